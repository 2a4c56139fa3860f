//! Eigen solver driver: shift choice, single-shift and sliced runs, Sturm verification.

use std::time::Instant;

use faer::{Mat, MatRef};

use super::krylov_schur::{krylov_schur, KsParams};
use super::op::ShiftInvert;
use super::reduced::MassReduction;
use super::rr::{orthogonality_error, rayleigh_ritz, relative_residuals, worst, Ritz};
use super::{dense, EigenError, EigenRequest, EigenSolution, EigenStats, SturmCheck};
use crate::{Ldlt, SymSparse, SymbolicCholesky};

/// Problems up to this size use the dense path by default.
pub(crate) const DENSE_MAX: usize = 200;
/// Up to this size the dense path is also used when the request is close to the number of
/// finite eigenvalues.
pub(crate) const DENSE_NEAR_RANK_MAX: usize = 3000;
/// Acceptance limit of the final true relative residual `‖Kφ − λMφ‖/‖Kφ‖`. With the default
/// `tol = 1e-10` converged modes are orders of magnitude below it; a mode above it signals a
/// factorisation that lost accuracy and is rejected ([`EigenError::Inaccurate`]).
pub(crate) const RESIDUAL_LIMIT: f64 = 1e-6;
/// A relative gap below this is treated as "same eigenvalue (cluster)" when placing a Sturm
/// shift between computed eigenvalues.
pub(super) const CLUSTER_RTOL: f64 = 1e-6;

/// Shared state of one solve.
pub(crate) struct Ctx<'a> {
    pub k: &'a SymSparse,
    /// `M` on the pattern of `K` (for `K − σM`)
    pub m: &'a SymSparse,
    /// `M` as given (possibly much sparser, e.g. diagonal): used for all products
    pub m_prod: &'a SymSparse,
    /// Lanczos in the mass-carrying DOFs (diagonal `M`), see [`MassReduction`]
    pub reduction: Option<&'a MassReduction>,
    pub symbolic: SymbolicCholesky,
    pub req: &'a EigenRequest,
    pub stats: EigenStats,
    /// typical magnitude of λ (for absolute tolerances near λ = 0)
    pub lambda_scale: f64,
}

impl Ctx<'_> {
    /// `LDLᵀ(K − σM)`.
    pub(crate) fn factor(&mut self, sigma: f64) -> Result<Ldlt, EigenError> {
        let t = Instant::now();
        let a = self.k.lin_comb(1.0, self.m, -sigma)?;
        self.stats.factorizations += 1;
        let f = Ldlt::factor_with(&self.symbolic, &a);
        self.stats.seconds_factor += t.elapsed().as_secs_f64();
        Ok(f?)
    }

    /// Number of eigenvalues below `sigma` (negative pivots of `K − σM`). If `σ` is numerically
    /// an eigenvalue (zero pivots) it is moved up by `1e-9·scale` (up to 5 times) and the
    /// moved value is returned with the count.
    pub(crate) fn sturm_count(&mut self, sigma: f64) -> Result<(f64, usize), EigenError> {
        let mut s = sigma;
        for _ in 0..5 {
            match self.factor(s) {
                Ok(f) => {
                    let inertia = f.inertia();
                    if inertia.zero == 0 {
                        return Ok((s, inertia.negative));
                    }
                }
                Err(EigenError::Factor(crate::LinalgError::Singular { .. })) => {}
                Err(e) => return Err(e),
            }
            s += 1e-9 * s.abs().max(self.lambda_scale);
        }
        let f = self.factor(s)?;
        Ok((s, f.inertia().negative + f.inertia().zero))
    }
}

