//! The advice as text: the goals as given, the best solution with what each addition fixed,
//! the alternatives, or — when no set meets the goals — which goals stay violated and the
//! best partial result.

use crate::{Advice, Evaluation, Goal, Solution, Stop};
use std::fmt::Write;

fn goal_lines(out: &mut String, e: &Evaluation, indent: &str) {
    for g in e
        .goals
        .iter()
        .filter(|g| g.goal != Goal::Solved || g.violation > 0.0)
    {
        let mark = if g.violation > 0.0 { "FAIL" } else { "ok  " };
        let _ = writeln!(out, "{indent}{mark} {}: {}", g.goal.name(), g.detail);
    }
}

fn solution(out: &mut String, s: &Solution) {
    for a in &s.additions {
        let c = a.candidate;
        let _ = writeln!(
            out,
            "  + {} at node {} (cost {})",
            c.kind.name(),
            c.node,
            c.cost
        );
        if a.effects.is_empty() {
            let _ = writeln!(out, "      (needed together with the others)");
        }
        for e in &a.effects {
            let _ = writeln!(
                out,
                "      {}: {} → {}",
                e.goal.name(),
                e.before.detail,
                e.after.detail
            );
        }
    }
}

fn names(s: &Solution) -> String {
    s.additions
        .iter()
        .map(|a| format!("{} at {}", a.candidate.kind.name(), a.candidate.node))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The advice for the terminal.
pub fn text(a: &Advice) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "Design advice");
    let _ = writeln!(out, "Goals of the model as given:");
    goal_lines(&mut out, &a.initial, "  ");
    if a.initial.passed() {
        let _ = writeln!(
            out,
            "Every goal is already met: no support needs to be added."
        );
    } else if let Some(stop) = a.stop {
        let why = match stop {
            Stop::NoImprovement => {
                "no further candidate (or pair of candidates) lowers the violation"
            }
            Stop::MaxAdditions => "max_additions supports were added",
            Stop::NoCandidates => "every candidate is used",
        };
        let _ = writeln!(
            out,
            "INFEASIBLE — no set of the candidates meets every goal ({why})."
        );
        for g in a.best.eval.goals.iter().filter(|g| g.violation > 0.0) {
            let worse = a
                .initial
                .get(&g.goal)
                .is_some_and(|i| g.violation > i.violation + 1e-9);
            let _ = writeln!(
                out,
                "  goal not met: {}: {}{}",
                g.goal.name(),
                g.detail,
                if worse {
                    match g.goal {
                        Goal::Code(pipedyn_codes::Category::Expansion) => " — made worse by the additions: a new restraint stiffens the thermal path",
                        _ => " — made worse by the additions",
                    }
                } else {
                    ""
                }
            );
        }
        for c in &a.conflicts {
            let _ = writeln!(
                out,
                "  {} at {} would meet the {} ({}) but breaks the {}: {}{}",
                c.candidate.kind.name(),
                c.candidate.node,
                c.fixes.goal.name(),
                c.fixes.detail,
                c.breaks.goal.name(),
                c.breaks.detail,
                if c.breaks.goal == Goal::Code(pipedyn_codes::Category::Expansion) {
                    " (the new restraint stiffens the thermal path)"
                } else {
                    ""
                }
            );
        }
        if a.best.additions.is_empty() {
            let _ = writeln!(
                out,
                "Best partial result: the model as given (no candidate lowers the violation)."
            );
        } else {
            let _ = writeln!(
                out,
                "Best partial result (cost {}): {}",
                a.best.cost,
                names(&a.best)
            );
        }
        solution(&mut out, &a.best);
    } else {
        let _ = writeln!(
            out,
            "Best solution (cost {}): {}",
            a.best.cost,
            names(&a.best)
        );
        solution(&mut out, &a.best);
        let _ = writeln!(out, "Goals with it:");
        goal_lines(&mut out, &a.best.eval, "  ");
        for (i, s) in a.alternatives.iter().enumerate() {
            let _ = writeln!(out, "Alternative {} (cost {}): {}", i + 1, s.cost, names(s));
        }
    }
    let _ = writeln!(
        out,
        "Search: {} candidate sets in {:.2} s ({:.1} per second; {} model evaluations in full, {} without the modal analyses as bounds), {:.2} s in all",
        a.sets,
        a.eval_seconds,
        a.sets as f64 / a.eval_seconds.max(1e-9),
        a.evaluations,
        a.bound_evaluations,
        a.seconds
    );
    out
}
