//! Block Krylov–Schur (thick-restart) Lanczos for the shift-inverted operator at one shift.
//!
//! References: Ericsson & Ruhe (1980) for the spectral transformation; Grimes, Lewis & Simon
//! (1994), "A shifted block Lanczos algorithm for solving sparse symmetric generalized
//! eigenproblems", SIAM J. Matrix Anal. Appl. 15(1), pp. 228–272 (blocks, M inner product,
//! full reorthogonalisation); Wu & Simon (2000), "Thick-restart Lanczos method for large
//! symmetric eigenvalue problems", SIAM J. Matrix Anal. Appl. 22(2), pp. 602–616, and
//! Stewart (2001), "A Krylov–Schur algorithm for large eigenproblems", SIAM J. Matrix Anal.
//! Appl. 23(3) (thick restart with the Rayleigh quotient kept diagonal after a restart).
//!
//! Invariant: `Op V_e = V_e T_e + V_next R E_lastᵀ`, `V = [V_e, V_next]` M-orthonormal, `T_e`
//! the symmetric projection `V_eᵀ M Op V_e`. Ritz pairs `(θ, V_e y)`; their residual norm is
//! `‖R · y_last‖₂` (`y_last` = rows of `y` on the last expanded block), no extra operator
//! application needed.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef};

use super::op::{
    col_m_norm_max, orthogonalize_against, orthonormalize_block, par, project_once, ShiftInvert,
};
use super::rng::SplitMix64;
use super::tall;
use super::EigenError;

/// Convergence tolerance of the guard pairs: the few pairs computed beyond the requested ones
/// so that the Sturm shift can be placed in a gap of the spectrum (their eigenvalues only
/// have to be good enough to locate that gap: a residual `‖r‖ ≤ 1e-6·|θ|` bounds the error of
/// `θ` by `1e-12·|θ|²/gap`, the Kato–Temple bound `|θ − λ| ≤ ‖r‖²/gap`; Parlett, *The
/// Symmetric Eigenvalue Problem*, SIAM 1998). They are not returned as modes. Measured on the 100k-node plant
/// network: one restart (36 solves) fewer than converging them to `1e-10`.
pub(crate) const GUARD_TOL: f64 = 1e-6;

/// Parameters of one Krylov–Schur run.
#[derive(Debug, Clone)]
pub(crate) struct KsParams {
    /// number of wanted eigenpairs (largest |θ|, i.e. λ closest to σ)
    pub nwant: usize,
    /// block size
    pub block: usize,
    /// basis size (columns of V_e at a restart)
    pub max_basis: usize,
    /// the first `n_strict` wanted pairs (by |θ|) must meet `tol`; the others are guard pairs
    /// that only have to meet [`GUARD_TOL`]
    pub n_strict: usize,
    /// convergence: ‖r‖_M <= tol·|θ|
    pub tol: f64,
    pub max_restarts: usize,
    pub seed: u64,
}

/// Result: wanted Ritz pairs, purified (Ericsson & Ruhe 1980: `x = V_e y + V_next R
/// y_last / θ`, the Ritz vector pushed once more through `Op`, which removes components
/// outside `range(Op)` and squares the residual's effect).
pub(crate) struct KsResult {
    /// purified Ritz vectors, n × nwant (not yet M-normalised)
    pub vectors: Mat<f64>,
    pub restarts: usize,
}

fn copy_cols(src: MatRef<'_, f64>, mut dst: faer::MatMut<'_, f64>) {
    dst.copy_from(src);
}

