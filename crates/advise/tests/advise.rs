//! The advisor on the bundled failing examples and variants of them: a feasible fix, an
//! infeasible goal reported as such, the margin option, and the same answer on 1 and 2
//! threads. Every number compared is the advisor's own output checked against a full,
//! independent run of the modified file (`pipedyn_engine::run`), not a stored result.

use pipedyn_advise::{advise, Goal};
use std::path::PathBuf;

fn example(name: &str) -> (String, String) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/advise")
        .join(name);
    let src = std::fs::read_to_string(&path).expect("example");
    (src, path.display().to_string())
}

/// The full run of a modified file: does it pass?
fn passes(src: &str) -> bool {
    let m = pipedyn_model::parse(src, "advised.toml").expect("the modified file validates");
    pipedyn_engine::run(&m, &pipedyn_engine::RunOptions::default()).passed()
}

fn nodes(a: &pipedyn_advise::Solution) -> Vec<u32> {
    let mut n: Vec<u32> = a.additions.iter().map(|x| x.candidate.node).collect();
    n.sort_unstable();
    n
}

#[test]
fn overstressed_line_gets_rests_next_to_the_hand_fix() {
    let (src, file) = example("overstressed.toml");
    assert!(!passes(&src), "the example fails as given");
    let a = advise(&src, &file).expect("advice");
    assert!(a.feasible(), "{}", pipedyn_advise::report::text(&a));
    assert!(!a.best.additions.is_empty());
    // the hand fix (examples/overstressed_fixed.toml) has rests at 20 and 30; the file's
    // nodes are 10, 20, 30, 40 so "within one node" is: every addition at 20 or 30
    for n in nodes(&a.best) {
        assert!(n == 20 || n == 30, "rest at {n}");
    }
    assert!(
        passes(&a.modified_source),
        "the modified model passes in full"
    );
    // the user's comments are kept
    for l in src.lines().filter(|l| l.trim_start().starts_with('#')) {
        assert!(a.modified_source.contains(l), "comment lost: {l}");
    }
    // the first addition's effect names the sustained ratio it fixed
    let text = pipedyn_advise::report::text(&a);
    assert!(text.contains("sustained ratio"), "{text}");
}

/// The water-hammer line without its line stop: SUS + the surge time history fails the
/// occasional allowable (B31.3 para. 302.3.6(a)); one line stop on the rack (cost 2, cheaper
/// than a snubber, and a snubber acts laterally where the surge pushes axially) brings it
/// within, and the modified file passes a full run, its occasional ratio the advisor's.
#[test]
fn water_hammer_line_gets_a_line_stop_within_the_occasional_allowable() {
    let (src, file) = example("water_hammer.toml");
    let occasional = |src: &str| {
        let m = pipedyn_model::parse(src, "w.toml").expect("valid");
        let o = pipedyn_engine::run(&m, &pipedyn_engine::RunOptions::default());
        match &o.code_check {
            Some(pipedyn_engine::CodeOutcome::Checked { check, .. }) => {
                check
                    .verdict
                    .worst
                    .iter()
                    .find(|w| w.category == pipedyn_codes::Category::Occasional)
                    .expect("occasional checks")
                    .worst
                    .ratio
            }
            _ => panic!("the code check ran"),
        }
    };
    let before = occasional(&src);
    assert!(
        before > 1.5,
        "the surge overstresses the line as given: {before}"
    );
    assert!(!passes(&src));
    let a = advise(&src, &file).expect("advice");
    assert!(a.feasible(), "{}", pipedyn_advise::report::text(&a));
    assert_eq!(
        a.best.additions.len(),
        1,
        "{}",
        pipedyn_advise::report::text(&a)
    );
    let add = &a.best.additions[0];
    assert_eq!(add.candidate.kind, pipedyn_model::advise::AddKind::LineStop);
    assert!((30..=60).contains(&add.candidate.node));
    let occ = add
        .effects
        .iter()
        .find(|e| e.goal == Goal::Code(pipedyn_codes::Category::Occasional))
        .expect("the addition names the occasional ratio it fixed");
    assert!(occ.before.violation > 0.0 && occ.after.violation <= 0.0);
    assert!(
        passes(&a.modified_source),
        "the modified model passes in full"
    );
    let after = occasional(&a.modified_source);
    assert!(after <= 1.0, "{after}");
}

