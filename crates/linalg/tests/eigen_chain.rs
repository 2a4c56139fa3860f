//! Closed-form spring–mass systems: lowest modes, rigid-body modes, dense path.
#![allow(clippy::needless_range_loop)] // mode-by-mode comparisons of two arrays read best indexed
mod common;
use common::*;
use pipedyn_linalg::eigen::{solve, EigenError, EigenRequest};
use pipedyn_linalg::SymSparse;

/// Lowest 20 modes of a 2,000-mass fixed–fixed chain against the closed form.
/// Tolerance 1e-9 relative: the closed form is exact and the solver's Ritz residual is
/// 1e-10·|θ|; the final Rayleigh quotient error is second order, far below 1e-9.
/// M-orthonormality 1e-10 (a final Rayleigh–Ritz makes it hold to rounding).
#[test]
fn chain_2000_lowest_20() {
    let (k, m) = chain(2000, 1.0e6, 2.0);
    let exact = chain_eigs(2000, 1.0e6, 2.0);
    let req = EigenRequest {
        n_modes: Some(20),
        ..Default::default()
    };
    let s = solve(&k, &m, &req).unwrap();
    assert_eq!(s.values.len(), 20);
    for (j, &l) in s.values.iter().enumerate() {
        assert!(rel(l, exact[j]) < 1e-9, "mode {j}: {l} vs {}", exact[j]);
    }
    assert!(orth_error(&m, &s.vectors) < 1e-10);
    assert!(s.check.passed && s.check.expected_below >= 20);
    assert!(!s.stats.dense);
    assert!(s.stats.max_relative_residual < 1e-6);
}

/// 6-DOF-per-node block tridiagonal model (1,000 nodes, 6,000 DOFs, full 6×6 coupling):
/// lowest 20 against the Kronecker closed form, same tolerances as the chain.
#[test]
fn block_chain_lowest_20() {
    let (k, m, exact) = block_chain(1000, [1.0e4, 2.5e4, 4.0e4, 7.0e4, 1.1e5, 1.6e5]);
    let req = EigenRequest {
        n_modes: Some(20),
        ..Default::default()
    };
    let s = solve(&k, &m, &req).unwrap();
    for (j, &l) in s.values.iter().enumerate() {
        assert!(rel(l, exact[j]) < 1e-9, "mode {j}: {l} vs {}", exact[j]);
    }
    assert!(orth_error(&m, &s.vectors) < 1e-10);
    assert!(s.check.passed);
}

/// Two masses, three springs (wall–k–m–k–m–k–wall): det(K − λM) = (2k − λm)² − k² = 0 gives
/// ω = √(k/m), √(3k/m). n = 2 → dense path. Tolerance 1e-12 (exact arithmetic up to
/// a 2×2 eigenproblem).
#[test]
fn two_mass_three_spring() {
    let (kk, mm) = (2.5e3, 4.0);
    let k = SymSparse::from_lower_triplets(2, &[(0, 0, 2.0 * kk), (1, 0, -kk), (1, 1, 2.0 * kk)])
        .unwrap();
    let m = SymSparse::from_diagonal(&[mm, mm]).unwrap();
    let s = solve(
        &k,
        &m,
        &EigenRequest {
            n_modes: Some(2),
            ..Default::default()
        },
    )
    .unwrap();
    assert!(s.stats.dense);
    assert!(rel(s.values[0].sqrt(), (kk / mm).sqrt()) < 1e-12);
    assert!(rel(s.values[1].sqrt(), (3.0 * kk / mm).sqrt()) < 1e-12);
    assert!(s.check.passed && s.check.expected_below == 2);
    // mode shapes: in phase and anti-phase, M-normalised (φᵀMφ = 1 ⇒ |φ_i| = 1/√(2m))
    let a = 1.0 / (2.0 * mm).sqrt();
    assert!((s.vectors[0][0].abs() - a).abs() < 1e-12 && s.vectors[0][0] * s.vectors[0][1] > 0.0);
    assert!((s.vectors[1][0].abs() - a).abs() < 1e-12 && s.vectors[1][0] * s.vectors[1][1] < 0.0);
}

