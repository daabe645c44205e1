//! The model tree: groups, promotion, connections, setup into a flat model.

mod flatten;
mod group;
pub(crate) mod order;
mod partials;

pub(crate) use flatten::{setup, suggest};
pub use group::{Group, System};
