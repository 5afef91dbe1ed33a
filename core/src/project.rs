//! The project model: the curve type, the placed points and vectors, and the recorded sampling.
//!
//! A project is plain data. It does not know how to compute a curve; it is what
//! a project file (CSV) holds and what the UI keeps.

use crate::{CurveKind, Point};

/// What one placed entry is: a control point or the tip of a Hermite vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum EntryKind {
    /// A control point (`P` row).
    P,
    /// The tip of the Hermite vector of the control point with the same index (`V` row).
    V,
}

/// One placed entry: a control point or a vector tip, with its index.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Entry {
    /// Control point or vector tip.
    pub kind: EntryKind,
    /// The index of the control point (a `V` has the index of its point).
    pub index: usize,
    /// Where it was placed in the logical plane.
    pub point: Point,
}

/// A CurveLab project: what a project file holds.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Project {
    /// The curve type from the `# curve:` line; `None` if the file had none.
    pub curve: Option<CurveKind>,
    /// The placed entries in placement order (Hermite: P0, V0, P1, V1, …).
    pub entries: Vec<Entry>,
    /// Per arc, the t values of its recorded samples (`C` rows), for replay.
    /// Empty when the file had no `C` rows.
    pub recorded_ts: Vec<Vec<f64>>,
    /// Other `# key: value` lines, in file order, kept as they were read.
    pub metadata: Vec<(String, String)>,
    /// Whether the file has the optional `s` column (the length of the curve to each `C` row's
    /// sample), so that writing the project again writes it too. Its values are not kept: the
    /// writer measures them from the curve.
    #[serde(default)]
    pub length_column: bool,
}

impl Entry {
    /// A control point with index `index`.
    pub const fn p(index: usize, point: Point) -> Self {
        Self {
            kind: EntryKind::P,
            index,
            point,
        }
    }

    /// The tip of the vector of control point `index`.
    pub const fn v(index: usize, point: Point) -> Self {
        Self {
            kind: EntryKind::V,
            index,
            point,
        }
    }
}

impl Project {
    /// The ordered point list the curve math takes: every entry's point, in
    /// placement order (Hermite reads it as alternating P, V).
    pub fn placed(&self) -> Vec<Point> {
        self.entries.iter().map(|e| e.point).collect()
    }

    /// How many entries of `kind` there are (control points P, or Hermite vectors V).
    pub fn count(&self, kind: EntryKind) -> usize {
        self.entries.iter().filter(|e| e.kind == kind).count()
    }

    /// The value of the metadata line `# key: value`, if any (the key in any case).
    pub fn meta(&self, key: &str) -> Option<&str> {
        self.metadata
            .iter()
            .find(|(k, _)| k.eq_ignore_ascii_case(key))
            .map(|(_, v)| v.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placed_keeps_placement_order() {
        let project = Project {
            entries: vec![
                Entry::p(0, Point::new(1.0, 2.0)),
                Entry::v(0, Point::new(3.0, 4.0)),
                Entry::p(1, Point::new(5.0, 6.0)),
            ],
            ..Project::default()
        };
        let placed = project.placed();
        assert_eq!(
            placed,
            vec![
                Point::new(1.0, 2.0),
                Point::new(3.0, 4.0),
                Point::new(5.0, 6.0)
            ],
            "placed: {placed:?}"
        );
    }

    #[test]
    fn meta_finds_keys_in_any_case() {
        let project = Project {
            metadata: vec![("Exercise".into(), "3".into())],
            ..Project::default()
        };
        assert_eq!(project.meta("exercise"), Some("3"), "{project:?}");
        assert_eq!(project.meta("student"), None, "{project:?}");
    }
}
