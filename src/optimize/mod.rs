//! Single-mode path optimizers: the [`PathOptimizer`] trait and the simplifier built of
//! small passes, one per file.

mod optimizer;
pub mod passes;
mod simplifier;

pub use optimizer::PathOptimizer;
pub use simplifier::Simplifier;
