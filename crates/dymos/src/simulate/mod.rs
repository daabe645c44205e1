//! Explicit simulation: integrate a solved phase's ODE from its solved initial states, with
//! its controls interpolated from the solution (the segment polynomials through the
//! control values at the nodes) and its parameters, by an adaptive Runge-Kutta method
//! (Dormand-Prince 5(4), `ode_solvers::Dopri5`), node to node, and compare with the
//! collocation solution. For stiff ODEs choose [`SimMethod::Bdf`], the implicit
//! variable-order backward differentiation formulas (`differential-equations`' BDF).
//!
//! The crate's DOP853 was tried first: on the brachistochrone it took over 300 steps for an
//! interval of 0.06 s at rtol = 1e-10 (Dopri5: 3) and then reported stiffness, and its dense
//! output returned wrong values; Dopri5 with sparse output is used instead.

mod implicit;
mod model;
mod quantities;

pub use model::SimModel;
pub(crate) use model::{Rate, Source};

use crate::grid::{differentiation_matrix, interpolation_matrix};
use crate::paths;
use ode_solvers::dop_shared::OutputType;
use ode_solvers::{DVector, Dopri5, System};
use std::cell::RefCell;

/// The integration method of a simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SimMethod {
    /// Dormand-Prince 5(4), explicit and adaptive: the default, for non-stiff ODEs.
    #[default]
    Dopri5,
    /// Backward differentiation formulas of orders 1-5, implicit and adaptive in step and
    /// order, with a finite-difference Jacobian: for stiff ODEs, where an explicit method's
    /// steps are limited by stability rather than accuracy.
    Bdf,
}

/// Options of a simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulateOptions {
    /// Relative tolerance of the integrator.
    pub rtol: f64,
    /// Absolute tolerance of the integrator.
    pub atol: f64,
    /// The integrator.
    pub method: SimMethod,
}

impl Default for SimulateOptions {
    fn default() -> Self {
        SimulateOptions {
            rtol: 1e-10,
            atol: 1e-10,
            method: SimMethod::Dopri5,
        }
    }
}

/// How a phase's simulation ended.
#[derive(Debug, Clone, PartialEq)]
pub enum SimStatus {
    /// Integrated to the end of the phase.
    Completed,
    /// Stopped early (the ODE failed or returned NaN, or the step size underflowed);
    /// the trajectory holds the nodes reached.
    Failed(String),
}

/// One phase's simulated trajectory, at the solution's nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseSimulation {
    /// The phase.
    pub phase: String,
    /// Times of the nodes reached.
    pub time: Vec<f64>,
    /// Each state's simulated values, node-major.
    pub states: Vec<(String, Vec<f64>)>,
    /// The phase's expression quantities (`add_timeseries_output("q = ...")` and those of
    /// its constraints and objective) at the nodes reached, evaluated from the simulated
    /// states (NaN where a quantity is not finite).
    pub outputs: Vec<(String, Vec<f64>)>,
    /// Each state's largest difference from the solution, relative to the state's largest
    /// magnitude (at least 1).
    pub max_error: Vec<(String, f64)>,
    /// How it ended.
    pub status: SimStatus,
    /// Number of evaluations of the ODE's right-hand side.
    pub evaluations: usize,
}

/// A simulated trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// Per phase.
    pub phases: Vec<PhaseSimulation>,
}

impl Simulation {
    /// The largest relative state error over all phases (infinite if a phase failed).
    pub fn max_error(&self) -> f64 {
        self.phases
            .iter()
            .flat_map(|p| {
                let failed = p.status != SimStatus::Completed;
                p.max_error
                    .iter()
                    .map(move |e| if failed { f64::INFINITY } else { e.1 })
            })
            .fold(0.0, f64::max)
    }
}

