//! The flat tape: one operation per slot, operands are earlier slots (SSA). Identical
//! operations are stored once (hash-consing), operations of constants are folded, and a few
//! identities (`x + 0`, `x * 1`, `x ^ 1`, `--x`) are dropped.

use crate::func::{Fun1, Fun2};
use crate::lexer::CmpOp;
use crate::table::Table;
use dymos_model::Scalar;
use std::collections::HashMap;

/// One operation; operands are slot indices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Op {
    /// Entry `elem` of input `var`.
    Input(usize, usize),
    /// A constant (its bits, so that the op hashes).
    Const(u64),
    /// A copy of a slot: a table's arguments, made contiguous (never shared).
    Copy(usize),
    Neg(usize),
    Add(usize, usize),
    Sub(usize, usize),
    Mul(usize, usize),
    Div(usize, usize),
    /// Integer power.
    Powi(usize, i32),
    /// Real constant power (its bits).
    Powf(usize, u64),
    /// Variable exponent: `exp(ln(a) b)`.
    Pow(usize, usize),
    F1(Fun1, usize),
    F2(Fun2, usize, usize),
    /// 1 if the comparison holds (on the real parts), else 0.
    Cmp(CmpOp, usize, usize),
    /// `where(c, a, b)`: `a` if `c` is not 0, else `b`.
    Where(usize, usize, usize),
    /// Table `t` at the `n` contiguous slots from `first`.
    Table(usize, usize, usize),
}

impl Op {
    /// Replace every operand slot `s` by `f(s)`.
    pub(crate) fn remap(&mut self, f: impl Fn(usize) -> usize) {
        use Op::*;
        match self {
            Input(..) | Const(_) => {}
            Copy(a) | Neg(a) | Powi(a, _) | Powf(a, _) | F1(_, a) => *a = f(*a),
            Add(a, b)
            | Sub(a, b)
            | Mul(a, b)
            | Div(a, b)
            | Pow(a, b)
            | F2(_, a, b)
            | Cmp(_, a, b) => {
                *a = f(*a);
                *b = f(*b);
            }
            Where(c, a, b) => {
                *c = f(*c);
                *a = f(*a);
                *b = f(*b);
            }
            Table(_, first, _) => *first = f(*first),
        }
    }

    /// Call `f` with every operand slot.
    pub(crate) fn operands(&self, mut f: impl FnMut(usize)) {
        use Op::*;
        match *self {
            Input(..) | Const(_) => {}
            Copy(a) | Neg(a) | Powi(a, _) | Powf(a, _) | F1(_, a) => f(a),
            Add(a, b)
            | Sub(a, b)
            | Mul(a, b)
            | Div(a, b)
            | Pow(a, b)
            | F2(_, a, b)
            | Cmp(_, a, b) => {
                f(a);
                f(b);
            }
            Where(c, a, b) => {
                f(c);
                f(a);
                f(b);
            }
            Table(_, first, n) => (first..first + n).for_each(f),
        }
    }
}

/// Evaluate one operation, reading operands from `w` and inputs through `input`.
#[inline(always)]
pub(crate) fn eval_op<D: Scalar>(
    op: &Op,
    w: &[D],
    tables: &[Table],
    input: &impl Fn(usize, usize) -> D,
) -> D {
    use Op::*;
    match *op {
        Input(v, e) => input(v, e),
        Const(b) => D::from(f64::from_bits(b)),
        Copy(a) => w[a],
        Neg(a) => -w[a],
        Add(a, b) => w[a] + w[b],
        Sub(a, b) => w[a] - w[b],
        Mul(a, b) => w[a] * w[b],
        Div(a, b) => w[a] / w[b],
        Powi(a, n) => w[a].powi(n),
        Powf(a, p) => w[a].powf(f64::from_bits(p)),
        Pow(a, b) => (w[a].ln() * w[b]).exp(),
        F1(f, a) => crate::func::eval1(f, w[a]),
        F2(f, a, b) => crate::func::eval2(f, w[a], w[b]),
        Cmp(c, a, b) => D::from(f64::from(u8::from(c.apply(w[a].re(), w[b].re())))),
        Where(c, a, b) => {
            if w[c].re() != 0.0 {
                w[a]
            } else {
                w[b]
            }
        }
        Table(t, first, n) => tables[t].eval(&w[first..first + n]),
    }
}

/// Where a slot came from: output `out`'s text from byte `start` to `end`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Origin {
    pub out: usize,
    pub start: usize,
    pub end: usize,
}

/// A key for sharing: an op, or a table call by its argument slots.
#[derive(Hash, PartialEq, Eq)]
enum Key {
    Op(Op),
    Table(usize, Vec<usize>),
}

/// Builds the tape, sharing and folding as it goes.
#[derive(Default)]
pub(crate) struct TapeBuilder {
    pub ops: Vec<Op>,
    pub origin: Vec<Origin>,
    /// Per slot, the sorted input variables it reads.
    pub deps: Vec<Vec<usize>>,
    /// Per slot, its value if it is a constant, else NaN (with `known`).
    vals: Vec<f64>,
    known: Vec<bool>,
    shared: HashMap<Key, usize>,
}

