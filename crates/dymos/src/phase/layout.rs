//! Where a transcribed phase keeps its values: for initial guesses and the timeseries.

/// How a phase's variables map onto nodes (names relative to the problem's root).
#[derive(Debug, Clone)]
pub struct PhaseLayout {
    /// The phase's name (and group path).
    pub name: String,
    /// Phase tau of every node.
    pub ptau: Vec<f64>,
    /// For every node, the index of its state design value.
    pub state_input_of_node: Vec<usize>,
    /// Number of state design values per state.
    pub n_state_inputs: usize,
    /// For every control design value, a node where it sits.
    pub control_input_node: Vec<usize>,
    /// States: (name, size, units).
    pub states: Vec<(String, usize, Option<String>)>,
    /// Controls: (name, size, units).
    pub controls: Vec<(String, usize, Option<String>)>,
    /// ODE outputs: (name, size, units), available at every node.
    pub outputs: Vec<(String, usize, Option<String>)>,
    /// Parameters: (name, size).
    pub params: Vec<(String, usize)>,
    /// Units of time.
    pub time_units: Option<String>,
}

impl PhaseLayout {
    /// Units of a timeseries variable (`time`, a state, control, control rate or second
    /// rate, or an ODE output); `None` when unitless or unknown.
    pub fn units_of(&self, name: &str) -> Option<String> {
        let per = |u: &Option<String>, p: &str| match (u, &self.time_units) {
            (Some(u), Some(t)) => Some(format!("{u}/{t}{p}")),
            (u, _) => u.clone(),
        };
        if name == "time" {
            return self.time_units.clone();
        }
        let var = |v: &[(String, usize, Option<String>)]| {
            v.iter().find(|x| x.0 == name).map(|x| x.2.clone())
        };
        if let Some(u) = var(&self.states).or_else(|| var(&self.controls)) {
            return u;
        }
        for (c, _, u) in &self.controls {
            if name == format!("{c}_rate") {
                return per(u, "");
            }
            if name == format!("{c}_rate2") {
                return per(u, "**2");
            }
        }
        var(&self.outputs).flatten()
    }

    /// The model path of a variable of this phase.
    pub(crate) fn path(&self, local: &str) -> String {
        format!("{}.{}", self.name, local)
    }
}
