//! Sparse Cholesky factorisation `A = LLᵀ` with a reusable symbolic analysis.

use std::sync::Arc;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{LltError, LltRegularization};
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky as FaerSymbolic,
    SymmetricOrdering,
};
use faer::{Conj, MatMut, Par, Side};

use crate::sym_sparse::LowerStructure;
use crate::trisolve::TriStructure;
use crate::{Ldlt, LinalgError, SymSparse};

/// Parallelism used for factorisations and multi-column solves (faer's global setting, rayon
/// by default).
pub(crate) fn par() -> Par {
    faer::get_global_parallelism()
}

/// Parallelism of triangular solves: sequential for a simplicial factor (a column-by-column
/// sparse sweep has nothing to share between threads; measured: threads made it slower),
/// faer's global setting for a supernodal one (dense blocks).
pub(crate) fn solve_par(inner: &FaerSymbolic<usize>) -> Par {
    match inner.raw() {
        faer::sparse::linalg::cholesky::SymbolicCholeskyRaw::Simplicial(_) => Par::Seq,
        faer::sparse::linalg::cholesky::SymbolicCholeskyRaw::Supernodal(_) => par(),
    }
}

thread_local! {
    /// The last solve workspace of this thread, reused while the requirement is unchanged
    /// (a Lanczos run solves hundreds of times with the same block width: a fresh buffer per
    /// solve cost page faults comparable to the solve itself at 600k DOF).
    static SOLVE_SCRATCH: std::cell::RefCell<Option<(faer::dyn_stack::StackReq, MemBuffer)>> =
        const { std::cell::RefCell::new(None) };
}

/// Run `f` with a solve workspace of requirement `req` (see [`SOLVE_SCRATCH`]).
pub(crate) fn with_solve_scratch<R>(
    req: faer::dyn_stack::StackReq,
    f: impl FnOnce(&mut MemStack) -> R,
) -> R {
    let cached = SOLVE_SCRATCH.with(|c| c.take());
    let mut buf = match cached {
        Some((r, b)) if r == req => b,
        _ => MemBuffer::new(req),
    };
    let out = f(MemStack::new(&mut buf));
    SOLVE_SCRATCH.with(|c| *c.borrow_mut() = Some((req, buf)));
    out
}

pub(crate) fn mem_buffer(req: faer::dyn_stack::StackReq) -> Result<MemBuffer, LinalgError> {
    MemBuffer::try_new(req).map_err(|_| LinalgError::Library("out of memory (workspace)".into()))
}

/// Symbolic analysis of a symmetric sparse matrix: fill-reducing ordering (approximate
/// minimum degree, Amestoy, Davis & Duff, SIAM J. Matrix Anal. Appl. 17(4), 1996), elimination
/// tree and column counts, and the choice simplicial/supernodal (Davis, *Direct Methods for
/// Sparse Linear Systems*, SIAM 2006, ch. 4). It depends only on the pattern, so it is done
/// once per model and shared (cheap `Clone`) by every numeric factorisation of `K`, `M`,
/// `K − σM` on that pattern ([`Cholesky::factor_with`], [`Ldlt::factor_with`]).
#[derive(Debug, Clone)]
pub struct SymbolicCholesky {
    pub(crate) inner: Arc<FaerSymbolic<usize>>,
    pub(crate) structure: Arc<LowerStructure>,
    /// relabelled factor pattern of the interleaved two-thread solve (built on first use;
    /// `None` for a supernodal factor)
    tri: Arc<std::sync::OnceLock<Option<Arc<TriStructure>>>>,
}

impl SymbolicCholesky {
    /// Analyse the pattern of `a` (values are not used).
    pub fn analyse(a: &SymSparse) -> Result<Self, LinalgError> {
        let inner = factorize_symbolic_cholesky(
            a.faer_lower().symbolic(),
            Side::Lower,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| LinalgError::Library(format!("{e:?}")))?;
        Ok(SymbolicCholesky {
            inner: Arc::new(inner),
            structure: Arc::clone(&a.structure),
            tri: Arc::default(),
        })
    }

    /// Dimension of the analysed matrix.
    pub fn n(&self) -> usize {
        self.structure.n
    }

    /// True if faer chose the supernodal (blocked) factorisation, false for simplicial.
    pub fn is_supernodal(&self) -> bool {
        matches!(
            self.inner.raw(),
            faer::sparse::linalg::cholesky::SymbolicCholeskyRaw::Supernodal(_)
        )
    }

    /// Number of stored values of the factor `L` (a measure of fill-in and memory).
    pub fn factor_len(&self) -> usize {
        self.inner.len_val()
    }

