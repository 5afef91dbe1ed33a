//! Sampling arcs at `t_k = k·Δt`, ending at exactly t = 1.

use crate::Point;

/// One computed point of the curve: which arc, at which t, and where.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sample {
    /// Index of the arc, from 0.
    pub arc: usize,
    /// Parameter in [0, 1].
    pub t: f64,
    /// The point of the curve at `t`.
    pub point: Point,
}
