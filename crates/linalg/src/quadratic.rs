//! Many quadratic forms with one matrix: `s_q = a_qᵀ P a_q` for every row `q` of a tall
//! matrix `A` whose columns are given separately (one per mode), `a_qi = c_i · col_i[q]`
//! (optionally `|col_i[q]|`). The modal double sums of a response spectrum (CQC, the
//! RG 1.92 double sum, the ten-percent and grouping rules) are this form with P their
//! correlation matrix, over every response quantity: as one product `A·P` per block of rows
//! (faer's GEMM) the sum costs `rows·n²` multiply-adds at the machine's dense speed instead
//! of a scalar double loop per quantity.
//!
//! Each block's product runs sequentially (`Par::Seq`) and the blocks in parallel (rayon):
//! the result is the same to the bit on any thread count (the combination of a response
//! spectrum must not depend on the machine).

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use rayon::prelude::*;

/// Rows gathered per block: 1,024 rows of 100 modes is 0.8 MB of `A` and as much of `A·P`.
const BLOCK: usize = 1024;

/// `out[q] = Σ_ij a_qi P_ij a_qj`, `a_qi = scale[i] · cols[i][q]` (`abs`: `|cols[i][q]|`).
/// `p` is `n × n`, row-major, symmetric; every column has `out.len()` rows.
pub fn quadratic_forms(cols: &[&[f64]], scale: &[f64], p: &[f64], abs: bool, out: &mut [f64]) {
    quadratic_forms_scaled(cols, &[scale], p, abs, &mut [out]);
}

