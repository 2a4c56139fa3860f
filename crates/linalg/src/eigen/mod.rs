//! Generalised symmetric eigenproblem `K φ = λ M φ` (natural frequencies `ω = √λ`).
//!
//! Method: shift-invert block Lanczos in the M inner product (Ericsson & Ruhe 1980, "The
//! spectral transformation Lanczos method", Math. Comp. 35(152); Grimes, Lewis & Simon 1994,
//! "A shifted block Lanczos algorithm for solving sparse symmetric generalized
//! eigenproblems", SIAM J. Matrix Anal. Appl. 15(1)) with full reorthogonalisation done as
//! dense block products, Krylov–Schur thick restart (Wu & Simon 2000, SIAM J. Matrix Anal.
//! Appl. 22(2); Stewart 2001, SIAM J. Matrix Anal. Appl. 23(3)), a final Rayleigh–Ritz on
//! `K` and `M`, a true residual check and a Sturm sequence check of completeness (Bathe,
//! *Finite Element Procedures*, 1996, §11.6): a missed mode is an ERROR
//! ([`EigenError::MissedModes`]), never a warning. Cut-off requests ("every mode below
//! 33 Hz") use spectrum slicing (several shifts), each slice proven complete by a Sturm count.
//!
//! Measured (2-core machine, 6-DOF beam-like block-tridiagonal model of `benches/`, 50 lowest
//! modes, block size 4, release build): 60k DOFs 1.2 s (168 solves), 600k DOFs 15.5 s; for
//! comparison `shared/design/numerics.md` lists 1.15 s / 27 s for ARPACK and 2.2 s / 48 s for
//! a vector-by-vector Lanczos on similar chains.
//!
//! `M` may be singular (lumped mass, massless rotations): it is multiplied, never factored.
//! `K` may be singular (insufficient supports, rigid-body modes): the default shift is then
//! slightly negative and rigid-body modes come out as ordinary eigenvalues `λ ≈ 0`.

mod dense;
mod driver;
mod krylov_schur;
mod op;
mod reduced;
mod rng;
mod rr;
mod slicing;
mod tall;
mod types;

pub use driver::solve;
pub use types::{EigenError, EigenRequest, EigenSolution, EigenStats, SturmCheck};
