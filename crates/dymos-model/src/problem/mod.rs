//! The Problem: a model plus design variables, an objective and constraints. It is an NLP.

mod check;
mod driver;
mod multipliers;
mod nlp;
mod options;
mod scaling;
mod scaling_report;
mod setup;

pub use check::{HessianCheck, PartialsCheck, PartialsRow, TotalsCheck};
pub use driver::{DriverResult, HessianSource, Iterate, ObserverFn};
pub use multipliers::ConstraintMultiplier;
pub use options::{Constraint, DesignVar, Objective, Scaling};

pub use scaling::{AutoScale, ScaleSource};
pub use scaling_report::{
    LARGE_JACOBIAN, LARGE_VALUE, SMALL_JACOBIAN, ScaleKind, ScalingFlag, ScalingGroup,
    ScalingReport,
};

use crate::derivatives::DerivMode;
use crate::error::ModelError;
use crate::graph::Group;
use crate::model::Model;
use setup::Layout;

/// Where [`Problem::setup`] spent its time, in seconds of wall time: to find which stage
/// grows with the size of a model (BENCHMARKS.md measures them on Birkhoff phases).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SetupTimes {
    /// The model graph: name resolution, connections, execution order, vector layout.
    pub graph_s: f64,
    /// The total-Jacobian sparsity pattern (the pattern of `dR/du` and its reachability).
    pub sparsity_s: f64,
    /// The total-Jacobian coloring (with the split of the linear rows), or reading it from
    /// the [`crate::ColoringCache`].
    pub coloring_s: f64,
    /// The Hessian plan (the Lagrangian's sparsity and its coloring).
    pub hessian_plan_s: f64,
    /// The whole set-up (the stages above and the resolution of the design variables,
    /// objective and constraints).
    pub total_s: f64,
}

/// A model with an optimization problem on it.
///
/// ```
/// use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, Constraint, DesignVar, Group, Objective, Problem, Scalar};
/// struct Parab;
/// impl AdFunction for Parab {
///     fn setup(&mut self, s: &mut AdSetup) {
///         s.add_input("x", 1).val(&[3.0]);
///         s.add_input("y", 1).val(&[-4.0]);
///         s.add_output("f", 1);
///     }
///     fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
///         let (x, y) = (i.scalar("x"), i.scalar("y"));
///         o.set("f", (x - 3.0).powi(2) + x * y + (y + 4.0).powi(2) - 3.0);
///     }
/// }
/// let mut model = Group::new();
/// model.add_ad("parab", Parab, &["*"]);
/// let mut p = Problem::new(model);
/// p.add_design_var("x", DesignVar::new().bounds(-50.0, 50.0));
/// p.add_design_var("y", DesignVar::new().bounds(-50.0, 50.0));
/// p.add_objective("f", Objective::new());
/// p.setup().unwrap();
/// p.run_model().unwrap();
/// assert_eq!(p.get_val("f").unwrap(), vec![-15.0]);
/// ```
pub struct Problem {
    root: Option<Group>,
    pub(crate) model: Option<Model>,
    dvs: Vec<(String, DesignVar)>,
    objective: Option<(String, Objective)>,
    cons: Vec<(String, Constraint)>,
    mode: DerivMode,
    pub(crate) layout: Option<Layout>,
    setup_time_s: f64,
    /// Seconds of [`Problem::setup`] spent on the model graph (before the layout).
    graph_time_s: f64,
    /// The scaled constraint multipliers of the last solve.
    last_lambda: Option<Vec<f64>>,
    /// Where a solve's model evaluations may split over threads.
    pub(crate) parallelism: crate::Parallelism,
}

impl Problem {
    /// A problem on this model (call [`Problem::setup`] before running it).
    pub fn new(model: Group) -> Self {
        Problem {
            root: Some(model),
            model: None,
            dvs: Vec::new(),
            objective: None,
            cons: Vec::new(),
            mode: DerivMode::Auto,
            layout: None,
            setup_time_s: 0.0,
            graph_time_s: 0.0,
            last_lambda: None,
            parallelism: crate::Parallelism::default(),
        }
    }

    /// Where the evaluations of a solve (the model runs, partials, totals and Hessian the
    /// solver asks for) may split over threads; default automatic (see [`Parallelism`]).
    /// The answer is bit-identical whatever is set: only the time changes.
    ///
    /// [`Parallelism`]: crate::Parallelism
    pub fn set_parallelism(&mut self, p: crate::Parallelism) -> &mut Self {
        self.parallelism = p;
        self
    }