/// [`quadratic_forms`] for several scalings of the same columns at once (the directions
/// of a response spectrum: one set of mode shapes, one factor per mode and direction):
/// `outs[k][q] = a_kqᵀ P a_kq`, `a_kqi = scales[k][i] · cols[i][q]`. With
/// `a_kq = D_k c_q` the form is `c_qᵀ (D_k P D_k) c_q`, so the columns are gathered once
/// per block and multiplied by all the scaled matrices side by side, `C · [D₁PD₁ | D₂PD₂ | …]`,
/// one GEMM for every scaling.
pub fn quadratic_forms_scaled(
    cols: &[&[f64]],
    scales: &[&[f64]],
    p: &[f64],
    abs: bool,
    outs: &mut [&mut [f64]],
) {
    let n = cols.len();
    let n_s = scales.len();
    assert_eq!(outs.len(), n_s, "one output per scaling");
    assert!(scales.iter().all(|s| s.len() == n), "one scale per column");
    assert_eq!(p.len(), n * n, "P is n × n");
    if n_s == 0 {
        return; // no scaling, nothing to form
    }
    let rows = outs[0].len();
    assert!(
        outs.iter().all(|o| o.len() == rows),
        "outputs of equal length"
    );
    assert!(
        cols.iter().all(|c| c.len() == rows),
        "columns of equal length"
    );
    if n == 0 {
        outs.iter_mut().for_each(|o| o.fill(0.0));
        return;
    }
    // [D₁PD₁ | D₂PD₂ | …], n × n_s·n
    let pm = Mat::<f64>::from_fn(n, n_s * n, |i, c| {
        let (k, j) = (c / n, c % n);
        scales[k][i] * p[i * n + j] * scales[k][j]
    });
    let mut sums = vec![0.0; rows * n_s];
    sums.par_chunks_mut(BLOCK * n_s)
        .enumerate()
        .for_each(|(b, sums)| {
            let start = b * BLOCK;
            let m = sums.len() / n_s;
            let mut a = Mat::<f64>::zeros(m, n);
            let mut ap = Mat::<f64>::zeros(m, n_s * n);
            for (i, c) in cols.iter().enumerate() {
                let dst = a
                    .col_mut(i)
                    .try_as_col_major_mut()
                    .expect("a column of a faer Mat is contiguous")
                    .as_slice_mut();
                let src = &c[start..start + m];
                if abs {
                    for (d, x) in dst.iter_mut().zip(src) {
                        *d = x.abs();
                    }
                } else {
                    dst.copy_from_slice(src);
                }
            }
            matmul(
                ap.as_mut(),
                Accum::Replace,
                a.as_ref(),
                pm.as_ref(),
                1.0,
                Par::Seq,
            );
            // row-wise dot of C and C·D_kPD_k, column by column (contiguous); sums[k·m + q]
            sums.fill(0.0);
            for (k, out) in sums.chunks_exact_mut(m).enumerate() {
                for i in 0..n {
                    let ai = a.col(i).try_as_col_major().expect("contiguous").as_slice();
                    let pi = ap
                        .col(k * n + i)
                        .try_as_col_major()
                        .expect("contiguous")
                        .as_slice();
                    for ((o, x), y) in out.iter_mut().zip(ai).zip(pi) {
                        *o += x * y;
                    }
                }
            }
        });
    for (b, block) in sums.chunks(BLOCK * n_s).enumerate() {
        let m = block.len() / n_s;
        for (out, part) in outs.iter_mut().zip(block.chunks_exact(m)) {
            out[b * BLOCK..b * BLOCK + m].copy_from_slice(part);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_double_loop() {
        let n = 7;
        let rows = 2500; // three blocks, the last one partial
        let cols: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                (0..rows)
                    .map(|q| ((q * 31 + i * 17) % 13) as f64 - 6.0 + 0.1 * i as f64)
                    .collect()
            })
            .collect();
        let refs: Vec<&[f64]> = cols.iter().map(|c| c.as_slice()).collect();
        let scale: Vec<f64> = (0..n).map(|i| 1.0 + 0.25 * i as f64).collect();
        let mut p = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                p[i * n + j] = 1.0 / (1.0 + (i as f64 - j as f64).abs());
            }
        }
        for abs in [false, true] {
            let mut out = vec![0.0; rows];
            quadratic_forms(&refs, &scale, &p, abs, &mut out);
            for q in [0, 1, 1023, 1024, 2047, 2048, rows - 1] {
                let a: Vec<f64> = (0..n)
                    .map(|i| scale[i] * if abs { cols[i][q].abs() } else { cols[i][q] })
                    .collect();
                let mut s = 0.0;
                for i in 0..n {
                    for j in 0..n {
                        s += a[i] * p[i * n + j] * a[j];
                    }
                }
                // round-off of a sum of 49 terms of size ~100
                assert!(
                    (out[q] - s).abs() <= 1e-12 * s.abs().max(1.0),
                    "{q}: {} vs {s}",
                    out[q]
                );
            }
        }
    }

    /// Several scalings at once equal each scaling alone (to rounding: the scale moves
    /// from the columns into the matrix), over three blocks with a partial one.
    #[test]
    fn scaled_equals_one_at_a_time() {
        let n = 5;
        let rows = 2 * BLOCK + 77;
        let cols: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                (0..rows)
                    .map(|q| ((q * 7 + i * 3) % 17) as f64 - 8.0)
                    .collect()
            })
            .collect();
        let refs: Vec<&[f64]> = cols.iter().map(|c| c.as_slice()).collect();
        let p: Vec<f64> = (0..n * n)
            .map(|k| 1.0 / (1.0 + ((k / n) as f64 - (k % n) as f64).abs()))
            .collect();
        let scales: Vec<Vec<f64>> = (0..3)
            .map(|k| {
                (0..n)
                    .map(|i| (k as f64 - 1.0) * 0.5 + 0.1 * i as f64)
                    .collect()
            })
            .collect();
        let scale_refs: Vec<&[f64]> = scales.iter().map(|s| s.as_slice()).collect();
        for abs in [false, true] {
            let mut outs = vec![vec![0.0; rows]; 3];
            let mut out_refs: Vec<&mut [f64]> = outs.iter_mut().map(|o| o.as_mut_slice()).collect();
            quadratic_forms_scaled(&refs, &scale_refs, &p, abs, &mut out_refs);
            for (k, out) in outs.iter().enumerate() {
                let mut alone = vec![0.0; rows];
                quadratic_forms(&refs, &scales[k], &p, abs, &mut alone);
                for q in 0..rows {
                    assert!(
                        (out[q] - alone[q]).abs() <= 1e-12 * alone[q].abs().max(1.0),
                        "scaling {k} row {q}: {} vs {}",
                        out[q],
                        alone[q]
                    );
                }
            }
        }
    }

    /// No scaling: nothing is formed (the columns' length is not the outputs' then).
    #[test]
    fn no_scaling_forms_nothing() {
        let col = vec![1.0; 10];
        quadratic_forms_scaled(&[&col], &[], &[1.0], false, &mut []);
    }
}
