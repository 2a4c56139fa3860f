//! Extremes of many linear combinations of a few long rows, without storing them:
//! `x_q(t) = Σ_r c(q, r) y_r(t)` for every quantity `q` and step `t`, reduced at once to
//! the signed value of the largest `|x_q(t)|` over `t` and its first step. The response of
//! a modal time history at every DOF, element end and support is this product
//! (quantities × modes) · (modes × steps) (Chopra, *Dynamics of Structures*, 4th ed.,
//! §12.7: `u(t) = Σₙ φₙ qₙ(t)`), evaluated block by block with faer's GEMM (the SIMD
//! kernels of the machine, chosen at run time) and scanned while the block is in cache.
//!
//! Each block's product runs sequentially (`Par::Seq`) and the blocks of quantities in
//! parallel: every quantity's sums are the same to the bit on any thread count.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use rayon::prelude::*;

/// Quantities per parallel task and steps per block: the block of products, 512 × 256
/// values (1 MB), stays in a core's L2 while it is scanned, and the coefficients are
/// packed by the GEMM once per 256 steps (with 128 steps the packing was 5 % of the time).
const Q_BLOCK: usize = 512;
const T_BLOCK: usize = 256;

/// The extreme of one quantity: the signed value of largest magnitude and its first step
/// (`(0.0, 0)` when every value is zero).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RowExtreme {
    pub value: f64,
    pub step: usize,
}

/// Extremes over the steps of `x_q = Σ_r c(q, r) rows[r]` for `q` in `0..n_q`; every row
/// has the same length (the steps). Ties keep the first step.
pub fn product_extremes(
    n_q: usize,
    c: impl Fn(usize, usize) -> f64 + Sync,
    rows: &[&[f64]],
) -> Vec<RowExtreme> {
    let zero = RowExtreme {
        value: 0.0,
        step: 0,
    };
    let n_r = rows.len();
    let n_t = rows.first().map_or(0, |r| r.len());
    assert!(rows.iter().all(|r| r.len() == n_t), "rows of equal length");
    if n_r == 0 || n_t == 0 {
        return vec![zero; n_q];
    }
    // Y: rows × steps, column-major (one step's row values contiguous)
    let y = Mat::<f64>::from_fn(n_r, n_t, |r, t| rows[r][t]);
    let starts: Vec<usize> = (0..n_q).step_by(Q_BLOCK).collect();
    starts
        .par_iter()
        .flat_map_iter(|&q0| {
            let m = Q_BLOCK.min(n_q - q0);
            let coef = Mat::<f64>::from_fn(m, n_r, |q, r| c(q0 + q, r));
            let mut buf = Mat::<f64>::zeros(m, T_BLOCK.min(n_t));
            let mut best_abs = vec![0.0_f64; m];
            let mut best = vec![zero; m];
            let mut block_max = vec![0.0_f64; m];
            for t0 in (0..n_t).step_by(T_BLOCK) {
                let nt = T_BLOCK.min(n_t - t0);
                matmul(
                    buf.as_mut().subcols_mut(0, nt),
                    Accum::Replace,
                    coef.as_ref(),
                    y.as_ref().subcols(t0, nt),
                    1.0,
                    Par::Seq,
                );
                let col = |k: usize| {
                    buf.col(k)
                        .try_as_col_major()
                        .expect("a column of a faer Mat is contiguous")
                        .as_slice()
                };
                // the block's largest magnitude of each quantity (a branch-free max, in the
                // machine's vector units), then the first step reaching it, looked for only
                // where the block beats the running maximum: the same step and value as a
                // step-by-step scan with "strictly larger replaces"
                block_max.fill(0.0);
                pulp::Arch::new().dispatch(|| {
                    for k in 0..nt {
                        column_max(&mut block_max, col(k));
                    }
                });
                for (q, (&bm, a)) in block_max.iter().zip(&mut best_abs).enumerate() {
                    if bm > *a {
                        let k = (0..nt)
                            .find(|&k| col(k)[q].abs() == bm)
                            .expect("the block's maximum is one of its values");
                        *a = bm;
                        best[q] = RowExtreme {
                            value: col(k)[q],
                            step: t0 + k,
                        };
                    }
                }
            }
            best
        })
        .collect()
}

