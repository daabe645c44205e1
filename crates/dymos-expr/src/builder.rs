//! [`ProgramBuilder`]: declarations, name resolution and compilation of the syntax trees.

use crate::error::{ExprError, ExprErrorKind, suggest};
use crate::func::{Builtin, CONSTANTS, FUNCTIONS, builtin};
use crate::parser::{BinOp, Node, NodeKind, parse};
use crate::program::Program;
use crate::table::Table;
use crate::tape::{Op, Origin, TapeBuilder};

/// Declares a [`Program`]'s inputs, constants, tables and outputs (by value, chained), then
/// compiles them with [`build`](Self::build).
///
/// ```
/// use dymos_expr::Program;
/// let p = Program::builder()
///     .input("v")
///     .input("theta")
///     .constant("g", 9.80665)
///     .output("xdot", "v * sin(theta)")
///     .output("vdot", "g * cos(theta)")
///     .build()?;
/// let mut out = [0.0; 2];
/// p.eval(&[&[2.0], &[0.5]], &mut out, &mut Vec::new())?;
/// assert!((out[0] - 2.0 * 0.5f64.sin()).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct ProgramBuilder {
    inputs: Vec<(String, usize)>,
    /// The inputs declared by `input_array` (read only with an index, even of size 1).
    arrays: Vec<String>,
    constants: Vec<(String, f64)>,
    tables: Vec<(String, Table)>,
    free: bool,
    outputs: Vec<(String, String)>,
}

impl ProgramBuilder {
    /// Declare a scalar input.
    pub fn input(mut self, name: &str) -> Self {
        self.inputs.push((name.to_string(), 1));
        self
    }
    /// Declare a vector input of `size` entries, read as `name[0]`, `name[1]`, ...
    pub fn input_array(mut self, name: &str, size: usize) -> Self {
        self.inputs.push((name.to_string(), size));
        self.arrays.push(name.to_string());
        self
    }
    /// Declare a named constant (folded into the tape).
    pub fn constant(mut self, name: &str, value: f64) -> Self {
        self.constants.push((name.to_string(), value));
        self
    }
    /// Declare a table, callable as `name(x, y, ..)` with one argument per axis.
    pub fn table(mut self, name: &str, table: Table) -> Self {
        self.tables.push((name.to_string(), table));
        self
    }
    /// With `true`, a name that is nothing declared becomes a scalar input (after the
    /// declared ones, in order of first use) instead of an error.
    pub fn free_inputs(mut self, yes: bool) -> Self {
        self.free = yes;
        self
    }
    /// Add an output computed by `expr`. Outputs are evaluated in order; an expression may
    /// read the outputs before it by name.
    pub fn output(mut self, name: &str, expr: &str) -> Self {
        self.outputs.push((name.to_string(), expr.to_string()));
        self
    }

    /// Parse and compile every output into one tape.
    pub fn build(self) -> Result<Program, ExprError> {
        self.check_names()?;
        let mut trees = Vec::with_capacity(self.outputs.len());
        for (name, expr) in &self.outputs {
            trees.push(parse(expr).map_err(|e| e.in_output(name))?);
        }
        let tables: Vec<Table> = self.tables.iter().map(|(_, t)| t.clone()).collect();
        let mut c = Compiler {
            b: &self,
            inputs: self.inputs.clone(),
            tape: TapeBuilder::default(),
            tables: &tables,
            out_slot: Vec::new(),
            k: 0,
        };
        for (k, tree) in trees.iter().enumerate() {
            c.k = k;
            let s = c.node(tree).map_err(|e| e.in_output(&self.outputs[k].0))?;
            c.out_slot.push(s);
        }
        let out_inputs = c.out_slot.iter().map(|&s| c.tape.deps[s].clone()).collect();
        c.tape.compact(&mut c.out_slot);
        Ok(Program {
            inputs: c.inputs,
            outputs: self.outputs.iter().map(|(n, _)| n.clone()).collect(),
            exprs: self.outputs.iter().map(|(_, e)| e.clone()).collect(),
            ops: c.tape.ops,
            origin: c.tape.origin,
            out_slot: c.out_slot,
            out_inputs,
            tables,
        })
    }