/// Free–free chain (no supports: K singular, one rigid-body mode). Closed form
/// λ_j = (2k/m)(1 − cos(jπ/n)), j = 0..n−1 (λ_0 = 0). The rigid mode must come out as an
/// ordinary eigenvalue ≈ 0: |λ_0| <= 1e-9·λ_1 (its Rayleigh quotient is rounding-level);
/// elastic modes 1e-9 relative.
#[test]
fn free_free_chain_rigid_mode() {
    let n = 1500;
    let (kk, mm) = (1.0e5, 1.0);
    let mut t = Vec::new();
    for i in 0..n {
        let d = if i == 0 || i == n - 1 { kk } else { 2.0 * kk };
        t.push((i, i, d));
        if i + 1 < n {
            t.push((i + 1, i, -kk));
        }
    }
    let k = SymSparse::from_lower_triplets(n, &t).unwrap();
    let m = SymSparse::from_diagonal(&vec![mm; n]).unwrap();
    let s = solve(
        &k,
        &m,
        &EigenRequest {
            n_modes: Some(10),
            ..Default::default()
        },
    )
    .unwrap();
    let exact: Vec<f64> = (0..n)
        .map(|j| 2.0 * kk / mm * (1.0 - (j as f64 * std::f64::consts::PI / n as f64).cos()))
        .collect();
    assert!(
        s.values[0].abs() <= 1e-9 * exact[1],
        "rigid λ = {}",
        s.values[0]
    );
    for j in 1..10 {
        assert!(
            rel(s.values[j], exact[j]) < 1e-9,
            "mode {j}: {} vs {}",
            s.values[j],
            exact[j]
        );
    }
    assert!(orth_error(&m, &s.vectors) < 1e-10);
    assert!(s.check.passed);
}

/// The dense path (forced) and the sparse Lanczos path (forced) agree on a 150-DOF problem
/// with a singular M (twin chains with massless midpoints, n = 37 masses per chain): values to
/// 1e-10 relative (both are Rayleigh quotients of converged vectors), and the closed form to
/// 1e-9.
#[test]
fn dense_and_sparse_paths_agree() {
    let (k, m, exact) = twin_chains_massless(37, 2.0e4, 3.0);
    assert_eq!(k.n(), 150);
    let base = EigenRequest {
        n_modes: Some(12),
        ..Default::default()
    };
    let (d, s) = dense_and_sparse(&k, &m, &base);
    for j in 0..12 {
        assert!(
            rel(d.values[j], s.values[j]) < 1e-10,
            "mode {j}: {} vs {}",
            d.values[j],
            s.values[j]
        );
        assert!(rel(d.values[j], exact[j / 2]) < 1e-9);
    }
    assert!(orth_error(&m, &d.vectors) < 1e-10 && orth_error(&m, &s.vectors) < 1e-10);
}

#[test]
fn request_errors() {
    let (k, m) = chain(50, 1.0, 1.0);
    let zero = m.lin_comb(0.0, &m, 0.0).unwrap();
    assert_eq!(
        solve(
            &k,
            &zero,
            &EigenRequest {
                n_modes: Some(1),
                ..Default::default()
            }
        )
        .unwrap_err(),
        EigenError::ZeroMass
    );
    assert!(matches!(
        solve(&k, &m, &EigenRequest::default()),
        Err(EigenError::InvalidRequest(_))
    ));
    assert_eq!(
        solve(
            &k,
            &m,
            &EigenRequest {
                n_modes: Some(51),
                ..Default::default()
            }
        )
        .unwrap_err(),
        EigenError::TooManyModes {
            requested: 51,
            available: 50
        }
    );
}

