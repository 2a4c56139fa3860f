//! The bounded search against the search that runs every set in full: a set run without
//! its modal analyses is measured on a subset of the full evaluation's goals with the same
//! values (the `Solved` goal excepted, which the full run can only raise), and the advice
//! made with bounds is the advice made by running every set in full, with fewer full runs.

#[path = "../benches/common/mod.rs"]
mod common;

use pipedyn_advise::evaluator::Evaluator;
use pipedyn_advise::{advise_with, Advice, Goal, Options};
use pipedyn_model::advise::Candidate;
use std::path::PathBuf;

fn example(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/advise")
        .join(name);
    std::fs::read_to_string(path).expect("example")
}

/// The report without its `Search:` line (counts and times).
fn text(a: &Advice) -> String {
    pipedyn_advise::report::text(a)
        .lines()
        .filter(|l| !l.starts_with("Search:"))
        .collect::<Vec<_>>()
        .join("\n")
}

fn same_advice(src: &str, name: &str) -> (Advice, Advice) {
    let run = |bounds| {
        advise_with(
            src,
            name,
            Options {
                compose: true,
                bounds,
            },
        )
        .expect("advice")
    };
    let (fast, full) = (run(true), run(false));
    assert_eq!(fast.initial, full.initial, "{name}");
    assert_eq!(fast.best.eval, full.best.eval, "{name}");
    assert_eq!(fast.modified_source, full.modified_source, "{name}");
    assert_eq!(text(&fast), text(&full), "{name}");
    assert_eq!(fast.conflicts.len(), full.conflicts.len(), "{name}");
    assert_eq!(full.bound_evaluations, 0, "{name}");
    assert!(fast.evaluations <= full.evaluations, "{name}");
    (fast, full)
}

/// A small network (the benchmark model's kind: every code category, three excitations,
/// a modal analysis of 50 modes) with a few candidate rests.
fn small_network() -> String {
    common::network_model_of(200, 10).0
}

#[test]
fn bounded_advice_equals_the_advice_with_every_set_in_full() {
    let pump = example("pump_detuned.toml");
    let cases = [
        ("pump_detuned.toml", pump.clone()),
        (
            "pump_min_frequency.toml",
            pump.replace("[advise]\n", "[advise]\nmin_frequency = \"20 Hz\"\n"),
        ),
        ("overstressed.toml", example("overstressed.toml")),
        // up to the look-ahead: after 7 rests no single one lowers the violation
        (
            "network.toml",
            small_network().replace("[advise]\n", "[advise]\nmax_additions = 10\n"),
        ),
    ];
    for (name, src) in &cases {
        same_advice(src, name);
    }
}

#[test]
fn bounds_save_full_runs_on_a_network() {
    let src = small_network().replace("[advise]\n", "[advise]\nmax_additions = 3\n");
    let (fast, full) = same_advice(&src, "network.toml");
    assert!(fast.bound_evaluations > 0);
    assert!(
        fast.evaluations < full.evaluations,
        "{} full runs with bounds, {} without",
        fast.evaluations,
        full.evaluations
    );
    assert_eq!(fast.sets, full.sets);
}

#[test]
fn a_bound_is_the_full_evaluation_without_the_modal_goals() {
    let src = small_network();
    let model = pipedyn_model::parse(&src, "network.toml").expect("valid");
    let settings = model.advise.clone().expect("[advise]");
    let cands = settings.candidates.clone();
    let mut ev = Evaluator::new(model, &src, "network.toml", &settings, &cands, true);
    assert!(ev.bounded());
    let sets: Vec<Vec<Candidate>> = std::iter::once(vec![])
        .chain(cands.iter().take(4).map(|c| vec![*c]))
        .chain(std::iter::once(cands[..2].to_vec()))
        .collect();
    let bounds = ev.bounds(&sets);
    assert_eq!(ev.runs, 0);
    let full = ev.many(&sets);
    for (b, f) in bounds.iter().zip(&full) {
        assert!(
            f.goals.len() > b.goals.len(),
            "the full run adds the modal goals"
        );
        assert!(f
            .goals
            .iter()
            .any(|g| matches!(g.goal, Goal::Separation(_))));
        for g in &b.goals {
            let h = f.get(&g.goal).expect("a bound's goal is a full goal");
            if g.goal == Goal::Solved {
                assert!(h.violation >= g.violation);
            } else {
                assert_eq!(g, h);
            }
        }
        assert!(b.worst() <= f.worst() && b.total() <= f.total());
    }
    // once run in full, a set's full evaluation is what `bounds` returns
    assert_eq!(ev.bounds(&sets), full);
}
