//! The linear static analyses of a run solved together: one mesh, assembly and
//! factorisation for all their load cases and those the code check needs, made at the first
//! static analysis or on a worker thread alongside the dynamic analyses ([`crate::run`]).

use crate::{AnalysisFailure, AnalysisResult};
use pipedyn_analysis::statics;
use pipedyn_model::{AnalysisRequest, Model};
use std::time::Instant;

/// The linear static analyses of a run share one mesh, assembly and factorisation:
/// `statics::solve` is called once with all their load cases and those the code check needs
/// (grouped by support regime and imposed-displacement DOFs inside), at the first static
/// analysis. If that joint solve fails, each analysis is solved alone so that the error
/// names its own load case (and the code check solves its cases itself). A load case's
/// result does not depend on the others solved with it: the same factorisation of the same
/// matrix solves it.
pub(crate) struct StaticBatch {
    pub(crate) load_cases: Vec<String>,
    solved: Option<Option<StaticCases>>,
    /// the joint solve's wall time, and whether it ran alongside the dynamic analyses,
    /// until its timing line is reported
    seconds: Option<(f64, bool)>,
}

impl StaticBatch {
    pub(crate) fn new(selected: &[&AnalysisRequest], code_cases: &[&str]) -> Self {
        let mut load_cases: Vec<String> = Vec::new();
        for r in selected {
            if let AnalysisRequest::Static { load_case, .. } = r {
                if !load_cases.contains(load_case) {
                    load_cases.push(load_case.clone());
                }
            }
        }
        if !load_cases.is_empty() {
            for c in code_cases {
                if !load_cases.iter().any(|l| l == c) {
                    load_cases.push(c.to_string());
                }
            }
        }
        StaticBatch {
            load_cases,
            solved: None,
            seconds: None,
        }
    }

    /// The load cases of the joint solve, if it was made and succeeded.
    pub(crate) fn solved(&self) -> &[statics::StaticCaseResult] {
        match &self.solved {
            Some(Some(r)) => r,
            _ => &[],
        }
    }

    /// Whether the static analyses are solved jointly (two load cases or more).
    pub(crate) fn batched(&self) -> bool {
        self.load_cases.len() >= 2
    }

    /// The joint solve ([`solve_joint`]), made `alongside` the dynamic analyses or not; its
    /// timing line goes to the first static analysis that takes a result.
    pub(crate) fn install(
        &mut self,
        (solved, seconds): (Option<StaticCases>, f64),
        alongside: bool,
    ) {
        self.solved = Some(solved);
        self.seconds = Some((seconds, alongside));
    }

    fn timing_line(&self, (seconds, alongside): (f64, bool)) -> (String, f64) {
        (
            format!(
                "static load cases {} (one assembly and factorisation{})",
                self.load_cases.join(", "),
                if alongside {
                    ", alongside the dynamic analyses"
                } else {
                    ""
                }
            ),
            seconds,
        )
    }

    /// The solved case, or `None` to solve the analysis alone. The joint solve is made at
    /// the first call unless it was installed; its timing line is pushed to `timings` then.
    pub(crate) fn result(
        &mut self,
        model: &Model,
        load_case: &str,
        timings: &mut Vec<(String, f64)>,
    ) -> Option<Result<AnalysisResult, AnalysisFailure>> {
        if !self.batched() {
            return None;
        }
        if self.solved.is_none() {
            let joint = solve_joint(model, &self.load_cases);
            self.install(joint, false);
        }
        if let Some(t) = self.seconds.take() {
            timings.push(self.timing_line(t));
        }
        let i = self.load_cases.iter().position(|c| c == load_case)?;
        let r = self.solved.as_ref()?.as_ref()?.get(i)?;
        Some(Ok(AnalysisResult::Static(r.clone())))
    }
}

/// The joint solve of a [`StaticBatch`]'s load cases and its wall time (`None`: it failed).
pub(crate) fn solve_joint(model: &Model, load_cases: &[String]) -> (Option<StaticCases>, f64) {
    let started = Instant::now();
    let names: Vec<&str> = load_cases.iter().map(String::as_str).collect();
    let r = statics::solve(&model.structure, &names).ok();
    (r, started.elapsed().as_secs_f64())
}

pub(crate) type StaticCases = Vec<statics::StaticCaseResult>;
