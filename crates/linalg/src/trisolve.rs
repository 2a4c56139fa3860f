//! Triangular solves with a simplicial `LDLᵀ` factor, four right-hand sides at a time, with the
//! elimination tree split between two threads.
//!
//! faer's simplicial solve keeps each right-hand side in its own column, so every entry of `L`
//! touches four cache lines of the solution, and it runs on one thread. Here the four
//! right-hand sides of a block are interleaved (`[f64; 4]` per equation: one cache line), the
//! row indices are 32-bit, and the columns are relabelled in a topological order of the
//! elimination tree that puts two disjoint groups of subtrees first and their common
//! ancestors ("top") last. Column `j` of `L` only has rows that are ancestors of `j`
//! (Liu 1990, "The role of elimination trees in sparse factorization", SIAM J. Matrix Anal.
//! Appl. 11(1), Thm 3.1), so in the forward sweep the two groups are independent except for
//! their updates of top rows, done afterwards, and in the backward sweep they are independent
//! once the top is solved. This is the subtree-to-processor mapping of George, Liu & Ng
//! (1989), "Communication results for parallel sparse Cholesky factorization", Parallel
//! Computing 10(3).
//!
//! The relabelling depends only on the pattern: [`TriStructure`] is built once per symbolic
//! analysis and shared by every numeric factor (`K − σM` for each shift), which only gathers
//! its values into the new order ([`TriFactor`]).

use std::sync::Arc;

/// Interleaved block of four right-hand sides, one entry per equation.
pub(crate) type Row4 = [f64; 4];

/// Work below which the sweeps run on one thread (entries of `L`).
const MIN_PARALLEL_NNZ: usize = 200_000;
/// Largest share of the work that may go to the sequential top of the tree.
const MAX_TOP_SHARE: f64 = 0.12;

/// Pattern of `L` in the solver's column order.
#[derive(Debug)]
pub(crate) struct TriStructure {
    n: usize,
    /// solver position of each original equation
    pos_of_orig: Vec<u32>,
    /// off-diagonal entries of `L`, by solver column, rows ascending
    col_ptr: Vec<usize>,
    row: Vec<u32>,
    /// index into the factor's value array of each entry of `row`
    src: Vec<usize>,
    /// index into the factor's value array of each pivot `d_j`
    src_diag: Vec<usize>,
    /// solver columns `[0, a_end)` group A, `[a_end, top)` group B, `[top, n)` the top
    a_end: usize,
    top: usize,
    /// for columns `< top`: first entry with a row in the top
    tail: Vec<usize>,
    /// columns `< top` with entries in the top
    border: Vec<u32>,
}

