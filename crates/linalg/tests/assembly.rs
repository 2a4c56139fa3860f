//! Pattern assembly, refill, lin_comb, Matrix Market export.
#![allow(clippy::needless_range_loop)] // mode-by-mode comparisons of two arrays read best indexed
mod common;
use pipedyn_linalg::{LinalgError, Pattern, SymSparse};

/// Duplicates are summed exactly (values chosen to be exact in binary: tolerance 0).
#[test]
fn duplicates_summed_and_refill() {
    let e = [(0, 0), (1, 0), (1, 1), (0, 0), (2, 1), (1, 0), (2, 2)];
    let p = Pattern::new(3, &e).unwrap();
    assert_eq!(p.len(), 7);
    assert_eq!(p.nnz_lower(), 5);
    let a = p.fill(&[1.0, 2.0, 3.0, 4.0, 5.0, 0.5, 6.0]).unwrap();
    assert_eq!(a.diagonal(), vec![5.0, 3.0, 6.0]);
    assert_eq!(
        a.lower_triplets(),
        vec![
            (0, 0, 5.0),
            (1, 0, 2.5),
            (1, 1, 3.0),
            (2, 1, 5.0),
            (2, 2, 6.0)
        ]
    );
    // y = A x with the symmetric expansion
    let mut y = vec![0.0; 3];
    a.mul_vec(&[1.0, 1.0, 1.0], &mut y);
    assert_eq!(y, vec![7.5, 10.5, 11.0]);
    // refill with other values on the same pattern
    let b = p.fill(&[1.0; 7]).unwrap();
    assert_eq!(b.diagonal(), vec![2.0, 1.0, 1.0]);
    assert!(a.same_pattern(&b));
    let c = a.lin_comb(1.0, &b, -2.0).unwrap();
    assert_eq!(c.diagonal(), vec![1.0, 1.0, 4.0]);
    // a(1,0) = 2 + 0.5, b(1,0) = 1 + 1 (two entries)
    assert_eq!(c.lower_triplets()[1], (1, 0, 2.5 - 2.0 * 2.0));
}

#[test]
fn bad_entries_rejected() {
    assert_eq!(
        Pattern::new(3, &[(0, 1)]).unwrap_err(),
        LinalgError::BadEntry {
            row: 0,
            col: 1,
            n: 3
        }
    );
    assert_eq!(
        Pattern::new(3, &[(3, 0)]).unwrap_err(),
        LinalgError::BadEntry {
            row: 3,
            col: 0,
            n: 3
        }
    );
    let p = Pattern::new(2, &[(0, 0), (1, 1)]).unwrap();
    assert!(matches!(
        p.fill(&[1.0]),
        Err(LinalgError::DimensionMismatch {
            expected: 2,
            got: 1,
            ..
        })
    ));
    assert!(matches!(
        p.fill(&[1.0, f64::NAN]),
        Err(LinalgError::NonFinite { index: 1, .. })
    ));
}

#[test]
fn lin_comb_pattern_mismatch() {
    let a = SymSparse::from_lower_triplets(2, &[(0, 0, 1.0), (1, 1, 1.0)]).unwrap();
    let b = SymSparse::from_lower_triplets(2, &[(0, 0, 1.0), (1, 0, 1.0), (1, 1, 1.0)]).unwrap();
    assert_eq!(
        a.lin_comb(1.0, &b, 1.0).unwrap_err(),
        LinalgError::PatternMismatch
    );
    // structurally equal patterns built separately are accepted
    let c = SymSparse::from_lower_triplets(2, &[(1, 1, 3.0), (0, 0, 2.0)]).unwrap();
    assert_eq!(a.lin_comb(2.0, &c, 1.0).unwrap().diagonal(), vec![4.0, 5.0]);
    let (a2, b2) = SymSparse::on_union_pattern(&a, &b).unwrap();
    assert_eq!(
        a2.lin_comb(1.0, &b2, 1.0).unwrap().lower_triplets(),
        vec![(0, 0, 2.0), (1, 0, 1.0), (1, 1, 2.0)]
    );
}

