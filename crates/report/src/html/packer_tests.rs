//! The packer against the tree and `pack_tree`: the same page data, byte for byte.

use super::packed_value;
use crate::html::data::pack_tree;
use serde::Serialize;
use std::collections::BTreeMap;

#[derive(Serialize)]
enum Kind {
    Unit,
    Wrap(Vec<[f64; 2]>),
    Pair(u32, f64),
    Named {
        shapes: Vec<Vec<f64>>,
        table: Vec<[u32; 3]>,
    },
}

#[derive(Serialize)]
struct Modal {
    shapes: Vec<Vec<[f64; 6]>>,
    frequencies: Vec<f64>,
}

#[derive(Serialize)]
struct Doc {
    modal: Modal,
    big: Vec<[f64; 6]>,
    small: Vec<[f64; 6]>,
    labelled: Vec<(u32, [f64; 6])>,
    ints: Vec<Vec<i64>>,
    wide: Vec<Vec<f64>>,
    uneven: Vec<Vec<f64>>,
    short_later: Vec<Vec<f64>>,
    mixed: Vec<(f64, String)>,
    optional: Option<Vec<Option<[f64; 2]>>>,
    kinds: Vec<Kind>,
    by_number: BTreeMap<u32, Vec<[f32; 3]>>,
    nested: Vec<Vec<Vec<f64>>>,
    empty: Vec<Vec<f64>>,
}

fn rows(n: usize, w: usize, k: f64) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| {
            (0..w)
                .map(|j| k * (i as f64) - 0.37 * j as f64 + 1e-9)
                .collect()
        })
        .collect()
}

fn six(n: usize, k: f64) -> Vec<[f64; 6]> {
    rows(n, 6, k)
        .into_iter()
        .map(|r| [r[0], r[1], r[2], r[3], r[4], r[5]])
        .collect()
}

fn doc() -> Doc {
    let mut uneven = rows(40, 14, 0.5);
    uneven[7].truncate(13);
    let mut short_later = rows(40, 4, 0.25);
    short_later[30].truncate(2);
    Doc {
        modal: Modal {
            shapes: vec![six(5, 1.0), six(50, -2.0), vec![]],
            frequencies: vec![1.0, 2.5],
        },
        big: six(33, 3.0),
        small: six(32, 3.0),
        labelled: (0..40).map(|i| (i, [i as f64 * 0.1; 6])).collect(),
        ints: (0..40).map(|i| vec![i, -i, 3 * i]).collect(),
        wide: rows(35, 15, 1e40),
        uneven,
        short_later,
        mixed: (0..40).map(|i| (i as f64, format!("n{i}"))).collect(),
        optional: Some(
            (0..40)
                .map(|i| (i % 3 > 0).then_some([i as f64, 1.0]))
                .collect(),
        ),
        kinds: vec![
            Kind::Unit,
            Kind::Wrap(rows(40, 2, 1.5).iter().map(|r| [r[0], r[1]]).collect()),
            Kind::Pair(3, 0.5),
            Kind::Named {
                shapes: rows(3, 5, 2.0),
                table: (0..40).map(|i| [i, i + 1, i + 2]).collect(),
            },
        ],
        by_number: (0..3u32)
            .map(|k| (k, (0..40).map(|i| [i as f32 * 0.1, 0.3, -1.0]).collect()))
            .collect(),
        nested: vec![rows(40, 3, 1.0), rows(2, 3, 1.0)],
        empty: vec![],
    }
}

fn page_json(mut v: serde_json::Value) -> String {
    pack_tree(&mut v, "");
    serde_json::to_string(&v).unwrap()
}

#[test]
fn packed_while_built_is_the_tree_packed_after() {
    let d = doc();
    let tree = serde_json::to_value(&d).unwrap();
    let packed = packed_value(&d).unwrap();
    // the big tables are packed while built, not after
    assert!(packed["big"]["f32"].is_string(), "{}", packed["big"]);
    assert!(packed["modal"]["shapes"][1]["f32"].is_string());
    assert!(packed["small"].is_array());
    assert_eq!(page_json(packed), page_json(tree));
}

#[test]
fn a_non_finite_number_is_refused_with_its_path() {
    let mut d = doc();
    d.modal.shapes[1][7][2] = f64::NAN;
    let e = d
        .serialize(crate::finite::Finite(super::Packer))
        .unwrap_err()
        .to_string();
    assert_eq!(e, "non-finite number NaN at modal.shapes[1][7][2]");
    let mut d = doc();
    d.big[40 - 8][0] = f64::INFINITY;
    let e = d
        .serialize(crate::finite::Finite(super::Packer))
        .unwrap_err()
        .to_string();
    assert_eq!(e, "non-finite number inf at big[32][0]");
}