#[test]
fn impossible_ratio_is_reported_infeasible_with_the_best_partial_result() {
    let (src, file) = example("overstressed.toml");
    // no set of rests brings every stress to 2 % of its allowable: pressure alone is more
    let src = src.replace("[advise]\n", "[advise]\nmax_ratio = 0.02\n");
    let a = advise(&src, &file).expect("advice");
    assert!(!a.feasible());
    assert!(!a.best.eval.passed());
    let text = pipedyn_advise::report::text(&a);
    assert!(text.contains("INFEASIBLE"), "{text}");
    assert!(text.contains("goal not met"), "{text}");
    assert!(text.contains("Best partial result"), "{text}");
}

#[test]
fn margin_holds_every_ratio_below_its_reciprocal() {
    let (src, file) = example("overstressed.toml");
    let plain = advise(&src, &file).expect("advice");
    let src_m = src.replace("[advise]\n", "[advise]\nmargin = 1.5\n");
    let a = advise(&src_m, &file).expect("advice");
    assert!(a.feasible(), "{}", pipedyn_advise::report::text(&a));
    for g in &a.best.eval.goals {
        if let Goal::Code(_) = g.goal {
            // v = ratio / (1/1.5) − 1 ≤ 0  ⇔  ratio ≤ 0.667
            assert!(g.violation <= 0.0, "{}", g.detail);
        }
    }
    // a stricter goal never costs less
    assert!(a.best.cost >= plain.best.cost - 1e-12);
    // margin 2.5 (ratios ≤ 0.4): the best two rests leave the sustained ratio at 0.48
    // (the hand fix's), so the goal is out of reach and reported as such
    let strict = src.replace("[advise]\n", "[advise]\nmargin = 2.5\n");
    let s = advise(&strict, &file).expect("advice");
    assert!(!s.feasible());
    let sus = s
        .best
        .eval
        .get(&Goal::Code(pipedyn_codes::Category::Sustained))
        .expect("sustained goal");
    assert!(
        sus.violation > 0.0 && sus.detail.contains("(limit 0.400)"),
        "{}",
        sus.detail
    );
}

#[test]
fn same_answer_on_one_and_two_threads() {
    let (src, file) = example("pump_detuned.toml");
    let on = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .expect("pool")
            .install(|| advise(&src, &file).expect("advice"))
    };
    let (a, b) = (on(1), on(2));
    let strip = |t: String| {
        t.lines()
            .filter(|l| !l.starts_with("Search:"))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(
        strip(pipedyn_advise::report::text(&a)),
        strip(pipedyn_advise::report::text(&b))
    );
    assert_eq!(a.modified_source, b.modified_source);
    assert_eq!(a.evaluations, b.evaluations);
    assert_eq!(a.bound_evaluations, b.bound_evaluations);
}

#[test]
fn pump_line_is_detuned_from_running_speed() {
    let (src, file) = example("pump_detuned.toml");
    assert!(
        !passes_screening(&src),
        "a mode sits in a separation band as given"
    );
    let a = advise(&src, &file).expect("advice");
    assert!(a.feasible(), "{}", pipedyn_advise::report::text(&a));
    assert!(passes_screening(&a.modified_source));
    let sep = a
        .best
        .additions
        .iter()
        .flat_map(|x| &x.effects)
        .any(|e| matches!(e.goal, Goal::Separation(_)));
    assert!(sep, "{}", pipedyn_advise::report::text(&a));
}

/// No mode of the full run within the separation band of any excitation.
fn passes_screening(src: &str) -> bool {
    let m = pipedyn_model::parse(src, "p.toml").expect("valid");
    let o = pipedyn_engine::run(&m, &pipedyn_engine::RunOptions::default());
    !o.screening.is_empty()
        && o.screening
            .iter()
            .all(|s| s.rows.iter().all(|r| r.modes.is_empty()))
}

