//! Lanczos in the space of the mass-carrying DOFs when `M` is diagonal (lumped mass).
//!
//! With `M = diag(D, 0)` (DOFs `m` with `d_i > 0`, DOFs `r` massless, e.g. the rotations of a
//! lumped-mass pipe model), `Kφ = λMφ` has exactly `|m|` finite eigenvalues, and
//! `(K − σM)φ = (λ − σ)Mφ` gives `φ = (λ − σ)(K − σM)⁻¹ Mφ`: the whole problem is carried by
//! `y = D^{1/2} φ_m`. The operator
//!
//! ```text
//! A = D^{1/2} [(K − σM)⁻¹]_mm D^{1/2},      A y = θ y,  θ = 1/(λ − σ),
//! ```
//!
//! is symmetric in the Euclidean inner product (`[(K − σM)⁻¹]_mm` is the inverse of the
//! statically condensed `K̂ − σD`, Guyan 1965, AIAA J. 3(2), p. 380; the symmetric form of
//! the spectral transformation is Ericsson & Ruhe 1980, Math. Comp. 35(152), §2). Lanczos
//! vectors then have `|m|` entries instead of `n` (on a lumped pipe model about half the
//! DOFs, fewer where the mesh subdivides elements), the reorthogonalisation that dominates the
//! run at scale reads correspondingly less memory, and no product with `M` is needed. A Ritz
//! vector `y` is lifted back with one solve, `φ ∝ (K − σM)⁻¹ [D^{1/2} y; 0]`, which is also
//! one step of inverse iteration (the purification of Ericsson & Ruhe, §4).

use faer::{Mat, MatMut, MatRef};

use crate::SymSparse;

/// Map between the full DOF space and the space of the mass-carrying DOFs.
pub(crate) struct MassReduction {
    /// full indices of the DOFs with `m_ii > 0`, ascending
    dofs: Vec<usize>,
    /// `√m_ii` of those DOFs
    sqrt_m: Vec<f64>,
    /// dimension of the full space
    n_full: usize,
}

impl MassReduction {
    /// The reduction for a diagonal `M` with non-negative entries; `None` otherwise (a
    /// consistent mass keeps the general M-inner-product Lanczos).
    pub(crate) fn new(m: &SymSparse) -> Option<MassReduction> {
        if !m.is_diagonal() {
            return None;
        }
        let d = m.diagonal();
        if d.iter().any(|&v| !(v >= 0.0 && v.is_finite())) {
            return None;
        }
        let dofs: Vec<usize> = (0..d.len()).filter(|&i| d[i] > 0.0).collect();
        if dofs.is_empty() {
            return None;
        }
        let sqrt_m = dofs.iter().map(|&i| d[i].sqrt()).collect();
        Some(MassReduction {
            n_full: d.len(),
            dofs,
            sqrt_m,
        })
    }

    /// Dimension of the reduced space (number of finite eigenvalues).
    pub(crate) fn dim(&self) -> usize {
        self.dofs.len()
    }

    /// Full indices of the mass-carrying DOFs.
    pub(crate) fn dofs(&self) -> &[usize] {
        &self.dofs
    }

    /// `√m_ii` of the mass-carrying DOFs.
    pub(crate) fn sqrt_m(&self) -> &[f64] {
        &self.sqrt_m
    }

    /// Dimension of the full space.
    pub(crate) fn n_full(&self) -> usize {
        self.n_full
    }

    /// `Y = D^{1/2} X_m` (full → reduced; M-orthonormal columns map to orthonormal ones).
    pub(crate) fn restrict(&self, x: MatRef<'_, f64>) -> Mat<f64> {
        Mat::from_fn(self.dim(), x.ncols(), |i, c| {
            self.sqrt_m[i] * x[(self.dofs[i], c)]
        })
    }

    /// `Z = [D^{1/2} Y; 0]` into a full-size block (overwritten).
    pub(crate) fn scatter(&self, y: MatRef<'_, f64>, mut z: MatMut<'_, f64>) {
        z.fill(0.0);
        for c in 0..y.ncols() {
            for (i, (&dof, &s)) in self.dofs.iter().zip(&self.sqrt_m).enumerate() {
                z[(dof, c)] = s * y[(i, c)];
            }
        }
    }

    /// `W = D^{1/2} Z_m` from a full-size block.
    pub(crate) fn gather(&self, z: MatRef<'_, f64>, mut w: MatMut<'_, f64>) {
        for c in 0..z.ncols() {
            for (i, (&dof, &s)) in self.dofs.iter().zip(&self.sqrt_m).enumerate() {
                w[(i, c)] = s * z[(dof, c)];
            }
        }
    }
}
