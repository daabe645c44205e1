//! Recursive descent over the tokens into a syntax tree (precedence climbing, as Python:
//! comparison < `+ -` < `* /` < unary minus < `^`/`**`, which is right-associative and whose
//! right operand may carry its own sign: `-2^2 = -4`, `2^-1 = 0.5`, `2^3^2 = 512`).

use crate::error::{ExprError, ExprErrorKind};
use crate::lexer::{CmpOp, Tok, Token, lex};

/// A binary arithmetic operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

/// A syntax-tree node with its byte span in the source.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Node {
    pub kind: NodeKind,
    pub start: usize,
    pub end: usize,
}

/// What a node is.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum NodeKind {
    Num(f64),
    Name(String),
    /// `name[index]`; the index's byte offset for errors.
    Index(String, usize, usize),
    Neg(Box<Node>),
    Bin(BinOp, Box<Node>, Box<Node>),
    Cmp(CmpOp, Box<Node>, Box<Node>),
    /// `name(args)`; the name's end offset (for arity errors pointing at the name).
    Call(String, Vec<Node>),
}

/// The deepest nesting accepted (parentheses, signs, powers), so that a hostile text
/// cannot overflow the stack.
const MAX_DEPTH: usize = 200;

struct Parser<'a> {
    src: &'a str,
    toks: Vec<Token>,
    pos: usize,
    depth: usize,
}

/// Parse a whole expression.
pub(crate) fn parse(src: &str) -> Result<Node, ExprError> {
    let mut p = Parser {
        src,
        toks: lex(src)?,
        pos: 0,
        depth: 0,
    };
    let n = p.comparison()?;
    match p.peek() {
        Tok::End => Ok(n),
        Tok::Cmp(_) => Err(p.unexpected("an operator other than a second comparison")),
        _ => Err(p.unexpected("an operator or the end of the expression")),
    }
}