impl TriStructure {
    /// Relabel the simplicial factor pattern `col_ptr`/`row_idx` (CSC of `L` with its
    /// diagonal first in every column, elimination order); `step_of_orig[i]` is the
    /// elimination step of original equation `i` (`None`: the identity).
    pub(crate) fn new(
        col_ptr: &[usize],
        row_idx: &[usize],
        step_of_orig: Option<&[usize]>,
    ) -> Option<TriStructure> {
        let n = col_ptr.len().checked_sub(1)?;
        if n >= u32::MAX as usize {
            return None;
        }
        const NONE: usize = usize::MAX;
        // elimination tree: the parent of k is the first off-diagonal row of column k
        let parent: Vec<usize> = (0..n)
            .map(|k| {
                if col_ptr[k + 1] - col_ptr[k] > 1 {
                    row_idx[col_ptr[k] + 1]
                } else {
                    NONE
                }
            })
            .collect();
        let (label, a_len, b_len) = split_tree(col_ptr, &parent);
        // solver order: group A, group B, top, each ascending (a topological order)
        let mut next = [0usize, a_len, a_len + b_len];
        let mut pos = vec![0u32; n];
        for k in 0..n {
            let g = label[k] as usize;
            pos[k] = next[g] as u32;
            next[g] += 1;
        }
        let mut step_of_pos = vec![0usize; n];
        for k in 0..n {
            step_of_pos[pos[k] as usize] = k;
        }
        let nnz_off = row_idx.len() - n;
        let mut new_ptr = Vec::with_capacity(n + 1);
        let mut row = Vec::with_capacity(nnz_off);
        let mut src = Vec::with_capacity(nnz_off);
        let mut src_diag = Vec::with_capacity(n);
        new_ptr.push(0);
        let mut entries: Vec<(u32, usize)> = Vec::new();
        for &k in &step_of_pos {
            src_diag.push(col_ptr[k]);
            entries.clear();
            entries.extend((col_ptr[k] + 1..col_ptr[k + 1]).map(|p| (pos[row_idx[p]], p)));
            entries.sort_unstable();
            for &(r, p) in &entries {
                row.push(r);
                src.push(p);
            }
            new_ptr.push(row.len());
        }
        let (a_end, top) = (a_len, a_len + b_len);
        let tail: Vec<usize> = (0..top)
            .map(|j| {
                let (s, e) = (new_ptr[j], new_ptr[j + 1]);
                s + row[s..e].partition_point(|&r| (r as usize) < top)
            })
            .collect();
        let border: Vec<u32> = (0..top)
            .filter(|&j| tail[j] < new_ptr[j + 1])
            .map(|j| j as u32)
            .collect();
        let pos_of_orig = match step_of_orig {
            Some(st) => st.iter().map(|&k| pos[k]).collect(),
            None => pos,
        };
        Some(TriStructure {
            n,
            pos_of_orig,
            col_ptr: new_ptr,
            row,
            src,
            src_diag,
            a_end,
            top,
            tail,
            border,
        })
    }

    /// Numeric values of a factor (`values`: faer's simplicial `LDLᵀ` value array).
    pub(crate) fn factor(self: &Arc<Self>, values: &[f64]) -> TriFactor {
        TriFactor {
            structure: Arc::clone(self),
            val: self.src.iter().map(|&p| values[p]).collect(),
            d: self.src_diag.iter().map(|&p| values[p]).collect(),
            d_inv: self.src_diag.iter().map(|&p| 1.0 / values[p]).collect(),
        }
    }

    /// True if the sweeps are split between two threads.
    #[cfg(test)]
    pub(crate) fn is_parallel(&self) -> bool {
        self.top > 0
    }
}

/// Split the elimination forest into two groups of subtrees of about equal work and a top
/// (ancestor-closed). Returns per step its group (0 = A, 1 = B, 2 = top) and the sizes of A
/// and B. Without a worthwhile split everything is top (one sequential sweep).
fn split_tree(col_ptr: &[usize], parent: &[usize]) -> (Vec<u8>, usize, usize) {
    let n = parent.len();
    let nnz = col_ptr[n];
    let all_top = || (vec![2u8; n], 0, 0);
    if nnz < MIN_PARALLEL_NNZ {
        return all_top();
    }
    // subtree work (entries of L), children lists
    let mut work: Vec<f64> = (0..n)
        .map(|k| (col_ptr[k + 1] - col_ptr[k]) as f64)
        .collect();
    let mut n_children = vec![0usize; n + 1];
    for k in 0..n {
        if parent[k] != usize::MAX {
            work[parent[k]] += work[k];
            n_children[parent[k]] += 1;
        }
    }
    let mut child_ptr = vec![0usize; n + 1];
    for k in 0..n {
        child_ptr[k + 1] = child_ptr[k] + n_children[k];
    }
    let mut fill = child_ptr.clone();
    let mut children = vec![0usize; child_ptr[n]];
    for k in 0..n {
        if parent[k] != usize::MAX {
            children[fill[parent[k]]] = k;
            fill[parent[k]] += 1;
        }
    }
    let total = nnz as f64;
    // descend from the roots into the heaviest subtree while it holds more than half of the
    // work below the top
    let mut in_top = vec![false; n];
    let mut heap: std::collections::BinaryHeap<(u64, usize)> = (0..n)
        .filter(|&k| parent[k] == usize::MAX)
        .map(|k| (work[k] as u64, k))
        .collect();
    let mut top_work = 0.0;
    let mut below = total;
    while let Some(&(w, c)) = heap.peek() {
        if (w as f64) <= 0.5 * below || top_work > MAX_TOP_SHARE * total {
            break;
        }
        heap.pop();
        in_top[c] = true;
        let own = (col_ptr[c + 1] - col_ptr[c]) as f64;
        top_work += own;
        below -= own;
        for &ch in &children[child_ptr[c]..child_ptr[c + 1]] {
            heap.push((work[ch] as u64, ch));
        }
    }
    if top_work > MAX_TOP_SHARE * total {
        return all_top();
    }
    // longest-processing-time assignment of the candidate subtrees to two groups
    let mut cands: Vec<(u64, usize)> = heap.into_vec();
    cands.sort_unstable_by(|a, b| b.cmp(a));
    let mut group_of_root = vec![u8::MAX; n];
    let mut load = [0.0f64; 2];
    for &(w, c) in &cands {
        let g = if load[0] <= load[1] { 0 } else { 1 };
        load[g] += w as f64;
        group_of_root[c] = g as u8;
    }
    if load[0].min(load[1]) < 0.25 * total {
        return all_top();
    }
    // label every step: top, a candidate root's group, or its parent's label (parents have
    // higher step numbers, so a descending sweep sees them first)
    let mut label = vec![2u8; n];
    for k in (0..n).rev() {
        label[k] = if in_top[k] {
            2
        } else if group_of_root[k] != u8::MAX {
            group_of_root[k]
        } else {
            label[parent[k]]
        };
    }
    let a = label.iter().filter(|&&g| g == 0).count();
    let b = label.iter().filter(|&&g| g == 1).count();
    (label, a, b)
}