/// The solution of one phase, as simulation reads it.
pub(crate) struct PhaseData {
    pub name: String,
    /// Node times.
    pub time: Vec<f64>,
    /// Node index ranges of the segments.
    pub segments: Vec<std::ops::Range<usize>>,
    /// Controls at every node (node-major), in the SimModel's order.
    pub controls: Vec<Vec<f64>>,
    /// Parameter values by name.
    pub params: Vec<(String, Vec<f64>)>,
    /// Polynomial controls, in the SimModel's order.
    pub polynomials: Vec<PolynomialData>,
    /// Solved states at every node (node-major), in the SimModel's order.
    pub states: Vec<Vec<f64>>,
}

/// The right-hand side within one segment (also what grid refinement's error estimate
/// evaluates).
pub(crate) struct SegmentRhs<'a> {
    pub(crate) model: &'a RefCell<SimModel>,
    pub(crate) data: &'a PhaseData,
    pub(crate) seg: std::ops::Range<usize>,
    pub(crate) failure: &'a RefCell<Option<String>>,
    pub(crate) evaluations: &'a std::cell::Cell<usize>,
}

impl SegmentRhs<'_> {
    /// Control `c` (value, rate or second rate) at `t`, by Lagrange interpolation through
    /// the segment's nodes.
    fn control(&self, c: usize, order: u8, size: usize, t: f64) -> Result<Vec<f64>, String> {
        let nodes: Vec<f64> = self.seg.clone().map(|k| self.data.time[k]).collect();
        let err = |e: crate::GridError| e.to_string();
        // Weights of the node values at t: L, D, or D D (the first derivative is a polynomial
        // of lower degree, represented exactly by its values at the nodes).
        let w: Vec<f64> = match order {
            0 => interpolation_matrix(&nodes, &[t])
                .map_err(err)?
                .row(0)
                .to_vec(),
            1 => differentiation_matrix(&nodes, &[t])
                .map_err(err)?
                .row(0)
                .to_vec(),
            _ => {
                let d1 = differentiation_matrix(&nodes, &nodes).map_err(err)?;
                let d = differentiation_matrix(&nodes, &[t]).map_err(err)?;
                (0..nodes.len())
                    .map(|j| (0..nodes.len()).map(|i| d.row(0)[i] * d1.row(i)[j]).sum())
                    .collect()
            }
        };
        let vals = &self.data.controls[c];
        let mut out = vec![0.0; size];
        for (j, wj) in w.iter().enumerate() {
            for (e, o) in out.iter_mut().enumerate() {
                *o += wj * vals[(self.seg.start + j) * size + e];
            }
        }
        Ok(out)
    }

    /// Polynomial control `c` (value, rate or second rate) at `t`: the phase's one
    /// polynomial through its design values, in phase tau, times `(2 / duration)^order`.
    fn polynomial(&self, c: usize, order: u8, size: usize, t: f64) -> Result<Vec<f64>, String> {
        let time = &self.data.time;
        let (t0, td) = (time[0], time[time.len() - 1] - time[0]);
        let tau = -1.0 + 2.0 * (t - t0) / td;
        let (nodes, vals) = &self.data.polynomials[c];
        let err = |e: crate::GridError| e.to_string();
        let w: Vec<f64> = match order {
            0 => interpolation_matrix(nodes, &[tau])
                .map_err(err)?
                .row(0)
                .to_vec(),
            1 => differentiation_matrix(nodes, &[tau])
                .map_err(err)?
                .row(0)
                .to_vec(),
            _ => {
                let d1 = differentiation_matrix(nodes, nodes).map_err(err)?;
                let d = differentiation_matrix(nodes, &[tau]).map_err(err)?;
                (0..nodes.len())
                    .map(|j| (0..nodes.len()).map(|i| d.row(0)[i] * d1.row(i)[j]).sum())
                    .collect()
            }
        };
        let scale = (2.0 / td).powi(i32::from(order));
        let mut out = vec![0.0; size];
        for (j, wj) in w.iter().enumerate() {
            for (e, o) in out.iter_mut().enumerate() {
                *o += scale * wj * vals[j * size + e];
            }
        }
        Ok(out)
    }

    /// The value of `src` (`size` entries) at the point `(t, y)`.
    fn value(&self, src: &Source, size: usize, t: f64, y: &[f64]) -> Result<Vec<f64>, String> {
        Ok(match src {
            Source::State(off) => y[*off..off + size].to_vec(),
            Source::Control(c, order) => self.control(*c, *order, size, t)?,
            Source::Polynomial(c, order) => self.polynomial(*c, *order, size, t)?,
            Source::Parameter(p) => self
                .data
                .params
                .iter()
                .find(|x| &x.0 == p)
                .map(|x| x.1.clone())
                .ok_or_else(|| format!("parameter '{p}' has no value"))?,
            Source::Time => vec![t],
        })
    }

    pub(crate) fn eval(&self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        self.evaluations.set(self.evaluations.get() + 1);
        let mut guard = self.model.borrow_mut();
        let m = &mut *guard;
        for ((_, size, src), path) in m.inputs.iter().zip(&m.input_paths) {
            let v = self.value(src, *size, t, y)?;
            m.eval.set_val(path, &v).map_err(|e| e.to_string())?;
        }
        m.eval.run_model().map_err(|e| e.to_string())?;
        for (&(_, size, off, ref rate), path) in m.states.iter().zip(&m.rate_paths) {
            let r = match rate {
                Rate::Output(_, f) => {
                    // Built with the rate, so never empty (an empty path would be an
                    // unknown-variable error, not a panic).
                    let path = path.as_deref().unwrap_or_default();
                    m.eval
                        .get_val(path)
                        .map_err(|e| e.to_string())?
                        .iter()
                        .map(|v| v * f)
                        .collect()
                }
                Rate::State(src) => y[*src..src + size].to_vec(),
                Rate::Control(c) => {
                    let sz = m.controls[*c].1;
                    self.control(*c, 0, sz, t)?
                }
                Rate::Polynomial(c) => {
                    let sz = m.polynomials[*c].1;
                    self.polynomial(*c, 0, sz, t)?
                }
                Rate::Parameter(p) => self
                    .data
                    .params
                    .iter()
                    .find(|x| &x.0 == p)
                    .map(|x| x.1.clone())
                    .ok_or_else(|| format!("parameter '{p}' has no value"))?,
                Rate::Time => vec![1.0],
            };
            dy[off..off + size].copy_from_slice(&r);
        }
        if dy.iter().any(|v| !v.is_finite()) {
            return Err(format!("the ODE's rates are not finite at t = {t}"));
        }
        Ok(())
    }
}

