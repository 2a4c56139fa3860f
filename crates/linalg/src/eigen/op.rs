//! The spectral transformation operator `Op = (K − σM)⁻¹ M` and the M-inner-product block
//! kernels of the Lanczos process (all as dense BLAS-3 products on blocks of vectors).

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};

use super::reduced::MassReduction;
use super::tall;
use crate::ldlt::Phase;
use crate::{Ldlt, SymSparse};

/// Shift-invert operator of Ericsson & Ruhe (1980), "The spectral transformation Lanczos
/// method for the numerical solution of large sparse generalized symmetric eigenvalue
/// problems", Math. Comp. 35(152), pp. 1251–1268: `Op = (K − σM)⁻¹ M` is self-adjoint in the
/// (semi-)inner product `⟨x, y⟩_M = xᵀ M y`, and `Kφ = λMφ ⇔ Op φ = θ φ` with
/// `θ = 1 / (λ − σ)`. `M` is only multiplied, never factored, so a singular lumped mass is
/// allowed: the infinite eigenvalues of massless DOFs map to `θ = 0` and vectors in
/// `range(Op)` never see them.
///
/// With a diagonal `M` the operator works in the space of the mass-carrying DOFs instead
/// ([`MassReduction`]): `A = D^{1/2}[(K − σM)⁻¹]_mm D^{1/2}`, Euclidean inner product, and
/// [`ShiftInvert::m`] is the identity of that space.
/// Inner-product matrix of the Lanczos space.
#[derive(Clone, Copy)]
pub(crate) enum Inner<'a> {
    /// `⟨x, y⟩ = xᵀ M y`
    Mass(&'a SymSparse),
    /// Euclidean, of the given dimension (the reduced space of a diagonal `M`)
    Identity(usize),
}

impl Inner<'_> {
    pub(crate) fn dim(&self) -> usize {
        match self {
            Inner::Mass(m) => m.n(),
            Inner::Identity(n) => *n,
        }
    }

    /// `Y = B X` for the inner-product matrix `B`.
    pub(crate) fn mul(&self, x: MatRef<'_, f64>, mut y: MatMut<'_, f64>) {
        match self {
            Inner::Mass(m) => m.mul_mat(x, y),
            Inner::Identity(_) => y.copy_from(x),
        }
    }
}

pub(crate) struct ShiftInvert<'a> {
    /// the inner product of the Lanczos space: `M`, or the identity of the reduced space
    pub(crate) m: Inner<'a>,
    pub(crate) factor: Ldlt,
    reduction: Option<&'a MassReduction>,
    /// solver positions (interleaved solve) of the mass-carrying DOFs of the reduction
    mass_pos: Option<Vec<u32>>,
    /// full-size work block of the reduced operator
    scratch: Mat<f64>,
    /// number of right-hand sides solved so far
    pub(crate) solves: usize,
}

