//! Errors of the face crate: every one names the file, pose or shape and the element.

use std::path::PathBuf;

/// A face-crate error.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// A mesh file is malformed (truncated, a bad number, an index out of range).
    #[error("{file}: line {line}: {message}")]
    Obj {
        /// The file (or the name given to the text).
        file: String,
        /// The 1-based line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A glTF file is malformed or lacks what is needed.
    #[error("{file}: {message}")]
    Gltf {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// A coordinate is NaN or infinite.
    #[error("{mesh}: vertex {vertex} has a non-finite coordinate")]
    NonFinite {
        /// The mesh, pose or shape.
        mesh: String,
        /// The vertex index.
        vertex: usize,
    },
    /// A triangle refers to a vertex that does not exist.
    #[error("{mesh}: triangle {triangle} refers to vertex {vertex}, but there are {count} vertices")]
    BadIndex {
        /// The mesh.
        mesh: String,
        /// The triangle index.
        triangle: usize,
        /// The vertex it names.
        vertex: u32,
        /// The number of vertices.
        count: usize,
    },
    /// Two meshes (poses, shapes, masks) do not correspond vertex for vertex.
    #[error("{other} does not correspond to {reference}: {what}")]
    Mismatch {
        /// The mesh the others are checked against.
        reference: String,
        /// The mesh that differs.
        other: String,
        /// How it differs (counts, or the first differing triangle).
        what: String,
    },
    /// A shape, control, target or weight name is not known.
    #[error("no {kind} named {name:?}")]
    UnknownName {
        /// What was looked for (shape, control, ...).
        kind: &'static str,
        /// The name.
        name: String,
    },
    /// A weight or control value is NaN, infinite or outside the allowed range.
    #[error("{what} = {value} is outside {lo}..={hi}")]
    OutOfRange {
        /// The weight or control.
        what: String,
        /// The value given.
        value: f64,
        /// The lower end.
        lo: f64,
        /// The upper end.
        hi: f64,
    },
    /// Something that needs data got none (no shapes, no poses, no vertices).
    #[error("{0}")]
    Empty(String),
    /// An invalid parameter (a negative blend width, a zero plane normal, ...).
    #[error("{0}")]
    Invalid(String),
}

/// The face crate's result.
pub type Result<T> = std::result::Result<T, Error>;

pub(crate) fn io_error(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> Error + '_ {
    move |source| Error::Io {
        path: path.to_path_buf(),
        source,
    }
}
