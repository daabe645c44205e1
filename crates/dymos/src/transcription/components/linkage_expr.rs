//! Linkage expressions: a constraint on an expression of phases' boundary values
//! (`"descent.v@initial - ascent.v@final"`), the general form of Dymos'
//! `add_linkage_constraint(phase_a, phase_b, var_a, var_b, loc_a, loc_b, sign_a, sign_b)`.
//! Each expression is evaluated by one [`ExprComponent`] at trajectory level (`linkx_<k>`)
//! fed by the referenced boundary values, so its derivatives are exact (dual numbers) and it
//! depends only on the values it reads.

use crate::error::DymosError;
use crate::phase::{Bound, Loc, PhaseLayout};
use crate::trajectory::Trajectory;
use dymos_expr::{ExprComponent, Program};
use dymos_model::{Constraint, Group};

pub use super::linkage_expr_error::LinkageProblem;
use crate::phase::nearest;

/// A constraint `lower <= expr <= upper` (or `expr == equals`) on an expression of the
/// phases' values at their ends.
///
/// The expression is in the language of [`dymos_expr`] and reads references
/// `PHASE.VARIABLE@initial` or `PHASE.VARIABLE@final`: time, a state, control, control
/// rate, polynomial control, parameter, ODE output or expression quantity of the phase at
/// its first or last node, in the units the phase declares for it. A vector variable is
/// read by entry, `ascent.r@final[0]`. Any number of phases may be referenced.
///
/// ```
/// use dymos::prelude::*;
/// // The plain linkage `a(end of ascent) - b(start of descent) = 0` in `v`, and a
/// // speed drop of at most 10 m/s, written as expressions.
/// let same = LinkageExpression::new("descent.v@initial - ascent.v@final");
/// let drop = LinkageExpression::new("ascent.v@final - descent.v@final")
///     .bound(Bound::upper(10.0).scaled(10.0));
/// let mut traj = Trajectory::new();
/// traj.add_linkage_expression(same).add_linkage_expression(drop);
/// ```
///
/// Mistakes are refused when the problem is built, as
/// [`DymosError::LinkageExpression`]: a phase or variable the trajectory does not have
/// (with the nearest names), a location other than `initial` or `final`, a name that is no
/// reference, a syntax error (with its column).
#[derive(Debug, Clone, PartialEq)]
pub struct LinkageExpression {
    pub(crate) expr: String,
    pub(crate) bound: Bound,
}

impl LinkageExpression {
    /// The expression, constrained to equal 0 (change it with [`bound`](Self::bound)).
    pub fn new(expr: &str) -> Self {
        LinkageExpression {
            expr: expr.to_string(),
            bound: Bound::equals(0.0),
        }
    }
    /// Choose the bound (and its scaling) on the expression's value.
    pub fn bound(mut self, bound: Bound) -> Self {
        self.bound = bound;
        self
    }
    /// The expression as given.
    pub fn expr(&self) -> &str {
        &self.expr
    }
}

impl Trajectory {
    /// Add a constraint on an expression of the phases' boundary values (see
    /// [`LinkageExpression`]).
    pub fn add_linkage_expression(&mut self, l: LinkageExpression) -> &mut Self {
        self.link_exprs.push(l);
        self
    }
}

/// One reference `PHASE.VAR@LOC` in the text: its byte span, and what it names.
#[derive(Debug, Clone, PartialEq)]
struct Ref {
    start: usize,
    end: usize,
    phase: String,
    var: String,
    loc: String,
}

fn name_char(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_'
}