/// Values of one factor in the solver's order.
#[derive(Debug, Clone)]
pub(crate) struct TriFactor {
    structure: Arc<TriStructure>,
    val: Vec<f64>,
    d: Vec<f64>,
    d_inv: Vec<f64>,
}

impl TriFactor {
    /// Solver position of each original equation.
    pub(crate) fn positions(&self) -> &[u32] {
        &self.structure.pos_of_orig
    }

    /// Solve `L D Lᵀ x = b` in place for four interleaved right-hand sides in solver order.
    pub(crate) fn solve4(&self, x: &mut [Row4]) {
        let s = &*self.structure;
        assert_eq!(x.len(), s.n, "TriFactor::solve4: wrong length");
        let (a_end, top) = (s.a_end, s.top);
        // forward L y = b and D z = y (each y_j scaled right after its column is used): the
        // two groups, their updates of the top, the top
        {
            let (xa, rest) = x.split_at_mut(a_end);
            let (xb, _) = rest.split_at_mut(top - a_end);
            if top > 0 {
                rayon::join(
                    || self.forward_group(xa, 0),
                    || self.forward_group(xb, a_end),
                );
            }
        }
        // border: the groups' updates of the top rows (their x is scaled by D⁻¹ already:
        // y_j = d_j z_j)
        for &j in &s.border {
            let j = j as usize;
            let d = self.d[j];
            let yj = x[j].map(|v| v * d);
            for p in s.tail[j]..s.col_ptr[j + 1] {
                axpy(&mut x[s.row[p] as usize], -self.val[p], &yj);
            }
        }
        for j in top..s.n {
            let xj = x[j];
            for p in s.col_ptr[j]..s.col_ptr[j + 1] {
                axpy(&mut x[s.row[p] as usize], -self.val[p], &xj);
            }
            x[j] = xj.map(|v| v * self.d_inv[j]);
        }
        // backward Lᵀ x = z: the top, then the two groups (reading the top)
        for j in (top..s.n).rev() {
            let mut acc = x[j];
            for p in s.col_ptr[j]..s.col_ptr[j + 1] {
                axpy(&mut acc, -self.val[p], &x[s.row[p] as usize]);
            }
            x[j] = acc;
        }
        if top > 0 {
            let (xab, xt) = x.split_at_mut(top);
            let (xa, xb) = xab.split_at_mut(a_end);
            let xt: &[Row4] = xt;
            rayon::join(
                || self.backward_group(xa, 0, xt),
                || self.backward_group(xb, a_end, xt),
            );
        }
    }

