//! Mass points on straight pipe (`pipedyn-model` `validate/mass_points.rs`).
//!
//! Source of the reference: Blevins, *Formulas for Natural Frequency and Mode Shape* (1979),
//! Table 8-1, clamped-clamped beam: f_n = λ_n² / (2π L²) · √(EI/m), λ₁ = 4.73004,
//! λ₂ = 7.85320 (Euler–Bernoulli).
//!
//! Sketch: one straight NPS 6 Sch 40 A106-B run, water filled, 8 m between two anchors
//! (nodes 10 and 20, no node in between), SI units (the model file's mm, N, kg/m³).
//! Lumped mass. The tube's two bending planes are alike, so the modes come in pairs.
//!
//! Reference values, from the model's own E, I and mass per length: f₁ = 12.54 Hz (Blevins)
//! and 12.456 Hz for the converged Timoshenko FE beam (consistent mass, 1000 Hz mass points,
//! 130 pieces): the shear flexibility the Euler–Bernoulli formula leaves out lowers f₁ of
//! this span by 0.7 %. With the default 33 Hz rule the run is cut into 5 pieces, and the
//! lumped f₁ is within 0.3 % of the converged value (measured −0.10 %, the lumping error of
//! a clamped beam in 5 pieces) and within 1 % of Blevins. Without mass points the run has no
//! free mass at all, so the modal analysis has nothing to find.

use pipedyn_analysis::modal::{self, ModalParams};
use pipedyn_analysis::statics;
use pipedyn_fem::MassModel;
use pipedyn_model::{NodeOrigin, SupportType};

fn span(mass_points: &str, extra: &str) -> String {
    format!(
        r#"
title = "8 m clamped span"
units = "SI"
vertical = "Y"
{mass_points}
[[section]]
name = "6in"
nps = 6
schedule = "40"
[[node]]
label = 10
at = [0, 0, 0]
[[element]]
from = 10
to = 20
dx = 8000
section = "6in"
material = "A106-B"
fluid_density = "1000 kg/m3"
[[support]]
node = 10
type = "anchor"
[[support]]
node = 20
type = "anchor"
[[load_case]]
name = "W"
gravity = true
[[analysis]]
name = "Modes"
type = "modal"
modes = 4
mass = "lumped"
{extra}
"#
    )
}

/// EI (N·m²) and mass per length (kg/m) of the model's only pipe.
fn props(m: &pipedyn_model::Model) -> (f64, f64) {
    let s = &m.structure.sections[0];
    let mat = &m.structure.materials[0];
    (mat.e * s.iy, mat.density * s.area + s.added_mass_per_length)
}

#[test]
fn clamped_span_frequencies_match_blevins_table_8_1() {
    let m = pipedyn_model::validate::validate(&span("", ""), "span.toml").unwrap();
    let mp = m
        .piping
        .mass_points
        .expect("a modal model gets mass points");
    assert_eq!(mp.frequency_hz, 33.0);
    let (ei, mu) = props(&m);
    // the rule's own count: pieces no longer than half the 33 Hz simply supported span
    let piece = 0.5 * ((std::f64::consts::PI / (2.0 * 33.0)) * (ei / mu).sqrt()).sqrt();
    let n = (8.0 / piece).ceil() as usize;
    assert_eq!(n, 5);
    assert_eq!(mp.inserted, n - 1);
    assert_eq!(m.structure.elements.len(), n);
    let p = ModalParams {
        modes: Some(4),
        cutoff_hz: None,
        mass: MassModel::Lumped,
    };
    let (r, _) = modal::solve(&m.structure, &p).unwrap();
    assert!(r.check.sturm_passed);
    // the converged FE beam: consistent mass, 1000 Hz mass points
    let fine = pipedyn_model::validate::validate(
        &span("mass_points = \"1000 Hz\"", "")
            .replace("mass = \"lumped\"", "mass = \"consistent\""),
        "fine.toml",
    )
    .unwrap();
    let (conv, _) = modal::solve(
        &fine.structure,
        &ModalParams {
            mass: MassModel::Consistent,
            ..p
        },
    )
    .unwrap();
    let f = |lambda: f64| lambda * lambda / (2.0 * std::f64::consts::PI * 64.0) * (ei / mu).sqrt();
    let f1 = f(4.73004);
    for k in 0..2 {
        let got = r.modes[k].frequency_hz;
        let e = got / conv.modes[k].frequency_hz - 1.0;
        assert!(
            e.abs() < 3e-3,
            "mode {}: {got} vs converged {}",
            k + 1,
            conv.modes[k].frequency_hz
        );
        assert!(
            (got / f1 - 1.0).abs() < 1e-2,
            "mode {}: {got} vs Blevins {f1} Hz",
            k + 1
        );
    }
    // the second clamped mode (34 Hz) lies just above the mass modelling frequency: five
    // pieces still put it within 3 % of the converged beam (measured −1.2 %)
    let e = r.modes[2].frequency_hz / conv.modes[2].frequency_hz - 1.0;
    assert!(
        e.abs() < 3e-2,
        "mode 3: {} vs {}",
        r.modes[2].frequency_hz,
        conv.modes[2].frequency_hz
    );
    assert!((f(7.85320) / conv.modes[2].frequency_hz - 1.0).abs() < 3e-2);
    // without mass points the lumped model has no free mass
    let bare = pipedyn_model::validate::validate(&span("mass_points = \"none\"", ""), "s").unwrap();
    assert!(modal::solve(&bare.structure, &p).is_err());
}

