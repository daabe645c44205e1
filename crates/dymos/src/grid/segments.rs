//! The segment layout of a phase ([`GridData`]): where the nodes are and what role each one plays.

use std::ops::Range;

use super::birkhoff::BirkhoffNodes;
use super::cgl::cgl;
use super::lgl::lgl;
use super::lgr::lgr;
use super::picard::PicardDirection;
use super::spec::{GridSpec, Transcription, segment_ends, segment_orders};
use crate::error::GridError;

/// A checked segment layout: every node's location and role, and the maps from nodes to
/// design-variable inputs.
///
/// A phase spans $\tau \in [-1, 1]$ ("phase tau", `ptau`), split by segment ends
/// $-1 = e_0 < e_1 < \dots < e_S = 1$. Inside segment $s$ each node has a segment tau
/// $\sigma \in [-1, 1]$ (`stau`) with $\tau = e_s + (\sigma + 1)\,(e_{s+1} - e_s)/2$, so
/// $d\tau/d\sigma = (e_{s+1} - e_s)/2$.
///
/// | transcription | nodes per segment of order $k$ | state discretization | collocation | controls |
/// |---|---|---|---|---|
/// | Gauss-Lobatto ($k$ odd, $\ge 3$) | the $k$ LGL nodes | even indices $0, 2, \dots, k-1$ | odd indices | all $k$ nodes |
/// | Radau ($k \ge 1$) | the $k$ LGR nodes and $\sigma = 1$ | all $k + 1$ nodes | the $k$ LGR nodes | the $k$ LGR nodes |
/// | Birkhoff ($k \ge 3$, one or several segments) | the $k$ LGL or CGL nodes | all nodes | all nodes | all nodes |
/// | analytic ($k \ge 2$) | the $k$ LGL nodes | first node (unused: the states are outputs) | none | none |
/// | Picard shooting ($k \ge 2$) | the $k$ LGL or CGL nodes | the phase's first (forward) or last (backward) node | none | all nodes |
///
/// Nodes on a segment boundary appear once per segment in the node list. With
/// `compressed = true` the state values at a boundary are one design value shared by both
/// segments (the *input map* sends both nodes to the same input index); so are Gauss-Lobatto
/// control values. Radau controls live only at LGR nodes, which never sit on the segment end,
/// so they are never shared and need explicit value-continuity constraints.
///
/// Node indices run over all nodes of all segments in order (boundary nodes appear once per
/// segment). Build one with [`GridSpec::build`].
#[derive(Debug, Clone, PartialEq)]
pub struct GridData {
    transcription: Transcription,
    compressed: bool,
    orders: Vec<usize>,
    segment_ends: Vec<f64>,
    node_ptau: Vec<f64>,
    node_stau: Vec<f64>,
    node_segment: Vec<usize>,
    segment_nodes: Vec<Range<usize>>,
    state_disc: Vec<usize>,
    col: Vec<usize>,
    control_disc: Vec<usize>,
    state_input_map: Vec<usize>,
    num_state_inputs: usize,
    control_input_map: Vec<usize>,
    num_control_inputs: usize,
}

impl GridData {
    /// Checks `spec` and lays out the grid (the same as [`GridSpec::build`]).
    ///
    /// # Errors
    /// As [`GridSpec::build`].
    pub fn new(spec: &GridSpec) -> Result<Self, GridError> {
        let orders = segment_orders(spec)?;
        let n = orders.len();
        let ends = segment_ends(spec)?;
        let mut g = Self {
            transcription: spec.transcription,
            compressed: spec.compressed,
            orders,
            segment_ends: ends,
            node_ptau: Vec::new(),
            node_stau: Vec::new(),
            node_segment: Vec::new(),
            segment_nodes: Vec::new(),
            state_disc: Vec::new(),
            col: Vec::new(),
            control_disc: Vec::new(),
            state_input_map: Vec::new(),
            num_state_inputs: 0,
            control_input_map: Vec::new(),
            num_control_inputs: 0,
        };
        for s in 0..n {
            g.push_segment(s)?;
        }
        (g.state_input_map, g.num_state_inputs) = g.input_map(&g.state_disc);
        (g.control_input_map, g.num_control_inputs) = g.input_map(&g.control_disc);
        Ok(g)
    }

