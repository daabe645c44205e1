//! The error estimate of each segment (Patterson, Hager and Rao 2015; Dymos'
//! `grid_refinement`): the solved states and controls are interpolated onto one more LGR
//! node per segment, the ODE is evaluated there, its rates are integrated from the segment
//! start with the higher-order quadrature, and the result is compared with the
//! interpolated states.

use crate::error::DymosError;
use crate::error::GridError;
use crate::grid::{Matrix, interpolation_matrix, lgl, lgr};
use crate::paths;
use crate::problem::OptimalControlProblem;
use crate::simulate::{PhaseData, SegmentRhs, SimModel};
use std::cell::RefCell;
use std::ops::Range;

/// The estimated errors of one phase.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseErrors {
    /// The phase.
    pub phase: String,
    /// The relative error of each segment: the largest over states, entries and nodes of
    /// $|\hat x - x| / (1 + \max_{seg} |x|)$.
    pub segments: Vec<f64>,
}

impl PhaseErrors {
    /// The largest segment error (0 for no segments).
    pub fn max(&self) -> f64 {
        self.segments.iter().copied().fold(0.0, f64::max)
    }
}

/// The integration matrix of the polynomial through values at `nodes` (in $[-1, 1]$):
/// `I[i][j]` = $\int_{-1}^{y_i} \ell_j(s)\,ds$ at each point `y_i` of `at`, exact for the
/// interpolating polynomial (an LGL rule of `nodes.len() + 2` points on each subinterval).
pub fn integration_matrix(nodes: &[f64], at: &[f64]) -> Result<Matrix, GridError> {
    let q = lgl(nodes.len() + 2)?;
    let mut m = Matrix::zeros(at.len(), nodes.len());
    for (i, &y) in at.iter().enumerate() {
        let half = (y + 1.0) / 2.0;
        if half == 0.0 {
            continue;
        }
        let pts: Vec<f64> = q.nodes.iter().map(|s| -1.0 + (s + 1.0) * half).collect();
        let l = interpolation_matrix(nodes, &pts)?;
        for j in 0..nodes.len() {
            let v: f64 = (0..pts.len()).map(|k| q.weights[k] * l.row(k)[j]).sum();
            m.set(i, j, v * half);
        }
    }
    Ok(m)
}

/// The node-index ranges of the segments of a phase, from each node's segment.
pub(crate) fn segment_ranges(node_segment: &[usize]) -> Vec<Range<usize>> {
    let mut out = Vec::new();
    let mut start = 0;
    for k in 1..=node_segment.len() {
        if k == node_segment.len() || node_segment[k] != node_segment[k - 1] {
            out.push(start..k);
            start = k;
        }
    }
    out
}

