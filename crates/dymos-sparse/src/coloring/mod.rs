//! Jacobian coloring: modes, the [`Coloring`] type, and the algorithms behind it.
//!
//! - `side_graph`: the implicit conflict graph of one side (columns or rows)
//! - `ordering`: largest-first, smallest-last and incidence-degree orderings
//! - `greedy`: first-fit coloring, best over the orderings
//! - `iterated`: iterated greedy recoloring (Culberson) of a coloring
//! - `bidirectional`: the forward/reverse split search
//! - `partition`: the [`Coloring`] type and its constructors
//! - `substitution`: recovery orders that subtract already recovered nonzeros
//! - `subst_search`: class elimination under substitution recovery
//! - `recover`: recovery and validation
//! - `restore`: a coloring rebuilt from its colors alone (cached colorings)

mod bidirectional;
mod greedy;
mod iterated;
mod mode;
mod ordering;
mod partition;
mod recover;
mod restore;
mod side_graph;
mod subst_search;
mod substitution;

pub use mode::{ColoringMode, Direction};
pub use partition::Coloring;
