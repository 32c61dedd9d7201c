use std::path::PathBuf;

use thiserror::Error;

/// Everything that can go wrong reading or writing a file. Each message is one line that
/// names the file, the field (a JSON path such as `points[2][1]`) and the problem.
#[derive(Debug, Error)]
pub enum Error {
    /// The input is not valid JSON for the curve format.
    #[error("{file}: {path}: {message}")]
    Format {
        /// The file (or `<stdin>`).
        file: String,
        /// The JSON path of the offending field (`.` for the top level).
        path: String,
        /// What is wrong there.
        message: String,
    },
    /// The JSON is well formed but the curve it describes is not valid.
    #[error("{file}: {path}: {source}")]
    Curve {
        /// The file (or `<stdin>`).
        file: String,
        /// The JSON path of the offending field.
        path: String,
        /// The curve kernel's error.
        source: inbetween::Error,
    },
    /// The JSON is well formed but the keyframe track it describes is not valid (the
    /// message names the key).
    #[error("{file}: {source}")]
    Track {
        /// The file (or `<stdin>`).
        file: String,
        /// The animation crate's error.
        source: inbetween_anim::Error,
    },
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// PNG encoding or rasterisation failed.
    #[error("{}: {message}", path.display())]
    Render {
        /// The output file.
        path: PathBuf,
        /// What failed.
        message: String,
    },
}

/// `Result` with this crate's [`Error`](enum@Error).
pub type Result<T, E = Error> = core::result::Result<T, E>;
