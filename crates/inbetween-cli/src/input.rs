//! Reading the curve description and writing results.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use inbetween_io::spec::{self, LoadedCurve};

/// Reads FILE (or stdin for `None` / `-`): its name for messages and its text.
pub fn read_input(file: Option<&Path>) -> Result<(String, String), String> {
    match file {
        Some(p) if p != Path::new("-") => {
            let text = std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?;
            Ok((p.display().to_string(), text))
        }
        _ => {
            let mut text = String::new();
            std::io::stdin()
                .read_to_string(&mut text)
                .map_err(|e| format!("<stdin>: {e}"))?;
            Ok(("<stdin>".to_string(), text))
        }
    }
}

/// Reads FILE (or stdin for `None` / `-`) and validates the curve in it.
pub fn load_curve(file: Option<&Path>) -> Result<LoadedCurve, String> {
    let (name, text) = read_input(file)?;
    spec::load(&text, &name).map_err(|e| e.to_string())
}

/// Parses the values of `--at` (numbers, each finite), naming the first bad one.
pub fn parse_times(values: &[String]) -> Result<Vec<f64>, String> {
    values
        .iter()
        .enumerate()
        .map(|(i, text)| {
            let t: f64 = text
                .trim()
                .parse()
                .map_err(|_| format!("--at: value {} `{text}` is not a number", i + 1))?;
            if t.is_finite() {
                Ok(t)
            } else {
                Err(format!("--at: value {} `{text}` is not finite", i + 1))
            }
        })
        .collect()
}

/// Writes `text` to FILE atomically, or to stdout for `None` / `-`.
pub fn write_output(out: Option<&PathBuf>, text: &str) -> Result<(), String> {
    match out {
        Some(p) if p != Path::new("-") => {
            inbetween_io::atomic::write_atomic(p, text.as_bytes()).map_err(|e| e.to_string())
        }
        _ => {
            let mut stdout = std::io::stdout().lock();
            stdout
                .write_all(text.as_bytes())
                .and_then(|_| stdout.flush())
                .or_else(|e| {
                    // A closed pipe (`| head`) is not an error worth reporting.
                    if e.kind() == std::io::ErrorKind::BrokenPipe {
                        Ok(())
                    } else {
                        Err(format!("<stdout>: {e}"))
                    }
                })
        }
    }
}
