//! The chaining setters that the options of states, controls and polynomial controls share.
//!
//! [`StateOptions`](super::StateOptions), [`ControlOptions`](super::ControlOptions) and
//! [`PolynomialControlOptions`](super::PolynomialControlOptions) keep their own fields (they
//! are public API, read and written by users), but the fields they share have the same
//! names and meaning: `units`, `size`/`shape`, `lower`/`upper`, `bounds_per_element`,
//! `opt`, `fix_initial`/`fix_final`, `ref0`/`ref_`, `scaler`/`adder` and the ODE targets.
//! [`setters!`] writes the body of each setter once; each type lists the ones it has, each
//! with its own doc comment (what the option means differs a little between them).

/// Generate chaining setters by name inside an `impl` block: each entry is the doc comment
/// and the name of the setter, e.g.
///
/// ```ignore
/// impl ControlOptions {
///     setters! {
///         /// Set the units.
///         units;
///     }
/// }
/// ```
macro_rules! setters {
    ($( $(#[$m:meta])* $name:ident; )*) => {
        $( setters!(@one [$(#[$m])*] $name); )*
    };
    (@one [$(#[$m:meta])*] units) => {
        $(#[$m])*
        pub fn units(mut self, u: &str) -> Self {
            self.units = Some(u.into());
            self
        }
    };
    (@one [$(#[$m:meta])*] size) => {
        $(#[$m])*
        pub fn size(mut self, n: usize) -> Self {
            self.size = n;
            self.shape = vec![n];
            self
        }
    };
    (@one [$(#[$m:meta])*] shape) => {
        $(#[$m])*
        pub fn shape(mut self, shape: &[usize]) -> Self {
            self.size = shape.iter().product();
            self.shape = shape.to_vec();
            self
        }
    };
    (@one [$(#[$m:meta])*] bounds) => {
        $(#[$m])*
        pub fn bounds(mut self, lower: f64, upper: f64) -> Self {
            self.lower = lower;
            self.upper = upper;
            self
        }
    };
    (@one [$(#[$m:meta])*] bounds_per_element) => {
        $(#[$m])*
        pub fn bounds_per_element(mut self, lower: &[f64], upper: &[f64]) -> Self {
            self.bounds_per_element = Some((lower.to_vec(), upper.to_vec()));
            self
        }
    };
    (@one [$(#[$m:meta])*] refs) => {
        $(#[$m])*
        pub fn refs(mut self, ref0: f64, ref_: f64) -> Self {
            self.ref0 = ref0;
            self.ref_ = ref_;
            self
        }
    };
    (@one [$(#[$m:meta])*] targets) => {
        $(#[$m])*
        pub fn targets(mut self, t: &[&str]) -> Self {
            self.targets = Some(t.iter().map(|s| s.to_string()).collect());
            self
        }
    };
    (@one [$(#[$m:meta])*] rate_targets) => {
        $(#[$m])*
        pub fn rate_targets(mut self, t: &[&str]) -> Self {
            self.rate_targets = Some(t.iter().map(|s| s.to_string()).collect());
            self
        }
    };
    (@one [$(#[$m:meta])*] rate2_targets) => {
        $(#[$m])*
        pub fn rate2_targets(mut self, t: &[&str]) -> Self {
            self.rate2_targets = Some(t.iter().map(|s| s.to_string()).collect());
            self
        }
    };
    // What the crate reads back the same way from each.
    (@one [$(#[$m:meta])*] scaling) => {
        $(#[$m])*
        pub(crate) fn scaling(&self) -> dymos_model::Scaling {
            super::state_options::scaling_of(self.scaler, self.adder, self.ref0, self.ref_)
        }
    };
    (@one [$(#[$m:meta])*] default_guess) => {
        $(#[$m])*
        pub(crate) fn default_guess(&self) -> f64 {
            super::state_options::default_guess(self.lower, self.upper)
        }
    };
    (@one [$(#[$m:meta])*] bounds_of) => {
        $(#[$m])*
        pub(crate) fn bounds_of(&self, e: usize) -> (f64, f64) {
            match &self.bounds_per_element {
                Some((lo, hi)) => (lo[e], hi[e]),
                None => (self.lower, self.upper),
            }
        }
    };
    // The plain setters: `name(value)` stores `value` in the field of that name.
    (@one [$(#[$m:meta])*] opt) => { setters!(@set [$(#[$m])*] opt opt bool); };
    (@one [$(#[$m:meta])*] fix_initial) => {
        setters!(@set [$(#[$m])*] fix_initial fix_initial bool);
    };
    (@one [$(#[$m:meta])*] fix_final) => {
        setters!(@set [$(#[$m])*] fix_final fix_final bool);
    };
    (@one [$(#[$m:meta])*] ref_) => { setters!(@set [$(#[$m])*] ref_ ref_ f64); };
    (@one [$(#[$m:meta])*] scaler) => { setters!(@some [$(#[$m])*] scaler); };
    (@one [$(#[$m:meta])*] adder) => { setters!(@some [$(#[$m])*] adder); };
    (@set [$(#[$m:meta])*] $name:ident $field:ident $ty:ty) => {
        $(#[$m])*
        pub fn $name(mut self, v: $ty) -> Self {
            self.$field = v;
            self
        }
    };
    (@some [$(#[$m:meta])*] $field:ident) => {
        $(#[$m])*
        pub fn $field(mut self, v: f64) -> Self {
            self.$field = Some(v);
            self
        }
    };
}

pub(super) use setters;
