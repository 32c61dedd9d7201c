//! Wavefront OBJ: reading the positions and faces of a mesh in file order, and writing
//! a pose back.
//!
//! The reader keeps the `v` lines in the order of the file, which is what vertex
//! correspondence means: the poses of one face exported from one tool, and glTF files
//! made from them, number their vertices the same way. (General-purpose OBJ loaders such
//! as `tobj` renumber vertices in order of first use by the faces, which breaks that
//! correspondence, so this reader is the crate's own.) Polygons become triangle fans;
//! texture and normal indices (`v/vt/vn`) are read past; `#` comments, groups and
//! materials are ignored. Every error names the file and line.

use std::fmt::Write as _;
use std::path::Path;

use glam::Vec3;

use crate::error::{Error, Result, io_error};
use crate::mesh::Mesh;

/// Reads an OBJ file into a [`Mesh`] named after the file's stem.
pub fn read_obj(path: &Path) -> Result<Mesh> {
    let bytes = std::fs::read(path).map_err(io_error(path))?;
    let text = String::from_utf8_lossy(&bytes);
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| path.display().to_string());
    parse_obj(&name, &text)
}

/// Parses OBJ text into a [`Mesh`] called `name` (errors name it as the file).
///
/// ```
/// let mesh = inbetween_face::obj::parse_obj("quad", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n").unwrap();
/// assert_eq!(mesh.triangles(), &[[0, 1, 2], [0, 2, 3]]);
/// ```
pub fn parse_obj(name: &str, text: &str) -> Result<Mesh> {
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    let error = |line: usize, message: String| Error::Obj {
        file: name.to_string(),
        line,
        message,
    };
    for (number, line) in text.lines().enumerate() {
        let line_no = number + 1;
        let line = line.split('#').next().unwrap_or("");
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => {
                let mut xyz = [0.0f32; 3];
                for (k, c) in xyz.iter_mut().enumerate() {
                    let word = words
                        .next()
                        .ok_or_else(|| error(line_no, format!("vertex has {k} coordinates, not 3")))?;
                    *c = word
                        .parse()
                        .map_err(|_| error(line_no, format!("{word:?} is not a number")))?;
                    if !c.is_finite() {
                        return Err(error(line_no, format!("coordinate {word:?} is not finite")));
                    }
                }
                positions.push(Vec3::from_array(xyz));
            }
            Some("f") => {
                let mut corners = Vec::with_capacity(4);
                for word in words {
                    let index = word.split('/').next().unwrap_or("");
                    let i: i64 = index
                        .parse()
                        .map_err(|_| error(line_no, format!("{word:?} is not a vertex index")))?;
                    // 1-based, or negative: relative to the vertices read so far.
                    let n = positions.len() as i64;
                    let resolved = if i > 0 { i - 1 } else { n + i };
                    if i == 0 || resolved < 0 || resolved >= n {
                        return Err(error(
                            line_no,
                            format!("vertex index {i} is outside the {n} vertices read so far"),
                        ));
                    }
                    corners.push(resolved as u32);
                }
                if corners.len() < 3 {
                    return Err(error(
                        line_no,
                        format!("a face needs 3 vertices, not {}", corners.len()),
                    ));
                }
                for k in 1..corners.len() - 1 {
                    triangles.push([corners[0], corners[k], corners[k + 1]]);
                }
            }
            _ => {}
        }
    }
    if positions.is_empty() {
        return Err(Error::Obj {
            file: name.to_string(),
            line: text.lines().count(),
            message: "no vertices".into(),
        });
    }
    Mesh::new(name, positions, triangles)
}

/// The OBJ text of `mesh` in the pose `positions` (triangles, 1-based), after `header`
/// lines written as `#` comments (licence notices travel with derived poses).
pub fn obj_text(mesh: &Mesh, positions: &[Vec3], header: &[&str]) -> String {
    let mut out = String::with_capacity(positions.len() * 32 + mesh.triangles().len() * 24);
    for line in header {
        let _ = writeln!(out, "# {line}");
    }
    for p in positions {
        let _ = writeln!(out, "v {} {} {}", p.x, p.y, p.z);
    }
    for [a, b, c] in mesh.triangles() {
        let _ = writeln!(out, "f {} {} {}", a + 1, b + 1, c + 1);
    }
    out
}
