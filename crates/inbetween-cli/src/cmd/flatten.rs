//! `inbetween flatten`: a curve as a polyline, by one of the four methods, with stats.

use std::path::PathBuf;

use inbetween::Bezier;
use inbetween::draw::{self, Polyline};
use inbetween::spline::Spline;
use inbetween_io::samples::{self, Sample};
use inbetween_io::spec::{Coords, Loaded, LoadedCurve};

/// Options of `inbetween flatten`.
#[derive(clap::Args)]
pub struct Args {
    /// Curve description (JSON); omit or `-` for standard input.
    file: Option<PathBuf>,
    /// How to turn the curve into lines.
    #[arg(long, value_enum, default_value_t = Method::Adaptive)]
    method: Method,
    /// Maximum distance between curve and polyline (adaptive and flat).
    #[arg(long, default_value_t = 0.01)]
    tolerance: f64,
    /// Number of segments (step).
    #[arg(long, default_value_t = 32)]
    segments: usize,
    /// Subdivision depth (subdivide): 2^depth pieces per Bezier piece.
    #[arg(long, default_value_t = 4)]
    depth: u32,
    /// Output format of the polyline.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// The four drawing methods.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Method {
    /// Adaptive flattening with a guaranteed tolerance, close to the fewest segments
    /// (every curve type: polynomial pieces, circles, sines and NURBS).
    Adaptive,
    /// Equal parameter steps.
    Step,
    /// De Casteljau subdivision to a uniform depth.
    Subdivide,
    /// De Casteljau subdivision until each control polygon is flat within the tolerance.
    Flat,
}

/// Output formats.
#[derive(Clone, Copy, clap::ValueEnum)]
enum Format {
    /// `t,x,y,...` rows.
    Csv,
    /// `{"dimension", "samples": [{"t", "point"}]}`.
    Json,
}

/// Runs the subcommand: the polyline to the output, the statistics to stderr.
pub fn run(args: Args) -> Result<(), String> {
    if !(args.tolerance > 0.0) || !args.tolerance.is_finite() {
        return Err(format!(
            "--tolerance: must be a positive number, got {}",
            args.tolerance
        ));
    }
    if !(1..=10_000_000).contains(&args.segments) {
        return Err(format!(
            "--segments: must be 1 to 10000000, got {}",
            args.segments
        ));
    }
    if args.depth > 20 {
        return Err(format!("--depth: at most 20, got {}", args.depth));
    }
    let curve = crate::input::load_curve(args.file.as_deref())?;
    let text = match &curve {
        LoadedCurve::D1(c) => render(c, &args)?,
        LoadedCurve::D2(c) => render(c, &args)?,
        LoadedCurve::D3(c) => render(c, &args)?,
        LoadedCurve::D4(c) => render(c, &args)?,
    };
    crate::input::write_output(args.output.as_ref(), &text)
}

/// The pieces as one spline, where each starts at the parameter where the one before
/// ends (and the knots increase).
fn as_spline<P: Coords>(pieces: &[(f64, f64, Bezier<P>)]) -> Option<Spline<Bezier<P>>> {
    let joined = pieces.windows(2).all(|w| w[0].1 == w[1].0);
    let knots = std::iter::once(pieces.first()?.0)
        .chain(pieces.iter().map(|p| p.1))
        .collect();
    let segments = pieces.iter().map(|p| p.2.clone()).collect();
    joined.then(|| Spline::with_knots(segments, knots).ok()).flatten()
}

/// Joins per-piece polylines into one, mapping each piece's `[0, 1]` to its range.
fn join<P: Coords>(pieces: impl Iterator<Item = (f64, f64, Polyline<P>)>) -> Polyline<P> {
    let mut out = Polyline {
        points: Vec::new(),
        params: Vec::new(),
    };
    for (t0, t1, p) in pieces {
        let skip = usize::from(!out.points.is_empty());
        for (q, u) in p.points.iter().zip(&p.params).skip(skip) {
            out.points.push(*q);
            out.params.push(t0 + (t1 - t0) * u);
        }
    }
    out
}

fn render<P: Coords>(c: &Loaded<P>, args: &Args) -> Result<String, String> {
    let curve = &*c.curve;
    let needs_bezier = |name: &str| {
        format!(
            "--method {name}: needs a curve made of polynomial Bezier pieces (not a circle, sine or NURBS)"
        )
    };
    // Refuse work that no display needs: estimate the count first.
    const MAX_SEGMENTS: f64 = 5_000_000.0;
    let estimate: f64 = match args.method {
        Method::Step => args.segments as f64,
        Method::Subdivide => c.beziers.len().max(1) as f64 * 2f64.powi(args.depth as i32),
        _ if c.beziers.is_empty() => draw::optimal_segments(&curve, args.tolerance),
        _ => c
            .beziers
            .iter()
            .map(|(_, _, b)| draw::optimal_segments(b, args.tolerance))
            .sum(),
    };
    if estimate > MAX_SEGMENTS {
        return Err(format!(
            "--tolerance/--segments/--depth: would produce about {estimate:.0} segments, more than {MAX_SEGMENTS:.0}"
        ));
    }
    let poly = match args.method {
        Method::Adaptive => match &c.flatten {
            Some(flatten) => flatten(args.tolerance),
            None if !c.beziers.is_empty() => match as_spline(&c.beziers) {
                // A spline's pieces flatten as a run (the next one planned while this
                // one is drawn).
                Some(spline) => draw::flatten(&spline, args.tolerance),
                None => join(
                    c.beziers
                        .iter()
                        .map(|(a, b, bez)| (*a, *b, draw::flatten(bez, args.tolerance))),
                ),
            },
            None => draw::flatten_sampled(&curve, args.tolerance),
        },
        Method::Step => draw::step(&curve, args.segments),
        Method::Subdivide if !c.beziers.is_empty() => join(
            c.beziers
                .iter()
                .map(|(a, b, bez)| (*a, *b, draw::subdivide_depth(bez, args.depth).polyline)),
        ),
        Method::Flat if !c.beziers.is_empty() => join(
            c.beziers
                .iter()
                .map(|(a, b, bez)| (*a, *b, draw::subdivide_flat(bez, args.tolerance).polyline)),
        ),
        Method::Subdivide => return Err(needs_bezier("subdivide")),
        Method::Flat => return Err(needs_bezier("flat")),
    };
    let stats = draw::stats(&curve, &poly);
    eprintln!(
        "segments: {}, max deviation: {:e}",
        stats.segments, stats.max_deviation
    );
    let list: Vec<Sample> = poly
        .points
        .iter()
        .zip(&poly.params)
        .map(|(p, &t)| Sample {
            t,
            point: p.coords(),
            derivatives: Vec::new(),
        })
        .collect();
    Ok(match args.format {
        Format::Csv => samples::to_csv(&list, P::DIM),
        Format::Json => samples::to_json(&list, P::DIM),
    })
}
