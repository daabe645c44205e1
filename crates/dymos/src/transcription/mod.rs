//! The model components that transcriptions are assembled from.

mod birkhoff_defects;
mod continuity;
mod control_interp;
mod control_rate2;
mod gl_defects;
mod gl_interp;
mod interp;
mod linkage;
mod linkage_expr;
mod linkage_expr_error;
mod passthrough;
mod picard_update;
mod polynomial_control;
mod radau_collocation;
mod rk_combine;
mod state_assemble;
mod step_gather;
mod time_comp;

pub(crate) use birkhoff_defects::{BirkhoffRateDefects, BirkhoffStateDefects};
pub(crate) use continuity::Difference;
pub(crate) use control_interp::ControlInterp;
pub(crate) use control_rate2::{ControlRate2, Rate2Spec};
pub(crate) use gl_defects::GlDefects;
pub(crate) use gl_interp::{GlStateInterp, Interleave, gl_segments};
pub(crate) use interp::{SegMap, SegmentMaps};
pub(crate) use linkage::add_linkage_systems;
pub(crate) use linkage_expr::add_linkage_expressions;
pub use linkage_expr::{LinkageExpression, LinkageProblem};
pub(crate) use passthrough::Passthrough;
pub(crate) use picard_update::{PicardUpdate, PicardVar, SegmentStarts};
pub(crate) use polynomial_control::{PolySpec, PolynomialControlInterp};
pub(crate) use radau_collocation::RadauDefects;
pub(crate) use rk_combine::{RkCombine, RkVar};
pub(crate) use state_assemble::StateAssemble;
pub(crate) use step_gather::StepGather;
pub(crate) use time_comp::TimeComp;
