//! Evaluated samples as CSV or JSON.

use std::fmt::Write;

use serde::Serialize;

/// One sampled parameter: the point and optionally derivatives `Q', Q'', ...`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sample {
    /// The parameter.
    pub t: f64,
    /// The point's coordinates.
    pub point: Vec<f64>,
    /// Derivatives of order 1, 2, ... (coordinates each); omitted when none were asked.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub derivatives: Vec<Vec<f64>>,
}

/// Coordinate names for a dimension: `x` for 1-D, `x, y[, z[, w]]` otherwise.
pub fn axis_names(dim: usize) -> &'static [&'static str] {
    &["x", "y", "z", "w"][..dim.clamp(1, 4)]
}

/// Formats a number with the shortest representation that round-trips (`3`, `2.775`).
pub fn num(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    format!("{v}")
}

/// CSV with a header `t,x,y,...,d1_x,d1_y,...`.
pub fn to_csv(samples: &[Sample], dim: usize) -> String {
    let axes = axis_names(dim);
    let orders = samples.first().map_or(0, |s| s.derivatives.len());
    let mut header: Vec<String> = vec!["t".into()];
    header.extend(axes.iter().map(|a| a.to_string()));
    for k in 1..=orders {
        header.extend(axes.iter().map(|a| format!("d{k}_{a}")));
    }
    let mut out = header.join(",");
    out.push('\n');
    for s in samples {
        let mut row = vec![num(s.t)];
        row.extend(s.point.iter().map(|&v| num(v)));
        for d in &s.derivatives {
            row.extend(d.iter().map(|&v| num(v)));
        }
        let _ = writeln!(out, "{}", row.join(","));
    }
    out
}

/// JSON: `{"dimension": d, "samples": [{"t", "point", "derivatives"?}, ...]}`.
pub fn to_json(samples: &[Sample], dim: usize) -> String {
    #[derive(Serialize)]
    struct Doc<'a> {
        dimension: usize,
        samples: &'a [Sample],
    }
    let mut s = serde_json::to_string_pretty(&Doc {
        dimension: dim,
        samples,
    })
    .expect("finite numbers serialise");
    s.push('\n');
    s
}

/// A plain-text table with right-aligned columns (the course's layout).
pub fn to_table(header: &[String], rows: &[Vec<f64>]) -> String {
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|r| r.iter().map(|&v| table_num(v)).collect())
        .collect();
    let widths: Vec<usize> = (0..header.len())
        .map(|c| {
            cells
                .iter()
                .map(|r| r[c].len())
                .chain([header[c].chars().count()])
                .max()
                .unwrap_or(1)
        })
        .collect();
    let mut out = String::new();
    let line = |out: &mut String, items: &[String]| {
        let parts: Vec<String> = items
            .iter()
            .zip(&widths)
            .map(|(s, &w)| format!("{s:>w$}"))
            .collect();
        let _ = writeln!(out, "{}", parts.join("  "));
    };
    line(&mut out, header);
    for r in &cells {
        line(&mut out, r);
    }
    out
}

/// Table numbers: rounded to 12 significant decimals so `0.30000000000000004` prints
/// as the course's `0.3`.
fn table_num(v: f64) -> String {
    let r = (v * 1e12).round() / 1e12;
    num(if r == 0.0 { 0.0 } else { r })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_header_and_rows() {
        let s = vec![Sample {
            t: 0.5,
            point: vec![1.0, 2.5],
            derivatives: vec![vec![3.0, 0.0]],
        }];
        assert_eq!(to_csv(&s, 2), "t,x,y,d1_x,d1_y\n0.5,1,2.5,3,0\n");
        let j: serde_json::Value = serde_json::from_str(&to_json(&s, 2)).unwrap();
        assert_eq!(j["samples"][0]["derivatives"][0][0], 3.0);
    }

    #[test]
    fn table_rounds_like_the_course() {
        let t = to_table(
            &["u".into(), "x(u)".into()],
            &[vec![0.30000000000000004, 2.6850000000000005]],
        );
        assert_eq!(t, "  u   x(u)\n0.3  2.685\n");
    }
}
