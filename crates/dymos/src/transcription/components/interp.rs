//! Per-segment interpolation plans shared by the transcription components.

use crate::GridError;
use crate::grid::{GridData, Matrix, differentiation_matrix, interpolation_matrix};

/// For each segment: the global node indices of its "from" points and of its "to" points,
/// and the interpolation and differentiation matrices between them (in segment tau).
pub(crate) struct SegmentMaps {
    pub segs: Vec<SegMap>,
}

pub(crate) struct SegMap {
    /// Positions (into the component's "from" array) of the segment's from-points.
    pub from: Vec<usize>,
    /// Global node indices of the to-points.
    pub to: Vec<usize>,
    pub l: Matrix,
    pub d: Matrix,
}

impl SegmentMaps {
    /// From the nodes listed in `from_nodes` (global node indices, in order) to the nodes
    /// `to_nodes`, segment by segment.
    pub fn new(
        grid: &GridData,
        from_nodes: &[usize],
        to_nodes: &[usize],
    ) -> Result<Self, GridError> {
        let stau = grid.node_stau();
        let seg = grid.node_segment();
        let n_seg = grid.num_segments();
        // Bucket both node lists by segment in one pass each (in order).
        let (mut from_of, mut to_of) = (vec![Vec::new(); n_seg], vec![Vec::new(); n_seg]);
        for (k, &n) in from_nodes.iter().enumerate() {
            from_of[seg[n]].push(k);
        }
        for &n in to_nodes {
            to_of[seg[n]].push(n);
        }
        let mut segs = Vec::with_capacity(n_seg);
        for (from, to) in from_of.into_iter().zip(to_of) {
            let x: Vec<f64> = from.iter().map(|&k| stau[from_nodes[k]]).collect();
            let y: Vec<f64> = to.iter().map(|&n| stau[n]).collect();
            let l = interpolation_matrix(&x, &y)?;
            let d = differentiation_matrix(&x, &y)?;
            segs.push(SegMap { from, to, l, d });
        }
        Ok(SegmentMaps { segs })
    }
}
