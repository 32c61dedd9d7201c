//! `inbetween fit`: a G1 Bezier path through sampled points, as a curve description.

use std::io::Read;
use std::path::{Path, PathBuf};

use glam::{DVec2, DVec3};
use inbetween::fit::fit_curve;
use inbetween::measure::Nearest;
use inbetween_io::spec::Coords;

/// Options of `inbetween fit`.
#[derive(clap::Args)]
pub struct Args {
    /// Points as CSV, one `x,y` or `x,y,z` per line (a header line and `#` comments are
    /// skipped); omit or `-` for standard input.
    file: Option<PathBuf>,
    /// Every point ends up within this distance of the curve.
    #[arg(long, default_value_t = 0.5)]
    tolerance: f64,
    /// Write the curve description (JSON, type "spline") here instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Parses the CSV into rows of 2 or 3 numbers, naming the line of the first problem.
fn parse_points(text: &str, name: &str) -> Result<Vec<Vec<f64>>, String> {
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let parsed: Result<Vec<f64>, _> = cells.iter().map(|c| c.parse::<f64>()).collect();
        match parsed {
            Ok(v) if (2..=3).contains(&v.len()) && v.iter().all(|x| x.is_finite()) => rows.push(v),
            Ok(v) if !(2..=3).contains(&v.len()) => {
                return Err(format!(
                    "{name}: line {}: expected 2 or 3 numbers, got {}",
                    i + 1,
                    v.len()
                ));
            }
            Ok(_) => return Err(format!("{name}: line {}: numbers must be finite", i + 1)),
            Err(_) if rows.is_empty() && i == 0 => {} // a header
            Err(_) => {
                return Err(format!(
                    "{name}: line {}: `{line}` is not a row of numbers",
                    i + 1
                ));
            }
        }
        if let Some(first) = rows.first()
            && first.len() != rows[rows.len() - 1].len()
        {
            return Err(format!(
                "{name}: line {}: has {} coordinates, the first row has {}",
                i + 1,
                rows[rows.len() - 1].len(),
                first.len()
            ));
        }
    }
    Ok(rows)
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<(), String> {
    if !(args.tolerance > 0.0) || !args.tolerance.is_finite() {
        return Err(format!(
            "--tolerance: must be a positive number, got {}",
            args.tolerance
        ));
    }
    let (name, text) = match args.file.as_deref() {
        Some(p) if p != Path::new("-") => (
            p.display().to_string(),
            std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?,
        ),
        _ => {
            let mut s = String::new();
            std::io::stdin()
                .read_to_string(&mut s)
                .map_err(|e| format!("<stdin>: {e}"))?;
            ("<stdin>".to_string(), s)
        }
    };
    let rows = parse_points(&text, &name)?;
    if rows.len() < 2 {
        return Err(format!(
            "{name}: needs at least 2 points to fit, got {}",
            rows.len()
        ));
    }
    let json = match rows.first().map(Vec::len) {
        Some(3) => fit::<DVec3>(&rows, args.tolerance, &name)?,
        _ => fit::<DVec2>(&rows, args.tolerance, &name)?,
    };
    crate::input::write_output(args.output.as_ref(), &json)
}

fn fit<P: Coords>(rows: &[Vec<f64>], tol: f64, name: &str) -> Result<String, String> {
    let pts: Vec<P> = rows.iter().map(|r| P::from_coords(r)).collect();
    let spline = fit_curve(&pts, tol).map_err(|e| format!("{name}: {e}"))?;
    let worst = pts
        .iter()
        .map(|&p| spline.nearest(p).distance)
        .fold(0.0, f64::max);
    eprintln!("segments: {}, max distance: {worst:e}", spline.len());
    let points: Vec<Vec<f64>> = spline.points().into_iter().map(|p| p.coords()).collect();
    let doc = serde_json::json!({ "type": "spline", "points": points });
    Ok(format!(
        "{}\n",
        serde_json::to_string_pretty(&doc).expect("finite numbers")
    ))
}
