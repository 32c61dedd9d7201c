//! `inbetween length`: arc length, of the whole curve or a range, and its inverse.

use std::path::PathBuf;

use inbetween::measure::ArcLength;
use inbetween_io::spec::{Coords, Loaded, LoadedCurve};

/// Options of `inbetween length`.
#[derive(clap::Args)]
pub struct Args {
    /// Curve description (JSON); omit or `-` for standard input.
    file: Option<PathBuf>,
    /// Absolute accuracy of the length, in the curve's units.
    #[arg(long, default_value_t = 1e-9)]
    accuracy: f64,
    /// Start of the parameter range (default: start of the domain).
    #[arg(long, allow_hyphen_values = true)]
    from: Option<f64>,
    /// End of the parameter range (default: end of the domain).
    #[arg(long, allow_hyphen_values = true)]
    to: Option<f64>,
    /// Instead of the length, print the parameter where the length from the start
    /// reaches this value.
    #[arg(long)]
    at_length: Option<f64>,
}

/// Runs the subcommand: prints one number.
pub fn run(args: Args) -> Result<(), String> {
    if !(args.accuracy > 0.0) || !args.accuracy.is_finite() {
        return Err(format!(
            "--accuracy: must be a positive number, got {}",
            args.accuracy
        ));
    }
    for (name, v) in [
        ("--from", args.from),
        ("--to", args.to),
        ("--at-length", args.at_length),
    ] {
        if let Some(v) = v
            && !v.is_finite()
        {
            return Err(format!("{name}: must be finite, got {v}"));
        }
    }
    let curve = crate::input::load_curve(args.file.as_deref())?;
    let value = match &curve {
        LoadedCurve::D1(c) => measure(c, &args),
        LoadedCurve::D2(c) => measure(c, &args),
        LoadedCurve::D3(c) => measure(c, &args),
        LoadedCurve::D4(c) => measure(c, &args),
    };
    crate::input::write_output(None, &format!("{value}\n"))
}

fn measure<P: Coords>(c: &Loaded<P>, args: &Args) -> f64 {
    let curve = &*c.curve;
    let (a, b) = curve.domain();
    match args.at_length {
        Some(s) => curve.inv_arclen(s, args.accuracy),
        None => curve.arclen_range(args.from.unwrap_or(a), args.to.unwrap_or(b), args.accuracy),
    }
}
