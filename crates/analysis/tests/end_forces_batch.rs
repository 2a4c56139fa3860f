//! The batched end-force recovery (`pipedyn_analysis::end_forces`) against the element's
//! own `Element::end_forces(u_e, 0)`, vector by vector, on a line with every element kind
//! that splits or not into mesh pieces: straight beams, a bend (several pieces), a rigid
//! link, a bellows and a reducer (16 pieces), anchored at both ends and held vertically at
//! one node (held DOFs enter as zero).
//!
//! Tolerance 1e-12 of the largest end force: the same products summed in another order.

#[path = "dynamics_support/mod.rs"]
mod dynamics_support;

use dynamics_support::*;
use pipedyn_analysis::end_forces::{deck_end_forces, EndForceMatrices};
use pipedyn_analysis::modal::DynamicSystem;
use pipedyn_fem::*;

fn line() -> Structure {
    let mut s = deck();
    let a = node(&mut s, [0.0, 0.0, 0.0]);
    fixed(&mut s, a, [true; 6]);
    let b = node(&mut s, [1.0, 0.0, 0.0]);
    beam(&mut s, a, b);
    let r = 0.3;
    let c = node(&mut s, [2.0 - r, 0.0, 0.0]);
    beam(&mut s, b, c);
    fixed(&mut s, c, [false, false, true, false, false, false]);
    let d = node(&mut s, [2.0, r, 0.0]);
    let push = |s: &mut Structure, kind: ElementKind| {
        let label = s.elements.len() as u32 + 1;
        s.elements.push(Element { label, kind });
    };
    push(
        &mut s,
        ElementKind::Bend {
            nodes: [NodeIx(c), NodeIx(d)],
            center: [2.0 - r, r, 0.0],
            section: SectionIx(0),
            material: MaterialIx(0),
            flexibility: 2.0,
        },
    );
    let e = node(&mut s, [2.0, 1.0, 0.0]);
    push(
        &mut s,
        ElementKind::Rigid {
            nodes: [NodeIx(d), NodeIx(e)],
        },
    );
    let f = node(&mut s, [2.0, 1.5, 0.2]);
    push(
        &mut s,
        ElementKind::Bellows {
            nodes: [NodeIx(e), NodeIx(f)],
            rates: BellowsRates {
                axial: Some(2e6),
                lateral: 5e6,
                angular: 3e4,
                torsional: 1e6,
            },
        },
    );
    let g = node(&mut s, [2.0, 2.5, 0.2]);
    push(
        &mut s,
        ElementKind::Reducer {
            nodes: [NodeIx(f), NodeIx(g)],
            sections: vec![SectionIx(0); 16],
            material: MaterialIx(0),
        },
    );
    let h = node(&mut s, [3.0, 2.5, 0.2]);
    beam(&mut s, g, h);
    fixed(&mut s, h, [true; 6]);
    s
}

/// The reference: each deck element's first and last mesh piece through the element's
/// own `end_forces`.
fn reference(d: &DynamicSystem, e: usize, u: &[f64]) -> [f64; 12] {
    let sys = &d.system;
    let piece = |me: usize| {
        let el = &sys.mesh.elements[me];
        let ue: [f64; 12] = std::array::from_fn(|k| match sys.dofs.eq(el.nodes[k / 6], k % 6) {
            Eq::Free(i) => u[i],
            Eq::Held(_) => 0.0,
        });
        el.model.as_element().end_forces(&ue, &[0.0; 12])
    };
    let range = sys.mesh.pieces[e].clone();
    let (a, b) = (piece(range.start), piece(range.end - 1));
    std::array::from_fn(|k| if k < 6 { a[k] } else { b[k] })
}

#[test]
fn batched_end_forces_equal_the_elements_own() {
    let s = line();
    let d = DynamicSystem::new(&s, MassModel::Lumped).expect("system");
    let n = d.system.dofs.n_free();
    assert!(
        d.system.mesh.pieces.iter().any(|r| r.len() > 1),
        "split elements"
    );
    let vectors: Vec<Vec<f64>> = (0..3)
        .map(|v| {
            (0..n)
                .map(|i| (((i * 37 + v * 11) % 23) as f64 - 11.0) * 1e-4)
                .collect()
        })
        .collect();
    let refs: Vec<&[f64]> = vectors.iter().map(|v| v.as_slice()).collect();
    let batch = deck_end_forces(&d.system, &refs);
    let kept = EndForceMatrices::new(&d.system);
    assert_eq!(batch.len(), 3);
    assert_eq!(kept.len(), s.elements.len());
    for (v, u) in refs.iter().enumerate() {
        assert_eq!(batch[v].len(), s.elements.len());
        for (e, got) in batch[v].iter().enumerate() {
            let want = reference(&d, e, u);
            let scale = want.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            assert!(scale > 0.0, "element {e} carries force");
            for k in 0..12 {
                assert!(
                    (got[k] - want[k]).abs() <= 1e-12 * scale,
                    "vector {v} element {e} component {k}: {} vs {}",
                    got[k],
                    want[k]
                );
            }
            assert_eq!(kept.element(e, u), *got, "kept rows, same bits");
        }
    }
}
