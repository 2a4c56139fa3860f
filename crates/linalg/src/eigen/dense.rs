//! Dense path for small problems: all finite eigenpairs of `Kφ = λMφ` by a symmetric
//! reduction that needs no factor of `M` (so a singular lumped `M` is fine).

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Side};

use super::op::{par, symmetrize};
use super::rr::rayleigh_ritz;
use super::EigenError;
use crate::{LinalgError, SymSparse};

fn to_dense(a: &SymSparse) -> Mat<f64> {
    let n = a.n();
    let mut d = Mat::<f64>::zeros(n, n);
    for (i, j, v) in a.lower_triplets() {
        d[(i, j)] += v;
        if i != j {
            d[(j, i)] += v;
        }
    }
    d
}

/// All finite eigenpairs, ascending, M-orthonormal.
///
/// With `A = K − σM = LLᵀ` positive definite (σ below the spectrum), `Kφ = λMφ` is equivalent
/// to the standard symmetric problem `(L⁻¹ M L⁻ᵀ) z = θ z`, `θ = 1/(λ − σ)`, `φ = L⁻ᵀ z/√θ`
/// (the dense form of the spectral transformation of Ericsson & Ruhe 1980; cf. Parlett, *The
/// Symmetric Eigenvalue Problem*, SIAM 1998, ch. 15). Massless directions give `θ = 0` and are
/// dropped (`θ <= 1e-12·θ_max`). The lowest `refine` pairs are then refined by a Rayleigh–Ritz
/// step with `K` and `M`, exactly as on the sparse path; the others keep `λ = σ + 1/θ`.
pub(crate) fn all_finite_modes(
    k: &SymSparse,
    m: &SymSparse,
    sigma: f64,
    refine: usize,
) -> Result<(Vec<f64>, Mat<f64>), EigenError> {
    let n = k.n();
    let kd = to_dense(k);
    let md = to_dense(m);
    let mut a = kd.clone();
    a -= sigma * &md;
    let llt = a.llt(Side::Lower).map_err(|e| match e {
        faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index } => {
            EigenError::Factor(LinalgError::NotPositiveDefinite { index })
        }
    })?;
    // L⁻¹ M L⁻ᵀ via the explicit inverse factor (n ≤ a few hundred)
    let l = llt.L().to_owned();
    let mut linv = Mat::<f64>::identity(n, n);
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(
        l.as_ref(),
        linv.as_mut(),
        par(),
    );
    let mut t = Mat::<f64>::zeros(n, n);
    matmul(
        t.as_mut(),
        Accum::Replace,
        linv.as_ref(),
        md.as_ref(),
        1.0,
        par(),
    );
    let mut s = Mat::<f64>::zeros(n, n);
    matmul(
        s.as_mut(),
        Accum::Replace,
        t.as_ref(),
        linv.transpose(),
        1.0,
        par(),
    );
    symmetrize(s.as_mut());
    let evd = s
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| EigenError::NoConvergence {
            converged: 0,
            wanted: n,
        })?;
    let th = evd.S().column_vector();
    let tmax = (0..n).map(|i| th[i]).fold(0.0f64, f64::max);
    let keep: Vec<usize> = (0..n).filter(|&i| th[i] > 1e-12 * tmax).collect();
    let z = Mat::<f64>::from_fn(n, keep.len(), |i, c| {
        evd.U()[(i, keep[c])] / th[keep[c]].sqrt()
    });
    let mut phi = Mat::<f64>::zeros(n, keep.len());
    matmul(
        phi.as_mut(),
        Accum::Replace,
        linv.transpose(),
        z.as_ref(),
        1.0,
        par(),
    );
    // θ descending = λ ascending; keep that order
    let mut order: Vec<usize> = (0..keep.len()).collect();
    order.sort_by(|&a, &b| th[keep[b]].total_cmp(&th[keep[a]]));
    let mut vectors = Mat::<f64>::from_fn(n, keep.len(), |i, c| phi[(i, order[c])]);
    let lambda: Vec<f64> = order.iter().map(|&c| sigma + 1.0 / th[keep[c]]).collect();
    // Rayleigh–Ritz on the lowest `refine` vectors only: over the whole basis its projected
    // K carries the largest eigenvalue, and its rounding (ε·λ_max) swamps the lowest modes
    // when the spectrum spans many decades (short Timoshenko pieces with rotary inertia:
    // measured λ_max/λ_1 ≈ 1e9 and a residual of 3e-4 on mode 1 before this restriction).
    // The refined pairs replace the first columns; the rest keep λ = σ + 1/θ.
    let refine = refine.min(lambda.len());
    let r = rayleigh_ritz(k, m, vectors.subcols(0, refine).to_owned());
    let nr = r.vectors.ncols();
    vectors.subcols_mut(0, nr).copy_from(&r.vectors);
    let mut values = r.values;
    values.extend_from_slice(&lambda[nr..]);
    Ok((values, vectors))
}