/// Solve `Kφ = λMφ` as requested. See the [module documentation](super).
///
/// `K` and `M` need not share a pattern (a diagonal lumped `M` is fine): they are put on the
/// union pattern first.
pub fn solve(
    k: &SymSparse,
    m: &SymSparse,
    req: &EigenRequest,
) -> Result<EigenSolution, EigenError> {
    let t0 = Instant::now();
    if k.n() != m.n() {
        return Err(EigenError::DimensionMismatch { k: k.n(), m: m.n() });
    }
    if req.n_modes.is_none() && req.max_eigenvalue.is_none() {
        return Err(EigenError::InvalidRequest("give n_modes or max_eigenvalue"));
    }
    if !(req.tol > 0.0 && req.tol < 1e-2) {
        return Err(EigenError::InvalidRequest("tol must be in (0, 1e-2)"));
    }
    if req.max_eigenvalue.is_some_and(|c| !c.is_finite())
        || req.shift.is_some_and(|s| !s.is_finite())
    {
        return Err(EigenError::InvalidRequest(
            "max_eigenvalue and shift must be finite",
        ));
    }
    if m.values().iter().all(|&v| v == 0.0) {
        return Err(EigenError::ZeroMass);
    }
    // products with M use M without its explicit zeros (a lumped M assembled on K's pattern
    // would otherwise cost as much as K per product)
    let m_compact;
    let m_prod = if m.values().iter().filter(|&&v| v != 0.0).count() * 10 < m.nnz_lower() * 9 {
        m_compact = m.drop_zeros();
        &m_compact
    } else {
        m
    };
    // K and M on one pattern, for K − σM; no copy of K in the usual cases (M given on the
    // pattern of K, or a lumped M inside it: a copy of K is 86 MB at 578k DOF)
    let (k_union, m_union);
    let (k, m): (&SymSparse, &SymSparse) = if k.same_pattern(m) {
        (k, m)
    } else if let Some(m_on_k) = m.refill_on(k) {
        m_union = m_on_k;
        (k, &m_union)
    } else {
        let (a, b) = SymSparse::on_union_pattern(k, m)?;
        (k_union, m_union) = (a, b);
        (&k_union, &m_union)
    };
    let n = k.n();
    let kd = k.diagonal();
    let md = m.diagonal();
    let available = md.iter().filter(|&&d| d > 0.0).count();
    let ratios: Vec<f64> = kd
        .iter()
        .zip(&md)
        .filter(|(&a, &b)| b > 0.0 && a > 0.0)
        .map(|(&a, &b)| a / b)
        .collect();
    let min_ratio = ratios.iter().copied().fold(f64::INFINITY, f64::min);
    let lambda_scale = if min_ratio.is_finite() {
        min_ratio
    } else {
        (k.norm_inf() / m.norm_inf()).max(f64::MIN_POSITIVE)
    };
    let reduction = MassReduction::new(m_prod);
    let t_sym = Instant::now();
    let symbolic = SymbolicCholesky::analyse(k)?;
    let t_sym = t_sym.elapsed().as_secs_f64();
    let mut ctx = Ctx {
        k,
        m,
        m_prod,
        reduction: reduction.as_ref(),
        symbolic,
        req,
        stats: EigenStats {
            seconds_factor: t_sym,
            ..EigenStats::default()
        },
        lambda_scale,
    };

    // ---- shift
    let (sigma0, factor0) = match req.shift {
        Some(s) => (s, None),
        None => match ctx.factor(0.0) {
            Ok(f)
                if f.inertia().negative == 0
                    && f.inertia().zero == 0
                    && f.min_relative_pivot() > 1e-10 =>
            {
                (0.0, Some(f))
            }
            Ok(_) | Err(EigenError::Factor(crate::LinalgError::Singular { .. })) => {
                (-1e-5 * lambda_scale, None)
            }
            Err(e) => return Err(e),
        },
    };

    // ---- how many modes
    let n_min = req.n_modes.unwrap_or(0);
    let cut = match req.max_eigenvalue {
        Some(c) => {
            let (c2, count) = ctx.sturm_count(c)?;
            Some((c2, count))
        }
        None => None,
    };
    let n_total = n_min.max(cut.map_or(0, |c| c.1));
    if n_total > available {
        return Err(EigenError::TooManyModes {
            requested: n_total,
            available,
        });
    }
    if n_total == 0 {
        let shift = cut.map_or(sigma0, |c| c.0);
        ctx.stats.seconds = t0.elapsed().as_secs_f64();
        return Ok(EigenSolution {
            values: vec![],
            vectors: vec![],
            check: SturmCheck {
                shift,
                expected_below: 0,
                found_below: 0,
                passed: true,
            },
            stats: ctx.stats,
        });
    }

    // dense for small problems, and for requests close to the number of finite eigenvalues
    // (where a Krylov space of twice the wanted size does not exist)
    let near_rank = n_total + 2 * extra(&ctx) > available / 2 && n <= DENSE_NEAR_RANK_MAX;
    let use_dense = req.dense.unwrap_or(n <= DENSE_MAX || near_rank);
    let dense_result = if use_dense {
        match dense::all_finite_modes(k, m, sigma0, n_total + 2 * extra(&ctx)) {
            Ok(r) => Some(r),
            // automatic choice: K − σM not positive definite densely -> sparse path
            Err(_) if req.dense.is_none() => None,
            Err(e) => return Err(e),
        }
    } else {
        None
    };
    // the true residual of each pair, when the Rayleigh–Ritz steps that gave them formed it
    let (values, vectors, residuals, mut check) = match dense_result {
        Some((vals, vecs)) => {
            ctx.stats.dense = true;
            let (check, _) = verify_lowest(&mut ctx, &vals, n_total.min(vals.len()), None)?;
            if !check.passed {
                return Err(EigenError::MissedModes {
                    expected: check.expected_below,
                    found: check.found_below,
                    shift: check.shift,
                });
            }
            (vals, vecs, None, check)
        }
        None => {
            let (r, check) = super::slicing::sliced(&mut ctx, sigma0, factor0, n_total)?;
            (r.values, r.vectors, Some(r.residuals), check)
        }
    };
    // keep the lowest n_total
    let keep = n_total.min(values.len());
    let values: Vec<f64> = values[..keep].to_vec();
    let mut x = vectors;
    x.truncate(n, keep);

    if let Some((c, count)) = cut {
        if count >= n_min {
            let found = values.iter().filter(|&&l| l < c).count();
            check = SturmCheck {
                shift: c,
                expected_below: count,
                found_below: found,
                passed: found == count,
            };
            if !check.passed {
                return Err(EigenError::MissedModes {
                    expected: count,
                    found,
                    shift: c,
                });
            }
        }
    }
    let (res, worst) = match residuals {
        Some(r) => worst(&r[..keep]),
        None => worst(&relative_residuals(k, m_prod, &values, x.as_ref(), None)),
    };
    ctx.stats.max_relative_residual = res;
    ctx.stats.max_orthogonality_error = orthogonality_check(m_prod, x.as_ref());
    if res.is_nan() || res > RESIDUAL_LIMIT {
        return Err(EigenError::Inaccurate {
            mode: worst,
            residual: res,
            limit: RESIDUAL_LIMIT,
        });
    }
    let vectors = (0..keep)
        .map(|c| {
            x.col(c)
                .try_as_col_major()
                .expect("column-major")
                .as_slice()
                .to_vec()
        })
        .collect();
    drop(x);
    ctx.stats.seconds = t0.elapsed().as_secs_f64();
    Ok(EigenSolution {
        values,
        vectors,
        check,
        stats: ctx.stats,
    })
}

