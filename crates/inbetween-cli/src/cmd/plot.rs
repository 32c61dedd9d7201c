//! `inbetween plot`: draw a curve with its control polygon, hull and end tangents.

use std::path::PathBuf;

use inbetween_io::projection::Camera;

use crate::figures::{self, PlotOptions};

/// Options of `inbetween plot`.
#[derive(clap::Args)]
pub struct Args {
    /// Curve description (JSON); omit or `-` for standard input.
    file: Option<PathBuf>,
    /// Write an SVG here.
    #[arg(long)]
    svg: Option<PathBuf>,
    /// Write a PNG here (anti-aliased; labels from DejaVu Sans outlines).
    #[arg(long)]
    png: Option<PathBuf>,
    /// Canvas width in pixels.
    #[arg(long, default_value_t = 640)]
    width: u32,
    /// Canvas height in pixels.
    #[arg(long, default_value_t = 480)]
    height: u32,
    /// 3-D camera azimuth in degrees (rotation about z; 0 looks from +x).
    #[arg(long, default_value_t = Camera::default().azimuth, allow_hyphen_values = true)]
    azimuth: f64,
    /// 3-D camera elevation in degrees above the xy plane.
    #[arg(long, default_value_t = Camera::default().elevation, allow_hyphen_values = true)]
    elevation: f64,
    /// Points used to draw curves that have no exact Bezier path.
    #[arg(long, default_value_t = 400)]
    samples: usize,
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<(), String> {
    if args.svg.is_none() && args.png.is_none() {
        return Err("plot: give --svg FILE and/or --png FILE".into());
    }
    if !(16..=8192).contains(&args.width) || !(16..=8192).contains(&args.height) {
        return Err(format!(
            "--width/--height: must be 16 to 8192 pixels, got {}×{}",
            args.width, args.height
        ));
    }
    if !(2..=1_000_000).contains(&args.samples) {
        return Err(format!("--samples: must be 2 to 1000000, got {}", args.samples));
    }
    if !args.azimuth.is_finite() || !args.elevation.is_finite() {
        return Err("--azimuth/--elevation: must be finite".into());
    }
    let curve = crate::input::load_curve(args.file.as_deref())?;
    let opts = PlotOptions {
        width: args.width as f64,
        height: args.height as f64,
        camera: Camera {
            azimuth: args.azimuth,
            elevation: args.elevation,
        },
        samples: args.samples,
    };
    let fig = figures::curve_figure(&curve, &opts)?;
    figures::write_figure(&fig, args.svg.as_deref(), args.png.as_deref())
}
