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
//! With a diagonal `M` (lumped mass) the Lanczos vectors live in the space of the
//! mass-carrying DOFs only (`reduced.rs`: the symmetric form `D^{1/2}[(K − σM)⁻¹]_mm D^{1/2}`
//! of the operator), the dense products are split by rows between threads (`tall.rs`) and
//! the solves with `LDLᵀ(K − σM)` run on an elimination tree split between two threads
//! (`crate::trisolve`).
//!
//! Measured (2-core machine, idle, release, generated plant network seed 1 with rigid valves,
//! lumped mass, 50 lowest modes with the Sturm check; `docs/benchmarks.md`): 10,183 mesh
//! nodes (58,038 DOFs) 0.43 s; 101,496 mesh nodes (578,012 DOFs) 7.6–8.9 s, 414 solves,
//! 5 restarts, peak RSS of the whole process 1.4 GiB; scipy `eigsh` in shift-invert mode on
//! the same matrices is 6× (10k) and 4.7× (100k) slower. With consistent mass (general
//! M-inner-product path, all 578,012 DOFs in the Lanczos vectors) the 100k network takes
//! 20 s.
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