/// Run block Krylov–Schur on `op`, deflating the M-orthonormal columns of `locked`.
pub(crate) fn krylov_schur(
    op: &mut ShiftInvert<'_>,
    locked: MatRef<'_, f64>,
    p: &KsParams,
) -> Result<KsResult, EigenError> {
    let n = op.dim();
    let b = p.block.max(1);
    let mmax = p.max_basis;
    debug_assert!(p.nwant + 2 * b <= mmax);
    let mut rng = SplitMix64::new(p.seed);
    let mut v = Mat::<f64>::zeros(n, mmax + b);
    let mut t = Mat::<f64>::zeros(mmax, mmax);
    let mut r_last = Mat::<f64>::zeros(b, b);
    // work blocks, allocated once: the operator's input, its image and `M` times the image
    let mut x = Mat::<f64>::zeros(n, b);
    let mut w = Mat::<f64>::zeros(n, b);
    let mut mw = Mat::<f64>::zeros(n, b);
    // `M` times the unexpanded block `v[:, e..e + b]` when known: the M-image that
    // `orthonormalize_block` carries along (not after fresh vectors were put in)
    let mut mx = Mat::<f64>::zeros(n, b);
    let mut mx_valid = false;

    // start block in range(Op), orthogonal to the locked vectors
    fill_fresh(
        op,
        &mut rng,
        locked,
        &mut v,
        0,
        b,
        &(0..b).collect::<Vec<_>>(),
    )?;
    let mut e = 0usize; // expanded columns
    let mut j = b; // e + b: basis columns incl. the unexpanded block
    let mut restarts = 0usize;
    let mut restart_k = 0usize;
    loop {
        // ---- expand until the basis is full
        while j <= mmax {
            x.copy_from(v.as_ref().subcols(e, b));
            op.apply_given(x.as_ref(), mx_valid.then(|| mx.as_ref()), w.as_mut());
            op.m.mul(w.as_ref(), mw.as_mut());
            let scale = col_m_norm_max(w.as_ref(), mw.as_ref());
            if locked.ncols() > 0 {
                orthogonalize_against(op.m, locked, w.as_mut(), mw.as_mut());
            }
            // local Lanczos step against the current and previous block (all of the basis
            // right after a restart, where the Krylov–Schur "arrow" couples every kept
            // vector), then full reorthogonalisation; the coefficients add up.
            let lo = if e == restart_k { 0 } else { e - b };
            let mut c = Mat::<f64>::zeros(j, b);
            let cl = project_once(v.as_ref().subcols(lo, j - lo), w.as_mut(), mw.as_ref());
            c.as_mut().subrows_mut(lo, j - lo).copy_from(cl.as_ref());
            c += orthogonalize_against(op.m, v.as_ref().subcols(0, j), w.as_mut(), mw.as_mut());
            for cc in 0..b {
                for i in 0..j {
                    t[(i, e + cc)] = c[(i, cc)];
                    t[(e + cc, i)] = c[(i, cc)];
                }
            }
            for a in 0..b {
                for cc in 0..a {
                    let s = 0.5 * (c[(e + a, cc)] + c[(e + cc, a)]);
                    t[(e + a, e + cc)] = s;
                    t[(e + cc, e + a)] = s;
                }
            }
            let (r, deficient) = orthonormalize_block(w.as_mut(), mw.as_mut(), scale, 1e-11);
            copy_cols(w.as_ref(), v.as_mut().subcols_mut(j, b));
            if deficient.is_empty() {
                // the new block is the next one expanded; the thick restart moves it
                // unchanged, so its M-image stays valid across a restart
                std::mem::swap(&mut mx, &mut mw);
                mx_valid = true;
            } else {
                fill_fresh(op, &mut rng, locked, &mut v, j, b, &deficient)?;
                mx_valid = false;
            }
            r_last = r;
            e = j;
            j += b;
        }
        // ---- Rayleigh–Ritz on T_e
        let te = t.as_ref().submatrix(0, 0, e, e).to_owned();
        let evd =
            te.self_adjoint_eigen(faer::Side::Lower)
                .map_err(|_| EigenError::NoConvergence {
                    converged: 0,
                    wanted: p.nwant,
                })?;
        let s = evd.S().column_vector();
        let y = evd.U();
        let mut order: Vec<usize> = (0..e).collect();
        order.sort_by(|&a, &c| s[c].abs().total_cmp(&s[a].abs()));
        let resid = |i: usize| -> f64 {
            let mut acc = 0.0;
            for a in 0..b {
                let mut z = 0.0;
                for cc in 0..b {
                    z += r_last[(a, cc)] * y[(e - b + cc, i)];
                }
                acc += z * z;
            }
            acc.sqrt()
        };
        let res: Vec<f64> = order.iter().map(|&i| resid(i)).collect();
        let conv = |k: usize| {
            let tol = if k < p.n_strict {
                p.tol
            } else {
                p.tol.max(GUARD_TOL)
            };
            res[k] <= tol * s[order[k]].abs()
        };
        let nconv = (0..p.nwant).filter(|&k| conv(k)).count();
        if nconv == p.nwant {
            let sel: Vec<usize> = order[..p.nwant].to_vec();
            let ysel = Mat::<f64>::from_fn(e, p.nwant, |i, k| y[(i, sel[k])]);
            let mut x = Mat::<f64>::zeros(n, p.nwant);
            tall::nn(
                x.as_mut(),
                Accum::Replace,
                v.as_ref().subcols(0, e),
                ysel.as_ref(),
                1.0,
            );
            // purification: x += V_next (R y_last) / θ
            let ylast = ysel.as_ref().subrows(e - b, b);
            let mut ry = Mat::<f64>::zeros(b, p.nwant);
            matmul(
                ry.as_mut(),
                Accum::Replace,
                r_last.as_ref(),
                ylast,
                1.0,
                par(),
            );
            for k in 0..p.nwant {
                let th = s[sel[k]];
                for a in 0..b {
                    ry[(a, k)] /= th;
                }
            }
            tall::nn(
                x.as_mut(),
                Accum::Add,
                v.as_ref().subcols(e, b),
                ry.as_ref(),
                1.0,
            );
            return Ok(KsResult {
                vectors: x,
                restarts,
            });
        }
        if restarts >= p.max_restarts {
            return Err(EigenError::NoConvergence {
                converged: nconv,
                wanted: p.nwant,
            });
        }
        restarts += 1;
        // ---- thick restart: keep k Ritz vectors (ARPACK's rule: nev + min(nconv, (ncv-nev)/2))
        let k = (p.nwant + nconv.min((mmax - p.nwant) / 2))
            .min(mmax - 2 * b)
            .max(p.nwant);
        let sel: Vec<usize> = order[..k].to_vec();
        let ysel = Mat::<f64>::from_fn(e, k, |i, c| y[(i, sel[c])]);
        tall::right_mul_in_place(v.as_mut().subcols_mut(0, e), ysel.as_ref());
        {
            // the unexpanded block moves from columns e.. to k.. (k + b <= e: no overlap)
            let (mut head, tail) = v.as_mut().split_at_col_mut(e);
            head.as_mut()
                .subcols_mut(k, b)
                .copy_from(tail.as_ref().subcols(0, b));
        }
        t.fill(0.0);
        for (c, &i) in sel.iter().enumerate() {
            t[(c, c)] = s[i];
        }
        e = k;
        j = k + b;
        restart_k = k;
    }
}

