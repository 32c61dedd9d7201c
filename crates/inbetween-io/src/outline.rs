//! Real outlines in: SVG path data (parsed by `svgtypes`) and glyph outlines from
//! TrueType/OpenType fonts (read by `ttf-parser`), as closed or open Bezier contours.

use glam::DVec2;
use inbetween::Bezier;

use crate::{Error, Result};

/// One contour: Bezier pieces of degree 1 to 3, each starting where the last ended.
#[derive(Clone, Debug, PartialEq)]
pub struct Contour {
    /// The pieces in order.
    pub pieces: Vec<Bezier<DVec2>>,
    /// Whether the contour was closed (`Z`, or every font contour).
    pub closed: bool,
}

impl Contour {
    fn push(&mut self, pts: Vec<DVec2>) {
        self.pieces.push(Bezier::new(pts).expect("finite points"));
    }
}

fn bad(file: &str, message: String) -> Error {
    Error::Format {
        file: file.into(),
        path: "d".into(),
        message,
    }
}

/// Parses SVG path data (`M`, `L`, `H`, `V`, `C`, `S`, `Q`, `T`, `A`, `Z`, absolute and
/// relative; arcs arrive as cubics) into contours.
///
/// ```
/// use inbetween_io::outline::svg_path;
/// let c = svg_path("M 0 0 C 0 10 10 10 10 0 Z", "inline").unwrap();
/// assert_eq!(c.len(), 1);
/// assert!(c[0].closed);
/// assert_eq!(c[0].pieces.len(), 2); // the curve and the closing line
/// ```
///
/// # Errors
/// [`Error::Format`] with the parser's message for malformed data or non-finite
/// numbers.
pub fn svg_path(d: &str, file: &str) -> Result<Vec<Contour>> {
    use svgtypes::SimplePathSegment as S;
    let mut out: Vec<Contour> = Vec::new();
    let mut current = Contour {
        pieces: Vec::new(),
        closed: false,
    };
    let (mut pen, mut start) = (DVec2::ZERO, DVec2::ZERO);
    for seg in svgtypes::SimplifyingPathParser::from(d) {
        let seg = seg.map_err(|e| bad(file, e.to_string()))?;
        let finite = |v: DVec2| {
            if v.is_finite() {
                Ok(v)
            } else {
                Err(bad(file, "non-finite coordinate".into()))
            }
        };
        match seg {
            S::MoveTo { x, y } => {
                if !current.pieces.is_empty() {
                    out.push(std::mem::replace(
                        &mut current,
                        Contour {
                            pieces: Vec::new(),
                            closed: false,
                        },
                    ));
                }
                pen = finite(DVec2::new(x, y))?;
                start = pen;
            }
            S::LineTo { x, y } => {
                let p = finite(DVec2::new(x, y))?;
                current.push(vec![pen, p]);
                pen = p;
            }
            S::Quadratic { x1, y1, x, y } => {
                let (c, p) = (finite(DVec2::new(x1, y1))?, finite(DVec2::new(x, y))?);
                current.push(vec![pen, c, p]);
                pen = p;
            }
            S::CurveTo { x1, y1, x2, y2, x, y } => {
                let (c1, c2, p) = (
                    finite(DVec2::new(x1, y1))?,
                    finite(DVec2::new(x2, y2))?,
                    finite(DVec2::new(x, y))?,
                );
                current.push(vec![pen, c1, c2, p]);
                pen = p;
            }
            S::ClosePath => {
                if pen != start {
                    current.push(vec![pen, start]);
                }
                current.closed = true;
                pen = start;
                out.push(std::mem::replace(
                    &mut current,
                    Contour {
                        pieces: Vec::new(),
                        closed: false,
                    },
                ));
            }
        }
    }
    if !current.pieces.is_empty() {
        out.push(current);
    }
    Ok(out)
}

struct Builder {
    contours: Vec<Contour>,
    pen: DVec2,
    start: DVec2,
    scale: f64,
    origin: DVec2,
}

impl Builder {
    fn at(&self, x: f32, y: f32) -> DVec2 {
        self.origin + DVec2::new(x as f64, y as f64) * self.scale
    }
    fn current(&mut self) -> &mut Contour {
        if self.contours.is_empty() {
            self.contours.push(Contour {
                pieces: Vec::new(),
                closed: true,
            });
        }
        let n = self.contours.len();
        &mut self.contours[n - 1]
    }
}