    /// Appends the nodes of segment `s` and their roles.
    fn push_segment(&mut self, s: usize) -> Result<(), GridError> {
        let k = self.orders[s];
        let stau: Vec<f64> = match self.transcription {
            Transcription::GaussLobatto => lgl(k)?.nodes,
            Transcription::Radau => {
                let mut v = lgr(k)?.nodes;
                v.push(1.0);
                v
            }
            Transcription::Birkhoff(BirkhoffNodes::Lgl) | Transcription::Analytic => lgl(k)?.nodes,
            Transcription::Birkhoff(BirkhoffNodes::Cgl) => cgl(k)?.nodes,
            // The step points; the control nodes (LGL of order k) are the transcription's.
            Transcription::ExplicitShooting(o) => {
                if o.steps == 0 {
                    return Err(GridError::ZeroShootingSteps);
                }
                (0..=o.steps)
                    .map(|j| -1.0 + 2.0 * j as f64 / o.steps as f64)
                    .collect()
            }
            Transcription::PicardShooting(o) => match o.nodes {
                BirkhoffNodes::Lgl => lgl(k)?.nodes,
                BirkhoffNodes::Cgl => cgl(k)?.nodes,
            },
        };
        let (e0, e1) = (self.segment_ends[s], self.segment_ends[s + 1]);
        let start = self.node_ptau.len();
        let last = stau.len() - 1;
        for (local, &sig) in stau.iter().enumerate() {
            let idx = start + local;
            let ptau = match local {
                0 => e0,
                l if l == last => e1,
                _ => e0 + (sig + 1.0) * (e1 - e0) / 2.0,
            };
            self.node_ptau.push(ptau);
            self.node_stau.push(sig);
            self.node_segment.push(s);
            match self.transcription {
                Transcription::GaussLobatto => {
                    if local % 2 == 0 {
                        self.state_disc.push(idx);
                    } else {
                        self.col.push(idx);
                    }
                    self.control_disc.push(idx);
                }
                Transcription::Radau => {
                    self.state_disc.push(idx);
                    if local < last {
                        self.col.push(idx);
                        self.control_disc.push(idx);
                    }
                }
                Transcription::Birkhoff(_) => {
                    self.state_disc.push(idx);
                    self.col.push(idx);
                    self.control_disc.push(idx);
                }
                // One state design value per segment, at its start; no collocation.
                Transcription::ExplicitShooting(_) | Transcription::Analytic => {
                    if local == 0 {
                        self.state_disc.push(idx);
                    }
                }
                // One state design value per phase: its first node (forward) or its last
                // (backward); the states are solved at every node, with no defects.
                Transcription::PicardShooting(o) => {
                    let design = match o.direction {
                        PicardDirection::Forward => s == 0 && local == 0,
                        PicardDirection::Backward => s + 1 == self.orders.len() && local == last,
                    };
                    if design {
                        self.state_disc.push(idx);
                    }
                    self.control_disc.push(idx);
                }
            }
        }
        self.segment_nodes.push(start..self.node_ptau.len());
        Ok(())
    }

    /// The input index of each node in `disc` (a sorted node-index subset), and the count.
    ///
    /// When compressed, a node at the start of a segment that follows a node at the end of the
    /// previous segment (both in `disc`) reuses that node's input.
    fn input_map(&self, disc: &[usize]) -> (Vec<usize>, usize) {
        let mut map = Vec::with_capacity(disc.len());
        let mut next = 0;
        for (p, &node) in disc.iter().enumerate() {
            let shared = self.compressed
                && p > 0
                && self.node_segment[node] != self.node_segment[disc[p - 1]]
                && self.segment_nodes[self.node_segment[node]].start == node
                && self.segment_nodes[self.node_segment[disc[p - 1]]].end == disc[p - 1] + 1;
            if shared {
                map.push(next - 1);
            } else {
                map.push(next);
                next += 1;
            }
        }
        (map, next)
    }

    /// The collocation scheme.
    pub fn transcription(&self) -> Transcription {
        self.transcription
    }

    /// Whether boundary values are shared between segments.
    pub fn compressed(&self) -> bool {
        self.compressed
    }