    /// Forward sweep over the columns of one group (`x` = the group's rows, starting at
    /// solver row `off`), updates of the top left out, each `y_j` scaled by `1/d_j` once
    /// used.
    fn forward_group(&self, x: &mut [Row4], off: usize) {
        let s = &*self.structure;
        for jl in 0..x.len() {
            let j = off + jl;
            let xj = x[jl];
            for p in s.col_ptr[j]..s.tail[j] {
                axpy(&mut x[s.row[p] as usize - off], -self.val[p], &xj);
            }
            x[jl] = xj.map(|v| v * self.d_inv[j]);
        }
    }

    /// Backward sweep over one group, the top (`xt`, from solver row `top`) already solved.
    fn backward_group(&self, x: &mut [Row4], off: usize, xt: &[Row4]) {
        let s = &*self.structure;
        for jl in (0..x.len()).rev() {
            let j = off + jl;
            let mut acc = x[jl];
            for p in s.col_ptr[j]..s.tail[j] {
                axpy(&mut acc, -self.val[p], &x[s.row[p] as usize - off]);
            }
            for p in s.tail[j]..s.col_ptr[j + 1] {
                axpy(&mut acc, -self.val[p], &xt[s.row[p] as usize - s.top]);
            }
            x[jl] = acc;
        }
    }
}

#[inline(always)]
fn axpy(y: &mut Row4, a: f64, x: &Row4) {
    for q in 0..4 {
        y[q] += a * x[q];
    }
}

#[cfg(test)]
mod tests {
    use crate::{Ldlt, SymSparse};

    /// `A = L_G + diag(c) − σI` of a random tree `G` (each node hangs on one of the 40 nodes
    /// before it), shifted so that `A` is indefinite: the pattern of a branched piping model,
    /// with negative pivots as in `K − σM`.
    fn tree_matrix(n: usize, seed: u64) -> SymSparse {
        let mut state = seed;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 33) as usize
        };
        let mut diag = vec![0.0; n];
        let mut t = Vec::new();
        for i in 1..n {
            let p = i - 1 - next() % i.min(40);
            let w = 1.0 + (next() % 100) as f64 / 50.0;
            t.push((i, p, -w));
            diag[i] += w;
            diag[p] += w;
        }
        for (i, d) in diag.iter().enumerate() {
            t.push((i, i, d + 0.5 + (i % 7) as f64 * 0.1 - 0.9));
        }
        SymSparse::from_lower_triplets(n, &t).unwrap()
    }

    /// The interleaved solve (split between threads for the large tree, one sweep for the
    /// small one) solves `A X = B` for 7 right-hand sides (a block of 4 and a padded block of
    /// 3) to a relative residual of 1e-12 (backward stable LDLᵀ of a well-conditioned
    /// matrix: rounding level).
    #[test]
    fn interleaved_solve_solves() {
        for (n, parallel) in [(150_000, true), (3_000, false)] {
            let a = tree_matrix(n, 11);
            let f = Ldlt::factor(&a).unwrap();
            assert!(
                f.inertia().negative > 0,
                "the test matrix must be indefinite"
            );
            let tri = f.tri().expect("simplicial factor");
            assert_eq!(tri.structure.is_parallel(), parallel, "n = {n}");
            let k = 7;
            let b: Vec<f64> = (0..n * k).map(|i| ((i * 37) % 101) as f64 - 50.0).collect();
            let mut x = b.clone();
            f.solve_many_in_place(&mut x, k);
            let mut ax = vec![0.0; n * k];
            a.mul_many(&x, &mut ax, k);
            let num: f64 = ax.iter().zip(&b).map(|(p, q)| (p - q).powi(2)).sum();
            let den: f64 = b.iter().map(|q| q * q).sum();
            assert!(
                (num / den).sqrt() < 1e-12,
                "n = {n}: {}",
                (num / den).sqrt()
            );
        }
    }
}