/// The references of `text`. A phase name may hold `-`: of the name-and-minus run before
/// the `.`, the longest tail that is one of `phases` (cut at a `-`) is the phase, else the
/// whole run.
fn references(text: &str, phases: &[&str]) -> Result<Vec<Ref>, LinkageProblem> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 1;
    while i + 1 < b.len() {
        let dot = b[i] == b'.'
            && name_char(b[i - 1])
            && (b[i + 1].is_ascii_alphabetic() || b[i + 1] == b'_');
        if !dot {
            i += 1;
            continue;
        }
        let mut s = i;
        while s > 0 && (name_char(b[s - 1]) || b[s - 1] == b'-') {
            s -= 1;
        }
        while s < i && b[s] == b'-' {
            s += 1;
        }
        if b[s..i].iter().all(u8::is_ascii_digit) {
            // A number such as `1.e5`.
            i += 1;
            continue;
        }
        let start = (s..i)
            .filter(|&k| k == s || b[k - 1] == b'-')
            .find(|&k| phases.contains(&&text[k..i]))
            .unwrap_or(s);
        let mut e = i + 1;
        while e < b.len() && name_char(b[e]) {
            e += 1;
        }
        let (phase, var) = (&text[start..i], &text[i + 1..e]);
        if b.get(e) != Some(&b'@') {
            return Err(LinkageProblem::MissingLocation {
                reference: text[start..e].to_string(),
            });
        }
        let mut f = e + 1;
        while f < b.len() && name_char(b[f]) {
            f += 1;
        }
        out.push(Ref {
            start,
            end: f,
            phase: phase.into(),
            var: var.into(),
            loc: text[e + 1..f].into(),
        });
        i = f;
    }
    Ok(out)
}

/// Every name a phase's boundary value may be read by (for the nearest names).
fn layout_names(l: &PhaseLayout) -> Vec<String> {
    let mut v = vec!["time".to_string()];
    v.extend(l.states.iter().map(|s| s.0.clone()));
    for c in &l.controls {
        v.extend([
            c.0.clone(),
            format!("{}_rate", c.0),
            format!("{}_rate2", c.0),
        ]);
    }
    v.extend(l.polynomial_controls.iter().map(|p| p.name.clone()));
    v.extend(l.params.iter().map(|p| p.0.clone()));
    v.extend(l.outputs.iter().map(|o| o.0.clone()));
    v.extend(l.expressions.iter().map(|e| e.0.clone()));
    v
}

/// The model input a distinct reference feeds.
fn input_name(k: usize) -> String {
    format!("_{k}")
}

/// Add one `linkx_<k>` component per linkage expression to the root group, fed by the
/// referenced boundary values, and return the constraints on their values (root paths).
pub(crate) fn add_linkage_expressions(
    exprs: &[LinkageExpression],
    layouts: &[PhaseLayout],
    root: &mut Group,
) -> Result<Vec<(String, Constraint)>, DymosError> {
    let mut cons = Vec::new();
    for (k, l) in exprs.iter().enumerate() {
        let err = |problem| DymosError::LinkageExpression {
            expression: l.expr.clone(),
            problem: Box::new(problem),
        };
        let name = format!("linkx_{k}");
        let (program, sources) = compile(&l.expr, layouts).map_err(err)?;
        if l.bound.linear {
            return Err(err(LinkageProblem::Linear));
        }
        if l.bound.indices.as_ref().is_some_and(|v| v != &[0]) {
            return Err(err(LinkageProblem::Indices));
        }
        l.bound
            .check("the linkage expression")
            .map_err(|r| err(LinkageProblem::Bound(r)))?;
        root.add_explicit(&name, ExprComponent::new(program).diagnosed(&name), &[]);
        for (input, (path, idx)) in sources.into_iter().enumerate() {
            root.connect_indices(&path, &format!("{name}.{}", input_name(input)), idx);
        }
        cons.push((format!("{name}.value"), l.bound.constraint(vec![0])));
    }
    Ok(cons)
}

/// The expression's program (one output `value`, one input per distinct reference) and,
/// per input, the model path and indices of its boundary value.
type Sources = Vec<(String, Vec<usize>)>;