impl System<f64, DVector<f64>> for SegmentRhs<'_> {
    fn system(&self, t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        if let Err(e) = self.eval(t, y.as_slice(), dy.as_mut_slice()) {
            self.failure.borrow_mut().get_or_insert(e);
            dy.fill(f64::NAN);
        }
    }
    fn solout(&mut self, _t: f64, _y: &DVector<f64>, _dy: &DVector<f64>) -> bool {
        self.failure.borrow().is_some()
    }
}

/// A polynomial control of a solved phase: the phase tau of its design values and the
/// values (node-major).
pub(crate) type PolynomialData = (Vec<f64>, Vec<f64>);

/// The polynomial controls of a solved phase, in the SimModel's order.
pub(crate) fn polynomial_data(
    oc: &crate::OptimalControlProblem,
    l: &crate::PhaseLayout,
    model: &SimModel,
) -> Result<Vec<PolynomialData>, crate::DymosError> {
    model
        .polynomials
        .iter()
        .map(|(c, _)| {
            let tau = l
                .polynomial_controls
                .iter()
                .find(|p| &p.name == c)
                .map(|p| p.tau.clone())
                .unwrap_or_default();
            let v = oc
                .problem()
                .get_val(&l.path(&paths::polynomial_control(c)))?;
            Ok((tau, v))
        })
        .collect()
}

