//! Tall-skinny dense products of the Lanczos process (`n × j` bases, `j, b ≪ n`), split by
//! rows across threads.
//!
//! These products are memory bound (each entry of the basis is used for `2b` flops). Measured
//! on the 2-core target machine (200,000 × 128 basis, block of 4): one core streams 6.5 GB/s,
//! two cores splitting the rows 15 GB/s — a 2.3× speed-up, where faer's own threaded gemm on
//! the whole product was slower than sequential (it partitions the small dimensions). The
//! split is a fixed number of row chunks, whatever the number of threads, so that the
//! rounding of the partial sums — and with it every result — does not depend on the machine.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};

/// Row chunks of a split product.
const CHUNKS: usize = 4;
/// Products with fewer rows or multiply–adds than this run in one piece.
const MIN_ROWS: usize = 8192;
const MIN_FLOPS: usize = 1 << 20;

fn split(n: usize, j: usize, b: usize) -> bool {
    n >= MIN_ROWS && n.saturating_mul(j).saturating_mul(b) >= MIN_FLOPS
}

/// Row ranges of the split.
fn ranges(n: usize) -> Vec<(usize, usize)> {
    let step = n.div_ceil(CHUNKS);
    (0..CHUNKS)
        .map(|c| (c * step, ((c + 1) * step).min(n)))
        .filter(|(a, e)| e > a)
        .collect()
}

/// `C = Aᵀ B` (`A`: n × j, `B`: n × b, `C`: j × b overwritten).
pub(crate) fn tn(mut c: MatMut<'_, f64>, a: MatRef<'_, f64>, b: MatRef<'_, f64>) {
    let (n, j, nb) = (a.nrows(), a.ncols(), b.ncols());
    if !split(n, j, nb) {
        matmul(c, Accum::Replace, a.transpose(), b, 1.0, Par::Seq);
        return;
    }
    let parts: Vec<Mat<f64>> = {
        use rayon::prelude::*;
        ranges(n)
            .into_par_iter()
            .map(|(r0, r1)| {
                let mut p = Mat::<f64>::zeros(j, nb);
                matmul(
                    p.as_mut(),
                    Accum::Replace,
                    a.subrows(r0, r1 - r0).transpose(),
                    b.subrows(r0, r1 - r0),
                    1.0,
                    Par::Seq,
                );
                p
            })
            .collect()
    };
    c.fill(0.0);
    for p in &parts {
        c += p;
    }
}

