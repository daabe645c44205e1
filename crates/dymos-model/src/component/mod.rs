//! Components: the leaves of a model.

mod ad;
mod explicit;
mod implicit;
mod ivc;
mod partials;
mod setup;
mod vals;

pub use ad::{
    AdComponent, AdFunction, AdSetup, AdVals, AdValsMut, FaultKind, FaultVar, In, InArray,
    NodeFault, Out, OutArray, Scalar,
};
pub use explicit::ExplicitComponent;
pub use implicit::ImplicitComponent;
pub use ivc::IndepVarComp;
pub(crate) use partials::BlockLayout;
pub use partials::Partials;
pub use setup::{ComponentSetup, PartialDecl, PartialMethod};
pub use vals::{Vals, ValsMut, VarLayout};