impl<'a> ShiftInvert<'a> {
    /// Operator for the factor of `K − σM`; `m` is the full mass matrix, used when there is
    /// no reduction.
    pub(crate) fn new(
        m: &'a SymSparse,
        reduction: Option<&'a MassReduction>,
        factor: Ldlt,
    ) -> ShiftInvert<'a> {
        let mass_pos = reduction.and_then(|r| {
            let pos = factor.tri()?.positions();
            Some(r.dofs().iter().map(|&d| pos[d]).collect())
        });
        ShiftInvert {
            m: reduction.map_or(Inner::Mass(m), |r| Inner::Identity(r.dim())),
            factor,
            reduction,
            mass_pos,
            scratch: Mat::new(),
            solves: 0,
        }
    }

    /// True if the Lanczos space is that of the mass-carrying DOFs ([`MassReduction`]).
    pub(crate) fn is_reduced(&self) -> bool {
        self.reduction.is_some()
    }

    /// Dimension of the Lanczos space.
    pub(crate) fn dim(&self) -> usize {
        self.m.dim()
    }

    /// `W = Op X`.
    pub(crate) fn apply(&mut self, x: MatRef<'_, f64>, mut w: MatMut<'_, f64>) {
        match self.reduction {
            None => {
                self.m.mul(x, w.as_mut());
                self.factor.solve_mat(w.as_mut());
            }
            Some(r) if self.mass_pos.is_some() => {
                // D^{1/2} x scattered straight into the solver's interleaved buffer and
                // gathered back: no full-size intermediate
                let mp = self.mass_pos.as_deref().unwrap_or_default();
                let sq = r.sqrt_m();
                self.factor
                    .solve_interleaved(x.ncols(), |phase, c0, nc, buf, _| match phase {
                        Phase::Load => {
                            for (i, (&p, &s)) in mp.iter().zip(sq).enumerate() {
                                let row = &mut buf[p as usize];
                                for q in 0..nc {
                                    row[q] = s * x[(i, c0 + q)];
                                }
                            }
                        }
                        Phase::Store => {
                            for (i, (&p, &s)) in mp.iter().zip(sq).enumerate() {
                                let row = &buf[p as usize];
                                for q in 0..nc {
                                    w[(i, c0 + q)] = s * row[q];
                                }
                            }
                        }
                    });
            }
            Some(r) => {
                if self.scratch.nrows() != r.n_full() || self.scratch.ncols() != x.ncols() {
                    self.scratch = Mat::zeros(r.n_full(), x.ncols());
                }
                r.scatter(x, self.scratch.as_mut());
                self.factor.solve_mat(self.scratch.as_mut());
                r.gather(self.scratch.as_ref(), w);
            }
        }
        self.solves += x.ncols();
    }

    /// `W = Op X` when `MX = M X` is known already (the Lanczos block just M-orthonormalised
    /// carries its M-image): without a reduction the product with `M` is skipped; with one
    /// `Op` has no product with `M` anyway.
    pub(crate) fn apply_given(
        &mut self,
        x: MatRef<'_, f64>,
        mx: Option<MatRef<'_, f64>>,
        mut w: MatMut<'_, f64>,
    ) {
        match (self.reduction, mx) {
            (None, Some(mx)) => {
                w.copy_from(mx);
                self.factor.solve_mat(w.as_mut());
                self.solves += x.ncols();
            }
            _ => self.apply(x, w),
        }
    }

    /// Full-space vectors of the columns of `x` (Lanczos space → DOFs) into `out`: a copy
    /// without a reduction, otherwise `(K − σM)⁻¹ [D^{1/2} x; 0]` (eigenvectors up to their
    /// scale).
    pub(crate) fn lift_into(&mut self, x: MatRef<'_, f64>, mut out: MatMut<'_, f64>) {
        match self.reduction {
            None => out.copy_from(x),
            Some(r) => {
                r.scatter(x, out.as_mut());
                self.factor.solve_mat(out);
                self.solves += x.ncols();
            }
        }
    }

    /// Lanczos-space vectors of M-orthonormal full-space vectors (orthonormal in the Lanczos
    /// inner product).
    pub(crate) fn restrict(&self, x: MatRef<'_, f64>) -> Mat<f64> {
        match self.reduction {
            None => x.to_owned(),
            Some(r) => r.restrict(x),
        }
    }
}

/// Parallelism of the small dense products (`b × b`, `p × p`). The tall-skinny ones
/// (`n × j` times `j × b`) go through [`tall`], which splits their rows between threads:
/// faer's own threaded gemm was slower than sequential on them (measured on 2 cores).
pub(crate) fn par() -> Par {
    Par::Seq
}

/// `C = Vᵀ (M W)` then `W ← W − V C` (classical Gram–Schmidt in the M inner product as two
/// matrix–matrix products), repeated once if any column lost more than `1 − 1/√2` of its
/// M-norm (the criterion of Daniel, Gragg, Kaufman & Stewart 1976, Math. Comp. 30(136);
/// "twice is enough": Giraud, Langou & Rozložník 2005, Comput. Math. Appl. 50). The second
/// pass reuses the M-product computed for the test. Returns the accumulated `C`; on return
/// `mw = M W` for the updated `W` (so that the caller's next Gram matrix needs no product).
pub(crate) fn orthogonalize_against(
    m: Inner<'_>,
    v: MatRef<'_, f64>,
    mut w: MatMut<'_, f64>,
    mut mw: MatMut<'_, f64>,
) -> Mat<f64> {
    let b = w.ncols();
    let j = v.ncols();
    let mut c_total = Mat::<f64>::zeros(j, b);
    m.mul(w.as_ref(), mw.as_mut());
    if j == 0 {
        return c_total;
    }
    let mut c = Mat::<f64>::zeros(j, b);
    let mut before = col_dots(w.as_ref(), mw.as_ref());
    for pass in 0..2 {
        tall::tn(c.as_mut(), v, mw.as_ref());
        tall::nn(w.as_mut(), Accum::Add, v, c.as_ref(), -1.0);
        c_total += &c;
        m.mul(w.as_ref(), mw.as_mut());
        if pass == 1 {
            break;
        }
        let after = col_dots(w.as_ref(), mw.as_ref());
        let ok = (0..b).all(|i| after[i] > 0.5 * before[i]);
        if ok {
            break;
        }
        before = after;
    }
    c_total
}

