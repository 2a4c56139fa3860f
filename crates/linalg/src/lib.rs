//! pipedyn-linalg: a small facade over [faer](https://docs.rs/faer/0.24.4) for the sparse
//! linear algebra of piping stress and dynamic analysis.
//!
//! Nothing outside this crate names a faer type: a change of faer's API touches only this
//! crate. Contents:
//! - [`Pattern`] / [`SymSparse`]: assembly of symmetric sparse matrices on a fixed pattern;
//! - [`SymbolicCholesky`], [`Cholesky`], [`Ldlt`] (with [`Inertia`], the Sturm count);
//! - [`Lu`], [`solve_complex_symmetric`] for the direct harmonic solve;
//! - [`eigen`]: shift-invert block Lanczos for `Kφ = λMφ` with Sturm-sequence verification.

mod cholesky;
pub mod eigen;
mod error;
mod extremes;
mod ldlt;
mod lu;
mod pattern;
mod quadratic;
mod sym_sparse;
mod trisolve;

pub use cholesky::{Cholesky, SymbolicCholesky};
pub use error::LinalgError;
pub use extremes::{product_extremes, RowExtreme};
pub use ldlt::{Inertia, Ldlt, ZERO_PIVOT_RTOL};
pub use lu::{solve_complex_symmetric, Lu};
pub use pattern::Pattern;
pub use quadratic::{quadratic_forms, quadratic_forms_scaled};
pub use sym_sparse::SymSparse;
