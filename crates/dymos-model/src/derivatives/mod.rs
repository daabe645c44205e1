//! Partial and total derivatives.

mod coloring_cache;
mod hessian;
mod jacobian;
mod linear_rows;
mod partials;
mod reach;
mod totals;

pub use coloring_cache::{COLORING_FORMAT, ColoringCache, ColoringSource};
pub(crate) use hessian::HessianPlan;
pub(crate) use jacobian::Assembler;
pub(crate) use partials::{block_entry, eval as eval_comp, linearize_comp};
pub use totals::DerivMode;
pub(crate) use totals::TotalJac;