/// A DOF with neither stiffness nor mass makes K − σM singular for every σ: the solver must
/// stop with the factorisation error naming that DOF (original numbering), not return modes.
#[test]
fn dof_without_stiffness_and_mass_is_an_error() {
    let n = 400;
    let (k, m) = chain(n, 1.0e4, 1.0);
    // add DOF n (index 400) with a zero diagonal in both matrices
    let mut tk = k.lower_triplets();
    tk.push((n, n, 0.0));
    let mut tm = m.lower_triplets();
    tm.push((n, n, 0.0));
    let k = SymSparse::from_lower_triplets(n + 1, &tk).unwrap();
    let m = SymSparse::from_lower_triplets(n + 1, &tm).unwrap();
    let e = solve(
        &k,
        &m,
        &EigenRequest {
            n_modes: Some(5),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert_eq!(
        e,
        EigenError::Factor(pipedyn_linalg::LinalgError::Singular { index: n })
    );
}

/// Lumped mass on 48 of 249 DOFs (massless DOFs between the masses, as a lumped-mass piping
/// model has rotations and bend nodes without mass): range(Op) has dimension 48. Nine modes
/// take the sparse path, whose Krylov basis must stop short of the full 48 dimensions (a full
/// basis leaves no direction for the next block: "Krylov subspace exhausted at dimension 48"
/// on a 249-DOF pump line before the cap was fixed). Reference: the dense path on the same
/// matrices; 1e-10 relative (both are converged to rounding).
#[test]
fn sparse_path_with_low_rank_mass() {
    let n = 249;
    let kk = 3.0e5;
    let mut t = Vec::new();
    for i in 0..n {
        t.push((i, i, 2.0 * kk));
        if i + 1 < n {
            t.push((i + 1, i, -kk));
        }
    }
    let k = SymSparse::from_lower_triplets(n, &t).unwrap();
    let md: Vec<f64> = (0..n)
        .map(|i| {
            if i % 5 == 2 && i / 5 < 48 {
                10.0 + (i % 7) as f64
            } else {
                0.0
            }
        })
        .collect();
    assert_eq!(md.iter().filter(|&&v| v > 0.0).count(), 48);
    let m = SymSparse::from_diagonal(&md).unwrap();
    let req = EigenRequest {
        n_modes: Some(9),
        ..Default::default()
    };
    let s = solve(&k, &m, &req).unwrap();
    assert!(
        !s.stats.dense,
        "the automatic choice must be the sparse path here"
    );
    let d = solve(
        &k,
        &m,
        &EigenRequest {
            dense: Some(true),
            ..req
        },
    )
    .unwrap();
    for j in 0..9 {
        assert!(
            rel(s.values[j], d.values[j]) < 1e-10,
            "mode {j}: {} vs {}",
            s.values[j],
            d.values[j]
        );
    }
    assert!(s.check.passed);
}

/// The dense path on a spectrum that spans many decades (a 150-mass fixed–fixed chain whose
/// every other mass is 1e-8 of its neighbours: λ_max/λ_1 ≈ 1e13, as in a finely cut pipe
/// with consistent rotary inertia). A Rayleigh–Ritz step over every mode carried
/// ε·λ_max into the lowest ones (relative residual 3e-4 on a piping model); the dense path
/// now refines only the wanted modes. Dense and sparse agree to 1e-9 and both residuals
/// stay below the driver's 1e-6 limit (the solve would fail otherwise).
#[test]
fn dense_path_with_a_wide_spectrum() {
    let n = 150;
    let (k, _) = chain(n, 1.0e6, 1.0);
    let masses: Vec<f64> = (0..n)
        .map(|i| if i % 2 == 0 { 1.0 } else { 1e-8 })
        .collect();
    let m = SymSparse::from_diagonal(&masses).unwrap();
    let base = EigenRequest {
        n_modes: Some(10),
        ..Default::default()
    };
    let (d, s) = dense_and_sparse(&k, &m, &base);
    assert!(
        d.stats.max_relative_residual < 1e-9,
        "{}",
        d.stats.max_relative_residual
    );
    for j in 0..10 {
        assert!(
            rel(d.values[j], s.values[j]) < 1e-9,
            "mode {j}: {} vs {}",
            d.values[j],
            s.values[j]
        );
    }
}

/// The same request solved on the dense path and on the sparse path, both forced.
fn dense_and_sparse(
    k: &SymSparse,
    m: &SymSparse,
    base: &EigenRequest,
) -> (
    pipedyn_linalg::eigen::EigenSolution,
    pipedyn_linalg::eigen::EigenSolution,
) {
    let on = |dense: bool| {
        let req = EigenRequest {
            dense: Some(dense),
            ..base.clone()
        };
        solve(k, m, &req).unwrap()
    };
    let (d, s) = (on(true), on(false));
    assert!(d.stats.dense && !s.stats.dense);
    (d, s)
}