    /// The number of segments.
    pub fn num_segments(&self) -> usize {
        self.orders.len()
    }

    /// The order of each segment.
    pub fn orders(&self) -> &[usize] {
        &self.orders
    }

    /// The `num_segments + 1` segment ends in phase tau.
    pub fn segment_ends(&self) -> &[f64] {
        &self.segment_ends
    }

    /// The total number of nodes (boundary nodes counted once per segment).
    pub fn num_nodes(&self) -> usize {
        self.node_ptau.len()
    }

    /// Every node's location in phase tau, $[-1, 1]$.
    pub fn node_ptau(&self) -> &[f64] {
        &self.node_ptau
    }

    /// Every node's location in its segment's tau, $[-1, 1]$.
    pub fn node_stau(&self) -> &[f64] {
        &self.node_stau
    }

    /// Every node's segment index.
    pub fn node_segment(&self) -> &[usize] {
        &self.node_segment
    }

    /// The node-index range of segment `s`.
    ///
    /// # Panics
    /// If `s >= num_segments()`.
    pub fn segment_nodes(&self, s: usize) -> Range<usize> {
        self.segment_nodes[s].clone()
    }

    /// $d\tau/d\sigma = (e_{s+1} - e_s)/2$ for each segment (phase tau per segment tau).
    ///
    /// A phase of duration $t_p$ has $dt/d\tau = t_p/2$, so a segment's
    /// $dt/d\sigma = \Delta t_{seg}/2 = (t_p/2)\,d\tau/d\sigma$.
    pub fn dptau_dstau(&self) -> Vec<f64> {
        self.segment_ends
            .windows(2)
            .map(|w| (w[1] - w[0]) / 2.0)
            .collect()
    }

    /// $d\tau/d\sigma$ at every node (the value of the node's segment).
    pub fn node_dptau_dstau(&self) -> Vec<f64> {
        let per_segment = self.dptau_dstau();
        self.node_segment.iter().map(|&s| per_segment[s]).collect()
    }

    /// The node indices of the state discretization nodes (where state values are inputs).
    pub fn state_disc_indices(&self) -> &[usize] {
        &self.state_disc
    }

    /// The number of state discretization nodes.
    pub fn num_state_disc_nodes(&self) -> usize {
        self.state_disc.len()
    }

    /// The node indices of the collocation nodes (where defects are enforced).
    pub fn col_indices(&self) -> &[usize] {
        &self.col
    }

    /// The number of collocation nodes: the number of defect constraints per state.
    pub fn num_col_nodes(&self) -> usize {
        self.col.len()
    }

    /// For each state discretization node (parallel to [`state_disc_indices`](Self::state_disc_indices)),
    /// the index of its state design value.
    pub fn state_input_map(&self) -> &[usize] {
        &self.state_input_map
    }

    /// The number of state design values per (scalar) state.
    pub fn num_state_inputs(&self) -> usize {
        self.num_state_inputs
    }

    /// The node indices where control values are given (GL: all nodes; Radau: the LGR nodes).
    pub fn control_disc_indices(&self) -> &[usize] {
        &self.control_disc
    }

    /// For each control node (parallel to [`control_disc_indices`](Self::control_disc_indices)),
    /// the index of its control design value.
    pub fn control_input_map(&self) -> &[usize] {
        &self.control_input_map
    }

    /// The number of control design values per (scalar) control.
    pub fn num_control_inputs(&self) -> usize {
        self.num_control_inputs
    }

    /// The number of interior segment boundaries, `num_segments - 1`.
    pub fn num_segment_boundaries(&self) -> usize {
        self.num_segments() - 1
    }

    /// State continuity constraints per state: 0 when compressed, one per boundary otherwise.
    pub fn num_state_continuity_constraints(&self) -> usize {
        if self.compressed {
            0
        } else {
            self.num_segment_boundaries()
        }
    }

    /// Control value-continuity constraints per control: 0 when the boundary control values are
    /// shared (compressed Gauss-Lobatto), one per boundary otherwise (always for Radau).
    pub fn num_control_value_continuity_constraints(&self) -> usize {
        let shared = self.compressed && self.transcription == Transcription::GaussLobatto;
        if shared {
            0
        } else {
            self.num_segment_boundaries()
        }
    }
}