/// `C = beta·C + alpha·A B` with `beta ∈ {0, 1}` (`accum`), `A`: n × j, `B`: j × b, `C`: n × b.
pub(crate) fn nn(
    c: MatMut<'_, f64>,
    accum: Accum,
    a: MatRef<'_, f64>,
    b: MatRef<'_, f64>,
    alpha: f64,
) {
    let (n, j, nb) = (a.nrows(), a.ncols(), b.ncols());
    if !split(n, j, nb) {
        matmul(c, accum, a, b, alpha, Par::Seq);
        return;
    }
    let rs = ranges(n);
    // hand out disjoint row blocks of C
    let mut blocks: Vec<(usize, MatMut<'_, f64>)> = Vec::with_capacity(rs.len());
    let mut rest = c;
    let mut at = 0;
    for &(r0, r1) in &rs {
        let (head, tail) = rest.split_at_row_mut(r1 - at);
        blocks.push((r0, head));
        rest = tail;
        at = r1;
    }
    use rayon::prelude::*;
    blocks.into_par_iter().for_each(|(r0, blk)| {
        let rows = blk.nrows();
        matmul(blk, accum, a.subrows(r0, rows), b, alpha, Par::Seq);
    });
}

/// Rows per block of [`right_mul_in_place`].
const IN_PLACE_ROWS: usize = 2048;

/// `V[:, 0..k] ← V[:, 0..e] Y` in place (`V`: n × e, `Y`: e × k, `k ≤ e`), a block of rows
/// at a time: the thick restart of Krylov–Schur without an `n × k` temporary (at 578k DOF
/// with 91 kept vectors that temporary was 420 MB, the peak of the run).
pub(crate) fn right_mul_in_place(v: MatMut<'_, f64>, y: MatRef<'_, f64>) {
    let (n, e, k) = (v.nrows(), v.ncols(), y.ncols());
    assert!(y.nrows() == e && k <= e, "right_mul_in_place: shapes");
    let mut blocks: Vec<MatMut<'_, f64>> = Vec::with_capacity(n.div_ceil(IN_PLACE_ROWS));
    let mut rest = v;
    while rest.nrows() > 0 {
        let h = rest.nrows().min(IN_PLACE_ROWS);
        let (head, tail) = rest.split_at_row_mut(h);
        blocks.push(head);
        rest = tail;
    }
    let one = |blk: MatMut<'_, f64>| {
        let mut tmp = Mat::<f64>::zeros(blk.nrows(), k);
        matmul(tmp.as_mut(), Accum::Replace, blk.as_ref(), y, 1.0, Par::Seq);
        blk.subcols_mut(0, k).copy_from(&tmp);
    };
    if split(n, e, k) {
        use rayon::prelude::*;
        blocks.into_par_iter().for_each(one);
    } else {
        blocks.into_iter().for_each(one);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The split products equal the unsplit ones to rounding (1e-12 relative: the same sums in
    /// a different order).
    #[test]
    fn split_products_match_gemm() {
        let (n, j, b) = (40_000, 24, 4);
        let a = Mat::<f64>::from_fn(n, j, |i, c| ((i * 7 + c * 13) % 101) as f64 / 101.0 - 0.5);
        let x = Mat::<f64>::from_fn(n, b, |i, c| ((i * 3 + c) % 17) as f64 / 17.0 - 0.5);
        let y = Mat::<f64>::from_fn(j, b, |i, c| (i as f64 - c as f64) / 7.0);
        assert!(split(n, j, b));
        let mut c1 = Mat::<f64>::zeros(j, b);
        tn(c1.as_mut(), a.as_ref(), x.as_ref());
        let mut c2 = Mat::<f64>::zeros(j, b);
        matmul(
            c2.as_mut(),
            Accum::Replace,
            a.transpose(),
            x.as_ref(),
            1.0,
            Par::Seq,
        );
        let scale = c2.norm_max();
        assert!((&c1 - &c2).norm_max() <= 1e-12 * scale);
        let mut w1 = x.clone();
        nn(w1.as_mut(), Accum::Add, a.as_ref(), y.as_ref(), -0.5);
        let mut w2 = x.clone();
        matmul(
            w2.as_mut(),
            Accum::Add,
            a.as_ref(),
            y.as_ref(),
            -0.5,
            Par::Seq,
        );
        assert!((&w1 - &w2).norm_max() <= 1e-12 * w2.norm_max());
        let mut z1 = Mat::<f64>::zeros(n, b);
        nn(z1.as_mut(), Accum::Replace, a.as_ref(), y.as_ref(), 2.0);
        let mut z2 = Mat::<f64>::zeros(n, b);
        matmul(
            z2.as_mut(),
            Accum::Replace,
            a.as_ref(),
            y.as_ref(),
            2.0,
            Par::Seq,
        );
        assert!((&z1 - &z2).norm_max() <= 1e-12 * z2.norm_max());
        // in-place restart product: first 10 columns replaced by A Y[:, 0..10]
        let mut v = a.clone();
        let yk = Mat::<f64>::from_fn(j, 10, |i, c| ((i * 5 + c) % 11) as f64 / 3.0 - 1.0);
        right_mul_in_place(v.as_mut(), yk.as_ref());
        let mut r = Mat::<f64>::zeros(n, 10);
        matmul(
            r.as_mut(),
            Accum::Replace,
            a.as_ref(),
            yk.as_ref(),
            1.0,
            Par::Seq,
        );
        assert!((v.as_ref().subcols(0, 10) - &r).norm_max() <= 1e-12 * r.norm_max());
        assert_eq!(
            v.as_ref().subcols(10, j - 10),
            a.as_ref().subcols(10, j - 10)
        );
    }
}
