//! Symmetric sparse matrix stored as its lower triangle in compressed sparse column form.

use std::cell::RefCell;
use std::sync::Arc;

thread_local! {
    /// Scratch of [`SymSparse::mul_mat`].
    static MUL_SCRATCH: RefCell<Vec<[f64; 4]>> = const { RefCell::new(Vec::new()) };
}

use crate::LinalgError;

/// Sparsity structure of the lower triangle (CSC, rows sorted ascending inside each column,
/// no duplicates). Shared (`Arc`) between every matrix filled from one [`crate::Pattern`], so
/// that "same pattern" is a pointer comparison in the common case.
#[derive(Debug, PartialEq, Eq)]
pub(crate) struct LowerStructure {
    pub(crate) n: usize,
    pub(crate) col_ptr: Vec<usize>,
    pub(crate) row_idx: Vec<usize>,
}

/// Symmetric sparse matrix `A = Aᵀ`, stored as its lower triangle (`i >= j`) in compressed
/// sparse column form.
///
/// The product `y = A x` uses each stored off-diagonal entry twice (once as `a_ij`, once as
/// `a_ji`), so only one triangle is kept in memory. Build it with [`crate::Pattern::fill`] or
/// [`SymSparse::from_lower_triplets`].
#[derive(Debug, Clone)]
pub struct SymSparse {
    pub(crate) structure: Arc<LowerStructure>,
    pub(crate) values: Vec<f64>,
}

impl SymSparse {
    /// Build from lower-triangle triplets `(row, col, value)` with `row >= col`; duplicates are
    /// summed (finite-element assembly). A convenience wrapper of [`crate::Pattern`].
    pub fn from_lower_triplets(
        n: usize,
        triplets: &[(usize, usize, f64)],
    ) -> Result<SymSparse, LinalgError> {
        let pairs: Vec<(usize, usize)> = triplets.iter().map(|&(i, j, _)| (i, j)).collect();
        let values: Vec<f64> = triplets.iter().map(|&(_, _, v)| v).collect();
        crate::Pattern::new(n, &pairs)?.fill(&values)
    }

    /// Diagonal matrix `diag(d)` (used e.g. for a lumped mass matrix).
    pub fn from_diagonal(d: &[f64]) -> Result<SymSparse, LinalgError> {
        let t: Vec<(usize, usize, f64)> = d.iter().enumerate().map(|(i, &v)| (i, i, v)).collect();
        SymSparse::from_lower_triplets(d.len(), &t)
    }

    /// Dimension `n` of the `n × n` matrix.
    pub fn n(&self) -> usize {
        self.structure.n
    }

    /// Number of stored entries of the lower triangle (diagonal included).
    pub fn nnz_lower(&self) -> usize {
        self.values.len()
    }

