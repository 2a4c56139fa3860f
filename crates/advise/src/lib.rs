//! # pipedyn-advise
//!
//! The design advisor (issue 14): given a model with an `[advise]` section (candidate
//! locations, support kinds with costs, goals), find the cheapest set of added supports
//! that makes every code-check category pass (with the margin asked for), moves every mode
//! out of the separation band of every `[[excitation]]`, and meets the optional minimum
//! first frequency and displacement limits. Each candidate set is evaluated by running its
//! modified model in memory ([`evaluator`]), composed from the model as given and the
//! candidates lowered once ([`lowering`]); the search is greedy with look-ahead and
//! pruning ([`search`]); the result says what each addition fixed ([`report`]). The input
//! format and the limits are in `docs/advisor.md`.

pub mod evaluator;
pub mod goals;
pub mod insert;
pub mod lowering;
pub mod report;
pub mod search;

pub use goals::{Evaluation, Goal, GoalValue};
pub use search::Stop;

use evaluator::Evaluator;
use pipedyn_model::advise::Candidate;
use std::time::Instant;

/// Why no advice could be given.
#[derive(Debug, thiserror::Error)]
pub enum AdviseError {
    #[error(transparent)]
    Model(#[from] pipedyn_model::ModelError),
    #[error("{file}: the model has no [advise] section (see docs/advisor.md)")]
    NoAdviseSection { file: String },
}

/// What one addition did, goal by goal (only the goals it changed that were, or became,
/// violated).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Effect {
    pub goal: Goal,
    pub before: GoalValue,
    pub after: GoalValue,
}

/// One added support with its effects (measured against the set without it, in the order
/// of the search).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Addition {
    pub candidate: Candidate,
    pub effects: Vec<Effect>,
}

/// A set of additions with the goals it reaches.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Solution {
    pub additions: Vec<Addition>,
    pub cost: f64,
    pub eval: Evaluation,
}

/// A single addition that meets a goal the best result leaves unmet but breaks another
/// goal that the model as given meets (e.g. a line stop that raises the first frequency but
/// blocks the thermal growth: the expansion ratio).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Conflict {
    pub candidate: Candidate,
    pub fixes: GoalValue,
    pub breaks: GoalValue,
}

/// The advisor's answer.
#[derive(Debug, Clone)]
pub struct Advice {
    /// The goals of the model as given.
    pub initial: Evaluation,
    /// The cheapest set found that meets every goal, or the best partial result.
    pub best: Solution,
    /// `None` when `best` meets every goal; else why the search stopped.
    pub stop: Option<Stop>,
    /// Other feasible sets, by cost.
    pub alternatives: Vec<Solution>,
    /// When the goals cannot be met: the single additions that would meet an unmet goal but
    /// break another.
    pub conflicts: Vec<Conflict>,
    /// The user's file with `best`'s additions inserted.
    pub modified_source: String,
    /// Model runs made in full (distinct candidate sets).
    pub evaluations: usize,
    /// Runs without the modal analyses made for bounds (sets not run in full, or run in
    /// full after their bound).
    pub bound_evaluations: usize,
    /// Distinct candidate sets evaluated (in full or as a bound).
    pub sets: usize,
    /// Wall time of those runs, s.
    pub eval_seconds: f64,
    /// Wall time of the whole search, s.
    pub seconds: f64,
    /// Thread seconds of the evaluations per step (model, engine steps, goals), summed.
    pub split: evaluator::Split,
}

impl Advice {
    pub fn feasible(&self) -> bool {
        self.stop.is_none()
    }
}

/// How the candidate sets are evaluated.
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// Compose each modified model from the base model and the candidates lowered once
    /// ([`lowering`]); `false`: parse the modified file text of every set (the reference
    /// the composed models are tested against).
    pub compose: bool,
    /// Let the search run a set without its modal analyses first and in full only when
    /// that bound could change its choice (`crate::search`, `evaluator::Evaluator::bounds`);
    /// `false`: every set in full (the reference the bounded search is tested against).
    pub bounds: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            compose: true,
            bounds: true,
        }
    }
}

