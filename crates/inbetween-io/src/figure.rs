//! A small drawing model in world coordinates (y up), written out by
//! [`svg`](crate::svg) and [`png`](crate::png).

use glam::DVec2;

/// An RGBA colour, 8 bits per channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Color(pub u8, pub u8, pub u8, pub u8);

impl Color {
    /// Opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Color(r, g, b, 255)
    }
    /// The same colour with alpha `a`.
    pub const fn alpha(self, a: u8) -> Self {
        Color(self.0, self.1, self.2, a)
    }
    /// `#rrggbb` for SVG.
    pub fn hex(&self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }
    /// Opacity in `[0, 1]`.
    pub fn opacity(&self) -> f64 {
        self.3 as f64 / 255.0
    }
}

/// The palette used by the CLI's figures.
pub mod palette {
    use super::Color;
    /// The curve.
    pub const CURVE: Color = Color::rgb(0x1f, 0x4e, 0x9c);
    /// A second curve.
    pub const CURVE2: Color = Color::rgb(0xc2, 0x41, 0x0c);
    /// A third curve.
    pub const CURVE3: Color = Color::rgb(0x15, 0x80, 0x3d);
    /// A fourth curve.
    pub const CURVE4: Color = Color::rgb(0x7e, 0x22, 0xce);
    /// Control polygons.
    pub const CONTROL: Color = Color::rgb(0x6b, 0x72, 0x80);
    /// Convex hulls (filled translucent).
    pub const HULL: Color = Color::rgb(0xfb, 0xbf, 0x24);
    /// Tangent arrows.
    pub const TANGENT: Color = Color::rgb(0xdc, 0x26, 0x26);
    /// Axes and grid.
    pub const GRID: Color = Color::rgb(0xe5, 0xe7, 0xeb);
    /// Text.
    pub const TEXT: Color = Color::rgb(0x11, 0x18, 0x27);
}

/// How a line is stroked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stroke {
    /// Colour.
    pub color: Color,
    /// Width in pixels.
    pub width: f64,
    /// Dash length in pixels (`None` for solid).
    pub dash: Option<f64>,
}

impl Stroke {
    /// A solid stroke.
    pub const fn solid(color: Color, width: f64) -> Self {
        Stroke {
            color,
            width,
            dash: None,
        }
    }
    /// A dashed stroke.
    pub const fn dashed(color: Color, width: f64, dash: f64) -> Self {
        Stroke {
            color,
            width,
            dash: Some(dash),
        }
    }
}

/// Text alignment relative to its anchor point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// Text starts at the point.
    Start,
    /// Text is centred on the point.
    Middle,
    /// Text ends at the point.
    End,
}

/// One thing to draw.
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// A polyline (optionally closed).
    Polyline {
        /// Vertices in world coordinates.
        points: Vec<DVec2>,
        /// Stroke.
        stroke: Stroke,
        /// Join the last vertex to the first.
        closed: bool,
    },
    /// A filled polygon.
    Polygon {
        /// Vertices in world coordinates.
        points: Vec<DVec2>,
        /// Fill colour (use alpha for translucency).
        fill: Color,
        /// Optional outline.
        stroke: Option<Stroke>,
    },
    /// An exact cubic Bezier (SVG `C` command; PNG via tiny-skia's cubic).
    Cubic {
        /// Control points.
        points: [DVec2; 4],
        /// Stroke.
        stroke: Stroke,
    },
    /// A filled dot of a radius in pixels.
    Dot {
        /// Centre.
        at: DVec2,
        /// Radius in pixels.
        radius: f64,
        /// Fill colour.
        fill: Color,
    },
    /// An arrow from `from` to `to` with a head at `to`.
    Arrow {
        /// Tail.
        from: DVec2,
        /// Head.
        to: DVec2,
        /// Stroke (the head is filled in the same colour).
        stroke: Stroke,
    },
    /// A text label (SVG text; in PNG filled from DejaVu Sans outlines).
    Text {
        /// Anchor point in world coordinates.
        at: DVec2,
        /// Offset in pixels (x right, y down) from the anchor.
        offset: DVec2,
        /// The text.
        text: String,
        /// Font size in pixels.
        size: f64,
        /// Colour.
        color: Color,
        /// Alignment.
        anchor: Anchor,
    },
}

/// A figure: items in world coordinates, mapped to a `width × height` pixel canvas so
/// that `world` (plus a margin) fits with equal scale on both axes.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Canvas width in pixels.
    pub width: f64,
    /// Canvas height in pixels.
    pub height: f64,
    /// The items, drawn in order.
    pub items: Vec<Item>,
    /// Keep the aspect ratio of the world (true for geometry, false for graphs).
    pub equal_axes: bool,
    /// Draw a light grid with labelled lines at round values.
    pub grid: bool,
}

/// The map from world coordinates to pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    /// Pixels per world unit along x and y.
    pub scale: DVec2,
    /// World point at the pixel origin's offset.
    pub world_min: DVec2,
    /// World box top (max y).
    pub world_max: DVec2,
    /// Margin in pixels.
    pub margin: f64,
}

impl Viewport {
    /// World → pixel (y down).
    pub fn to_px(&self, p: DVec2) -> DVec2 {
        DVec2::new(
            self.margin + (p.x - self.world_min.x) * self.scale.x,
            self.margin + (self.world_max.y - p.y) * self.scale.y,
        )
    }
}

impl Figure {
    /// An empty figure.
    pub fn new(width: f64, height: f64) -> Self {
        Figure {
            width,
            height,
            items: Vec::new(),
            equal_axes: true,
            grid: true,
        }
    }

