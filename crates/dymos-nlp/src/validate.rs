//! Checks run before any backend sees a problem or a setting.
//!
//! A malformed problem (crossed bounds, structure indices out of range, a Hessian entry
//! above the diagonal, a non-finite start) is reported as a [`crate::Status::InvalidProblem`]
//! solution with a message naming the offending entry; bad settings are an
//! [`NlpError::InvalidSetting`].

use crate::{Nlp, NlpError, NlpSettings};

/// Everything a backend needs to know about a problem, read once and checked.
#[derive(Debug, Clone)]
pub(crate) struct ProblemData {
    /// Number of variables.
    pub n: usize,
    /// Number of constraints.
    pub m: usize,
    /// Lower variable bounds.
    pub x_l: Vec<f64>,
    /// Upper variable bounds.
    pub x_u: Vec<f64>,
    /// Lower constraint bounds.
    pub g_l: Vec<f64>,
    /// Upper constraint bounds.
    pub g_u: Vec<f64>,
    /// Starting point.
    pub x0: Vec<f64>,
    /// Jacobian rows (constraint indices), one per structural nonzero.
    pub jac_rows: Vec<usize>,
    /// Jacobian columns (variable indices).
    pub jac_cols: Vec<usize>,
    /// Lower-triangle Hessian structure `(rows, cols)`, when the exact Hessian is used.
    pub hess: Option<(Vec<usize>, Vec<usize>)>,
}

#[cfg_attr(not(any(feature = "pounce", feature = "ipopt")), allow(dead_code))]
impl ProblemData {
    /// Number of structural Jacobian nonzeros.
    pub fn nnz_jac(&self) -> usize {
        self.jac_rows.len()
    }

    /// Number of structural Hessian nonzeros (0 without an exact Hessian).
    pub fn nnz_hess(&self) -> usize {
        self.hess.as_ref().map_or(0, |(r, _)| r.len())
    }
}

/// Check the settings every backend honours.
pub(crate) fn check_settings(settings: &NlpSettings) -> Result<(), NlpError> {
    let bad = |name: &str, reason: String| {
        Err(NlpError::InvalidSetting {
            name: name.to_string(),
            reason,
        })
    };
    if !(settings.tol.is_finite() && settings.tol > 0.0) {
        return bad(
            "tol",
            format!("must be a positive finite number, got {}", settings.tol),
        );
    }
    if settings.max_iter > i32::MAX as usize {
        return bad(
            "max_iter",
            format!("must be at most {}, got {}", i32::MAX, settings.max_iter),
        );
    }
    if !(0..=12).contains(&settings.print_level) {
        return bad(
            "print_level",
            format!("must be in 0..=12, got {}", settings.print_level),
        );
    }
    if let Some(t) = settings.max_wall_time_s
        && !(t.is_finite() && t > 0.0)
    {
        return bad(
            "max_wall_time_s",
            format!("must be a positive finite number of seconds, got {t}"),
        );
    }
    for (name, _) in &settings.options {
        if name.trim().is_empty() || name.contains('\0') {
            return bad(
                name,
                "option names must be non-empty and contain no NUL".into(),
            );
        }
    }
    Ok(())
}

/// Read and check the problem's sizes, bounds, starting point and structures.
///
/// `want_hessian` asks for the Hessian structure (it is not read in limited-memory mode);
/// the returned `hess` is `None` when the problem has none.
pub(crate) fn read_problem(nlp: &dyn Nlp, want_hessian: bool) -> Result<ProblemData, String> {
    let n = nlp.n_vars();
    let m = nlp.n_cons();
    if n == 0 {
        return Err("the problem has no variables (n_vars() == 0)".into());
    }
    let mut x_l = vec![f64::NEG_INFINITY; n];
    let mut x_u = vec![f64::INFINITY; n];
    nlp.var_bounds(&mut x_l, &mut x_u);
    let mut g_l = vec![f64::NEG_INFINITY; m];
    let mut g_u = vec![f64::INFINITY; m];
    nlp.con_bounds(&mut g_l, &mut g_u);
    let mut x0 = vec![0.0; n];
    nlp.initial_point(&mut x0);

    check_bounds("variable", &x_l, &x_u)?;
    check_bounds("constraint", &g_l, &g_u)?;
    if let Some(i) = x0.iter().position(|v| !v.is_finite()) {
        return Err(format!("initial point x0[{i}] = {} is not finite", x0[i]));
    }

    let jac = nlp.jacobian_structure();
    let mut jac_rows = Vec::with_capacity(jac.len());
    let mut jac_cols = Vec::with_capacity(jac.len());
    for (k, &(r, c)) in jac.iter().enumerate() {
        if r >= m || c >= n {
            return Err(format!(
                "Jacobian structure entry {k} = ({r}, {c}) is out of range for {m} constraints x {n} variables"
            ));
        }
        jac_rows.push(r);
        jac_cols.push(c);
    }

    let hess = if want_hessian {
        match nlp.hessian_structure() {
            None => None,
            Some(h) => {
                let mut rows = Vec::with_capacity(h.len());
                let mut cols = Vec::with_capacity(h.len());
                for (k, &(r, c)) in h.iter().enumerate() {
                    if r >= n || c >= n {
                        return Err(format!(
                            "Hessian structure entry {k} = ({r}, {c}) is out of range for {n} variables"
                        ));
                    }
                    if r < c {
                        return Err(format!(
                            "Hessian structure entry {k} = ({r}, {c}) is above the diagonal; \
                             give the lower triangle only (row >= col)"
                        ));
                    }
                    rows.push(r);
                    cols.push(c);
                }
                Some((rows, cols))
            }
        }
    } else {
        None
    };

    Ok(ProblemData {
        n,
        m,
        x_l,
        x_u,
        g_l,
        g_u,
        x0,
        jac_rows,
        jac_cols,
        hess,
    })
}

fn check_bounds(what: &str, lo: &[f64], hi: &[f64]) -> Result<(), String> {
    let v = if what == "variable" { "x" } else { "g" };
    for (i, (&l, &u)) in lo.iter().zip(hi).enumerate() {
        if l.is_nan() || u.is_nan() {
            return Err(format!(
                "{what} bound {v}_l[{i}] = {l}, {v}_u[{i}] = {u} is NaN"
            ));
        }
        if l == f64::INFINITY || u == f64::NEG_INFINITY {
            return Err(format!(
                "{what} bound {v}_l[{i}] = {l}, {v}_u[{i}] = {u}: a lower bound of +inf or an upper bound of -inf admits no point"
            ));
        }
        if l > u {
            return Err(format!(
                "{what} bounds are crossed at index {i}: lower {l} > upper {u}"
            ));
        }
    }
    Ok(())
}