/// `xᵢᵀ yᵢ` for every column.
fn col_dots(x: MatRef<'_, f64>, y: MatRef<'_, f64>) -> Vec<f64> {
    (0..x.ncols())
        .map(|c| {
            let a = x
                .col(c)
                .try_as_col_major()
                .expect("column-major")
                .as_slice();
            let b = y
                .col(c)
                .try_as_col_major()
                .expect("column-major")
                .as_slice();
            a.iter().zip(b).map(|(p, q)| p * q).sum()
        })
        .collect()
}

/// One projection `C = Vᵀ(M W)`, `W ← W − V C` (the local Lanczos step against the last
/// blocks; full reorthogonalisation follows with [`orthogonalize_against`]). `mw` must hold
/// `M W` on entry; it is stale on return.
pub(crate) fn project_once(
    v: MatRef<'_, f64>,
    mut w: MatMut<'_, f64>,
    mw: MatRef<'_, f64>,
) -> Mat<f64> {
    let b = w.ncols();
    let mut c = Mat::<f64>::zeros(v.ncols(), b);
    tall::tn(c.as_mut(), v, mw);
    tall::nn(w.as_mut(), Accum::Add, v, c.as_ref(), -1.0);
    c
}

/// Largest M-norm of the columns of `w`, given `mw = M w`.
pub(crate) fn col_m_norm_max(w: MatRef<'_, f64>, mw: MatRef<'_, f64>) -> f64 {
    col_dots(w, mw)
        .into_iter()
        .map(|d| d.max(0.0).sqrt())
        .fold(0.0, f64::max)
}

/// Gram matrix `G = Xᵀ A X`, with `A X` formed [`GRAM_CHUNK`] columns at a time (an `n × p`
/// product would double the memory of the vectors at the end of a large run) and only the
/// lower block triangle multiplied out.
pub(crate) fn gram(a: &SymSparse, x: MatRef<'_, f64>) -> Mat<f64> {
    let (n, p) = (x.nrows(), x.ncols());
    let mut g = Mat::<f64>::zeros(p, p);
    let mut ax = Mat::<f64>::zeros(n, GRAM_CHUNK.min(p));
    let mut c0 = 0;
    while c0 < p {
        let w = GRAM_CHUNK.min(p - c0);
        let mut axc = ax.as_mut().subcols_mut(0, w);
        a.mul_mat(x.subcols(c0, w), axc.as_mut());
        gram_columns(g.as_mut(), x, c0, axc.as_ref());
        c0 += w;
    }
    mirror_gram(g)
}

/// [`gram`] with `A X` given (`ax`, n × p): the same products, so the same bits.
pub(crate) fn gram_of(x: MatRef<'_, f64>, ax: MatRef<'_, f64>) -> Mat<f64> {
    let p = x.ncols();
    let mut g = Mat::<f64>::zeros(p, p);
    let mut c0 = 0;
    while c0 < p {
        let w = GRAM_CHUNK.min(p - c0);
        gram_columns(g.as_mut(), x, c0, ax.subcols(c0, w));
        c0 += w;
    }
    mirror_gram(g)
}

/// Columns `c0..c0 + w` of the Gram matrix on and below the diagonal block, from
/// `axc = A X[:, c0..c0 + w]`.
fn gram_columns(mut g: MatMut<'_, f64>, x: MatRef<'_, f64>, c0: usize, axc: MatRef<'_, f64>) {
    let (p, w) = (x.ncols(), axc.ncols());
    tall::tn(
        g.as_mut().submatrix_mut(c0, c0, p - c0, w),
        x.subcols(c0, p - c0),
        axc,
    );
}

/// The strict upper part of the diagonal blocks is computed; mirror the rest.
fn mirror_gram(mut g: Mat<f64>) -> Mat<f64> {
    let p = g.nrows();
    for j in 0..p {
        for i in 0..j {
            if (i / GRAM_CHUNK) < (j / GRAM_CHUNK) {
                g[(i, j)] = g[(j, i)];
            }
        }
    }
    symmetrize(g.as_mut());
    g
}

/// Columns per sparse product in [`gram`] and the residual check.
pub(crate) const GRAM_CHUNK: usize = 16;

/// `G = Xᵀ Y` symmetrised (`Y = M X` given).
fn gram_given(x: MatRef<'_, f64>, mx: MatRef<'_, f64>) -> Mat<f64> {
    let mut g = Mat::<f64>::zeros(x.ncols(), x.ncols());
    tall::tn(g.as_mut(), x, mx);
    symmetrize(g.as_mut());
    g
}