/// Integrate one phase node to node.
pub(crate) fn simulate_phase(
    model: SimModel,
    data: &PhaseData,
    opts: &SimulateOptions,
) -> PhaseSimulation {
    let names: Vec<(String, usize, usize)> = model
        .states
        .iter()
        .map(|s| (s.0.clone(), s.1, s.2))
        .collect();
    let mut model = model;
    let mut quantities = model.quantities.take();
    let model = RefCell::new(model);
    let failure = RefCell::new(None);
    let evaluations = std::cell::Cell::new(0);
    let mut y: Vec<f64> = names
        .iter()
        .flat_map(|(_, size, _)| (0..*size).map(|_| 0.0))
        .collect();
    for (k, (_, size, off)) in names.iter().enumerate() {
        y[*off..off + size].copy_from_slice(&data.states[k][..*size]);
    }
    let mut time = vec![data.time[0]];
    let mut traj = vec![y.clone()];
    let mut status = SimStatus::Completed;
    'segments: for seg in &data.segments {
        for k in seg.start..seg.end {
            if k == 0 {
                continue;
            }
            let (t0, t1) = (data.time[k - 1], data.time[k]);
            if t1 < t0 {
                // A phase of negative duration: integrating "forward" from t0 to t1 would
                // not move, and the states returned would be the initial ones, wrong.
                status = SimStatus::Failed(format!(
                    "the phase's time runs backward (t = {t0} then {t1}: a negative duration), and the simulation integrates forward in time only"
                ));
                break 'segments;
            }
            if t1 > t0 {
                let rhs = SegmentRhs {
                    model: &model,
                    data,
                    seg: seg.clone(),
                    failure: &failure,
                    evaluations: &evaluations,
                };
                let r = match opts.method {
                    SimMethod::Dopri5 => dopri5(rhs, t0, t1, y.clone(), opts),
                    SimMethod::Bdf => implicit::bdf(&rhs, t0, t1, y.clone(), opts.rtol, opts.atol),
                };
                if let Some(e) = failure.borrow().clone() {
                    status = SimStatus::Failed(e);
                    break 'segments;
                }
                match r {
                    Ok(v) => y = v,
                    Err(e) => {
                        status = SimStatus::Failed(e);
                        break 'segments;
                    }
                }
            }
            time.push(t1);
            traj.push(y.clone());
        }
    }
    let reached = time.len();
    let mut states = Vec::new();
    let mut max_error = Vec::new();
    for (k, (name, size, off)) in names.iter().enumerate() {
        let sim: Vec<f64> = traj
            .iter()
            .flat_map(|y| y[*off..off + size].to_vec())
            .collect();
        let sol = &data.states[k][..reached * size];
        let scale = sol.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        let err = sim
            .iter()
            .zip(sol)
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs() / scale));
        states.push((name.clone(), sim));
        max_error.push((name.clone(), err));
    }
    let outputs = match &mut quantities {
        Some(q) => {
            let rhs = SegmentRhs {
                model: &model,
                data,
                seg: 0..data.time.len(),
                failure: &failure,
                evaluations: &evaluations,
            };
            rhs.quantities_along(q, &time, &traj)
        }
        None => Vec::new(),
    };
    PhaseSimulation {
        phase: data.name.clone(),
        time,
        states,
        outputs,
        max_error,
        status,
        evaluations: evaluations.get(),
    }
}

/// Integrate from `(t0, y)` to `t1` with Dormand-Prince 5(4), sparse output; the state at
/// `t1`.
fn dopri5(
    rhs: SegmentRhs<'_>,
    t0: f64,
    t1: f64,
    y: Vec<f64>,
    opts: &SimulateOptions,
) -> Result<Vec<f64>, String> {
    let mut solver = Dopri5::from_param(
        rhs,
        t0,
        t1,
        t1 - t0,
        DVector::from_vec(y),
        opts.rtol,
        opts.atol,
        0.9,
        0.04,
        0.2,
        10.0,
        t1 - t0,
        0.0,
        100_000,
        1000,
        OutputType::Sparse,
    );
    match solver.integrate() {
        Ok(_) => solver
            .y_out()
            .last()
            .map(|v| v.as_slice().to_vec())
            .ok_or_else(|| "the integrator returned no output".to_string()),
        Err(e) => Err(format!("{e:?} between t = {t0} and {t1}")),
    }
}
