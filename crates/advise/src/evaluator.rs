//! One evaluation of a candidate set: the modified model — the base model with the
//! additions' lowered supports appended ([`crate::lowering`], equal to parsing the user's
//! file with the additions inserted, [`crate::insert::with_additions`]; a set with an
//! addition that does not compose is parsed in full) — run in memory by
//! `pipedyn_engine::run`; then every goal measured ([`crate::goals::evaluate`]).
//!
//! Results are cached by the set (sorted by node, then kind); the sets of one search step
//! are evaluated in parallel with rayon and returned in input order, so the search sees the
//! same numbers in the same order on any number of threads. The time of every step of the
//! runs is summed per step ([`Evaluator::split`], thread seconds).
//!
//! Bounds ([`Evaluator::bounds`]): for a model whose analyses are static and modal only
//! (and whose set has no nonlinear support), a set can first be run without its modal
//! analyses — the static analyses and the code check, solved exactly as in the full run
//! (the engine's joint static solve takes the same load cases; the code check reads the
//! static analyses only) — and measured on the goals that do not need modes
//! ([`goals::evaluate_without_modes`]). Those goals are a subset of the full evaluation's,
//! with the same values (the `Solved` goal of the full run can only be larger: it also
//! counts the modal analyses), so the bound's worst and total violation are lower bounds
//! of the full evaluation's: the search ([`crate::search`]) runs in full only the sets
//! whose bound could still beat the best full evaluation.

use crate::goals::{self, Evaluation};
use crate::insert::with_additions;
use crate::lowering::Lowering;
use pipedyn_engine::AnalysisResult;
use pipedyn_model::advise::{AddKind, AdviseSettings, Candidate};
use pipedyn_model::{AnalysisRequest, Model};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::time::Instant;

/// A set's cache key: (node, kind), sorted.
pub type Key = Vec<(u32, AddKind)>;

pub fn key(set: &[Candidate]) -> Key {
    let mut k: Key = set.iter().map(|c| (c.node, c.kind)).collect();
    k.sort_unstable();
    k
}

/// The set sorted as it is written into the file.
pub fn sorted(set: &[Candidate]) -> Vec<Candidate> {
    let mut s = set.to_vec();
    s.sort_by_key(|c| (c.node, c.kind));
    s
}

/// Where the time of the evaluations went: step name → thread seconds, summed.
pub type Split = BTreeMap<String, f64>;

/// One run: the evaluation, whether it is a bound, and the thread seconds of its steps.
type Run = (Evaluation, bool, Vec<(String, f64)>);

pub struct Evaluator<'a> {
    pub source: &'a str,
    pub file: &'a str,
    pub settings: &'a AdviseSettings,
    lowering: Lowering,
    cache: BTreeMap<Key, Evaluation>,
    /// Bounds of sets not (yet) run in full ([`Evaluator::bounds`]).
    bound_cache: BTreeMap<Key, Evaluation>,
    /// The model's analyses allow bounds (static and modal ones only, at least one modal).
    bounded: bool,
    /// Names of the model's static analyses (the analyses of a bound run).
    static_names: Vec<String>,
    /// Model runs made in full (cache misses).
    pub runs: usize,
    /// Bound runs made (without the modal analyses).
    pub bound_runs: usize,
    /// Wall time of those runs, s.
    pub seconds: f64,
    /// Thread seconds of the runs per step.
    pub split: Split,
}

impl<'a> Evaluator<'a> {
    /// `base` is `source` parsed; `compose` are the candidates lowered here (one parse
    /// each) to compose the sets' models from (the others' sets are parsed in full).
    pub fn new(
        base: Model,
        source: &'a str,
        file: &'a str,
        settings: &'a AdviseSettings,
        compose: &[Candidate],
        use_bounds: bool,
    ) -> Self {
        let started = Instant::now();
        let modal = |r: &AnalysisRequest| matches!(r, AnalysisRequest::Modal { .. });
        let stat = |r: &AnalysisRequest| matches!(r, AnalysisRequest::Static { .. });
        let bounded = use_bounds
            && base.analyses.iter().all(|r| modal(r) || stat(r))
            && base.analyses.iter().any(modal);
        let static_names: Vec<String> = base
            .analyses
            .iter()
            .filter(|r| stat(r))
            .map(|r| r.name().to_string())
            .collect();
        // the bound run selects the static analyses by name
        let bounded = bounded
            && !base
                .analyses
                .iter()
                .any(|r| modal(r) && static_names.iter().any(|n| n == r.name()));
        let lowering = Lowering::new(base, source, file, compose);
        let mut split = Split::new();
        split.insert(
            "lowering the candidates (one parse each)".into(),
            started.elapsed().as_secs_f64(),
        );
        Evaluator {
            source,
            file,
            settings,
            lowering,
            cache: BTreeMap::new(),
            bound_cache: BTreeMap::new(),
            bounded,
            static_names,
            runs: 0,
            bound_runs: 0,
            seconds: 0.0,
            split,
        }
    }

    /// The modified file text of a set.
    pub fn text(&self, set: &[Candidate]) -> String {
        with_additions(self.source, &sorted(set))
    }

    /// The modified model of a set: composed, or parsed from the modified text.
    pub fn model(&self, set: &[Candidate]) -> Result<Model, pipedyn_model::ModelError> {
        match self.lowering.model(&sorted(set)) {
            Some(m) => Ok(m),
            None => pipedyn_model::parse(&self.text(set), self.file),
        }
    }

