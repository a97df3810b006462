//! Single-mode path optimizers: the [`PathOptimizer`] trait and the simplifier built of
//! small [`Pass`]es, one per file.

mod deadline;
mod optimizer;
mod pass;
pub mod passes;
mod pipeline;
mod simplifier;
mod tauten;

pub use deadline::{past_deadline, with_deadline};
pub use optimizer::PathOptimizer;
pub use pass::{Pass, PassContext};
pub use simplifier::Simplifier;
pub use tauten::tauten;
