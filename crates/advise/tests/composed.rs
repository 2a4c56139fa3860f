//! The fast evaluation against the full re-run: the model composed from the base model and
//! the candidates lowered once (`pipedyn_advise::lowering`) is the model parsed from the
//! modified file text, and the advice made with composed models is the advice made by
//! parsing every set's file (same evaluations, bit for bit, and the same additions).

use pipedyn_advise::evaluator::sorted;
use pipedyn_advise::insert::with_additions;
use pipedyn_advise::lowering::Lowering;
use pipedyn_advise::{advise_with, Options};
use pipedyn_model::advise::{AddKind, Candidate};
use std::path::PathBuf;

fn example(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/advise")
        .join(name);
    std::fs::read_to_string(path).expect("example")
}

fn lowering(src: &str) -> (Lowering, Vec<Candidate>) {
    let m = pipedyn_model::parse(src, "m.toml").expect("valid");
    let c = m.advise.as_ref().expect("[advise]").candidates.clone();
    (Lowering::new(m, src, "m.toml", &c), c)
}

#[test]
fn composed_model_equals_the_parsed_file() {
    for name in ["pump_detuned.toml", "overstressed.toml"] {
        let src = example(name);
        let (low, cands) = lowering(&src);
        assert!(cands.len() >= 2, "{name}: {} candidates", cands.len());
        // every single candidate, every pair in both orders of choice, and all of them
        let mut sets: Vec<Vec<Candidate>> = cands.iter().map(|c| vec![*c]).collect();
        for (i, a) in cands.iter().enumerate() {
            for b in &cands[i + 1..] {
                sets.push(vec![*a, *b]);
                sets.push(vec![*b, *a]);
            }
        }
        sets.push(cands.iter().rev().copied().collect());
        for set in sets {
            let s = sorted(&set);
            let composed = low.model(&s).expect("rests, guides, stops compose");
            let mut parsed =
                pipedyn_model::parse(&with_additions(&src, &s), "m.toml").expect("valid");
            assert!(composed.advise.is_none());
            parsed.advise = None;
            assert_eq!(
                format!("{composed:?}"),
                format!("{parsed:?}"),
                "{name}: {s:?}"
            );
        }
    }
}

#[test]
fn a_spring_hanger_is_not_composed() {
    let src = example("overstressed.toml")
        .replace("kinds = [\"rest\"]", "kinds = [\"rest\", \"hanger\"]");
    let (low, cands) = lowering(&src);
    let hanger = cands
        .iter()
        .find(|c| c.kind == AddKind::Hanger)
        .expect("a hanger candidate");
    let rest = cands
        .iter()
        .find(|c| c.kind == AddKind::Rest)
        .expect("rest");
    assert!(low.model(&[*rest]).is_some());
    // the hanger changes the hangers to design: its sets are parsed in full
    assert!(low.model(&sorted(&[*rest, *hanger])).is_none());
}

#[test]
fn composed_advice_equals_the_advice_from_parsed_files() {
    for (name, edit) in [
        ("pump_detuned.toml", None),
        ("overstressed.toml", None),
        (
            "overstressed.toml",
            Some(("[advise]\n", "[advise]\nmargin = 2.5\n")),
        ),
    ] {
        let mut src = example(name);
        if let Some((a, b)) = edit {
            src = src.replace(a, b);
        }
        let fast = advise_with(
            &src,
            name,
            Options {
                compose: true,
                bounds: false,
            },
        )
        .expect("advice");
        let full = advise_with(
            &src,
            name,
            Options {
                compose: false,
                bounds: false,
            },
        )
        .expect("advice");
        assert_eq!(fast.initial, full.initial, "{name}");
        assert_eq!(fast.best.eval, full.best.eval, "{name}");
        assert_eq!(fast.modified_source, full.modified_source, "{name}");
        assert_eq!(fast.evaluations, full.evaluations, "{name}");
        let keys = |a: &pipedyn_advise::Advice| {
            a.alternatives
                .iter()
                .map(|s| {
                    s.additions
                        .iter()
                        .map(|x| (x.candidate.node, x.candidate.kind))
                        .collect::<Vec<_>>()
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(keys(&fast), keys(&full), "{name}");
    }
}