fn compile(text: &str, layouts: &[PhaseLayout]) -> Result<(Program, Sources), LinkageProblem> {
    let phases: Vec<&str> = layouts.iter().map(|l| l.name.as_str()).collect();
    let refs = references(text, &phases)?;
    if refs.is_empty() {
        return Err(LinkageProblem::NoReference);
    }
    // Each reference becomes an input named `_k` padded with spaces to the reference's
    // length, so that a column of the rewritten text is the column of the text.
    let mut distinct: Vec<&Ref> = Vec::new();
    let mut rewritten = String::with_capacity(text.len());
    let mut at = 0;
    for r in &refs {
        let k = match distinct
            .iter()
            .position(|d| (&d.phase, &d.var, &d.loc) == (&r.phase, &r.var, &r.loc))
        {
            Some(k) => k,
            None => {
                distinct.push(r);
                distinct.len() - 1
            }
        };
        let id = input_name(k);
        rewritten.push_str(&text[at..r.start]);
        rewritten.push_str(&format!("{id:<width$}", width = r.end - r.start));
        at = r.end;
    }
    rewritten.push_str(&text[at..]);
    let shown: Vec<(String, String)> = distinct
        .iter()
        .enumerate()
        .map(|(k, r)| (input_name(k), text[r.start..r.end].to_string()))
        .collect();
    let parse = |error| LinkageProblem::Parse {
        error: Box::new(error),
        refs: shown.clone(),
    };
    for n in dymos_expr::names(&rewritten).map_err(parse)? {
        if !shown.iter().any(|(id, _)| *id == n) {
            return Err(LinkageProblem::FreeName { name: n });
        }
    }
    let mut b = Program::builder();
    let mut sources = Vec::new();
    for (k, r) in distinct.iter().enumerate() {
        let Some(l) = layouts.iter().find(|l| l.name == r.phase) else {
            return Err(LinkageProblem::UnknownPhase {
                phase: r.phase.clone(),
                nearest: nearest(&r.phase, phases.iter().copied()),
                known: phases.iter().map(|p| p.to_string()).collect(),
            });
        };
        let node = match r.loc.as_str() {
            "initial" => Loc::Initial,
            "final" => Loc::Final,
            _ => {
                return Err(LinkageProblem::BadLocation {
                    reference: text[r.start..r.end].to_string(),
                    loc: r.loc.clone(),
                });
            }
        };
        let node = if node == Loc::Initial {
            0
        } else {
            l.ptau.len() - 1
        };
        let located = l.size_of(&r.var).zip(l.locate(&r.var, Some(node)));
        let Some((size, (path, idx))) = located else {
            let names = layout_names(l);
            return Err(LinkageProblem::UnknownVariable {
                phase: r.phase.clone(),
                variable: r.var.clone(),
                nearest: nearest(&r.var, names.iter().map(String::as_str)),
            });
        };
        let id = input_name(k);
        b = if size == 1 {
            b.input(&id)
        } else {
            b.input_array(&id, size)
        };
        sources.push((format!("{}.{path}", r.phase), idx));
    }
    let program = b.output("value", &rewritten).build().map_err(parse)?;
    Ok((program, sources))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_are_found_with_their_phase_and_location() {
        let r = references("2 * b-1.v@final[0] - 1.e5 * asc.h@initial", &["b-1", "asc"]).unwrap();
        let got: Vec<(&str, &str, &str)> = r
            .iter()
            .map(|r| (r.phase.as_str(), r.var.as_str(), r.loc.as_str()))
            .collect();
        assert_eq!(got, [("b-1", "v", "final"), ("asc", "h", "initial")]);
        // A minus before a reference is an operator unless the run is a phase's name.
        let r = references("pi-asc.h@final", &["asc"]).unwrap();
        assert_eq!((r[0].phase.as_str(), r[0].start), ("asc", 3));
        assert!(matches!(
            references("asc.h - 1", &["asc"]),
            Err(LinkageProblem::MissingLocation { .. })
        ));
    }
}
