//! Generated networks go through the real pipeline: parse, validate, mesh, static solve.

use pipedyn_model::{AnalysisRequest, NodeOrigin, SupportType};
use pipedyn_netgen::{generate, NetgenError, Params, Vertical};
use std::collections::{BTreeSet, HashMap};

fn model_of(p: &Params) -> (pipedyn_netgen::Network, pipedyn_model::Model) {
    let net = generate(p).expect("generate");
    let model = match pipedyn_model::parse(&net.toml, "generated.toml") {
        Ok(m) => m,
        Err(e) => panic!("{}", e.render()),
    };
    (net, model)
}

#[test]
fn one_thousand_nodes_parse_validate_and_hit_the_target() {
    for seed in [1, 2, 3] {
        let (net, model) = model_of(&Params::new(1000, seed));
        let mesh = pipedyn_fem::Mesh::build(&model.structure).expect("mesh");
        let n = mesh.n_nodes();
        // The target is met to ±10 % (the planner's estimate is exact but for bends whose
        // angle rounds to one more 15° arc).
        assert!((900..=1100).contains(&n), "seed {seed}: {n} mesh nodes");
        assert!(
            n.abs_diff(net.stats.mesh_nodes) <= net.stats.bends,
            "estimate {} vs {n}",
            net.stats.mesh_nodes
        );
        assert_eq!(model.structure.nodes.len(), net.stats.model_nodes);
        // the generator's spacing already meets the model's 33 Hz mass-point rule, so the
        // model it writes is the model the solver sees
        let mp = model
            .piping
            .mass_points
            .expect("a modal network asks for mass points");
        assert_eq!((mp.frequency_hz, mp.inserted), (33.0, 0), "seed {seed}");
    }
}

#[test]
fn the_network_has_bends_tees_and_every_kind_of_support() {
    let (net, model) = model_of(&Params::new(1000, 1));
    let piping = &model.piping;
    let bends: BTreeSet<u32> = piping
        .nodes
        .iter()
        .filter_map(|n| match n.origin {
            NodeOrigin::BendNear { corner } => Some(corner),
            _ => None,
        })
        .collect();
    assert!(bends.len() >= 20, "{} bends", bends.len());
    assert_eq!(bends.len(), net.stats.bends);
    let tees = piping.nodes.iter().filter(|n| n.tee.is_some()).count();
    assert!(tees >= 10, "{tees} tees");
    let kinds: BTreeSet<SupportType> = piping.supports.iter().map(|s| s.kind).collect();
    for k in [
        SupportType::Anchor,
        SupportType::Rest,
        SupportType::Guide,
        SupportType::LimitStop,
    ] {
        assert!(kinds.contains(&k), "no {k:?} in {kinds:?}");
    }
    let summary = model.summary();
    assert!(summary.contains("rigid"), "{summary}");
    // Mixed sizes: at least a header, a sub-header and a branch size.
    let sections: BTreeSet<&str> = piping.elements.iter().map(|e| e.section.as_str()).collect();
    assert!(sections.len() >= 3, "{sections:?}");
    // Runs in all three directions, with elevation changes.
    let s = &model.structure;
    for axis in 0..3 {
        let (lo, hi) = s.nodes.iter().fold((f64::MAX, f64::MIN), |(lo, hi), n| {
            (lo.min(n.pos[axis]), hi.max(n.pos[axis]))
        });
        assert!(hi - lo > 5.0, "axis {axis}: extent {} m", hi - lo);
    }
    let m = model.mass_totals();
    assert!(m.contents > 0.0 && m.insulation > 0.0 && m.rigid > 0.0);
    assert!(matches!(
        model.analyses.last(),
        Some(AnalysisRequest::Modal {
            modes: Some(50),
            ..
        })
    ));
}

#[test]
fn no_two_nodes_coincide() {
    let net = generate(&Params::new(10_000, 5)).expect("generate");
    let mut seen: HashMap<[i64; 3], u32> = HashMap::new();
    for (label, p) in &net.numbered.positions {
        if let Some(other) = seen.insert(*p, *label) {
            panic!("nodes {other} and {label} both at {p:?}");
        }
    }
}

#[test]
fn static_solve_succeeds_so_nothing_is_a_mechanism() {
    let (_, model) = model_of(&Params::new(1000, 4));
    let r = pipedyn_analysis::statics::solve(&model.structure, &["W", "T1"]).expect("static solve");
    for case in &r {
        // The rigid-link penalty (1e6 × the stiffest term) limits the residual after
        // refinement to about κ·ε; the examples reach 4e-5 (examples/us_branch.toml). A
        // near-mechanism gives O(1).
        assert!(
            case.check.residual < 1e-4,
            "{}: {:e}",
            case.load_case,
            case.check.residual
        );
        assert!(
            case.check.force_balance < 1e-4,
            "{}",
            case.check.force_balance
        );
    }
    // Gravity moves the system down somewhere, and not absurdly (< 50 mm).
    let dy = r[0]
        .displacements
        .iter()
        .map(|u| u[1])
        .fold(0.0_f64, f64::min);
    assert!(dy < 0.0 && dy > -0.05, "{dy}");
}

#[test]
fn deterministic_and_seed_dependent() {
    let a = generate(&Params::new(2000, 9)).unwrap().toml;
    let b = generate(&Params::new(2000, 9)).unwrap().toml;
    let c = generate(&Params::new(2000, 10)).unwrap().toml;
    assert_eq!(a, b);
    assert_ne!(a, c);
}

#[test]
fn z_up_models_are_the_same_network_rotated() {
    let mut p = Params::new(1000, 3);
    let (_, y) = model_of(&p);
    p.vertical = Vertical::Z;
    let (_, z) = model_of(&p);
    assert_eq!(y.structure.nodes.len(), z.structure.nodes.len());
    for (a, b) in y.structure.nodes.iter().zip(&z.structure.nodes) {
        // (x, y, z) in Y-up is (x, -z, y) in Z-up; work points are whole mm, bend points
        // are computed, so 1 nm.
        let want = [a.pos[0], -a.pos[2], a.pos[1]];
        for (got, w) in b.pos.iter().zip(want) {
            assert!((got - w).abs() < 1e-9, "{a:?} {b:?}");
        }
    }
    let my = y.mass_totals().total();
    assert!((z.mass_totals().total() - my).abs() < 1e-9 * my);
}

#[test]
fn bad_sizes_are_typed_errors() {
    assert_eq!(
        generate(&Params::new(10, 1)).unwrap_err(),
        NetgenError::Size { nodes: 10 }
    );
    let mut p = Params::new(1000, 1);
    p.modes = 0;
    assert_eq!(generate(&p).unwrap_err(), NetgenError::NoModes);
}

#[test]
fn valves_as_masses_keep_the_total_mass() {
    let mut p = Params::new(1000, 2);
    let (net, rigid) = model_of(&p);
    assert!(net.stats.valves > 0);
    p.rigid_valves = false;
    let (_, lumped) = model_of(&p);
    let (a, b) = (rigid.mass_totals(), lumped.mass_totals());
    assert_eq!(b.rigid, 0.0);
    // The valve becomes pipe: its weight moves to `lumped`, and its length now carries pipe,
    // contents and insulation mass as well.
    assert!((b.lumped - a.lumped - a.rigid).abs() < 1e-9 * a.total());
    assert!(b.total() > a.total());
}
