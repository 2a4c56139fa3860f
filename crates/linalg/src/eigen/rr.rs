//! Rayleigh–Ritz projection of `Kφ = λMφ` onto a set of approximate eigenvectors, and the
//! true residual / orthogonality checks.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Side};

use super::op::{gram, gram_of, par, symmetrize, GRAM_CHUNK};
use super::tall;
use crate::SymSparse;

/// Result of a Rayleigh–Ritz step: ascending eigenvalues, M-orthonormal vectors and the
/// true relative residual of each pair ([`relative_residuals`]).
pub(crate) struct Ritz {
    pub values: Vec<f64>,
    pub vectors: Mat<f64>,
    pub residuals: Vec<f64>,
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
///
/// `X` is taken by value: `V = X (SZ)` overwrites it and `K V = (K X)(SZ)` overwrites the
/// product `K X` that `XᵀKX` was formed from, so the step holds two `n × p` arrays, as the
/// projection alone did, and the residuals need no second product with `K` (at 578k DOF and
/// 58 vectors that product was 0.25 s). `K V` is `K` applied to the exact combination
/// `X (SZ)`; it differs from `K` applied to the stored `V` by `K` times the rounding of that
/// product, `|δV| ≤ p·ε·|X||SZ|` (Higham, *Accuracy and Stability of Numerical Algorithms*,
/// 2nd ed., SIAM 2002, §3.5). `K V` is dropped here: the residuals are all the driver needs
/// of it, and it would otherwise be held through the Sturm check's factorisation.
pub(crate) fn rayleigh_ritz(k: &SymSparse, m: &SymSparse, mut x: Mat<f64>) -> Ritz {
    let (n, p) = (x.nrows(), x.ncols());
    let empty = || Ritz {
        values: vec![],
        vectors: Mat::zeros(n, 0),
        residuals: vec![],
    };
    if p == 0 {
        return empty();
    }
    let b = gram(m, x.as_ref());
    let mut kx = Mat::<f64>::zeros(n, p);
    k.mul_mat(x.as_ref(), kx.as_mut());
    let a = gram_of(x.as_ref(), kx.as_ref());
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
    tall::right_mul_in_place(x.as_mut(), sz.as_ref());
    tall::right_mul_in_place(kx.as_mut(), sz.as_ref());
    x.truncate(n, q);
    kx.truncate(n, q);
    let lam = ec.S().column_vector();
    let values: Vec<f64> = (0..q).map(|i| lam[i]).collect();
    let residuals = relative_residuals(k, m, &values, x.as_ref(), Some(kx.as_ref()));
    Ritz {
        values,
        vectors: x,
        residuals,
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

/// Columns of `M X` at a time in [`relative_residuals`] when `K X` is given.
const GIVEN_CHUNK: usize = 4;

/// The largest of `residuals` and its column (a NaN counts as the largest).
pub(crate) fn worst(residuals: &[f64]) -> (f64, usize) {
    let mut worst = (0.0f64, 0usize);
    for (c, &rel) in residuals.iter().enumerate() {
        if rel > worst.0 || rel.is_nan() {
            worst = (rel, c);
        }
    }
    worst
}

/// `‖Kφ − λMφ‖₂ / ‖Kφ‖₂` of each column, with `‖K‖∞‖φ‖₂` as the denominator where
/// `‖Kφ‖ < √ε·‖K‖∞‖φ‖` (rigid-body modes, `λ ≈ 0`). `kx` is `K X` when the caller has it
/// (the Rayleigh–Ritz step forms it); otherwise it is formed here [`GRAM_CHUNK`] columns at
/// a time. `M X` is formed in chunks of the same width, or of [`GIVEN_CHUNK`] with `K X`
/// given: the step's peak memory is then `X`, `K X` and that chunk.
pub(crate) fn relative_residuals(
    k: &SymSparse,
    m: &SymSparse,
    values: &[f64],
    x: MatRef<'_, f64>,
    kx: Option<MatRef<'_, f64>>,
) -> Vec<f64> {
    let (n, p) = (x.nrows(), x.ncols());
    let knorm = k.norm_inf();
    let chunk = if kx.is_some() {
        GIVEN_CHUNK
    } else {
        GRAM_CHUNK
    };
    let w0 = chunk.min(p);
    let mut kx_chunk = Mat::<f64>::zeros(if kx.is_some() { 0 } else { n }, w0);
    let mut mx = Mat::<f64>::zeros(n, w0);
    let mut out = Vec::with_capacity(p);
    let mut c0 = 0;
    while c0 < p {
        let w = chunk.min(p - c0);
        let kxc = match kx {
            Some(kx) => kx.subcols(c0, w),
            None => {
                k.mul_mat(x.subcols(c0, w), kx_chunk.as_mut().subcols_mut(0, w));
                kx_chunk.as_ref().subcols(0, w)
            }
        };
        m.mul_mat(x.subcols(c0, w), mx.as_mut().subcols_mut(0, w));
        for cc in 0..w {
            let c = c0 + cc;
            let lam = values[c];
            let (kc, mc, xc) = (column(kxc, cc), column(mx.as_ref(), cc), column(x, c));
            let (mut r2, mut k2, mut x2) = (0.0, 0.0, 0.0);
            for ((&kv, &mv), &xv) in kc.iter().zip(mc).zip(xc) {
                let r = kv - lam * mv;
                r2 += r * r;
                k2 += kv * kv;
                x2 += xv * xv;
            }
            let xnorm = f64::sqrt(x2);
            let floor = f64::EPSILON.sqrt() * knorm * xnorm;
            let den = if k2.sqrt() < floor {
                knorm * xnorm
            } else {
                k2.sqrt()
            };
            out.push(if den > 0.0 { r2.sqrt() / den } else { 0.0 });
        }
        c0 += w;
    }
    out
}

fn column(a: MatRef<'_, f64>, j: usize) -> &[f64] {
    a.col(j)
        .try_as_col_major()
        .expect("column-major")
        .as_slice()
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The residuals of a Rayleigh–Ritz step come from `(K X)(SZ)`; they must be those of
    /// the returned vectors computed with `K` itself. A 10-vector random subspace of a
    /// 400-DOF chain (unit masses): its Ritz pairs are far from converged (residuals of
    /// order 0.1–1), so the comparison is of real numbers, to 1e-10 relative (rounding of
    /// two products of a few hundred terms each).
    #[test]
    fn ritz_residuals_equal_the_residuals_of_the_returned_vectors() {
        let n = 400;
        let mut t = Vec::new();
        for i in 0..n {
            t.push((i, i, 2.0 + (i % 7) as f64 * 0.1));
            if i + 1 < n {
                t.push((i + 1, i, -1.0));
            }
        }
        let k = SymSparse::from_lower_triplets(n, &t).unwrap();
        let m = SymSparse::from_diagonal(&vec![1.0; n]).unwrap();
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        let x = Mat::<f64>::from_fn(n, 10, |_, _| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s % 2001) as f64 / 1000.0 - 1.0
        });
        let r = rayleigh_ritz(&k, &m, x);
        assert_eq!(r.residuals.len(), 10);
        let direct = relative_residuals(&k, &m, &r.values, r.vectors.as_ref(), None);
        for (a, b) in r.residuals.iter().zip(&direct) {
            assert!(*b > 1e-3, "a random subspace is not converged: {b}");
            assert!((a - b).abs() <= 1e-10 * b, "{a} vs {b}");
        }
        assert_eq!(worst(&[0.1, f64::NAN, 0.3]).1, 1, "a NaN is the worst");
        assert_eq!(worst(&[0.1, 0.3, 0.2]), (0.3, 1));
    }
}