    /// Every name declared once.
    fn check_names(&self) -> Result<(), ExprError> {
        let mut seen: Vec<(&str, &str)> = Vec::new();
        let decl = self
            .inputs
            .iter()
            .map(|(n, _)| (n.as_str(), "an input"))
            .chain(
                self.constants
                    .iter()
                    .map(|(n, _)| (n.as_str(), "a constant")),
            )
            .chain(self.tables.iter().map(|(n, _)| (n.as_str(), "a table")));
        for (name, what) in decl {
            if let Some((_, first)) = seen.iter().find(|(n, _)| *n == name) {
                return Err(ExprError::at(
                    "",
                    0,
                    ExprErrorKind::DuplicateName {
                        name: name.to_string(),
                        first: first.to_string(),
                    },
                ));
            }
            seen.push((name, what));
        }
        for (k, (name, _)) in self.outputs.iter().enumerate() {
            let kind = if self.outputs[..k].iter().any(|(n, _)| n == name) {
                ExprErrorKind::DuplicateOutput { name: name.clone() }
            } else if let Some((_, first)) = seen.iter().find(|(n, _)| n == name) {
                ExprErrorKind::DuplicateName {
                    name: name.clone(),
                    first: first.to_string(),
                }
            } else {
                continue;
            };
            return Err(ExprError::at("", 0, kind).in_output(name));
        }
        Ok(())
    }
}

struct Compiler<'a> {
    b: &'a ProgramBuilder,
    inputs: Vec<(String, usize)>,
    tape: TapeBuilder,
    tables: &'a [Table],
    out_slot: Vec<usize>,
    /// The output being compiled.
    k: usize,
}

