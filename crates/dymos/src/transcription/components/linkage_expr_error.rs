//! Why a linkage expression (`"descent.v@initial - ascent.v@final"`) cannot be used:
//! typed, with the fix in the message.

use std::fmt;

/// What is wrong with a linkage expression (in
/// [`DymosError::LinkageExpression`](crate::DymosError::LinkageExpression)).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum LinkageProblem {
    /// A reference names a phase the trajectory does not have.
    UnknownPhase {
        /// The phase as written.
        phase: String,
        /// The nearest phase names (edit distance), nearest first.
        nearest: Vec<String>,
        /// Every phase of the trajectory.
        known: Vec<String>,
    },
    /// A reference names a variable the phase does not have.
    UnknownVariable {
        /// The phase.
        phase: String,
        /// The variable as written.
        variable: String,
        /// The phase's nearest names, nearest first.
        nearest: Vec<String>,
    },
    /// A reference's location is neither `initial` nor `final`.
    BadLocation {
        /// The reference as written.
        reference: String,
        /// The location as written.
        loc: String,
    },
    /// A reference `PHASE.VARIABLE` without `@initial` or `@final`.
    MissingLocation {
        /// The reference as written.
        reference: String,
    },
    /// The expression references no boundary value.
    NoReference,
    /// The expression reads a name that is not a reference (nor `pi` or `e`).
    FreeName {
        /// The name as written.
        name: String,
    },
    /// The expression does not parse (line and column count characters of the text);
    /// `refs` maps the inputs `_k` back to the references, for the message.
    Parse {
        /// The language's error (boxed: it is large).
        error: Box<dymos_expr::ExprError>,
        /// (input, reference as written).
        refs: Vec<(String, String)>,
    },
    /// Declared linear ([`Bound::linear`](crate::Bound::linear)): an expression is not known
    /// to be linear.
    Linear,
    /// [`Bound::indices`](crate::Bound::indices) on the one value of an expression.
    Indices,
    /// The bound or its scaling is invalid (why, with the fix).
    Bound(String),
}

impl fmt::Display for LinkageProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use LinkageProblem::*;
        let list = |v: &[String]| {
            v.iter()
                .map(|s| format!("'{s}'"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        match self {
            UnknownPhase {
                phase,
                nearest,
                known,
            } => {
                write!(f, "names phase '{phase}', which is not in the trajectory")?;
                if !nearest.is_empty() {
                    write!(f, " (nearest: {})", list(nearest))?;
                }
                write!(f, "; its phases: {}; fix the phase name", list(known))
            }
            UnknownVariable {
                phase,
                variable,
                nearest,
            } => {
                write!(f, "phase '{phase}' has no variable '{variable}' to link")?;
                if !nearest.is_empty() {
                    write!(f, " (nearest: {})", list(nearest))?;
                }
                write!(
                    f,
                    "; a reference reads time, a state, control, control rate, polynomial control, parameter, ODE output or expression quantity"
                )
            }
            BadLocation { reference, loc } => write!(
                f,
                "'{reference}' has location '@{loc}'; a boundary value is '@initial' or '@final'"
            ),
            MissingLocation { reference } => write!(
                f,
                "'{reference}' has no location; write '{reference}@initial' or '{reference}@final'"
            ),
            NoReference => write!(
                f,
                "references no boundary value; write PHASE.VARIABLE@initial or PHASE.VARIABLE@final (e.g. 'descent.v@initial - ascent.v@final')"
            ),
            FreeName { name } => write!(
                f,
                "reads '{name}', which is not a reference; a linkage expression reads PHASE.VARIABLE@initial or PHASE.VARIABLE@final (and the constants pi and e)"
            ),
            Parse { error, refs } => {
                let mut text = error.to_string();
                for (id, r) in refs {
                    text = text.replace(&format!("'{id}'"), &format!("'{r}'"));
                }
                write!(f, "{text}; fix the expression")
            }
            Linear => write!(
                f,
                "is declared linear (Bound::linear), which an expression is not known to be; drop Bound::linear"
            ),
            Indices => write!(
                f,
                "has Bound::indices, but an expression has one value; index the references instead (ascent.r@final[0])"
            ),
            Bound(reason) => write!(f, "{reason}"),
        }
    }
}