/// Orthogonality error of all modes if affordable (`p ≤ 1500`), else within consecutive
/// groups of 500 modes.
fn orthogonality_check(m: &SymSparse, x: MatRef<'_, f64>) -> f64 {
    let p = x.ncols();
    if p <= 1500 {
        return orthogonality_error(m, x);
    }
    let mut e = 0.0f64;
    let mut s = 0;
    while s < p {
        let w = (p - s).min(500);
        let s0 = s.saturating_sub(100);
        e = e.max(orthogonality_error(m, x.subcols(s0, s + w - s0)));
        s += w;
    }
    e
}

/// Sturm shift between computed eigenvalue `ntarget−1` and the next computed one: the middle
/// of the first gap (index ≥ ntarget−1) wider than `CLUSTER_RTOL` relative, so that clusters
/// (exact pairs of symmetric structures) are never split; past the last computed value,
/// `λ_last + CLUSTER_RTOL·max(|λ_last|, scale)`.
pub(super) fn sturm_shift(values: &[f64], ntarget: usize, scale: f64) -> f64 {
    let p = values.len();
    for q in ntarget.max(1) - 1..p.saturating_sub(1) {
        let (a, b) = (values[q], values[q + 1]);
        if b - a > CLUSTER_RTOL * a.abs().max(b.abs()).max(1e-9 * scale) {
            return 0.5 * (a + b);
        }
    }
    let last = values[p - 1];
    last + CLUSTER_RTOL * last.abs().max(1e-9 * scale)
}

/// Verify that `values` (ascending, complete at their low end) contain every eigenvalue below
/// a Sturm shift placed just above `values[ntarget−1]`. Returns the check and the shift.
fn verify_lowest(
    ctx: &mut Ctx<'_>,
    values: &[f64],
    ntarget: usize,
    sigma: Option<f64>,
) -> Result<(SturmCheck, f64), EigenError> {
    let s = sigma.unwrap_or_else(|| sturm_shift(values, ntarget, ctx.lambda_scale));
    let (s, expected) = ctx.sturm_count(s)?;
    let found = values.iter().filter(|&&l| l < s).count();
    Ok((
        SturmCheck {
            shift: s,
            expected_below: expected,
            found_below: found,
            passed: expected == found,
        },
        s,
    ))
}