/// Matrix Market header and 1-based lower-triangle lines; values round-trip exactly
/// (17 significant digits).
#[test]
fn matrix_market() {
    let a =
        SymSparse::from_lower_triplets(2, &[(0, 0, 0.1), (1, 0, -2.0), (1, 1, 1.0 / 3.0)]).unwrap();
    let mut out = Vec::new();
    a.write_matrix_market(&mut out).unwrap();
    let s = String::from_utf8(out).unwrap();
    let lines: Vec<&str> = s.lines().collect();
    assert_eq!(lines[0], "%%MatrixMarket matrix coordinate real symmetric");
    assert_eq!(lines[2], "2 2 3");
    let last: Vec<&str> = lines[5].split_whitespace().collect();
    assert_eq!(&last[..2], &["2", "2"]);
    assert_eq!(last[2].parse::<f64>().unwrap(), 1.0 / 3.0);
    assert_eq!(
        lines[3]
            .split_whitespace()
            .nth(2)
            .unwrap()
            .parse::<f64>()
            .unwrap(),
        0.1
    );
}

/// Factorisations are shared across threads (e.g. rayon over load cases): they must be
/// `Send + Sync`. Compile-time check.
#[test]
fn types_are_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<SymSparse>();
    check::<Pattern>();
    check::<pipedyn_linalg::SymbolicCholesky>();
    check::<pipedyn_linalg::Cholesky>();
    check::<pipedyn_linalg::Ldlt>();
    check::<pipedyn_linalg::Lu>();
    check::<pipedyn_linalg::eigen::EigenSolution>();
}

/// `on_union_pattern`: a matrix inside the other's pattern (a lumped M in the pattern of K) is
/// put on that pattern without building a new one (same structure, entries exact); otherwise
/// the union is built. Exact values: tolerance 0.
#[test]
fn union_pattern_subset_and_general() {
    let k = SymSparse::from_lower_triplets(
        3,
        &[
            (0, 0, 4.0),
            (1, 0, -1.0),
            (1, 1, 4.0),
            (2, 1, -1.0),
            (2, 2, 4.0),
        ],
    )
    .unwrap();
    let m = SymSparse::from_diagonal(&[2.0, 0.0, 3.0]).unwrap();
    let (k2, m2) = SymSparse::on_union_pattern(&k, &m).unwrap();
    assert!(k2.same_pattern(&k) && m2.same_pattern(&k));
    assert_eq!(k2.lower_triplets(), k.lower_triplets());
    assert_eq!(
        m2.lower_triplets(),
        vec![
            (0, 0, 2.0),
            (1, 0, 0.0),
            (1, 1, 0.0),
            (2, 1, 0.0),
            (2, 2, 3.0)
        ]
    );
    // the other way round: K inside the pattern of a fuller matrix
    let (m3, k3) = SymSparse::on_union_pattern(&m, &k).unwrap();
    assert!(m3.same_pattern(&k) && k3.same_pattern(&k));
    assert_eq!(m3.diagonal(), vec![2.0, 0.0, 3.0]);
    // neither inside the other: entries (2,0) and (1,0) only in one each
    let a = SymSparse::from_lower_triplets(3, &[(0, 0, 1.0), (2, 0, 5.0), (1, 1, 1.0)]).unwrap();
    let (k4, a4) = SymSparse::on_union_pattern(&k, &a).unwrap();
    assert!(k4.same_pattern(&a4) && !k4.same_pattern(&k));
    assert_eq!(k4.nnz_lower(), 6);
    assert_eq!(
        a4.lower_triplets()
            .into_iter()
            .filter(|t| t.2 != 0.0)
            .collect::<Vec<_>>(),
        vec![(0, 0, 1.0), (2, 0, 5.0), (1, 1, 1.0)]
    );
}
