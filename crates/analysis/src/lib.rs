//! # pipedyn-analysis
//!
//! The analyses of a [`pipedyn_fem::Structure`]: each has its parameters, a solver and an
//! output struct carrying the solve's own check (equilibrium residual after a static solve,
//! Sturm-sequence count after an eigen solve, ...). Results never live in the model.

// Dense element and small-matrix kernels index several arrays in one loop.
#![allow(clippy::needless_range_loop)]

pub mod damping;
pub mod end_forces;
pub mod error;
pub mod finite;
pub mod harmonic;
pub mod modal;
pub mod spectrum;
pub mod statics;
pub mod support_loads;
pub mod time_history;

pub use error::AnalysisError;