    /// Run a set: in full, or (`bound`, when the set's model allows it) without its modal
    /// analyses. Returns the evaluation, whether it is a bound, and the time split.
    fn run(&self, set: &[Candidate], bound: bool) -> Run {
        let started = Instant::now();
        let model = self.model(set);
        let mut split = vec![("model (composed or parsed)".to_string(), elapsed(started))];
        let mut is_bound = false;
        let eval = match model {
            Ok(model) => {
                let t = Instant::now();
                // nonlinear supports: the dynamic analyses start from a static support
                // state, so the static part is not run apart
                is_bound = bound && self.bounded && model.structure.nonlinear_supports.is_empty();
                let options = pipedyn_engine::RunOptions {
                    analyses: is_bound.then(|| self.static_names.clone()),
                    code_check: true,
                };
                let outcome = pipedyn_engine::run(&model, &options);
                let step = if is_bound {
                    "engine run without the modal analyses (bounds)"
                } else {
                    "engine run"
                };
                split.push((step.into(), elapsed(t)));
                for (name, s) in &outcome.timings {
                    split.push((format!("  {name}"), *s));
                }
                for a in &outcome.analyses {
                    if let Ok(AnalysisResult::Modal(m)) = &a.result {
                        let name = format!("    of which eigen solve ('{}')", a.name);
                        split.push((name, m.check.seconds));
                    }
                }
                let t = Instant::now();
                let e = if is_bound {
                    goals::evaluate_without_modes(&model, self.settings, &outcome)
                } else {
                    goals::evaluate(&model, self.settings, &outcome)
                };
                split.push(("goals".into(), elapsed(t)));
                e
            }
            Err(e) => Evaluation::failed(format!("the modified model is invalid: {e}")),
        };
        (eval, is_bound, split)
    }

    /// Distinct sets evaluated, in full or as bounds.
    pub fn sets(&self) -> usize {
        self.cache.len() + self.bound_cache.len()
    }

    /// True if the search may use bounds ([`Evaluator::bounds`]).
    pub fn bounded(&self) -> bool {
        self.bounded
    }

    /// For every set, its full evaluation if it is known, else a bound: an evaluation of
    /// the goals that need no modes, on a run without the modal analyses (see the module
    /// documentation; a set whose model does not allow it is run in full). Every goal of a
    /// bound is a goal of the full evaluation with the same value, except `Solved`, which
    /// the full evaluation can only raise; so `worst()` (a maximum over more goals) and
    /// `total()` (a sum of more non-negative terms, and rounding is monotone:
    /// a ≤ b ⇒ fl(a + c) ≤ fl(b + c); IEEE 754-2019, sec. 4.3) of a bound are lower bounds of
    /// the full evaluation's, and a bound that does not pass means a full evaluation that
    /// does not pass.
    pub fn bounds(&mut self, sets: &[Vec<Candidate>]) -> Vec<Evaluation> {
        if !self.bounded {
            return self.many(sets);
        }
        let mut todo: Vec<(Key, &Vec<Candidate>)> = Vec::new();
        for s in sets {
            let k = key(s);
            let known = self.cache.contains_key(&k) || self.bound_cache.contains_key(&k);
            if !known && !todo.iter().any(|t| t.0 == k) {
                todo.push((k, s));
            }
        }
        self.run_all(todo, true);
        sets.iter()
            .map(|s| {
                let k = key(s);
                self.cache
                    .get(&k)
                    .unwrap_or_else(|| &self.bound_cache[&k])
                    .clone()
            })
            .collect()
    }

    /// Run the sets in parallel (in full, or as bounds) and file the results.
    fn run_all(&mut self, todo: Vec<(Key, &Vec<Candidate>)>, bound: bool) {
        if todo.is_empty() {
            return;
        }
        let started = Instant::now();
        let done: Vec<Run> = todo.par_iter().map(|(_, s)| self.run(s, bound)).collect();
        self.seconds += elapsed(started);
        for ((k, _), (e, is_bound, split)) in todo.into_iter().zip(done) {
            for (name, s) in split {
                *self.split.entry(name).or_insert(0.0) += s;
            }
            if is_bound {
                self.bound_runs += 1;
                self.bound_cache.insert(k, e);
            } else {
                self.runs += 1;
                self.bound_cache.remove(&k);
                self.cache.insert(k, e);
            }
        }
    }

    /// Evaluate every set, in order (parallel over the sets not yet cached).
    pub fn many(&mut self, sets: &[Vec<Candidate>]) -> Vec<Evaluation> {
        let mut todo: Vec<(Key, &Vec<Candidate>)> = Vec::new();
        for s in sets {
            let k = key(s);
            if !self.cache.contains_key(&k) && !todo.iter().any(|t| t.0 == k) {
                todo.push((k, s));
            }
        }
        self.run_all(todo, false);
        sets.iter().map(|s| self.cache[&key(s)].clone()).collect()
    }

    pub fn one(&mut self, set: &[Candidate]) -> Evaluation {
        self.many(&[set.to_vec()]).remove(0)
    }
}

fn elapsed(t: Instant) -> f64 {
    t.elapsed().as_secs_f64()
}