/// Advise on the model file text `source` (named `file` in messages).
pub fn advise(source: &str, file: &str) -> Result<Advice, AdviseError> {
    advise_with(source, file, Options::default())
}

/// [`advise`] with evaluation options.
pub fn advise_with(source: &str, file: &str, options: Options) -> Result<Advice, AdviseError> {
    let started = Instant::now();
    let model = pipedyn_model::parse(source, file)?;
    let settings = model
        .advise
        .clone()
        .ok_or_else(|| AdviseError::NoAdviseSection {
            file: file.to_string(),
        })?;
    let candidates = if options.compose {
        settings.candidates.as_slice()
    } else {
        &[]
    };
    let mut ev = Evaluator::new(model, source, file, &settings, candidates, options.bounds);
    let initial = ev.one(&[]);
    let (best, alts) = search::search(&mut ev);
    let stop = best.stop;
    let best_solution = explain(&mut ev, &best.additions);
    let alternatives = alts
        .iter()
        .map(|a| explain(&mut ev, &a.additions))
        .collect();
    let conflicts = if stop.is_some() {
        conflicts(&mut ev, &initial, &best.eval)
    } else {
        Vec::new()
    };
    Ok(Advice {
        conflicts,
        initial,
        modified_source: ev.text(&best.additions),
        best: best_solution,
        stop,
        alternatives,
        evaluations: ev.runs,
        bound_evaluations: ev.bound_runs,
        sets: ev.sets(),
        eval_seconds: ev.seconds,
        split: ev.split,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// Single candidates that meet a goal `unmet` leaves violated while breaking a goal the
/// model as given meets (the singles were evaluated by the search's first step: cached).
fn conflicts(ev: &mut Evaluator, initial: &Evaluation, unmet: &Evaluation) -> Vec<Conflict> {
    let all = ev.settings.candidates.clone();
    let sets: Vec<Vec<Candidate>> = all.iter().map(|c| vec![*c]).collect();
    let evals = ev.many(&sets);
    let mut out = Vec::new();
    for (c, e) in all.iter().zip(&evals) {
        let fixes = unmet
            .goals
            .iter()
            .filter(|g| g.violation > 0.0)
            .find_map(|g| e.get(&g.goal).filter(|x| x.violation <= 0.0));
        let breaks = e.goals.iter().find(|g| {
            g.violation > 0.0 && initial.get(&g.goal).is_some_and(|i| i.violation <= 0.0)
        });
        if let (Some(f), Some(b)) = (fixes, breaks) {
            out.push(Conflict {
                candidate: *c,
                fixes: f.clone(),
                breaks: b.clone(),
            });
        }
    }
    out
}

/// The effect of each addition against the set of those before it.
fn explain(ev: &mut Evaluator, additions: &[Candidate]) -> Solution {
    let prefixes: Vec<Vec<Candidate>> = (0..=additions.len())
        .map(|k| additions[..k].to_vec())
        .collect();
    let evals = ev.many(&prefixes);
    let mut out = Vec::new();
    for (k, c) in additions.iter().enumerate() {
        let (b, a) = (&evals[k], &evals[k + 1]);
        let effects = a
            .goals
            .iter()
            .filter_map(|after| {
                let before = b.get(&after.goal)?;
                let changed = (after.violation - before.violation).abs() > 1e-6;
                let relevant = before.violation > 0.0 || after.violation > 0.0;
                (changed && relevant).then(|| Effect {
                    goal: after.goal.clone(),
                    before: before.clone(),
                    after: after.clone(),
                })
            })
            .collect();
        out.push(Addition {
            candidate: *c,
            effects,
        });
    }
    Solution {
        additions: out,
        // + 0.0: the empty sum is −0.0
        cost: additions.iter().map(|c| c.cost).sum::<f64>() + 0.0,
        eval: evals[additions.len()].clone(),
    }
}
