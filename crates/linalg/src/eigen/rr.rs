//! Rayleigh–Ritz projection of `Kφ = λMφ` onto a set of approximate eigenvectors, and the
//! true residual / orthogonality checks.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Side};

use super::op::{gram, par, symmetrize, GRAM_CHUNK};
use super::tall;
use crate::SymSparse;

/// Result of a Rayleigh–Ritz step: ascending eigenvalues and M-orthonormal vectors.
pub(crate) struct Ritz {
    pub values: Vec<f64>,
    pub vectors: Mat<f64>,
}

/// Rayleigh–Ritz on `span(X)` with the full `K` and `M` (Parlett, *The Symmetric Eigenvalue
/// Problem*, SIAM 1998, ch. 11 and ch. 15): an `M`-orthonormal basis `XS` of the span is
/// formed, `C = Sᵀ(XᵀKX)S = Z Λ Zᵀ`, result `X S Z`. The eigenvalues are Rayleigh quotients of
/// `K` itself (second-order accurate in the vector error), the vectors M-orthonormal to
/// rounding.
///
/// `S` comes from the Cholesky factor of `B = XᵀMX = LLᵀ`, `S = L⁻ᵀ`, when `B` is well
/// conditioned (the usual case: `X` is nearly `M`-orthonormal already). Only when it is not
/// (duplicated vectors from merged runs) is `B = W D Wᵀ` diagonalised and the directions with
/// `d <= 1e-10·max d` dropped, `S = W D^{-1/2}`. The eigenvector route is not used for a
/// well-conditioned `B`: with `B ≈ I` all its eigenvalues form one cluster, and the
/// eigenvectors a divide-and-conquer solver returns for a large cluster need not be
/// orthogonal to working precision — measured on code_aster SDLL14 (146 DOFs), where it
/// raised the residual of a converged mode from 5e-13 to 2.5e-4.
pub(crate) fn rayleigh_ritz(k: &SymSparse, m: &SymSparse, x: MatRef<'_, f64>) -> Ritz {
    let (n, p) = (x.nrows(), x.ncols());
    let empty = || Ritz {
        values: vec![],
        vectors: Mat::zeros(n, 0),
    };
    if p == 0 {
        return empty();
    }
    let b = gram(m, x);
    let a = gram(k, x);
    let Some(s) = cholesky_basis(&b).or_else(|| eigen_basis(&b)) else {
        return empty();
    };
    let q = s.ncols();
    let mut tmp = Mat::<f64>::zeros(p, q);
    matmul(
        tmp.as_mut(),
        Accum::Replace,
        a.as_ref(),
        s.as_ref(),
        1.0,
        par(),
    );
    let mut c = Mat::<f64>::zeros(q, q);
    matmul(
        c.as_mut(),
        Accum::Replace,
        s.transpose(),
        tmp.as_ref(),
        1.0,
        par(),
    );
    symmetrize(c.as_mut());
    let Ok(ec) = c.self_adjoint_eigen(Side::Lower) else {
        return empty();
    };
    let mut sz = Mat::<f64>::zeros(p, q);
    matmul(sz.as_mut(), Accum::Replace, s.as_ref(), ec.U(), 1.0, par());
    let mut v = Mat::<f64>::zeros(n, q);
    tall::nn(v.as_mut(), Accum::Replace, x, sz.as_ref(), 1.0);
    let lam = ec.S().column_vector();
    Ritz {
        values: (0..q).map(|i| lam[i]).collect(),
        vectors: v,
    }
}

/// `S = L⁻ᵀ` with `B = LLᵀ`, if the factor exists and `B` is well conditioned
/// (`min Lᵢᵢ² > 1e-8·max Lᵢᵢ²`).
fn cholesky_basis(b: &Mat<f64>) -> Option<Mat<f64>> {
    let p = b.nrows();
    let llt = b.llt(Side::Lower).ok()?;
    let l = llt.L();
    let d: Vec<f64> = (0..p).map(|i| l[(i, i)] * l[(i, i)]).collect();
    let dmax = d.iter().copied().fold(0.0f64, f64::max);
    if d.iter().any(|&v| v.is_nan() || v <= 1e-8 * dmax) {
        return None;
    }
    let mut s = Mat::<f64>::identity(p, p);
    faer::linalg::triangular_solve::solve_upper_triangular_in_place(
        l.transpose(),
        s.as_mut(),
        par(),
    );
    Some(s)
}

