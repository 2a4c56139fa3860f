//! Spectrum slicing: all modes below a cut-off with several shifts, every slice proven
//! complete by a Sturm count at its upper boundary (the shift strategy of Grimes, Lewis & Simon 1994).

use faer::Mat;

use super::driver::{extra, lowest_verified, run_shift, Ctx, CLUSTER_RTOL};
use super::op::ShiftInvert;
use super::rr::Ritz;
use super::{EigenError, SturmCheck};
use crate::Ldlt;

/// Lowest `n_total` modes: one shift if `n_total` is small, otherwise spectrum slicing. The
/// pairs come with the true residuals their Rayleigh–Ritz steps gave them (the merged
/// vectors are copies of the slices').
pub(super) fn sliced(
    ctx: &mut Ctx<'_>,
    sigma0: f64,
    factor0: Option<Ldlt>,
    n_total: usize,
) -> Result<(Ritz, SturmCheck), EigenError> {
    let chunk = ctx.req.slice_modes.unwrap_or(60).max(1);
    let first = if n_total <= 2 * chunk { n_total } else { chunk };
    let (mut r, check) = lowest_verified(ctx, sigma0, factor0, first)?;
    // keep what is proven: below the Sturm shift
    let proven = check.found_below;
    if proven >= n_total {
        r.vectors.truncate(r.vectors.nrows(), proven);
        r.values.truncate(proven);
        r.residuals.truncate(proven);
        return Ok((r, check));
    }
    let mut values: Vec<f64> = r.values[..proven].to_vec();
    let mut residuals: Vec<f64> = r.residuals[..proven].to_vec();
    let mut blocks: Vec<Mat<f64>> = vec![r.vectors.as_ref().subcols(0, proven).to_owned()];
    drop(r);
    let mut boundary = check.shift;
    let mut last_check = check;
    let mut width_per_mode = spacing(&values, ctx.lambda_scale);
    while values.len() < n_total {
        let mut accepted = false;
        let mut offset = width_per_mode * (chunk as f64) * 0.5;
        for attempt in 0..4 {
            let sigma = boundary + offset;
            let factor = ctx.factor(sigma)?;
            let mut op = ShiftInvert::new(ctx.m_prod, ctx.reduction, factor);
            ctx.stats.shifts += 1;
            let n = ctx.k.n();
            let seed = ctx
                .req
                .seed
                .wrapping_add(104_729 * (values.len() as u64 + attempt));
            let Ritz {
                values: sv,
                vectors: sx,
                residuals: sr,
            } = run_shift(
                ctx,
                &mut op,
                Mat::<f64>::zeros(n, 0).as_ref(),
                chunk + extra(ctx),
                seed,
            )?;
            // the computed set must reach below the boundary (overlap with the previous slice)
            let lo = sv.first().copied().unwrap_or(sigma);
            if lo >= boundary {
                // the window does not reach down to the boundary: move the shift down
                offset *= 0.5;
                continue;
            }
            // New boundary: below the topmost cluster of the new eigenvalues. Every eigenvalue
            // closer to σ than the farthest computed one is in the set, except possibly a
            // partner of that farthest one (equal distance); dropping the top cluster (and
            // recomputing it in the next slice) makes the boundary safe for multiplicities.
            let cand: Vec<f64> = sv.iter().copied().filter(|&l| l >= boundary).collect();
            let Some(new_boundary) = below_top_cluster(&cand, ctx.lambda_scale) else {
                offset *= 0.5;
                continue;
            };
            let (nb, expected) = ctx.sturm_count(new_boundary)?;
            let take: Vec<usize> = (0..sv.len())
                .filter(|&i| sv[i] >= boundary && sv[i] < nb)
                .collect();
            let found = values.len() + take.len();
            last_check = SturmCheck {
                shift: nb,
                expected_below: expected,
                found_below: found,
                passed: expected == found,
            };
            if !last_check.passed {
                offset *= 0.5;
                continue;
            }
            let width = nb - boundary;
            for &i in &take {
                values.push(sv[i]);
                residuals.push(sr[i]);
            }
            blocks.push(Mat::<f64>::from_fn(sx.nrows(), take.len(), |r, c| {
                sx[(r, take[c])]
            }));
            if !take.is_empty() {
                width_per_mode = width / take.len() as f64;
            }
            boundary = nb;
            accepted = true;
            break;
        }
        if !accepted {
            return Err(EigenError::MissedModes {
                expected: last_check.expected_below,
                found: last_check.found_below,
                shift: last_check.shift,
            });
        }
    }
    let n = ctx.k.n();
    let total: usize = blocks.iter().map(|b| b.ncols()).sum();
    let mut x = Mat::<f64>::zeros(n, total);
    let mut c0 = 0;
    for b in &blocks {
        x.as_mut().subcols_mut(c0, b.ncols()).copy_from(b.as_ref());
        c0 += b.ncols();
    }
    Ok((
        Ritz {
            values,
            vectors: x,
            residuals,
        },
        last_check,
    ))
}

/// Mean eigenvalue spacing of a verified set (for placing the next slice).
fn spacing(values: &[f64], scale: f64) -> f64 {
    let p = values.len();
    if p >= 2 {
        ((values[p - 1] - values[0]) / (p - 1) as f64).max(1e-6 * scale)
    } else {
        values.first().map_or(scale, |v| v.abs().max(1e-6 * scale))
    }
}

/// Middle of the gap between the topmost cluster of `cand` (ascending) and the value below it;
/// `None` if all values form one cluster.
fn below_top_cluster(cand: &[f64], scale: f64) -> Option<f64> {
    (0..cand.len().saturating_sub(1)).rev().find_map(|q| {
        let (a, b) = (cand[q], cand[q + 1]);
        (b - a > CLUSTER_RTOL * a.abs().max(b.abs()).max(1e-9 * scale)).then_some(0.5 * (a + b))
    })
}
