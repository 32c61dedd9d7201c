//! `inbetween`: sample, plot and demonstrate parametric curves.
//!
//! ```text
//! inbetween demo [--out DIR]                      the gallery page of every curve
//! inbetween sample [FILE] [--steps N | --at T,..] [--derivatives K] [--format csv|json] [--table] [-o FILE]
//! inbetween plot [FILE] --svg OUT.svg [--png OUT.png] [--azimuth A --elevation E]
//! inbetween schema [-o FILE]                      the JSON Schema of the curve format
//! inbetween length [FILE] [--accuracy A] [--from T --to T | --at-length S]
//! inbetween flatten [FILE] [--method adaptive|step|subdivide|flat] [--tolerance τ] [-o FILE]
//! inbetween fit [POINTS.csv] [--tolerance τ] [-o curve.json]
//! inbetween track [FILE] [--rate R | --at T,..] [--format csv|json] [-o FILE]
//! inbetween face blend [--model M.glb] --weights a=1,.. | --controls "jaw open=0.5" [--plane ..|--mask M.json --inside ..] -o OUT.obj|png
//! inbetween face pca [--model M.glb | --poses A.obj,B.obj,..]
//! inbetween face bake [--model M.glb] [--animation NAME | --controls C.json] [--rate R] -o DIR
//! ```
//!
//! A missing FILE or `-` reads standard input. Errors print one line
//! (`inbetween: error: FILE: FIELD: problem`) and exit with status 1.

mod cmd;
mod figures;
mod ict;
mod input;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Parametric curves for animation and drawing.
#[derive(Parser)]
#[command(name = "inbetween", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Write the gallery page showing every curve of the library (no input needed).
    Demo(cmd::demo::Args),
    /// Evaluate a curve description at parameters; CSV, JSON or the course's table.
    Sample(cmd::sample::Args),
    /// Draw a curve with its control polygon, convex hull and end tangents (SVG/PNG).
    Plot(cmd::plot::Args),
    /// Print the JSON Schema of the curve description format.
    Schema(cmd::schema::Args),
    /// Arc length of a curve (or a range), or the parameter at a given length.
    Length(cmd::length::Args),
    /// Turn a curve into a polyline (adaptive, step, subdivide, flat) with its statistics.
    Flatten(cmd::flatten::Args),
    /// Sample a keyframe track (JSON) at times or at a frame rate, as CSV or JSON.
    Track(cmd::track::Args),
    /// Fit a G1 Bezier path to points (CSV in, curve description out).
    Fit(cmd::fit::Args),
    /// Facial animation: blend poses (regional blends, rig controls), PCA, bake.
    Face(cmd::face::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Demo(a) => cmd::demo::run(a),
        Command::Sample(a) => cmd::sample::run(a),
        Command::Plot(a) => cmd::plot::run(a),
        Command::Schema(a) => cmd::schema::run(a),
        Command::Length(a) => cmd::length::run(a),
        Command::Flatten(a) => cmd::flatten::run(a),
        Command::Fit(a) => cmd::fit::run(a),
        Command::Track(a) => cmd::track::run(a),
        Command::Face(a) => cmd::face::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            // One line, whatever the message held.
            let one_line = message.replace('\n', " ");
            eprintln!("inbetween: error: {one_line}");
            ExitCode::FAILURE
        }
    }
}