impl Compiler<'_> {
    fn src(&self) -> &str {
        &self.b.outputs[self.k].1
    }
    fn err(&self, at: usize, kind: ExprErrorKind) -> ExprError {
        ExprError::at(self.src(), at, kind)
    }
    fn push(&mut self, op: Op, n: &Node) -> usize {
        let origin = Origin {
            out: self.k,
            start: n.start,
            end: n.end,
        };
        self.tape.push(op, self.tables, origin)
    }

    /// Every name a value may have here, for suggestions.
    fn value_names(&self) -> Vec<&str> {
        let mut v: Vec<&str> = self.inputs.iter().map(|(n, _)| n.as_str()).collect();
        v.extend(self.b.outputs[..self.k].iter().map(|(n, _)| n.as_str()));
        v.extend(self.b.constants.iter().map(|(n, _)| n.as_str()));
        v.extend(CONSTANTS.iter().map(|(n, _)| *n));
        v
    }

    fn function_names(&self) -> Vec<&str> {
        let mut v: Vec<&str> = FUNCTIONS.to_vec();
        v.extend(self.b.tables.iter().map(|(n, _)| n.as_str()));
        v
    }

    /// The slot of a name read as a value (`index`: `Some(k)` for `name[k]`).
    fn name(
        &mut self,
        name: &str,
        index: Option<(usize, usize)>,
        n: &Node,
    ) -> Result<usize, ExprError> {
        let at = n.start;
        if let Some(j) = self.b.outputs.iter().position(|(o, _)| o == name) {
            let kind = if j == self.k {
                ExprErrorKind::ReadsItself { name: name.into() }
            } else if j > self.k {
                ExprErrorKind::ReadsLaterOutput { name: name.into() }
            } else if index.is_some() {
                ExprErrorKind::NotAVector { name: name.into() }
            } else {
                return Ok(self.out_slot[j]);
            };
            return Err(self.err(at, kind));
        }
        let var = self.inputs.iter().position(|(i, _)| i == name);
        if var.is_none() && index.is_none() {
            if let Some((_, v)) = self.b.constants.iter().find(|(c, _)| c == name) {
                return Ok(self.push(Op::Const(v.to_bits()), n));
            }
            if let Some((_, v)) = CONSTANTS.iter().find(|(c, _)| *c == name) {
                return Ok(self.push(Op::Const(v.to_bits()), n));
            }
        }
        if builtin(name).is_some() || self.b.tables.iter().any(|(t, _)| t == name) {
            return Err(self.err(at, ExprErrorKind::NotAValue { name: name.into() }));
        }
        let var = match var {
            Some(v) => v,
            None if self.b.free && index.is_none() => {
                self.inputs.push((name.to_string(), 1));
                self.inputs.len() - 1
            }
            None => {
                let suggestions = suggest(name, self.value_names().into_iter());
                let kind = ExprErrorKind::UnknownName {
                    name: name.into(),
                    suggestions,
                };
                return Err(self.err(at, kind));
            }
        };
        let size = self.inputs[var].1;
        let is_array = self.b.arrays.iter().any(|a| a == name);
        let elem = match index {
            None if !is_array => 0,
            None => {
                let kind = ExprErrorKind::MissingIndex {
                    name: name.into(),
                    size,
                };
                return Err(self.err(at, kind));
            }
            Some((k, k_at)) => {
                if !is_array {
                    return Err(self.err(at, ExprErrorKind::NotAVector { name: name.into() }));
                }
                if k >= size {
                    let kind = ExprErrorKind::IndexOutOfRange {
                        name: name.into(),
                        index: k,
                        size,
                    };
                    return Err(self.err(k_at, kind));
                }
                k
            }
        };
        Ok(self.push(Op::Input(var, elem), n))
    }

    fn node(&mut self, n: &Node) -> Result<usize, ExprError> {
        Ok(match &n.kind {
            NodeKind::Num(v) => self.push(Op::Const(v.to_bits()), n),
            NodeKind::Name(s) => self.name(s, None, n)?,
            NodeKind::Index(s, k, k_at) => self.name(s, Some((*k, *k_at)), n)?,
            NodeKind::Neg(a) => {
                let a = self.node(a)?;
                self.push(Op::Neg(a), n)
            }
            NodeKind::Bin(op, a, b) => {
                let (a, b) = (self.node(a)?, self.node(b)?);
                let op = match op {
                    BinOp::Add => Op::Add(a, b),
                    BinOp::Sub => Op::Sub(a, b),
                    BinOp::Mul => Op::Mul(a, b),
                    BinOp::Div => Op::Div(a, b),
                    BinOp::Pow => Op::Pow(a, b),
                };
                self.push(op, n)
            }
            NodeKind::Cmp(c, a, b) => {
                let (a, b) = (self.node(a)?, self.node(b)?);
                self.push(Op::Cmp(*c, a, b), n)
            }
            NodeKind::Call(f, args) => self.call(f, args, n)?,
        })
    }

    fn call(&mut self, f: &str, args: &[Node], n: &Node) -> Result<usize, ExprError> {
        let table = self.b.tables.iter().position(|(t, _)| t == f);
        let arity_err = |c: &Self, expected: String| {
            let kind = ExprErrorKind::Arity {
                function: f.into(),
                expected,
                got: args.len(),
            };
            c.err(n.start, kind)
        };
        if let Some(t) = table {
            let nd = self.tables[t].ndim();
            if args.len() != nd {
                return Err(arity_err(self, nd.to_string()));
            }
            let mut slots = Vec::with_capacity(nd);
            for a in args {
                slots.push(self.node(a)?);
            }
            let origin = Origin {
                out: self.k,
                start: n.start,
                end: n.end,
            };
            return Ok(self.tape.table_call(t, &slots, self.tables, origin));
        }
        let Some(b) = builtin(f) else {
            let known =
                self.value_names().contains(&f) || self.b.outputs.iter().any(|(o, _)| o == f);
            let kind = if known {
                ExprErrorKind::NotAFunction { name: f.into() }
            } else {
                let suggestions = suggest(f, self.function_names().into_iter());
                ExprErrorKind::UnknownName {
                    name: f.into(),
                    suggestions,
                }
            };
            return Err(self.err(n.start, kind));
        };
        if let Err(expected) = b.arity(args.len()) {
            return Err(arity_err(self, expected.to_string()));
        }
        let mut s = Vec::with_capacity(args.len());
        for a in args {
            s.push(self.node(a)?);
        }
        Ok(match b {
            Builtin::One(g) => self.push(Op::F1(g, s[0]), n),
            Builtin::Two(g) => self.push(Op::F2(g, s[0], s[1]), n),
            Builtin::Fold(g) => {
                let mut acc = s[0];
                for &x in &s[1..] {
                    acc = self.push(Op::F2(g, acc, x), n);
                }
                acc
            }
            Builtin::Where => self.push(Op::Where(s[0], s[1], s[2]), n),
        })
    }
}