/// Lanczos parameters for `nwant` pairs.
fn ks_params(ctx: &Ctx<'_>, nwant: usize, available: usize, seed: u64) -> KsParams {
    let b = ctx.req.block_size.unwrap_or(4).max(1);
    let dflt = (2 * nwant + 20).max(60);
    let mut mb = ctx.req.max_basis.unwrap_or(dflt).max(nwant + 2 * b);
    mb = mb.div_ceil(b) * b;
    // the basis and the block that extends it must fit in range(Op) (dimension `available`):
    // a basis of the full dimension leaves no direction for the next block
    let cap = (available.saturating_sub(b) / b) * b;
    mb = mb.min(cap.max(nwant + 2 * b));
    KsParams {
        nwant,
        n_strict: nwant.saturating_sub(extra(ctx)),
        block: b,
        max_basis: mb,
        tol: ctx.req.tol,
        max_restarts: ctx.req.max_restarts,
        seed,
    }
}

/// One Lanczos run at the operator's shift (deflating `locked`), followed by Rayleigh–Ritz on
/// `[locked, new]`. Returns ascending λ, the vectors and their true relative residuals.
pub(super) fn run_shift(
    ctx: &mut Ctx<'_>,
    op: &mut ShiftInvert<'_>,
    locked: MatRef<'_, f64>,
    nwant: usize,
    seed: u64,
) -> Result<Ritz, EigenError> {
    let available = ctx.m_prod.diagonal().iter().filter(|&&d| d > 0.0).count();
    let nwant = nwant.min(available.saturating_sub(locked.ncols()));
    let params = ks_params(ctx, nwant, available.saturating_sub(locked.ncols()), seed);
    let solves0 = op.solves;
    let t = Instant::now();
    let locked_l = op.restrict(locked);
    let res = krylov_schur(op, locked_l.as_ref(), &params);
    drop(locked_l);
    let l = locked.ncols();
    let x = match res {
        // nothing to lift or prepend: the Ritz vectors themselves (no n × p copy)
        Ok(r) if l == 0 && !op.is_reduced() => Ok((r.vectors, r.restarts)),
        Ok(r) => {
            let mut x = Mat::<f64>::zeros(ctx.k.n(), l + r.vectors.ncols());
            op.lift_into(
                r.vectors.as_ref(),
                x.as_mut().subcols_mut(l, r.vectors.ncols()),
            );
            x.as_mut().subcols_mut(0, l).copy_from(locked);
            Ok((x, r.restarts))
        }
        Err(e) => Err(e),
    };
    ctx.stats.seconds_lanczos += t.elapsed().as_secs_f64();
    ctx.stats.solves += op.solves - solves0;
    let (x, restarts) = x?;
    ctx.stats.restarts += restarts;
    Ok(rayleigh_ritz(ctx.k, ctx.m_prod, x))
}

pub(super) fn extra(ctx: &Ctx<'_>) -> usize {
    ctx.req.block_size.unwrap_or(4).max(4)
}

/// Lowest modes at `sigma0`, verified by a Sturm count; on a count mismatch the run is
/// repeated with the found vectors deflated (locked) and a fresh random start, up to twice.
pub(super) fn lowest_verified(
    ctx: &mut Ctx<'_>,
    sigma0: f64,
    factor0: Option<Ldlt>,
    ntarget: usize,
) -> Result<(Ritz, SturmCheck), EigenError> {
    let factor = match factor0 {
        Some(f) => f,
        None => ctx.factor(sigma0)?,
    };
    let mut op = ShiftInvert::new(ctx.m_prod, ctx.reduction, factor);
    ctx.stats.shifts += 1;
    let n = ctx.k.n();
    let nwant = ntarget + extra(ctx);
    let mut r = run_shift(
        ctx,
        &mut op,
        Mat::<f64>::zeros(n, 0).as_ref(),
        nwant,
        ctx.req.seed,
    )?;
    for attempt in 0..3 {
        let (check, _) = verify_lowest(ctx, &r.values, ntarget.min(r.values.len()), None)?;
        if check.passed && r.values.len() >= ntarget {
            return Ok((r, check));
        }
        if attempt == 2 || check.found_below > check.expected_below {
            return Err(EigenError::MissedModes {
                expected: check.expected_below,
                found: check.found_below,
                shift: check.shift,
            });
        }
        let missing = check
            .expected_below
            .saturating_sub(check.found_below)
            .max(1);
        let seed = ctx.req.seed.wrapping_add(7919 * (attempt as u64 + 1));
        r = run_shift(ctx, &mut op, r.vectors.as_ref(), missing + extra(ctx), seed)?;
    }
    unreachable!("loop returns on its last attempt")
}