/// Put fresh random vectors from `range(Op)` into columns `start + cols[i]` of the block
/// `v[:, start..start + width]`, M-orthonormal to `locked`, to `v[:, 0..start]` and to the
/// other columns of the block.
fn fill_fresh(
    op: &mut ShiftInvert<'_>,
    rng: &mut SplitMix64,
    locked: MatRef<'_, f64>,
    v: &mut Mat<f64>,
    start: usize,
    width: usize,
    cols: &[usize],
) -> Result<(), EigenError> {
    let orth_upto = start;
    let n = v.nrows();
    let d = cols.len();
    for _attempt in 0..5 {
        let mut z = Mat::<f64>::zeros(n, d);
        let mut mz = Mat::<f64>::zeros(n, d);
        // The random start is M-orthogonalised against the basis BEFORE it is mapped into
        // range(Op): Op amplifies the components along the lowest modes by θ, so a random
        // vector pushed through Op first is almost entirely in span(V) when the spectrum is
        // wide (lumped mass: λ_max/λ_min ~ 1e8), and what is left after deflation falls below
        // the dependence threshold ("subspace exhausted" on a 250-DOF line). Op maps the
        // M-orthogonal complement of an invariant subspace into itself, so the mapped vector
        // stays nearly orthogonal and the deflation below only cleans up.
        let mut r = Mat::<f64>::from_fn(n, d, |_, _| rng.next_sym());
        let mut mr = Mat::<f64>::zeros(n, d);
        if locked.ncols() > 0 {
            orthogonalize_against(op.m, locked, r.as_mut(), mr.as_mut());
        }
        orthogonalize_against(
            op.m,
            v.as_ref().subcols(0, orth_upto),
            r.as_mut(),
            mr.as_mut(),
        );
        op.apply(r.as_ref(), z.as_mut());
        op.m.mul(z.as_ref(), mz.as_mut());
        let scale = col_m_norm_max(z.as_ref(), mz.as_ref());
        if locked.ncols() > 0 {
            orthogonalize_against(op.m, locked, z.as_mut(), mz.as_mut());
        }
        orthogonalize_against(
            op.m,
            v.as_ref().subcols(0, orth_upto),
            z.as_mut(),
            mz.as_mut(),
        );
        // the block's other (already orthonormal) columns
        let others: Vec<usize> = (start..start + width)
            .filter(|c| !cols.contains(&(c - start)))
            .collect();
        if !others.is_empty() {
            let o = Mat::<f64>::from_fn(n, others.len(), |i, k| v[(i, others[k])]);
            orthogonalize_against(op.m, o.as_ref(), z.as_mut(), mz.as_mut());
        }
        let (_, def) = orthonormalize_block(z.as_mut(), mz.as_mut(), scale, 1e-8);
        if def.is_empty() {
            for (k, &c) in cols.iter().enumerate() {
                for i in 0..n {
                    v[(i, start + c)] = z[(i, k)];
                }
            }
            return Ok(());
        }
    }
    Err(EigenError::SubspaceExhausted {
        dimension: orth_upto + locked.ncols(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Ldlt, SymSparse, SymbolicCholesky};

    /// Deflation (the mechanism of the Sturm-check driven retry): with the 5 lowest exact
    /// eigenvectors of a fixed–fixed chain locked, Krylov–Schur must return the NEXT five
    /// (λ_6..λ_10, closed form, 1e-9 relative) and nothing from the locked set.
    #[test]
    fn locked_vectors_are_deflated() {
        let n = 300;
        let mut t = Vec::new();
        for i in 0..n {
            t.push((i, i, 2.0));
            if i + 1 < n {
                t.push((i + 1, i, -1.0));
            }
        }
        let k = SymSparse::from_lower_triplets(n, &t).unwrap();
        let m = SymSparse::from_diagonal(&vec![1.0; n]).unwrap();
        let (k, m) = SymSparse::on_union_pattern(&k, &m).unwrap();
        let pi = std::f64::consts::PI;
        let lam = |j: usize| 2.0 - 2.0 * (j as f64 * pi / (n as f64 + 1.0)).cos();
        // exact M-orthonormal eigenvectors sin(i j π/(n+1))·√(2/(n+1))
        let locked = Mat::<f64>::from_fn(n, 5, |i, c| {
            ((i + 1) as f64 * (c + 1) as f64 * pi / (n as f64 + 1.0)).sin()
                * (2.0 / (n as f64 + 1.0)).sqrt()
        });
        let sym = SymbolicCholesky::analyse(&k).unwrap();
        let factor = Ldlt::factor_with(&sym, &k).unwrap();
        let mut op = ShiftInvert::new(&m, None, factor);
        let p = KsParams {
            nwant: 5,
            n_strict: 5,
            block: 2,
            max_basis: 40,
            tol: 1e-12,
            max_restarts: 100,
            seed: 3,
        };
        let r = krylov_schur(&mut op, locked.as_ref(), &p).unwrap();
        let ritz = crate::eigen::rr::rayleigh_ritz(&k, &m, r.vectors);
        for (c, &l) in ritz.values.iter().enumerate() {
            let exact = lam(c + 6);
            assert!((l - exact).abs() < 1e-9 * exact, "{c}: {l} vs {exact}");
        }
    }
}