/// `m[q] = max(m[q], |x[q]|)`, written so that it vectorises (no NaN handling: the
/// values are finite).
#[inline(always)]
fn column_max(m: &mut [f64], x: &[f64]) {
    for (m, x) in m.iter_mut().zip(x) {
        let a = x.abs();
        *m = if a > *m { a } else { *m };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the direct sums, with sizes that leave partial blocks of quantities and
    /// steps, a quantity that is zero throughout, and one whose extreme is negative.
    #[test]
    #[allow(clippy::needless_range_loop)] // the reference sums, written as the definition
    fn matches_the_direct_sums() {
        let n_r = 7;
        let n_t = 2 * T_BLOCK + 44; // 2 full step blocks and a partial one
        let n_q = 1100; // 2 full quantity blocks and a partial one
        let rows: Vec<Vec<f64>> = (0..n_r)
            .map(|r| {
                (0..n_t)
                    .map(|t| ((t as f64) * 0.05 * (r + 1) as f64).sin() * (1.0 + r as f64))
                    .collect()
            })
            .collect();
        let refs: Vec<&[f64]> = rows.iter().map(|r| r.as_slice()).collect();
        let c = |q: usize, r: usize| {
            if q == 5 {
                0.0
            } else {
                (((q * 13 + r * 7) % 11) as f64 - 5.0) * 0.3
            }
        };
        let ex = product_extremes(n_q, c, &refs);
        assert_eq!(ex.len(), n_q);
        let mut negative = 0;
        for (q, e) in ex.iter().enumerate() {
            let mut best = RowExtreme {
                value: 0.0,
                step: 0,
            };
            for t in 0..n_t {
                let v: f64 = (0..n_r).map(|r| c(q, r) * rows[r][t]).sum();
                if v.abs() > best.value.abs() {
                    best = RowExtreme { value: v, step: t };
                }
            }
            assert!(
                (e.value - best.value).abs() <= 1e-12 * best.value.abs().max(1.0),
                "{q}: {e:?} vs {best:?}"
            );
            // a different step only where two steps tie to rounding
            if e.step != best.step {
                let at: f64 = (0..n_r).map(|r| c(q, r) * rows[r][e.step]).sum();
                assert!((at.abs() - best.value.abs()).abs() <= 1e-12 * best.value.abs());
            }
            negative += usize::from(best.value < 0.0);
        }
        assert_eq!(
            ex[5],
            RowExtreme {
                value: 0.0,
                step: 0
            }
        );
        assert!(negative > 0, "some extremes are negative");
        assert!(product_extremes(3, c, &[]).iter().all(|e| e.value == 0.0));
    }

    /// Exact ties keep the first step, within a block and across blocks: one row of
    /// ±1, 0 and ±2 values placed in different step blocks.
    #[test]
    fn ties_keep_the_first_step() {
        let n_t = 3 * T_BLOCK;
        let mut row = vec![0.0; n_t];
        row[3] = -1.0;
        row[7] = 1.0; // ties with step 3
        row[T_BLOCK + 5] = 2.0; // beats them in the second block
        row[T_BLOCK + 9] = -2.0; // ties, later
        row[2 * T_BLOCK + 1] = 2.0; // ties in a later block
        let ex = product_extremes(2, |q, _| if q == 0 { 1.0 } else { -0.5 }, &[&row]);
        assert_eq!(
            ex[0],
            RowExtreme {
                value: 2.0,
                step: T_BLOCK + 5
            }
        );
        assert_eq!(
            ex[1],
            RowExtreme {
                value: -1.0,
                step: T_BLOCK + 5
            }
        );
        let first_block = product_extremes(1, |_, _| 1.0, &[&row[..T_BLOCK]]);
        assert_eq!(
            first_block[0],
            RowExtreme {
                value: -1.0,
                step: 3
            }
        );
    }
}