#[test]
fn mass_points_lie_on_the_pipe_and_keep_its_mass() {
    let auto = pipedyn_model::validate::validate(&span("", ""), "span.toml").unwrap();
    let none = pipedyn_model::validate::validate(&span("mass_points = \"none\"", ""), "s").unwrap();
    assert!(none.piping.mass_points.is_none());
    assert_eq!(none.structure.nodes.len(), 2);
    assert_eq!(auto.structure.nodes.len(), 6);
    // labels after the highest label, on the straight line 10–20, equally spaced
    for (k, n) in auto.structure.nodes[2..].iter().enumerate() {
        assert_eq!(n.label, 21 + k as u32);
        let x = 8.0 * (k + 1) as f64 / 5.0;
        assert!((n.pos[0] - x).abs() < 1e-12 && n.pos[1] == 0.0 && n.pos[2] == 0.0);
        assert_eq!(
            auto.piping.nodes[k + 2].origin,
            NodeOrigin::MassPoint { from: 10, to: 20 }
        );
    }
    let total = |m: &pipedyn_model::Model| m.mass_totals().total();
    assert!((total(&auto) / total(&none) - 1.0).abs() < 1e-12);
    assert!((auto.total_length() - 8.0).abs() < 1e-12);
    assert!(auto.summary().contains("Mass points: 4 on straight pipe"));
    assert_eq!(auto.piping.supports[0].kind, SupportType::Anchor);
}

#[test]
fn static_results_at_the_model_nodes_do_not_change() {
    // a span with a free end: 10 anchor, 8 m to 20, 3 m up to 30 (free)
    let extra = "";
    let cantilever = |mp: &str| {
        span(mp, extra).replace(
            "[[support]]\nnode = 20\ntype = \"anchor\"",
            "[[element]]\nto = 30\ndy = 3000",
        )
    };
    let a = pipedyn_model::validate::validate(&cantilever(""), "a").unwrap();
    let b = pipedyn_model::validate::validate(&cantilever("mass_points = \"none\""), "b").unwrap();
    assert!(a.piping.mass_points.unwrap().inserted > 0);
    let ra = statics::solve(&a.structure, &["W"]).unwrap().remove(0);
    let rb = statics::solve(&b.structure, &["W"]).unwrap().remove(0);
    let scale = rb
        .displacements
        .iter()
        .flatten()
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    for (i, n) in b.structure.nodes.iter().enumerate() {
        let j = a.structure.node_by_label(n.label).unwrap().0;
        for k in 0..6 {
            let d = (ra.displacements[j][k] - rb.displacements[i][k]).abs();
            assert!(d <= 1e-9 * scale, "node {} dof {k}: {d}", n.label);
        }
    }
    let reaction = |r: &statics::StaticCaseResult| r.reactions[0].1;
    for k in 0..6 {
        let (x, y) = (reaction(&ra)[k], reaction(&rb)[k]);
        assert!(
            (x - y).abs() <= 1e-9 * y.abs().max(1.0),
            "reaction {k}: {x} vs {y}"
        );
    }
}

#[test]
fn mass_points_settings() {
    let at = |v: &str| pipedyn_model::validate::validate(&span(v, ""), "s.toml");
    let m = at("mass_points = \"100 Hz\"").unwrap();
    assert_eq!(m.piping.mass_points.unwrap().frequency_hz, 100.0);
    assert!(m.structure.nodes.len() > 6);
    // a modal cutoff above 33 Hz raises the automatic frequency
    let src = span("", "").replace("modes = 4", "cutoff = \"60 Hz\"");
    let m = pipedyn_model::validate::validate(&src, "s.toml").unwrap();
    assert_eq!(m.piping.mass_points.unwrap().frequency_hz, 60.0);
    // a static-only model gets none with "auto"
    let src = span("", "").replace(
        "type = \"modal\"\nmodes = 4\nmass = \"lumped\"",
        "type = \"static\"\nload_case = \"W\"",
    );
    let m = pipedyn_model::validate::validate(&src, "s.toml").unwrap();
    assert!(m.piping.mass_points.is_none());
    // bad values are errors that name the line
    let e = at("mass_points = \"-5 Hz\"").unwrap_err().to_string();
    assert!(e.contains("mass_points") && e.contains(":5:"), "{e}");
    let e = at("mass_points = \"fine\"").unwrap_err().to_string();
    assert!(e.contains("s.toml"), "{e}");
    // a mass point is not a node the user can name
    let src = span("", "[[mass]]\nnode = 21\nmass = \"10 kg\"");
    let e = pipedyn_model::validate::validate(&src, "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("21"), "{e}");
}
