//! `inbetween track`: sample a keyframe track at times or at a frame rate.

use std::path::PathBuf;

/// Options of `inbetween track`.
#[derive(clap::Args)]
pub struct Args {
    /// Track description (JSON, see the README); omit or `-` for standard input.
    file: Option<PathBuf>,
    /// Frames per second: samples from the first key to the last (default 24).
    #[arg(long, conflicts_with = "at")]
    rate: Option<f64>,
    /// Explicit times, comma separated (times outside the keys extrapolate).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    at: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Output formats.
#[derive(Clone, Copy, clap::ValueEnum)]
enum Format {
    /// `t,v` or `t,x,y[,z[,w]]` with a header row.
    Csv,
    /// `{"dimension", "samples": [{"t", "value"}]}`.
    Json,
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<(), String> {
    const MAX_SAMPLES: f64 = 10_000_000.0;
    let at = crate::input::parse_times(&args.at)?;
    let rate = args.rate.unwrap_or(24.0);
    if !(rate > 0.0) || !rate.is_finite() {
        return Err(format!(
            "--rate: must be a positive number of frames per second, got {rate}"
        ));
    }
    let (name, text) = crate::input::read_input(args.file.as_deref())?;
    let track = inbetween_io::track::load(&text, &name).map_err(|e| e.to_string())?;
    let times = if at.is_empty() {
        let (a, b) = track.span();
        let frames = ((b - a) * rate + 1e-9).floor();
        if frames > MAX_SAMPLES {
            return Err(format!(
                "--rate: {frames} frames over the keys; at most {MAX_SAMPLES}"
            ));
        }
        (0..=frames as usize).map(|f| a + f as f64 / rate).collect()
    } else {
        at
    };
    let dim = track.dimension();
    let mut out = String::new();
    match args.format {
        Format::Csv => {
            let names = ["x", "y", "z", "w"];
            let header: Vec<&str> = if dim == 1 {
                vec!["v"]
            } else {
                names[..dim].to_vec()
            };
            out.push_str(&format!("t,{}\n", header.join(",")));
            for t in times {
                let v: Vec<String> = track.sample(t).iter().map(|x| x.to_string()).collect();
                out.push_str(&format!("{t},{}\n", v.join(",")));
            }
        }
        Format::Json => {
            let samples: Vec<serde_json::Value> = times
                .iter()
                .map(|&t| serde_json::json!({"t": t, "value": track.sample(t)}))
                .collect();
            out = serde_json::to_string_pretty(&serde_json::json!({"dimension": dim, "samples": samples}))
                .map_err(|e| e.to_string())?;
            out.push('\n');
        }
    }
    crate::input::write_output(args.output.as_ref(), &out)
}