    /// The parallelism set by [`Problem::set_parallelism`].
    pub fn parallelism(&self) -> crate::Parallelism {
        self.parallelism
    }

    /// Add a design variable (an independent output or a promoted input name).
    pub fn add_design_var(&mut self, name: &str, dv: DesignVar) -> &mut Self {
        self.dvs.push((name.to_string(), dv));
        self
    }

    /// Set the objective (one scalar entry of an output).
    pub fn add_objective(&mut self, name: &str, obj: Objective) -> &mut Self {
        self.objective = Some((name.to_string(), obj));
        self
    }

    /// Add a constraint on an output.
    pub fn add_constraint(&mut self, name: &str, con: Constraint) -> &mut Self {
        self.cons.push((name.to_string(), con));
        self
    }

    /// Choose how total derivatives are computed (before or after setup).
    pub fn set_deriv_mode(&mut self, mode: DerivMode) -> Result<(), ModelError> {
        self.mode = mode;
        if self.model.is_some() {
            self.build_layout()?;
        }
        Ok(())
    }

    /// The total-derivative mode.
    pub fn deriv_mode(&self) -> DerivMode {
        self.mode
    }

    /// Set up the model: resolve names and connections, order systems, lay out vectors,
    /// and compute the total-derivative sparsity and coloring.
    pub fn setup(&mut self) -> Result<(), ModelError> {
        let t0 = std::time::Instant::now();
        let root = self
            .root
            .take()
            .ok_or_else(|| ModelError::BadProblem("setup was already called".into()))?;
        self.model = Some(crate::graph::setup(root)?);
        self.graph_time_s = t0.elapsed().as_secs_f64();
        self.build_layout()?;
        self.setup_time_s = t0.elapsed().as_secs_f64();
        Ok(())
    }

    fn build_layout(&mut self) -> Result<(), ModelError> {
        let model = self.model.as_ref().ok_or(ModelError::NotSetUp)?;
        self.layout = Some(Layout::new(
            model,
            &self.dvs,
            &self.objective,
            &self.cons,
            self.mode,
        )?);
        Ok(())
    }

    fn model_mut(&mut self) -> Result<&mut Model, ModelError> {
        self.model.as_mut().ok_or(ModelError::NotSetUp)
    }

    fn model_ref(&self) -> Result<&Model, ModelError> {
        self.model.as_ref().ok_or(ModelError::NotSetUp)
    }

    /// Run the model once (converging coupled groups with their solvers).
    pub fn run_model(&mut self) -> Result<(), ModelError> {
        let model = self.model_mut()?;
        crate::solvers::run_group(model, 0).map_err(ModelError::Evaluation)?;
        if let Some(l) = &mut self.layout {
            l.invalidate();
        }
        Ok(())
    }

    /// Set a value: an output (usually independent) or a promoted input name (its
    /// automatic independent variable). One value broadcasts.
    pub fn set_val(&mut self, name: &str, val: &[f64]) -> Result<(), ModelError> {
        let model = self.model_mut()?;
        let (start, size) = match model.out_names.get(name) {
            Some(&o) => (model.outputs[o].start, model.outputs[o].size),
            None => {
                let src = input_source(model, name)?;
                (model.outputs[src].start, model.outputs[src].size)
            }
        };
        if val.len() != size && val.len() != 1 {
            return Err(ModelError::ShapeMismatch {
                name: name.to_string(),
                reason: format!("{} values given for a variable of size {size}", val.len()),
            });
        }
        for k in 0..size {
            model.u[start + k] = if val.len() == 1 { val[0] } else { val[k] };
        }
        if let Some(l) = &mut self.layout {
            l.invalidate();
        }
        Ok(())
    }

    /// Set a value given in `units`, converted to the variable's units.
    pub fn set_val_units(
        &mut self,
        name: &str,
        val: &[f64],
        units: &str,
    ) -> Result<(), ModelError> {
        let target = self.units_of(name)?;
        let (scale, offset) =
            crate::units::conversion(Some(units), target.as_deref()).map_err(|e| {
                ModelError::Units {
                    name: name.to_string(),
                    source: e,
                }
            })?;
        let v: Vec<f64> = val.iter().map(|x| (x + offset) * scale).collect();
        self.set_val(name, &v)
    }