    /// Adds an item.
    pub fn push(&mut self, item: Item) -> &mut Self {
        self.items.push(item);
        self
    }

    /// The world bounding box of everything drawn.
    pub fn world_bounds(&self) -> (DVec2, DVec2) {
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        let mut add = |p: DVec2| {
            if p.is_finite() {
                lo = lo.min(p);
                hi = hi.max(p);
            }
        };
        for item in &self.items {
            match item {
                Item::Polyline { points, .. } | Item::Polygon { points, .. } => {
                    points.iter().for_each(|&p| add(p))
                }
                Item::Cubic { points, .. } => points.iter().for_each(|&p| add(p)),
                Item::Dot { at, .. } | Item::Text { at, .. } => add(*at),
                Item::Arrow { from, to, .. } => {
                    add(*from);
                    add(*to)
                }
            }
        }
        if !lo.is_finite() {
            return (DVec2::ZERO, DVec2::ONE);
        }
        // Never a zero-size box: pad degenerate extents.
        let size = (hi - lo).max(DVec2::splat(1e-9));
        let pad = DVec2::new(
            if hi.x - lo.x < 1e-9 {
                size.y.max(1.0) * 0.5
            } else {
                0.0
            },
            if hi.y - lo.y < 1e-9 {
                size.x.max(1.0) * 0.5
            } else {
                0.0
            },
        );
        (lo - pad, hi + pad)
    }

    /// The viewport mapping the world box into the canvas with a 36 px margin.
    pub fn viewport(&self) -> Viewport {
        let margin = 36.0;
        let (lo, hi) = self.world_bounds();
        let size = hi - lo;
        let avail = DVec2::new(self.width - 2.0 * margin, self.height - 2.0 * margin);
        let mut scale = avail / size;
        let (mut lo, mut hi) = (lo, hi);
        if self.equal_axes {
            let s = scale.x.min(scale.y);
            scale = DVec2::splat(s);
            // Centre the world in the canvas.
            let extra = avail / s - size;
            lo -= extra * 0.5;
            hi += extra * 0.5;
        }
        Viewport {
            scale,
            world_min: lo,
            world_max: hi,
            margin,
        }
    }
}

impl Viewport {
    /// The round world values where grid lines go, `(xs, ys)`, about six across and
    /// five up.
    pub fn grid_lines(&self) -> (Vec<f64>, Vec<f64>) {
        let lines = |lo: f64, hi: f64, target: f64| {
            let step = nice_step(hi - lo, target);
            let first = (lo / step).ceil() as i64;
            let last = (hi / step + 1e-9).floor() as i64;
            (first..=last).map(|k| k as f64 * step).collect::<Vec<_>>()
        };
        (
            lines(self.world_min.x, self.world_max.x, 6.0),
            lines(self.world_min.y, self.world_max.y, 5.0),
        )
    }

    /// The tick labels of the grid: pixel position of each label's anchor, its text and
    /// alignment (x values along the bottom edge, y values right-aligned at the left).
    pub fn tick_labels(&self, canvas_height: f64) -> Vec<(DVec2, String, Anchor)> {
        let step = self.grid_steps();
        let (xs, ys) = self.grid_lines();
        let x_labels = xs.iter().map(|&x| {
            let px = self.to_px(DVec2::new(x, self.world_min.y)).x;
            (
                DVec2::new(px, canvas_height - 10.0),
                fmt_tick(x, step.x),
                Anchor::Middle,
            )
        });
        let y_labels = ys.iter().map(|&y| {
            let py = self.to_px(DVec2::new(self.world_min.x, y)).y;
            (DVec2::new(30.0, py + 3.5), fmt_tick(y, step.y), Anchor::End)
        });
        x_labels.chain(y_labels).collect()
    }

    /// The grid spacing along x and y.
    pub fn grid_steps(&self) -> DVec2 {
        let size = self.world_max - self.world_min;
        DVec2::new(nice_step(size.x, 6.0), nice_step(size.y, 5.0))
    }
}

/// A tick label with as many decimals as the step needs.
pub fn fmt_tick(value: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let v = if value.abs() < step * 1e-9 { 0.0 } else { value };
    format!("{v:.decimals$}")
}

/// Round grid spacing (1, 2 or 5 times a power of ten) giving about `target` lines.
pub fn nice_step(extent: f64, target: f64) -> f64 {
    if !(extent > 0.0) || !extent.is_finite() {
        return 1.0;
    }
    let raw = extent / target;
    let mag = 10f64.powf(raw.log10().floor());
    let norm = raw / mag;
    let k = if norm < 1.5 {
        1.0
    } else if norm < 3.5 {
        2.0
    } else if norm < 7.5 {
        5.0
    } else {
        10.0
    };
    k * mag
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viewport_fits_world_with_equal_scale() {
        let mut f = Figure::new(400.0, 300.0);
        f.push(Item::Polyline {
            points: vec![DVec2::ZERO, DVec2::new(4.0, 1.0)],
            stroke: Stroke::solid(palette::CURVE, 1.0),
            closed: false,
        });
        let v = f.viewport();
        assert_eq!(v.scale.x, v.scale.y);
        let a = v.to_px(DVec2::ZERO);
        let b = v.to_px(DVec2::new(4.0, 1.0));
        assert!(a.x >= 36.0 - 1e-9 && b.x <= 364.0 + 1e-9);
        assert!(b.y < a.y, "y is flipped");
    }

    #[test]
    fn nice_steps() {
        assert_eq!(nice_step(10.0, 5.0), 2.0);
        assert_eq!(nice_step(1.0, 4.0), 0.2);
        assert_eq!(nice_step(0.0, 4.0), 1.0);
    }
}