    /// `y = A x`.
    ///
    /// # Panics
    /// If `x.len() != n` or `y.len() != n` (a programming error, not bad model input).
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let n = self.n();
        assert_eq!(x.len(), n, "SymSparse::mul_vec: x has the wrong length");
        assert_eq!(y.len(), n, "SymSparse::mul_vec: y has the wrong length");
        y.iter_mut().for_each(|v| *v = 0.0);
        self.mul_vec_add(x, y);
    }

    /// `y += A x` (lower-triangle symmetric kernel: each off-diagonal entry contributes to
    /// both `y_i` and `y_j`).
    pub(crate) fn mul_vec_add(&self, x: &[f64], y: &mut [f64]) {
        let s = &*self.structure;
        for j in 0..s.n {
            let xj = x[j];
            let mut acc = 0.0;
            let range = s.col_ptr[j]..s.col_ptr[j + 1];
            for (&i, &v) in s.row_idx[range.clone()].iter().zip(&self.values[range]) {
                if i == j {
                    acc += v * xj;
                } else {
                    y[i] += v * xj;
                    acc += v * x[i];
                }
            }
            y[j] += acc;
        }
    }

    /// `Y = A X` for `k` column-major columns of length `n`.
    pub fn mul_many(&self, x: &[f64], y: &mut [f64], k: usize) {
        let n = self.n();
        assert_eq!(
            x.len(),
            n * k,
            "SymSparse::mul_many: x has the wrong length"
        );
        assert_eq!(
            y.len(),
            n * k,
            "SymSparse::mul_many: y has the wrong length"
        );
        for c in 0..k {
            self.mul_vec(&x[c * n..(c + 1) * n], &mut y[c * n..(c + 1) * n]);
        }
    }

    /// `Y = A X` for faer matrices (crate-internal; any column stride). Columns are taken in
    /// groups of 4 so that the matrix is read once per group (sparse matrix × block product);
    /// with two groups or more on a large matrix the groups run on separate threads (the
    /// product is bound by one core's memory stream: measured 2× on the 2-core target for the
    /// 54-column products of the final Rayleigh–Ritz at 578k DOF).
    pub(crate) fn mul_mat(&self, x: faer::MatRef<'_, f64>, mut y: faer::MatMut<'_, f64>) {
        assert_eq!(x.nrows(), self.n());
        assert_eq!(y.nrows(), self.n());
        assert_eq!(x.ncols(), y.ncols());
        let ncols = x.ncols();
        if ncols < 8 || self.n() < 8192 {
            self.mul_mat_seq(x, y);
            return;
        }
        let mut chunks = Vec::with_capacity(ncols.div_ceil(4));
        let mut rest = y.as_mut();
        let mut c0 = 0;
        while c0 < ncols {
            let w = (ncols - c0).min(4);
            let (head, tail) = rest.split_at_col_mut(w);
            chunks.push((c0, head));
            rest = tail;
            c0 += w;
        }
        use rayon::prelude::*;
        chunks.into_par_iter().for_each(|(c0, yc)| {
            let w = yc.ncols();
            self.mul_mat_seq(x.subcols(c0, w), yc);
        });
    }

    /// [`SymSparse::mul_mat`] on the calling thread.
    fn mul_mat_seq(&self, x: faer::MatRef<'_, f64>, mut y: faer::MatMut<'_, f64>) {
        let s = &*self.structure;
        let ncols = x.ncols();
        let mut c0 = 0;
        while c0 < ncols {
            let g = (ncols - c0).min(4);
            if g < 4 {
                for c in c0..ncols {
                    let xs = x
                        .col(c)
                        .try_as_col_major()
                        .expect("column-major")
                        .as_slice();
                    let ys = y
                        .as_mut()
                        .col_mut(c)
                        .try_as_col_major_mut()
                        .expect("column-major")
                        .as_slice_mut();
                    self.mul_vec(xs, ys);
                }
                break;
            }
            let xs: [&[f64]; 4] = std::array::from_fn(|q| {
                x.col(c0 + q)
                    .try_as_col_major()
                    .expect("column-major")
                    .as_slice()
            });
            // interleaved accumulator, kept per thread: a fresh n × 4 buffer per call cost more
            // in page faults than the product itself at 600k DOF
            let mut yv = MUL_SCRATCH.with(|c| std::mem::take(&mut *c.borrow_mut()));
            yv.clear();
            yv.resize(s.n, [0.0f64; 4]);
            for j in 0..s.n {
                let xj = [xs[0][j], xs[1][j], xs[2][j], xs[3][j]];
                let mut acc = [0.0f64; 4];
                for p in s.col_ptr[j]..s.col_ptr[j + 1] {
                    let i = s.row_idx[p];
                    let v = self.values[p];
                    if i == j {
                        for q in 0..4 {
                            acc[q] += v * xj[q];
                        }
                    } else {
                        let yi = &mut yv[i];
                        for q in 0..4 {
                            yi[q] += v * xj[q];
                            acc[q] += v * xs[q][i];
                        }
                    }
                }
                for q in 0..4 {
                    yv[j][q] += acc[q];
                }
            }
            for q in 0..4 {
                let ys = y
                    .as_mut()
                    .col_mut(c0 + q)
                    .try_as_col_major_mut()
                    .expect("column-major")
                    .as_slice_mut();
                for (yi, r) in ys.iter_mut().zip(&yv) {
                    *yi = r[q];
                }
            }
            MUL_SCRATCH.with(|c| *c.borrow_mut() = yv);
            c0 += 4;
        }
    }

    /// Diagonal entries `a_ii` (zero where the pattern has no diagonal entry).
    pub fn diagonal(&self) -> Vec<f64> {
        let s = &*self.structure;
        let mut d = vec![0.0; s.n];
        for (j, dj) in d.iter_mut().enumerate() {
            let range = s.col_ptr[j]..s.col_ptr[j + 1];
            // rows are sorted ascending and i >= j, so the diagonal is first if present
            if let Some(&i) = s.row_idx[range.clone()].first() {
                if i == j {
                    *dj = self.values[range.start];
                }
            }
        }
        d
    }

    /// True if every stored off-diagonal entry is zero (a lumped mass matrix).
    pub(crate) fn is_diagonal(&self) -> bool {
        let s = &*self.structure;
        (0..s.n).all(|j| {
            (s.col_ptr[j]..s.col_ptr[j + 1]).all(|p| s.row_idx[p] == j || self.values[p] == 0.0)
        })
    }

    /// Lower-triangle triplets `(i, j, a_ij)` with `i >= j`, column by column.
    pub fn lower_triplets(&self) -> Vec<(usize, usize, f64)> {
        let s = &*self.structure;
        let mut t = Vec::with_capacity(self.values.len());
        for j in 0..s.n {
            for p in s.col_ptr[j]..s.col_ptr[j + 1] {
                t.push((s.row_idx[p], j, self.values[p]));
            }
        }
        t
    }

    /// Matrix Market writer, format `%%MatrixMarket matrix coordinate real symmetric`
    /// (lower triangle, 1-based indices), as specified by NIST: Boisvert, Pozo & Remington,
    /// "The Matrix Market Exchange Formats: Initial Design", NISTIR 5935 (1996).
    /// Values are written with 17 significant digits so that they round-trip exactly.
    pub fn write_matrix_market(&self, w: &mut impl std::io::Write) -> std::io::Result<()> {
        writeln!(w, "%%MatrixMarket matrix coordinate real symmetric")?;
        writeln!(w, "% written by pipedyn-linalg")?;
        writeln!(w, "{} {} {}", self.n(), self.n(), self.nnz_lower())?;
        for (i, j, v) in self.lower_triplets() {
            writeln!(w, "{} {} {:.16e}", i + 1, j + 1, v)?;
        }
        Ok(())
    }

    /// `a·self + b·other`; both must have been filled from the same pattern (used for
    /// `K − σM`). Returns [`LinalgError::PatternMismatch`] otherwise.
    pub fn lin_comb(&self, a: f64, other: &SymSparse, b: f64) -> Result<SymSparse, LinalgError> {
        if !self.same_pattern(other) {
            return Err(LinalgError::PatternMismatch);
        }
        let values = self
            .values
            .iter()
            .zip(&other.values)
            .map(|(&x, &y)| a * x + b * y)
            .collect();
        Ok(SymSparse {
            structure: Arc::clone(&self.structure),
            values,
        })
    }

    /// `self` on the (shared) structure of `target`, with explicit zeros where `self` has no
    /// entry; `None` if `self` has an entry outside the pattern of `target`. One merge of the
    /// sorted row lists per column, O(nnz).
    pub(crate) fn refill_on(&self, target: &SymSparse) -> Option<SymSparse> {
        if self.n() != target.n() {
            return None;
        }
        if self.same_pattern(target) {
            return Some(SymSparse {
                structure: Arc::clone(&target.structure),
                values: self.values.clone(),
            });
        }
        let (s, t) = (&*self.structure, &*target.structure);
        let mut values = vec![0.0; t.row_idx.len()];
        for j in 0..s.n {
            let mut q = t.col_ptr[j];
            let q_end = t.col_ptr[j + 1];
            for p in s.col_ptr[j]..s.col_ptr[j + 1] {
                let i = s.row_idx[p];
                while q < q_end && t.row_idx[q] < i {
                    q += 1;
                }
                if q == q_end || t.row_idx[q] != i {
                    return None;
                }
                values[q] = self.values[p];
            }
        }
        Some(SymSparse {
            structure: Arc::clone(&target.structure),
            values,
        })
    }

    /// Re-express `a` and `b` on the union of their patterns (entries missing in one matrix
    /// become explicit zeros), so that `a·A + b·B` and one symbolic factorisation apply.
    pub fn on_union_pattern(
        a: &SymSparse,
        b: &SymSparse,
    ) -> Result<(SymSparse, SymSparse), LinalgError> {
        if a.n() != b.n() {
            return Err(LinalgError::DimensionMismatch {
                what: "on_union_pattern: second matrix",
                expected: a.n(),
                got: b.n(),
            });
        }
        // the common case (a lumped or consistent M inside the pattern of K): no new pattern
        if let Some(b_on_a) = b.refill_on(a) {
            return Ok((a.clone(), b_on_a));
        }
        if let Some(a_on_b) = a.refill_on(b) {
            return Ok((a_on_b, b.clone()));
        }
        let ta = a.lower_triplets();
        let tb = b.lower_triplets();
        let pairs: Vec<(usize, usize)> = ta.iter().chain(&tb).map(|&(i, j, _)| (i, j)).collect();
        let pattern = crate::Pattern::new(a.n(), &pairs)?;
        let va: Vec<f64> = ta
            .iter()
            .map(|t| t.2)
            .chain(std::iter::repeat_n(0.0, tb.len()))
            .collect();
        let vb: Vec<f64> = std::iter::repeat_n(0.0, ta.len())
            .chain(tb.iter().map(|t| t.2))
            .collect();
        Ok((pattern.fill(&va)?, pattern.fill(&vb)?))
    }

    /// Copy without the explicitly stored zeros (a new, smaller pattern). Useful for products
    /// with a lumped mass matrix that was assembled on the stiffness pattern.
    pub fn drop_zeros(&self) -> SymSparse {
        let s = &*self.structure;
        let mut col_ptr = Vec::with_capacity(s.n + 1);
        let mut row_idx = Vec::new();
        let mut values = Vec::new();
        col_ptr.push(0);
        for j in 0..s.n {
            for p in s.col_ptr[j]..s.col_ptr[j + 1] {
                if self.values[p] != 0.0 {
                    row_idx.push(s.row_idx[p]);
                    values.push(self.values[p]);
                }
            }
            col_ptr.push(row_idx.len());
        }
        SymSparse {
            structure: Arc::new(LowerStructure {
                n: s.n,
                col_ptr,
                row_idx,
            }),
            values,
        }
    }

    /// True if both matrices have the same lower-triangle structure.
    pub fn same_pattern(&self, other: &SymSparse) -> bool {
        Arc::ptr_eq(&self.structure, &other.structure) || *self.structure == *other.structure
    }

    /// Stored values in pattern order (column by column, rows ascending).
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Largest absolute row sum, `‖A‖∞ = ‖A‖₁` for a symmetric matrix.
    pub fn norm_inf(&self) -> f64 {
        let s = &*self.structure;
        let mut r = vec![0.0; s.n];
        for j in 0..s.n {
            for p in s.col_ptr[j]..s.col_ptr[j + 1] {
                let i = s.row_idx[p];
                let v = self.values[p].abs();
                r[i] += v;
                if i != j {
                    r[j] += v;
                }
            }
        }
        r.into_iter().fold(0.0, f64::max)
    }

    /// faer view of the lower triangle (crate-internal: faer types never leave this crate).
    pub(crate) fn faer_lower(&self) -> faer::sparse::SparseColMatRef<'_, usize, f64> {
        let s = &*self.structure;
        // SAFETY-free constructor: `new_checked` validates col_ptr/row_idx (sorted, in range).
        let sym = faer::sparse::SymbolicSparseColMatRef::new_checked(
            s.n, s.n, &s.col_ptr, None, &s.row_idx,
        );
        faer::sparse::SparseColMatRef::new(sym, &self.values)
    }
}