impl Parser<'_> {
    fn peek(&self) -> &Tok {
        &self.toks[self.pos].tok
    }
    fn next(&mut self) -> Token {
        let t = self.toks[self.pos].clone();
        if self.pos + 1 < self.toks.len() {
            self.pos += 1;
        }
        t
    }
    fn unexpected(&self, expected: &str) -> ExprError {
        let t = &self.toks[self.pos];
        ExprError::at(
            self.src,
            t.start,
            ExprErrorKind::Syntax {
                found: t.tok.describe(),
                expected: expected.to_string(),
            },
        )
    }
    fn expect(&mut self, tok: Tok, expected: &str) -> Result<Token, ExprError> {
        if *self.peek() == tok {
            Ok(self.next())
        } else {
            Err(self.unexpected(expected))
        }
    }

    fn comparison(&mut self) -> Result<Node, ExprError> {
        let a = self.sum()?;
        if let Tok::Cmp(op) = *self.peek() {
            self.next();
            let b = self.sum()?;
            let (start, end) = (a.start, b.end);
            return Ok(Node {
                kind: NodeKind::Cmp(op, bx(a), bx(b)),
                start,
                end,
            });
        }
        Ok(a)
    }

    fn sum(&mut self) -> Result<Node, ExprError> {
        let mut a = self.term()?;
        loop {
            let op = match self.peek() {
                Tok::Plus => BinOp::Add,
                Tok::Minus => BinOp::Sub,
                _ => return Ok(a),
            };
            self.next();
            let b = self.term()?;
            a = bin(op, a, b);
        }
    }

    fn term(&mut self) -> Result<Node, ExprError> {
        let mut a = self.unary()?;
        loop {
            let op = match self.peek() {
                Tok::Star => BinOp::Mul,
                Tok::Slash => BinOp::Div,
                _ => return Ok(a),
            };
            self.next();
            let b = self.unary()?;
            a = bin(op, a, b);
        }
    }

    fn unary(&mut self) -> Result<Node, ExprError> {
        if self.depth >= MAX_DEPTH {
            return Err(self.unexpected(&format!(
                "an expression nested at most {MAX_DEPTH} deep (split it into outputs)"
            )));
        }
        self.depth += 1;
        let r = self.unary_inner();
        self.depth -= 1;
        r
    }

    fn unary_inner(&mut self) -> Result<Node, ExprError> {
        match self.peek() {
            Tok::Minus => {
                let t = self.next();
                let a = self.unary()?;
                let end = a.end;
                Ok(Node {
                    kind: NodeKind::Neg(bx(a)),
                    start: t.start,
                    end,
                })
            }
            Tok::Plus => {
                let t = self.next();
                let mut a = self.unary()?;
                a.start = t.start;
                Ok(a)
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<Node, ExprError> {
        let a = self.primary()?;
        if *self.peek() == Tok::Pow {
            self.next();
            let b = self.unary()?;
            return Ok(bin(BinOp::Pow, a, b));
        }
        Ok(a)
    }

    fn primary(&mut self) -> Result<Node, ExprError> {
        const OPERAND: &str = "a number, a name, '(' or '-'";
        let p0 = self.pos;
        let t = self.next();
        match t.tok {
            Tok::Num(v) => Ok(Node {
                kind: NodeKind::Num(v),
                start: t.start,
                end: t.end,
            }),
            Tok::LParen => {
                let mut n = self.comparison()?;
                let close = self.expect(Tok::RParen, "')' or an operator")?;
                n.start = t.start;
                n.end = close.end;
                Ok(n)
            }
            Tok::Ident(name) => match self.peek() {
                Tok::LParen => {
                    self.next();
                    let mut args = Vec::new();
                    if *self.peek() != Tok::RParen {
                        loop {
                            args.push(self.comparison()?);
                            match self.peek() {
                                Tok::Comma => {
                                    self.next();
                                }
                                Tok::RParen => break,
                                _ => return Err(self.unexpected("',' or ')' or an operator")),
                            }
                        }
                    }
                    let close = self.next();
                    Ok(Node {
                        kind: NodeKind::Call(name, args),
                        start: t.start,
                        end: close.end,
                    })
                }
                Tok::LBracket => {
                    self.next();
                    let p1 = self.pos;
                    let it = self.next();
                    let idx = match it.tok {
                        Tok::Num(v) if v >= 0.0 && v.fract() == 0.0 && v < 1e9 => v as usize,
                        _ => {
                            self.pos = p1;
                            return Err(self.unexpected("a whole-number index such as [0]"));
                        }
                    };
                    let close = self.expect(Tok::RBracket, "']'")?;
                    Ok(Node {
                        kind: NodeKind::Index(name, idx, it.start),
                        start: t.start,
                        end: close.end,
                    })
                }
                _ => Ok(Node {
                    kind: NodeKind::Name(name),
                    start: t.start,
                    end: t.end,
                }),
            },
            _ => {
                self.pos = p0;
                Err(self.unexpected(OPERAND))
            }
        }
    }
}

fn bx(n: Node) -> Box<Node> {
    Box::new(n)
}

fn bin(op: BinOp, a: Node, b: Node) -> Node {
    let (start, end) = (a.start, b.end);
    Node {
        kind: NodeKind::Bin(op, bx(a), bx(b)),
        start,
        end,
    }
}

/// Every name an expression reads (variables, not functions), in order of first use.
pub(crate) fn free_names(n: &Node, out: &mut Vec<String>) {
    let mut push = |s: &String| {
        if !out.contains(s) {
            out.push(s.clone());
        }
    };
    match &n.kind {
        NodeKind::Num(_) => {}
        NodeKind::Name(s) | NodeKind::Index(s, _, _) => push(s),
        NodeKind::Neg(a) => free_names(a, out),
        NodeKind::Bin(_, a, b) | NodeKind::Cmp(_, a, b) => {
            free_names(a, out);
            free_names(b, out);
        }
        NodeKind::Call(_, args) => args.iter().for_each(|a| free_names(a, out)),
    }
}