pub(crate) fn symmetrize(mut g: MatMut<'_, f64>) {
    for i in 0..g.nrows() {
        for j in 0..i {
            let s = 0.5 * (g[(i, j)] + g[(j, i)]);
            g[(i, j)] = s;
            g[(j, i)] = s;
        }
    }
}

/// M-orthonormalise the block `W` in place, `W_in = Q R` (Q overwrites W, `Qᵀ M Q = I` on the
/// kept columns), by two passes of an eigen-decomposition based "Cholesky QR"
/// (`G = Wᵀ M W = U S Uᵀ`, `Q = W U S^{-1/2}`, `R = S^{1/2} Uᵀ`; CholeskyQR2 of Fukaya,
/// Nakatsukasa, Yanagisawa & Yamamoto, 2014). Directions with `s_i <= (drop_tol·scale)²` are
/// numerically dependent (an invariant subspace has been found): their columns of Q are set
/// to zero, their rows of R are zero, and their indices are returned so that the caller can
/// put fresh vectors there. `mw` must hold `M W` on entry; it is transformed with `W`, so the
/// Gram matrices need no product with `M`, and it holds `M Q` on return.
pub(crate) fn orthonormalize_block(
    mut w: MatMut<'_, f64>,
    mut mw: MatMut<'_, f64>,
    scale: f64,
    drop_tol: f64,
) -> (Mat<f64>, Vec<usize>) {
    let b = w.ncols();
    let mut r = Mat::<f64>::zeros(b, b);
    // pass 1
    let g = gram_given(w.as_ref(), mw.as_ref());
    let Ok(evd) = g.self_adjoint_eigen(faer::Side::Lower) else {
        w.fill(0.0);
        mw.fill(0.0);
        return (r, (0..b).collect());
    };
    let (u, s) = (evd.U(), evd.S().column_vector());
    let thr = (drop_tol * scale).powi(2).max(f64::MIN_POSITIVE);
    let kept: Vec<usize> = (0..b).filter(|&c| s[c] > thr && s[c].is_finite()).collect();
    let deficient: Vec<usize> = (0..b).filter(|c| !kept.contains(c)).collect();
    let mut us = Mat::<f64>::zeros(b, b);
    for &c in &kept {
        let sq = s[c].sqrt();
        for i in 0..b {
            us[(i, c)] = u[(i, c)] / sq;
            r[(c, i)] = sq * u[(i, c)];
        }
    }
    right_multiply_in_place(w.as_mut(), us.as_ref());
    right_multiply_in_place(mw.as_mut(), us.as_ref());
    // pass 2 on the kept columns only (the dropped ones are zero now)
    let p = kept.len();
    if p == 0 {
        return (r, deficient);
    }
    let g2 = gram_given(w.as_ref(), mw.as_ref());
    let g2k = Mat::<f64>::from_fn(p, p, |i, j| g2[(kept[i], kept[j])]);
    let Ok(e2) = g2k.self_adjoint_eigen(faer::Side::Lower) else {
        return (r, deficient);
    };
    let (u2, s2) = (e2.U(), e2.S().column_vector());
    if !(0..p).all(|c| s2[c] > 0.0 && s2[c].is_finite()) {
        return (r, deficient);
    }
    let mut t2 = Mat::<f64>::zeros(b, b);
    let mut r2 = Mat::<f64>::zeros(p, p);
    for c in 0..p {
        let sq = s2[c].sqrt();
        for i in 0..p {
            t2[(kept[i], kept[c])] = u2[(i, c)] / sq;
            r2[(c, i)] = sq * u2[(i, c)];
        }
    }
    right_multiply_in_place(w.as_mut(), t2.as_ref());
    right_multiply_in_place(mw.as_mut(), t2.as_ref());
    let r1k = Mat::<f64>::from_fn(p, b, |k, j| r[(kept[k], j)]);
    let mut rk = Mat::<f64>::zeros(p, b);
    matmul(
        rk.as_mut(),
        Accum::Replace,
        r2.as_ref(),
        r1k.as_ref(),
        1.0,
        par(),
    );
    for (k, &c) in kept.iter().enumerate() {
        for j in 0..b {
            r[(c, j)] = rk[(k, j)];
        }
    }
    (r, deficient)
}

/// `W ← W T` for a small square `T` (through a copy of `W`: a row-by-row loop in place was
/// measured 3× slower than the blocked product).
fn right_multiply_in_place(mut w: MatMut<'_, f64>, t: MatRef<'_, f64>) {
    let w_old = w.to_owned();
    tall::nn(w.as_mut(), Accum::Replace, w_old.as_ref(), t, 1.0);
}