#[test]
fn a_fix_that_breaks_the_expansion_check_is_reported_not_taken() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/expansion_conflict.toml");
    let src = std::fs::read_to_string(&path).expect("model");
    let a = advise(&src, "expansion_conflict.toml").expect("advice");
    assert!(!a.feasible());
    // nothing is added: the line stop would trade a met goal (expansion) for the limit
    assert!(a.best.additions.is_empty());
    let c = a.conflicts.first().expect("the conflict is reported");
    assert_eq!(
        (c.candidate.node, c.candidate.kind),
        (20, pipedyn_model::advise::AddKind::LineStop)
    );
    assert_eq!(c.fixes.goal, Goal::Displacement(30));
    assert_eq!(
        c.breaks.goal,
        Goal::Code(pipedyn_codes::Category::Expansion)
    );
    assert!(c.breaks.violation > 0.0 && c.fixes.violation <= 0.0);
    let text = pipedyn_advise::report::text(&a);
    assert!(text.contains("stiffens the thermal path"), "{text}");
}

#[test]
fn an_excitation_above_the_modes_found_is_not_verified() {
    // the pump line with its modes cut at 30 Hz: the 2x band (to 59.2 Hz) is above them
    let (src, file) = example("pump_detuned.toml");
    let src = src.replace("cutoff = \"80 Hz\"", "cutoff = \"30 Hz\"");
    let a = advise(&src, &file).expect("advice");
    assert!(!a.feasible());
    let g = a
        .best
        .eval
        .goals
        .iter()
        .find(|g| matches!(g.goal, Goal::Separation(_)))
        .expect("separation goal");
    assert!(
        g.violation > 0.0 && g.detail.contains("not verified"),
        "{}",
        g.detail
    );
}

#[test]
fn spring_hangers_are_candidates_designed_in_every_evaluation() {
    let (src, file) = example("overstressed.toml");
    // hangers made cheaper than rests: the advice takes hangers where rests fixed it
    let src = src
        .replace("kinds = [\"rest\"]", "kinds = [\"rest\", \"hanger\"]")
        .replace("[advise]\n", "[advise]\ncost = { hanger = 0.5 }\n");
    let a = advise(&src, &file).expect("advice");
    assert!(a.feasible(), "{}", pipedyn_advise::report::text(&a));
    assert!(
        a.best
            .additions
            .iter()
            .all(|x| x.candidate.kind == pipedyn_model::advise::AddKind::Hanger),
        "{}",
        pipedyn_advise::report::text(&a)
    );
    assert!(a.modified_source.contains("type = \"hanger\""));
    // the modified file designs its hangers and passes in full
    let m = pipedyn_model::parse(&a.modified_source, "advised.toml").expect("valid");
    let out = pipedyn_engine::run(&m, &pipedyn_engine::RunOptions::default());
    assert!(out.passed());
    let h = out
        .hangers
        .as_ref()
        .expect("hangers")
        .as_ref()
        .expect("designed");
    assert_eq!(h.hangers.len(), a.best.additions.len());
    assert!(h.hangers.iter().all(|x| x.hot_load.unwrap() > 0.0));
}

#[test]
fn no_hanger_candidate_beside_a_rest() {
    let (src, _) = example("overstressed.toml");
    let src = src
        .replace("kinds = [\"rest\"]", "kinds = [\"hanger\"]")
        .replace(
            "[[support]]\nnode = 40\n",
            "[[support]]\nnode = 20\ntype = \"rest\"\n\n[[support]]\nnode = 40\n",
        );
    let m = pipedyn_model::parse(&src, "m.toml").expect("valid");
    let s = m.advise.as_ref().unwrap();
    assert!(!s.candidates.is_empty());
    assert!(
        s.candidates.iter().all(|c| c.node != 20),
        "{:?}",
        s.candidates
    );
    assert!(s
        .candidates
        .iter()
        .all(|c| c.kind == pipedyn_model::advise::AddKind::Hanger && c.cost == 4.0));
}
