//! `inbetween sample`: evaluate a curve at parameters.

use std::path::PathBuf;

use inbetween_io::samples::{self, Sample};
use inbetween_io::spec::{Coords, Loaded, LoadedCurve};

/// Options of `inbetween sample`.
#[derive(clap::Args)]
pub struct Args {
    /// Curve description (JSON); omit or `-` for standard input.
    file: Option<PathBuf>,
    /// Number of equal parameter steps over the curve's domain (N + 1 samples, ends
    /// included). Default 10, the course's u = 0, 0.1, ..., 1.
    #[arg(long, conflicts_with = "at")]
    steps: Option<usize>,
    /// Explicit parameters, comma separated (in the curve's domain units; values
    /// outside it extrapolate).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    at: Vec<String>,
    /// Also output derivatives of order 1..=K.
    #[arg(long, default_value_t = 0)]
    derivatives: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    format: Format,
    /// Print the course's table instead: `u, u², u³, x(u)` for polynomials,
    /// `u, x, y[, z]` otherwise.
    #[arg(long)]
    table: bool,
    /// Write to this file (atomically) instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Output formats.
#[derive(Clone, Copy, clap::ValueEnum)]
enum Format {
    /// Comma-separated values with a header row.
    Csv,
    /// A JSON document `{"dimension", "samples": [{"t", "point", "derivatives"}]}`.
    Json,
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<(), String> {
    const MAX_STEPS: usize = 10_000_000;
    if let Some(n) = args.steps
        && (n == 0 || n > MAX_STEPS)
    {
        return Err(format!("--steps: must be between 1 and {MAX_STEPS}, got {n}"));
    }
    if args.derivatives > 16 {
        return Err(format!(
            "--derivatives: at most 16 orders, got {}",
            args.derivatives
        ));
    }
    let at = crate::input::parse_times(&args.at)?;
    let curve = crate::input::load_curve(args.file.as_deref())?;
    let text = match &curve {
        LoadedCurve::D1(c) => render(c, &args, &at),
        LoadedCurve::D2(c) => render(c, &args, &at),
        LoadedCurve::D3(c) => render(c, &args, &at),
        LoadedCurve::D4(c) => render(c, &args, &at),
    };
    crate::input::write_output(args.output.as_ref(), &text)
}

/// The parameters to sample at: explicit ones, or `steps` equal steps over the domain.
fn parameters(domain: (f64, f64), steps: Option<usize>, at: &[f64]) -> Vec<f64> {
    if !at.is_empty() {
        return at.to_vec();
    }
    let n = steps.unwrap_or(10);
    (0..=n)
        .map(|i| {
            if i == n {
                domain.1
            } else {
                domain.0 + (domain.1 - domain.0) * i as f64 / n as f64
            }
        })
        .collect()
}

fn render<P: Coords>(c: &Loaded<P>, args: &Args, at: &[f64]) -> String {
    let ts = parameters(c.curve.domain(), args.steps, at);
    if args.table {
        return table(c, &ts);
    }
    let list: Vec<Sample> = ts
        .iter()
        .map(|&t| Sample {
            t,
            point: c.curve.eval(t).coords(),
            derivatives: (1..=args.derivatives)
                .map(|k| c.curve.derivative(t, k).coords())
                .collect(),
        })
        .collect();
    match args.format {
        Format::Csv => samples::to_csv(&list, P::DIM),
        Format::Json => samples::to_json(&list, P::DIM),
    }
}

/// The course's table: powers of `u` then the value for polynomials, else `u, x, y...`.
fn table<P: Coords>(c: &Loaded<P>, ts: &[f64]) -> String {
    let axes = samples::axis_names(P::DIM);
    let mut header = vec!["u".to_string()];
    let degree = c.polynomial.as_ref().map(|p| p.degree());
    if let Some(n) = degree {
        for k in 2..=n {
            header.push(format!("u{}", superscript(k)));
        }
    }
    header.extend(axes.iter().map(|a| format!("{a}(u)")));
    let rows: Vec<Vec<f64>> = ts
        .iter()
        .map(|&u| {
            let mut row = vec![u];
            if let Some(n) = degree {
                row.extend((2..=n).map(|k| u.powi(k as i32)));
            }
            row.extend(c.curve.eval(u).coords());
            row
        })
        .collect();
    samples::to_table(&header, &rows)
}

fn superscript(k: usize) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    k.to_string()
        .chars()
        .map(|c| DIGITS[c.to_digit(10).unwrap_or(0) as usize])
        .collect()
}