    /// Read a value: an output, or an input (as the input sees it, after unit conversion).
    pub fn get_val(&self, name: &str) -> Result<Vec<f64>, ModelError> {
        let model = self.model_ref()?;
        if let Some(&o) = model.out_names.get(name) {
            let v = &model.outputs[o];
            return Ok(model.u[v.start..v.start + v.size].to_vec());
        }
        match model.in_names.get(name) {
            Some(ids) => {
                let inv = &model.inputs[ids[0]];
                Ok((0..inv.size)
                    .map(|k| (model.u[inv.src_u(&model.outputs, k)] + inv.offset) * inv.scale)
                    .collect())
            }
            None => Err(unknown(model, name)),
        }
    }

    /// Whether `name` is a variable of the set-up model (an output, or a promoted input
    /// name), without building the "did you mean" suggestions of an unknown name's error:
    /// for callers that probe for an optional variable, where [`Problem::get_val`]'s error
    /// path (an edit distance against every name of the model) would cost more than the
    /// read itself.
    pub fn has_val(&self, name: &str) -> bool {
        self.model
            .as_ref()
            .is_some_and(|m| m.out_names.contains_key(name) || m.in_names.contains_key(name))
    }

    /// The units of a variable.
    pub fn units_of(&self, name: &str) -> Result<Option<String>, ModelError> {
        let model = self.model_ref()?;
        if let Some(&o) = model.out_names.get(name) {
            return Ok(model.outputs[o].units.clone());
        }
        match model.in_names.get(name) {
            Some(ids) => Ok(model.inputs[ids[0]].units.clone()),
            None => Err(unknown(model, name)),
        }
    }

    /// The shape of a variable.
    pub fn shape_of(&self, name: &str) -> Result<Vec<usize>, ModelError> {
        let model = self.model_ref()?;
        if let Some(&o) = model.out_names.get(name) {
            return Ok(model.outputs[o].shape.0.clone());
        }
        match model.in_names.get(name) {
            Some(ids) => Ok(model.inputs[ids[0]].shape.0.clone()),
            None => Err(unknown(model, name)),
        }
    }

    /// Names of all outputs (promoted where promoted), in execution order.
    pub fn output_names(&self) -> Vec<String> {
        self.model.as_ref().map_or_else(Vec::new, |m| {
            m.outputs.iter().map(|o| o.prom.clone()).collect()
        })
    }

    /// Number of NLP variables and constraints (after setup).
    pub fn nlp_size(&self) -> Option<(usize, usize)> {
        self.layout.as_ref().map(|l| (l.n_x(), l.n_g()))
    }

    /// Forward and reverse colors of the total-derivative coloring (after setup).
    pub fn colors(&self) -> Option<(usize, usize)> {
        self.layout
            .as_ref()
            .map(|l| (l.tj.coloring.n_fwd(), l.tj.coloring.n_rev()))
    }

    /// Seconds spent in setup (including sparsity and coloring).
    pub fn setup_time_s(&self) -> f64 {
        self.setup_time_s
    }

    /// The seconds of the last [`Problem::setup`] by stage (after setup; zeros before).
    pub fn setup_times(&self) -> SetupTimes {
        let l = self.layout.as_ref();
        SetupTimes {
            graph_s: self.graph_time_s,
            sparsity_s: l.map_or(0.0, |l| l.tj.sparsity_time_s),
            coloring_s: l.map_or(0.0, |l| l.tj.coloring_time_s),
            hessian_plan_s: l.map_or(0.0, |l| l.hess_plan_time_s),
            total_s: self.setup_time_s,
        }
    }

    /// Seconds spent computing the total-Jacobian coloring (or reading it from the
    /// [`crate::ColoringCache`]), after the sparsity.
    pub fn coloring_time_s(&self) -> f64 {
        self.layout.as_ref().map_or(0.0, |l| l.tj.coloring_time_s)
    }

    /// Seconds spent computing the total-Jacobian sparsity pattern (part of setup).
    pub fn sparsity_time_s(&self) -> f64 {
        self.layout.as_ref().map_or(0.0, |l| l.tj.sparsity_time_s)
    }

    /// The coloring of the total Jacobian (after setup); its
    /// [`pattern`](crate::Coloring::pattern) is the total-Jacobian sparsity, rows the
    /// objective then the constraint entries, columns the design-variable entries.
    pub fn total_coloring(&self) -> Option<&crate::Coloring> {
        self.layout.as_ref().map(|l| &l.tj.coloring)
    }

