//! `inbetween schema`: the JSON Schema of the curve format, generated from its types.

use std::path::PathBuf;

/// Options of `inbetween schema`.
#[derive(clap::Args)]
pub struct Args {
    /// Write to this file (atomically) instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Prints or writes the schema.
pub fn run(args: Args) -> Result<(), String> {
    let mut s = inbetween_io::spec::schema();
    s.push('\n');
    crate::input::write_output(args.output.as_ref(), &s)
}