impl ttf_parser::OutlineBuilder for Builder {
    fn move_to(&mut self, x: f32, y: f32) {
        self.pen = self.at(x, y);
        self.start = self.pen;
        self.contours.push(Contour {
            pieces: Vec::new(),
            closed: true,
        });
    }
    fn line_to(&mut self, x: f32, y: f32) {
        let p = self.at(x, y);
        let pen = self.pen;
        self.current().push(vec![pen, p]);
        self.pen = p;
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let (c, p) = (self.at(x1, y1), self.at(x, y));
        let pen = self.pen;
        self.current().push(vec![pen, c, p]);
        self.pen = p;
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let (c1, c2, p) = (self.at(x1, y1), self.at(x2, y2), self.at(x, y));
        let pen = self.pen;
        self.current().push(vec![pen, c1, c2, p]);
        self.pen = p;
    }
    fn close(&mut self) {
        if self.pen != self.start {
            let (pen, start) = (self.pen, self.start);
            self.current().push(vec![pen, start]);
        }
        self.pen = self.start;
    }
}

/// The outlines of `text` set in the font `font` (TrueType or OpenType bytes) at `size`
/// units per em, on a baseline from the origin, y up: one list of contours per glyph,
/// advanced by the font's horizontal metrics (no kerning or shaping).
///
/// # Errors
/// [`Error::Format`] when the font cannot be parsed or lacks a glyph for a character.
pub fn text_outlines(font: &[u8], text: &str, size: f64, file: &str) -> Result<Vec<Vec<Contour>>> {
    let face = ttf_parser::Face::parse(font, 0).map_err(|e| Error::Format {
        file: file.into(),
        path: ".".into(),
        message: format!("not a usable font: {e}"),
    })?;
    let scale = size / face.units_per_em() as f64;
    let mut x = 0.0;
    let mut glyphs = Vec::new();
    for ch in text.chars() {
        let id = face.glyph_index(ch).ok_or_else(|| Error::Format {
            file: file.into(),
            path: ".".into(),
            message: format!("the font has no glyph for {ch:?}"),
        })?;
        let mut b = Builder {
            contours: Vec::new(),
            pen: DVec2::ZERO,
            start: DVec2::ZERO,
            scale,
            origin: DVec2::new(x, 0.0),
        };
        face.outline_glyph(id, &mut b);
        glyphs.push(b.contours.into_iter().filter(|c| !c.pieces.is_empty()).collect());
        x += face.glyph_hor_advance(id).unwrap_or(0) as f64 * scale;
    }
    Ok(glyphs)
}

/// DejaVu Sans, shipped with the project (its licence is in `assets/fonts`), for the demo
/// and the tests.
pub const DEJAVU_SANS: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

#[cfg(test)]
mod tests {
    use super::*;
    use inbetween::Curve;

    #[test]
    fn svg_commands_become_contours() {
        let c = svg_path(
            "M10 10 h 20 v 20 H 10 z m 40 0 q 10 -10 20 0 t 20 0 a 5 5 0 0 1 10 0",
            "t",
        )
        .unwrap();
        assert_eq!(c.len(), 2);
        assert!(c[0].closed && !c[1].closed);
        assert_eq!(c[0].pieces.len(), 4);
        assert_eq!(
            c[0].pieces[1].points(),
            &[DVec2::new(30.0, 10.0), DVec2::new(30.0, 30.0)]
        );
        // Pieces join end to end.
        for contour in &c {
            for w in contour.pieces.windows(2) {
                assert!((w[0].end() - w[1].start()).length() < 1e-9);
            }
        }
        // The arc ends where the data says.
        assert!((c[1].pieces.last().unwrap().end() - DVec2::new(100.0, 10.0)).length() < 1e-9);
        assert!(
            svg_path("M 0 0 L 1", "bad.svg")
                .unwrap_err()
                .to_string()
                .starts_with("bad.svg: d: ")
        );
    }

    #[test]
    fn glyphs_have_closed_contours() {
        let g = text_outlines(DEJAVU_SANS, "o8", 100.0, "DejaVuSans.ttf").unwrap();
        assert_eq!(g.len(), 2);
        assert_eq!(g[0].len(), 2, "an o has an outer and an inner contour");
        assert_eq!(g[1].len(), 3, "an 8 has three");
        for contour in g.iter().flatten() {
            let (first, last) = (contour.pieces[0].start(), contour.pieces.last().unwrap().end());
            assert!((first - last).length() < 1e-9);
        }
        // The second glyph starts after the first one's advance.
        let min_x = |gl: &Vec<Contour>| {
            gl.iter()
                .flat_map(|c| c.pieces.iter().flat_map(|p| p.points().to_vec()))
                .map(|p| p.x)
                .fold(f64::MAX, f64::min)
        };
        assert!(min_x(&g[1]) > min_x(&g[0]) + 30.0);
        assert!(text_outlines(b"not a font", "a", 10.0, "x.ttf").is_err());
    }
}