impl TapeBuilder {
    fn konst(&self, s: usize) -> Option<f64> {
        self.known[s].then_some(self.vals[s])
    }

    /// Append `op` (or find it), returning its slot.
    pub(crate) fn push(&mut self, op: Op, tables: &[Table], origin: Origin) -> usize {
        let op = match self.simplify(op) {
            Ok(op) => op,
            Err(alias) => return alias,
        };
        // Fold an op of constants (unless it is not finite: evaluation then names it).
        let mut all_const = true;
        op.operands(|s| all_const &= self.known[s]);
        let op = match op {
            Op::Input(..) | Op::Const(_) => op,
            _ if all_const => {
                let v = eval_op::<f64>(&op, &self.vals, tables, &|_, _| f64::NAN);
                if v.is_finite() {
                    Op::Const(v.to_bits())
                } else {
                    op
                }
            }
            _ => op,
        };
        if let Some(&s) = self.shared.get(&Key::Op(op)) {
            return s;
        }
        let s = self.raw(op, origin);
        self.shared.insert(Key::Op(op), s);
        s
    }

    /// A table call: its arguments copied to contiguous slots, shared by argument slots.
    pub(crate) fn table_call(
        &mut self,
        t: usize,
        args: &[usize],
        tables: &[Table],
        origin: Origin,
    ) -> usize {
        let key = Key::Table(t, args.to_vec());
        if let Some(&s) = self.shared.get(&key) {
            return s;
        }
        let first = self.ops.len();
        for &a in args {
            let c = self.raw(Op::Copy(a), origin);
            self.vals[c] = self.vals[a];
            self.known[c] = self.known[a];
        }
        let s = self.push(Op::Table(t, first, args.len()), tables, origin);
        self.shared.insert(key, s);
        s
    }

    /// Drop the slots no output needs (constants folded into others, dead sub-expressions),
    /// renumbering the rest and the output slots `outs` in place.
    pub(crate) fn compact(&mut self, outs: &mut [usize]) {
        let n = self.ops.len();
        let mut live = vec![false; n];
        outs.iter().for_each(|&s| live[s] = true);
        for s in (0..n).rev() {
            if live[s] {
                self.ops[s].operands(|a| live[a] = true);
            }
        }
        let mut new = vec![usize::MAX; n];
        let mut k = 0;
        for s in 0..n {
            if live[s] {
                new[s] = k;
                k += 1;
            }
        }
        retain_live(&mut self.ops, &live);
        retain_live(&mut self.origin, &live);
        retain_live(&mut self.deps, &live);
        retain_live(&mut self.vals, &live);
        retain_live(&mut self.known, &live);
        self.ops.iter_mut().for_each(|op| op.remap(|a| new[a]));
        outs.iter_mut().for_each(|s| *s = new[*s]);
        self.shared.clear();
    }

    fn raw(&mut self, op: Op, origin: Origin) -> usize {
        let mut deps = Vec::new();
        if let Op::Input(v, _) = op {
            deps.push(v);
        }
        op.operands(|s| deps.extend_from_slice(&self.deps[s]));
        deps.sort_unstable();
        deps.dedup();
        let k = match op {
            Op::Const(b) => Some(f64::from_bits(b)),
            _ => None,
        };
        self.vals.push(k.unwrap_or(f64::NAN));
        self.known.push(k.is_some());
        self.ops.push(op);
        self.origin.push(origin);
        self.deps.push(deps);
        self.ops.len() - 1
    }

    /// Identities (`Err(slot)`: the op is that slot), powers by constants, and a canonical
    /// operand order for `+` and `*`.
    fn simplify(&self, op: Op) -> Result<Op, usize> {
        let is = |s: usize, v: f64| self.konst(s) == Some(v);
        Ok(match op {
            Op::Add(a, b) if is(b, 0.0) => return Err(a),
            Op::Add(a, b) if is(a, 0.0) => return Err(b),
            Op::Add(a, b) if b < a => Op::Add(b, a),
            Op::Sub(a, b) if is(b, 0.0) => return Err(a),
            Op::Mul(a, b) if is(b, 1.0) => return Err(a),
            Op::Mul(a, b) if is(a, 1.0) => return Err(b),
            Op::Mul(a, b) if b < a => Op::Mul(b, a),
            Op::Div(a, b) if is(b, 1.0) => return Err(a),
            Op::Neg(a) => match self.ops[a] {
                Op::Neg(x) => return Err(x),
                _ => op,
            },
            Op::Pow(a, b) => match self.konst(b) {
                Some(1.0) => return Err(a),
                Some(p) if p.fract() == 0.0 && p.abs() <= 64.0 => Op::Powi(a, p as i32),
                Some(0.5) => Op::F1(Fun1::Sqrt, a),
                Some(p) => Op::Powf(a, p.to_bits()),
                None => op,
            },
            _ => op,
        })
    }
}

fn retain_live<T>(v: &mut Vec<T>, live: &[bool]) {
    let mut s = 0;
    v.retain(|_| {
        s += 1;
        live[s - 1]
    });
}