    /// Where the total-Jacobian coloring came from (computed or cached), and why a cache
    /// file was not used when one was not (after setup).
    pub fn coloring_source(&self) -> Option<(&crate::ColoringSource, Option<&str>)> {
        self.layout
            .as_ref()
            .map(|l| (&l.tj.coloring_source, l.tj.coloring_warning.as_deref()))
    }

    /// The total Jacobian (rows: objective then constraint entries; columns: design
    /// variable entries), unscaled and dense, at the current point (runs the model).
    pub fn compute_totals(&mut self) -> Result<Vec<Vec<f64>>, ModelError> {
        let t = self.compute_totals_sparse()?;
        let mut d = vec![vec![0.0; t.ncols]; t.nrows];
        for (k, (&r, &c)) in t.rows.iter().zip(&t.cols).enumerate() {
            d[r][c] = t.values[k];
        }
        Ok(d)
    }

    /// The total Jacobian as sparse triplets (same rows and columns as
    /// [`Problem::compute_totals`]), at the current point (runs the model).
    pub fn compute_totals_sparse(&mut self) -> Result<SparseTotals, ModelError> {
        let (model, layout) = self.parts()?;
        crate::solvers::run_group(model, 0).map_err(ModelError::Evaluation)?;
        layout.invalidate();
        layout.tj.linearize(model).map_err(ModelError::Evaluation)?;
        layout.tj.compute().map_err(ModelError::Evaluation)?;
        let p = &layout.tj.pattern;
        let (rows, cols): (Vec<usize>, Vec<usize>) = p.entries().unzip();
        Ok(SparseTotals {
            nrows: p.nrows(),
            ncols: p.ncols(),
            rows,
            cols,
            values: layout.tj.values.clone(),
            n_solves: layout.tj.n_solves,
        })
    }

    /// The problem as a (scaled) NLP of the nlp layer, for use with any [`dymos_nlp::NlpSolver`]
    /// or for inspecting its functions and derivatives directly.
    pub fn nlp(&mut self) -> Result<impl dymos_nlp::Nlp + '_, ModelError> {
        nlp::ProblemNlp::new(self)
    }

    pub(crate) fn parts(&mut self) -> Result<(&mut Model, &mut Layout), ModelError> {
        match (&mut self.model, &mut self.layout) {
            (Some(m), Some(l)) => Ok((m, l)),
            _ => Err(ModelError::NotSetUp),
        }
    }
}

/// A sparse total Jacobian in triplet form.
#[derive(Debug, Clone, PartialEq)]
pub struct SparseTotals {
    /// Number of rows (objective plus constraint entries).
    pub nrows: usize,
    /// Number of columns (design-variable entries).
    pub ncols: usize,
    /// Row of each nonzero.
    pub rows: Vec<usize>,
    /// Column of each nonzero.
    pub cols: Vec<usize>,
    /// Values (unscaled).
    pub values: Vec<f64>,
    /// Linear solves used.
    pub n_solves: usize,
}

/// The source output of a (promoted) input name.
pub(crate) fn input_source(model: &Model, name: &str) -> Result<usize, ModelError> {
    let ids = model
        .in_names
        .get(name)
        .ok_or_else(|| unknown(model, name))?;
    Ok(model.inputs[ids[0]].src)
}

pub(crate) fn unknown(model: &Model, name: &str) -> ModelError {
    let names = model
        .outputs
        .iter()
        .map(|o| o.prom.as_str())
        .chain(model.in_names.keys().map(|s| s.as_str()));
    ModelError::UnknownVariable {
        name: name.to_string(),
        context: crate::graph::suggest(name, names),
    }
}

impl Problem {
    /// Names of the NLP's variables and constraints as `(variable, flat index)` pairs, in
    /// NLP order (after setup).
    #[allow(clippy::type_complexity)]
    pub fn nlp_names(&self) -> Option<(&[(String, usize)], &[(String, usize)])> {
        self.layout
            .as_ref()
            .map(|l| (l.x_names.as_slice(), l.g_names.as_slice()))
    }

    /// The design variables as added, `(name, definition)`, in the order added.
    pub fn design_vars(&self) -> &[(String, DesignVar)] {
        &self.dvs
    }

    /// The constraints as added, `(name, definition)`, in the order added.
    pub fn constraints(&self) -> &[(String, Constraint)] {
        &self.cons
    }

    /// The objective as added, `(name, definition)`.
    pub fn objective(&self) -> Option<&(String, Objective)> {
        self.objective.as_ref()
    }
}
