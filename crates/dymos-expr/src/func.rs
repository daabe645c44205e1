//! The built-in functions: their names, arities and values for every scalar type.
//!
//! Functions with kinks or branches (`abs`, `sign`, `min`, `max`, `where`, `atan2`'s
//! quadrants) decide on the real part, so the derivative is the one of the branch taken.

use dymos_model::Scalar;
use std::f64::consts::{FRAC_PI_2, PI};

/// A function of one argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Fun1 {
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
    Exp,
    Log,
    Log10,
    Sqrt,
    Abs,
    Sign,
}

/// A function of two arguments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Fun2 {
    Atan2,
    Min,
    Max,
}

/// A built-in function by name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Builtin {
    One(Fun1),
    Two(Fun2),
    /// `min`/`max` of two or more arguments.
    Fold(Fun2),
    Where,
}

/// The names of the built-in functions, in the order the documentation lists them.
pub const FUNCTIONS: &[&str] = &[
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log",
    "log10", "sqrt", "abs", "min", "max", "sign", "where",
];

/// The built-in constants.
pub const CONSTANTS: &[(&str, f64)] = &[("pi", PI), ("e", std::f64::consts::E)];

pub(crate) fn builtin(name: &str) -> Option<Builtin> {
    use Fun1::*;
    Some(match name {
        "sin" => Builtin::One(Sin),
        "cos" => Builtin::One(Cos),
        "tan" => Builtin::One(Tan),
        "asin" => Builtin::One(Asin),
        "acos" => Builtin::One(Acos),
        "atan" => Builtin::One(Atan),
        "sinh" => Builtin::One(Sinh),
        "cosh" => Builtin::One(Cosh),
        "tanh" => Builtin::One(Tanh),
        "exp" => Builtin::One(Exp),
        "log" => Builtin::One(Log),
        "log10" => Builtin::One(Log10),
        "sqrt" => Builtin::One(Sqrt),
        "abs" => Builtin::One(Abs),
        "sign" => Builtin::One(Sign),
        "atan2" => Builtin::Two(Fun2::Atan2),
        "min" => Builtin::Fold(Fun2::Min),
        "max" => Builtin::Fold(Fun2::Max),
        "where" => Builtin::Where,
        _ => return None,
    })
}

impl Builtin {
    /// Whether `n` arguments fit, and the arity as an error message says it.
    pub(crate) fn arity(self, n: usize) -> Result<(), &'static str> {
        let (ok, text) = match self {
            Builtin::One(_) => (n == 1, "1"),
            Builtin::Two(_) => (n == 2, "2"),
            Builtin::Fold(_) => (n >= 2, "2 or more"),
            Builtin::Where => (
                n == 3,
                "3 (a condition, its value if true, its value if false)",
            ),
        };
        if ok { Ok(()) } else { Err(text) }
    }
}

#[inline]
pub(crate) fn eval1<D: Scalar>(f: Fun1, x: D) -> D {
    use Fun1::*;
    match f {
        Sin => x.sin(),
        Cos => x.cos(),
        Tan => x.tan(),
        Asin => x.asin(),
        Acos => x.acos(),
        Atan => x.atan(),
        Sinh => x.sinh(),
        Cosh => x.cosh(),
        Tanh => x.tanh(),
        Exp => x.exp(),
        Log => x.ln(),
        Log10 => x.log10(),
        Sqrt => x.sqrt(),
        Abs => {
            if x.re() < 0.0 {
                -x
            } else {
                x
            }
        }
        Sign => {
            let r = x.re();
            D::from(if r > 0.0 {
                1.0
            } else if r < 0.0 {
                -1.0
            } else {
                0.0
            })
        }
    }
}

#[inline]
pub(crate) fn eval2<D: Scalar>(f: Fun2, a: D, b: D) -> D {
    match f {
        Fun2::Min => {
            if b.re() < a.re() {
                b
            } else {
                a
            }
        }
        Fun2::Max => {
            if b.re() > a.re() {
                b
            } else {
                a
            }
        }
        Fun2::Atan2 => atan2(a, b),
    }
}

/// `atan2(y, x)` from `atan` of the smaller ratio, so that neither `x = 0` nor `y = 0`
/// divides by zero in the derivatives; the quadrant is chosen on the real parts.
fn atan2<D: Scalar>(y: D, x: D) -> D {
    let (yr, xr) = (y.re(), x.re());
    if xr == 0.0 && yr == 0.0 {
        return D::from(yr.atan2(xr));
    }
    if xr.abs() >= yr.abs() {
        let a = (y / x).atan();
        if xr > 0.0 {
            a
        } else if yr >= 0.0 && !(yr == 0.0 && yr.is_sign_negative()) {
            a + PI
        } else {
            a - PI
        }
    } else {
        let a = -(x / y).atan();
        if yr > 0.0 {
            a + FRAC_PI_2
        } else {
            a - FRAC_PI_2
        }
    }
}