/// `S = W D^{-1/2} L₁⁻ᵀ` over the directions of `B = W D Wᵀ` with `d > 1e-10·max d`; the
/// second factor, from the Cholesky factor of `B₁ = (W D^{-1/2})ᵀ B (W D^{-1/2}) ≈ I`,
/// restores the orthogonality the eigenvectors of a clustered `B` may have lost.
fn eigen_basis(b: &Mat<f64>) -> Option<Mat<f64>> {
    let p = b.nrows();
    let eb = b.self_adjoint_eigen(Side::Lower).ok()?;
    let (w, d) = (eb.U(), eb.S().column_vector());
    let dmax = (0..p).map(|i| d[i]).fold(0.0f64, f64::max);
    let keep: Vec<usize> = (0..p).filter(|&i| d[i] > 1e-10 * dmax).collect();
    let s1 = Mat::<f64>::from_fn(p, keep.len(), |i, c| w[(i, keep[c])] / d[keep[c]].sqrt());
    let q = s1.ncols();
    let mut bs = Mat::<f64>::zeros(p, q);
    matmul(
        bs.as_mut(),
        Accum::Replace,
        b.as_ref(),
        s1.as_ref(),
        1.0,
        par(),
    );
    let mut b1 = Mat::<f64>::zeros(q, q);
    matmul(
        b1.as_mut(),
        Accum::Replace,
        s1.transpose(),
        bs.as_ref(),
        1.0,
        par(),
    );
    symmetrize(b1.as_mut());
    let Some(l1) = cholesky_basis(&b1) else {
        return Some(s1);
    };
    let mut s = Mat::<f64>::zeros(p, q);
    matmul(
        s.as_mut(),
        Accum::Replace,
        s1.as_ref(),
        l1.as_ref(),
        1.0,
        par(),
    );
    Some(s)
}

/// Max over columns of `‖Kφ − λMφ‖₂ / ‖Kφ‖₂`, with `‖K‖∞‖φ‖₂` as the denominator where
/// `‖Kφ‖ < √ε·‖K‖∞‖φ‖` (rigid-body modes, `λ ≈ 0`). Returns the max and its column.
pub(crate) fn max_relative_residual(
    k: &SymSparse,
    m: &SymSparse,
    values: &[f64],
    x: MatRef<'_, f64>,
) -> (f64, usize) {
    let (n, p) = (x.nrows(), x.ncols());
    let knorm = k.norm_inf();
    let w0 = GRAM_CHUNK.min(p);
    let mut kx = Mat::<f64>::zeros(n, w0);
    let mut mx = Mat::<f64>::zeros(n, w0);
    let mut worst = (0.0f64, 0usize);
    let mut c0 = 0;
    while c0 < p {
        let w = GRAM_CHUNK.min(p - c0);
        k.mul_mat(x.subcols(c0, w), kx.as_mut().subcols_mut(0, w));
        m.mul_mat(x.subcols(c0, w), mx.as_mut().subcols_mut(0, w));
        for cc in 0..w {
            let c = c0 + cc;
            let lam = values[c];
            let (mut r2, mut k2, mut x2) = (0.0, 0.0, 0.0);
            for i in 0..n {
                let r = kx[(i, cc)] - lam * mx[(i, cc)];
                r2 += r * r;
                k2 += kx[(i, cc)] * kx[(i, cc)];
                x2 += x[(i, c)] * x[(i, c)];
            }
            let xnorm = f64::sqrt(x2);
            let floor = f64::EPSILON.sqrt() * knorm * xnorm;
            let den = if k2.sqrt() < floor {
                knorm * xnorm
            } else {
                k2.sqrt()
            };
            let rel = if den > 0.0 { r2.sqrt() / den } else { 0.0 };
            if rel > worst.0 || rel.is_nan() {
                worst = (rel, c);
            }
        }
        c0 += w;
    }
    worst
}

/// `max |XᵀMX − I|` over all entries.
pub(crate) fn orthogonality_error(m: &SymSparse, x: MatRef<'_, f64>) -> f64 {
    let g = gram(m, x);
    let mut e = 0.0f64;
    for i in 0..g.nrows() {
        for j in 0..g.ncols() {
            let t = if i == j { 1.0 } else { 0.0 };
            e = e.max((g[(i, j)] - t).abs());
        }
    }
    e
}
