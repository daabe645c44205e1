//! Sparsity patterns and Jacobian coloring for dymos-rs.
//!
//! This crate is pure algorithms: it knows nothing about models or NLPs. It provides
//!
//! - [`Pattern`], a compressed sparse column (CSC) sparsity pattern with sorted, unique row
//!   indices per column, and its algebra (transpose, union, row/column selection), plus the
//!   triplet form [`Coo`];
//! - [`Coloring`], a partition of a Jacobian pattern `J` (`nrows x ncols`) into groups of
//!   columns seeded together in forward mode (`J * s`) and/or groups of rows seeded together
//!   in reverse mode (`s^T * J`), with exact *direct* recovery of every nonzero from one
//!   entry of one compressed product, or, for bidirectional colorings where it saves solves,
//!   *substitution* recovery (some nonzeros are a product entry minus nonzeros recovered
//!   before; accurate to rounding, see [`Coloring::recover`]);
//! - [`compress`], which forms those products from known values (for tests and benches).
//!
//! # Modes
//!
//! | [`ColoringMode`] | solves | method |
//! |---|---|---|
//! | `ForwardUncolored` | `ncols` | one forward solve per column |
//! | `ReverseUncolored` | `nrows` | one reverse solve per row |
//! | `Forward` | column colors | greedy distance-2 coloring of the column intersection graph, best of largest-first, smallest-last and incidence-degree orderings (Coleman & Moré 1983) |
//! | `Reverse` | row colors | the same on the rows (forward of the transpose) |
//! | `Bidirectional` | column + row colors | each nonzero read from its column's forward product or its row's reverse product (Coleman & Verma 1998); dense rows go reverse, dense columns forward; then color classes are eliminated while a substitution order still recovers every nonzero |
//!
//! A forward color can only hold columns that never share a row, so it needs at least as
//! many colors as the densest row has nonzeros; one dense row makes forward mode cost
//! `ncols` solves and one dense column makes reverse mode cost `nrows`. A bidirectional
//! partition handles both at once: block-diagonal plus a dense row and column
//! ("arrowhead") needs about block size + 2 solves. [`Coloring::best`] picks the cheapest
//! colored mode. One-sided colorings and both sides of a bidirectional one are finally
//! improved by iterated greedy recoloring (Culberson 1992), which never adds colors.
//!
//! # Example
//! ```
//! use dymos_sparse::{compress, Coloring, ColoringMode, Pattern};
//!
//! // A 6x6 tridiagonal Jacobian needs 3 forward solves instead of 6.
//! let n: usize = 6;
//! let entries = (0..n).flat_map(|i| [(i, i), (i, i.saturating_sub(1)), (i, (i + 1).min(n - 1))]);
//! let p = Pattern::new(n, n, entries).unwrap();
//! let c = Coloring::compute(&p, ColoringMode::Forward);
//! assert_eq!(c.n_fwd(), 3);
//! assert_eq!(c.fwd_groups()[0], vec![0, 3]);
//!
//! // Seed, then recover the nonzeros (in the pattern's CSC order) exactly.
//! let values: Vec<f64> = (0..p.nnz()).map(|k| 1.5 * k as f64 - 2.0).collect();
//! let (fwd, rev) = compress(&c, &values);
//! let mut recovered = vec![0.0; p.nnz()];
//! c.recover(&fwd, &rev, &mut recovered).unwrap();
//! assert_eq!(recovered, values);
//! c.validate().unwrap();
//! ```

mod buckets;
mod coloring;
mod compress;
mod coo;
mod error;
mod fingerprint;
mod pattern;
mod pattern_ops;
mod row_index;

pub use coloring::{Coloring, ColoringMode, Direction};
pub use compress::compress;
pub use coo::Coo;
pub use error::SparseError;
pub use fingerprint::Fnv64;
pub use pattern::Pattern;