    pub(crate) fn check(&self, a: &SymSparse) -> Result<(), LinalgError> {
        if Arc::ptr_eq(&self.structure, &a.structure) || *self.structure == *a.structure {
            Ok(())
        } else {
            Err(LinalgError::PatternMismatch)
        }
    }

    /// The factor pattern relabelled for [`crate::trisolve`] (simplicial factors only).
    pub(crate) fn tri_structure(&self) -> Option<Arc<TriStructure>> {
        self.tri
            .get_or_init(|| match self.inner.raw() {
                faer::sparse::linalg::cholesky::SymbolicCholeskyRaw::Simplicial(s) => {
                    let inv = self.inner.perm().map(|p| p.arrays().1);
                    TriStructure::new(s.col_ptr(), s.row_idx(), inv).map(Arc::new)
                }
                faer::sparse::linalg::cholesky::SymbolicCholeskyRaw::Supernodal(_) => None,
            })
            .clone()
    }

    /// Original (unpermuted) equation of elimination step `k`.
    pub(crate) fn original_index(&self, k: usize) -> usize {
        match self.inner.perm() {
            Some(p) => p.arrays().0[k],
            None => k,
        }
    }
}

/// Sparse Cholesky factor of a symmetric positive definite matrix
/// (`P A Pᵀ = L Lᵀ`, `P` the fill-reducing permutation of the [`SymbolicCholesky`]).
#[derive(Debug, Clone)]
pub struct Cholesky {
    symbolic: SymbolicCholesky,
    values: Vec<f64>,
}

impl Cholesky {
    /// Analyse and factor `a` in one call.
    pub fn factor(a: &SymSparse) -> Result<Cholesky, LinalgError> {
        let symbolic = SymbolicCholesky::analyse(a)?;
        Cholesky::factor_with(&symbolic, a)
    }

    /// Numeric factorisation reusing a symbolic analysis of the same pattern.
    ///
    /// Errors: [`LinalgError::PatternMismatch`] if `a` is not on the analysed pattern;
    /// [`LinalgError::NotPositiveDefinite`] with the failing equation in the original
    /// numbering (found by an `LDLᵀ` of the same matrix: without pivoting its pivots
    /// `d_k = l_kk²` coincide with Cholesky's up to the first failure, so the first `d_k <= 0`
    /// is the failing equation).
    pub fn factor_with(
        symbolic: &SymbolicCholesky,
        a: &SymSparse,
    ) -> Result<Cholesky, LinalgError> {
        symbolic.check(a)?;
        let inner = &*symbolic.inner;
        let mut values = vec![0.0; inner.len_val()];
        let par = par();
        let mut buf =
            mem_buffer(inner.factorize_numeric_llt_scratch::<f64>(par, Default::default()))?;
        let res = inner
            .factorize_numeric_llt(
                &mut values,
                a.faer_lower(),
                Side::Lower,
                LltRegularization::default(),
                par,
                MemStack::new(&mut buf),
                Default::default(),
            )
            .map(|_| ());
        match res {
            Ok(()) => Ok(Cholesky {
                symbolic: symbolic.clone(),
                values,
            }),
            Err(LltError::NonPositivePivot { index }) => {
                let index = match Ldlt::factor_with(symbolic, a) {
                    Ok(ldlt) => ldlt
                        .first_non_positive_pivot()
                        .unwrap_or_else(|| symbolic.original_index(index.min(a.n() - 1))),
                    Err(LinalgError::Singular { index }) => index,
                    Err(e) => return Err(e),
                };
                Err(LinalgError::NotPositiveDefinite { index })
            }
        }
    }

    /// Dimension.
    pub fn n(&self) -> usize {
        self.symbolic.n()
    }

    /// Solve `A x = b` in place (`rhs` = `b` on entry, `x` on exit).
    ///
    /// # Panics
    /// If `rhs.len() != n`.
    pub fn solve_in_place(&self, rhs: &mut [f64]) {
        self.solve_many_in_place(rhs, 1);
    }

    /// Solve for `k` right-hand sides stored column-major (`rhs.len() == n·k`).
    ///
    /// # Panics
    /// If `rhs.len() != n·k`.
    pub fn solve_many_in_place(&self, rhs: &mut [f64], k: usize) {
        let n = self.n();
        assert_eq!(
            rhs.len(),
            n * k,
            "Cholesky::solve_many_in_place: rhs length != n*k"
        );
        if k == 0 || n == 0 {
            return;
        }
        let inner = &*self.symbolic.inner;
        let par = solve_par(inner);
        let rhs = MatMut::from_column_major_slice_mut(rhs, n, k);
        with_solve_scratch(inner.solve_in_place_scratch::<f64>(k, par), |stack| {
            LltRef::<usize, f64>::new(inner, &self.values).solve_in_place_with_conj(
                Conj::No,
                rhs,
                par,
                stack,
            );
        });
    }
}