/// The solution of one phase as the ODE evaluation reads it.
pub(crate) fn phase_data(
    oc: &OptimalControlProblem,
    phase: usize,
    model: &SimModel,
) -> Result<PhaseData, DymosError> {
    let l = &oc.layouts()[phase];
    let controls = model
        .controls
        .iter()
        .map(|(c, _)| oc.timeseries(&l.name, c))
        .collect::<Result<Vec<_>, _>>()?;
    let states = model
        .states
        .iter()
        .map(|s| oc.timeseries(&l.name, &s.0))
        .collect::<Result<Vec<_>, _>>()?;
    let params = l
        .params
        .iter()
        .map(|(p, _)| {
            oc.problem()
                .get_val(&l.path(&paths::parameter(p)))
                .map(|v| (p.clone(), v))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(PhaseData {
        name: l.name.clone(),
        time: oc.timeseries(&l.name, "time")?,
        segments: segment_ranges(&l.node_segment),
        controls,
        params,
        polynomials: crate::simulate::polynomial_data(oc, l, model)?,
        states,
    })
}

/// The error estimate of every segment of every phase of a solved problem; `orders` are
/// each phase's segment orders (as [`OptimalControlProblem::grids`] gives them).
pub fn estimate_errors(oc: &OptimalControlProblem) -> Result<Vec<PhaseErrors>, DymosError> {
    let grids = oc.grids();
    let mut out = Vec::new();
    for (p, ph) in oc.phases().iter().enumerate() {
        let model = ph.sim_model()?;
        let data = phase_data(oc, p, &model)?;
        let orders = grids[p].1.build().map_err(|e| DymosError::Grid {
            phase: data.name.clone(),
            source: e,
        })?;
        let model = RefCell::new(model);
        let mut segments = Vec::new();
        for (s, seg) in data.segments.iter().enumerate() {
            let e = segment_error(&model, &data, seg.clone(), orders.orders()[s]).map_err(
                |reason| DymosError::Phase {
                    phase: data.name.clone(),
                    variable: format!("segment {s}"),
                    reason: format!("the error estimate failed: {reason}"),
                },
            )?;
            segments.push(e);
        }
        out.push(PhaseErrors {
            phase: data.name.clone(),
            segments,
        });
    }
    Ok(out)
}

/// The relative error of one segment of order `order`.
fn segment_error(
    model: &RefCell<SimModel>,
    data: &PhaseData,
    seg: Range<usize>,
    order: usize,
) -> Result<f64, String> {
    let times: Vec<f64> = seg.clone().map(|k| data.time[k]).collect();
    let (ta, tb) = (times[0], times[times.len() - 1]);
    if tb <= ta {
        return Ok(0.0);
    }
    let grid_err = |e: GridError| e.to_string();
    // The old nodes in segment tau, and the new ones: order + 1 LGR nodes and the end.
    let sigma: Vec<f64> = times
        .iter()
        .map(|t| -1.0 + 2.0 * (t - ta) / (tb - ta))
        .collect();
    let col = lgr(order + 1).map_err(grid_err)?.nodes;
    let mut new = col.clone();
    new.push(1.0);
    let interp = interpolation_matrix(&sigma, &new).map_err(grid_err)?;
    let integ = integration_matrix(&col, &new).map_err(grid_err)?;
    let m = model.borrow();
    let n_y: usize = m.states.iter().map(|s| s.1).sum();
    let offsets: Vec<(usize, usize, usize)> = m
        .states
        .iter()
        .enumerate()
        .map(|(k, s)| (k, s.1, s.2))
        .collect();
    drop(m);
    // Interpolated states at the new nodes, y-vector per node.
    let mut x = vec![vec![0.0; n_y]; new.len()];
    for &(k, size, off) in &offsets {
        let vals = &data.states[k];
        for (i, xi) in x.iter_mut().enumerate() {
            for e in 0..size {
                xi[off + e] = (0..times.len())
                    .map(|j| interp.row(i)[j] * vals[(seg.start + j) * size + e])
                    .sum();
            }
        }
    }
    let failure = RefCell::new(None);
    let evaluations = std::cell::Cell::new(0);
    let rhs = SegmentRhs {
        model,
        data,
        seg: seg.clone(),
        failure: &failure,
        evaluations: &evaluations,
    };
    let mut f = vec![vec![0.0; n_y]; col.len()];
    for (i, fi) in f.iter_mut().enumerate() {
        let t = ta + (col[i] + 1.0) / 2.0 * (tb - ta);
        rhs.eval(t, &x[i], fi)?;
    }
    let half = (tb - ta) / 2.0;
    let mut worst = 0.0_f64;
    for &(_, size, off) in &offsets {
        for e in 0..size {
            let c = off + e;
            let scale = 1.0 + x.iter().fold(0.0_f64, |a, xi| a.max(xi[c].abs()));
            for (i, xi) in x.iter().enumerate().skip(1) {
                let xhat = x[0][c]
                    + half
                        * (0..col.len())
                            .map(|j| integ.row(i)[j] * f[j][c])
                            .sum::<f64>();
                worst = worst.max((xhat - xi[c]).abs() / scale);
            }
        }
    }
    Ok(worst)
}
