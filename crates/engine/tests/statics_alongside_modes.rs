//! The joint static solve runs on a worker of the thread pool alongside the dynamic
//! analyses when a model asks for both (`pipedyn_engine::run`). It must change nothing but
//! the wall time: every result, the code check and the order of the analyses and of the
//! timing lines are those of runs that solve each part on the calling thread (the same
//! model with only its static analyses selected, and each dynamic analysis alone), and the
//! code check is the one `code::run` makes from those analyses with its load cases solved
//! on their own. `examples/pump_discharge.toml` (two static analyses and the modes, no code
//! check) and `examples/seismic_rs.toml` (static analyses, modes and a response spectrum,
//! the B31.3 check, whose load cases join the joint solve). Exact equality of the `Debug`
//! text of every result, wall times left out: no solve reads another's.

use pipedyn_engine::{code, run, AnalysisResult, RunOptions};
use std::path::PathBuf;

fn model(name: &str) -> pipedyn_model::Model {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name);
    let src = std::fs::read_to_string(&path).expect("example");
    pipedyn_model::parse(&src, name).expect("valid")
}

fn only(names: &[&str]) -> RunOptions {
    RunOptions {
        analyses: Some(names.iter().map(|n| n.to_string()).collect()),
        ..RunOptions::default()
    }
}

#[test]
fn statics_solved_alongside_the_modes_equal_statics_solved_first() {
    same_as_statics_first("pump_discharge.toml");
}

#[test]
fn with_a_spectrum_and_the_code_check_cases_too() {
    same_as_statics_first("seismic_rs.toml");
}

/// `Debug` text without the wall times a result carries (`seconds: 0.0123`).
fn text(v: &impl std::fmt::Debug) -> String {
    let s = format!("{v:?}");
    let mut out = String::with_capacity(s.len());
    let mut rest = s.as_str();
    while let Some(k) = rest.find("seconds: ") {
        let start = k + "seconds: ".len();
        out.push_str(&rest[..start]);
        let len = rest[start..]
            .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | 'e' | '-')))
            .unwrap_or(rest.len() - start);
        out.push('_');
        rest = &rest[start + len..];
    }
    out.push_str(rest);
    out
}

fn same_as_statics_first(name: &str) {
    let m = model(name);
    let statics: Vec<&str> = m
        .analyses
        .iter()
        .filter(|a| matches!(a, pipedyn_model::AnalysisRequest::Static { .. }))
        .map(|a| a.name())
        .collect();
    let dynamic: Vec<&str> = m
        .analyses
        .iter()
        .filter(|a| !matches!(a, pipedyn_model::AnalysisRequest::Static { .. }))
        .map(|a| a.name())
        .collect();
    assert!(
        statics.len() >= 2 && !dynamic.is_empty(),
        "{statics:?} {dynamic:?}"
    );

    let all = run(&m, &RunOptions::default());
    let first = run(&m, &only(&statics));

    let joint: Vec<&String> = all
        .timings
        .iter()
        .map(|(n, _)| n)
        .filter(|n| n.starts_with("static load cases"))
        .collect();
    assert_eq!(joint.len(), 1, "{:?}", all.timings);
    assert!(
        joint[0].ends_with("alongside the dynamic analyses)"),
        "{joint:?}"
    );
    assert!(
        first
            .timings
            .iter()
            .any(|(n, _)| n.starts_with("static load cases") && !n.contains("alongside")),
        "{:?}",
        first.timings
    );
    // the timing lines in the order of a sequential run: the joint solve, then every
    // analysis in the model's order
    let names: Vec<&str> = all.timings.iter().map(|(n, _)| n.as_str()).collect();
    let mut expected = vec![joint[0].as_str()];
    let lines: Vec<String> = m
        .analyses
        .iter()
        .map(|a| format!("analysis '{}'", a.name()))
        .collect();
    expected.extend(lines.iter().map(String::as_str));
    if m.code.is_some() {
        expected.push("code check");
    }
    assert_eq!(names, expected);

    let names: Vec<&str> = all.analyses.iter().map(|a| a.name.as_str()).collect();
    let declared: Vec<&str> = m.analyses.iter().map(|a| a.name()).collect();
    assert_eq!(names, declared);
    for a in &all.analyses {
        let alone;
        let reference = match a.result.as_ref().expect("solved") {
            AnalysisResult::Static(_) => &first,
            _ => {
                alone = run(&m, &only(&[a.name.as_str()]));
                &alone
            }
        };
        let b = reference
            .analyses
            .iter()
            .find(|b| b.name == a.name)
            .expect("in the reference run");
        assert_eq!(text(&a.result), text(&b.result), "{}", a.name);
    }
    assert_eq!(m.code.is_some(), all.code_check.is_some());
    if m.code.is_some() {
        let separate = code::run(&m, &all.analyses, &[], None);
        assert_eq!(text(&all.code_check), text(&Some(separate)));
    }
}
