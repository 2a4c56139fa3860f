//! # pipedyn-engine
//!
//! The analysis pipeline as a library: a validated [`Model`] in, a typed [`Outcome`] out.
//! [`run`] maps each of the model's analysis requests onto the analysis crate's parameters
//! (once, here: [`mapping`]), solves them in the model's order — the linear static cases in
//! one joint solve, on a worker thread alongside the dynamic analyses when there are both —
//! runs the code check on their force sets, and collects every solve's own check. It is
//! pure — no file I/O, no printing — and deterministic (no result depends on the threads);
//! progress goes to a [`Progress`] receiver.
//!
//! Clients: the CLI (`pipedyn run`: arguments, then `run`, then the writers of
//! `pipedyn-report`), the Python package, and anything that re-runs a model in memory.

pub mod code;
pub mod cold_spring;
pub mod equipment;
pub mod equipment_table;
pub mod error;
pub mod hangers;
pub mod harmonic;
pub mod mapping;
pub mod memory;
pub mod nonlinear;
pub mod nonlinear_code;
pub mod om3;
pub mod outcome;
pub mod progress;
pub mod screening;
pub mod spectrum;
mod static_batch;
pub mod time_history;

pub use error::EngineError;
pub use outcome::{
    AnalysisFailure, AnalysisOutcome, AnalysisResult, CheckLine, CodeOutcome, HarmonicOutcome,
    Outcome, SpectrumOutcome, TimeHistoryOutcome,
};
pub use progress::{Callback, Progress, Silent};

use pipedyn_analysis::{modal, statics};
use pipedyn_model::{AnalysisRequest, Model};
use static_batch::{solve_joint, StaticBatch};
use std::time::Instant;

/// What to run of a model.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Only the analyses of these names (all when `None`). An unknown name is ignored.
    pub analyses: Option<Vec<String>>,
    /// Run the code check when the model has `[code]`.
    pub code_check: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            analyses: None,
            code_check: true,
        }
    }
}

/// Run a model without progress reports.
pub fn run(model: &Model, options: &RunOptions) -> Outcome {
    run_with_progress(model, options, &mut Silent)
}

/// Run every analysis the model declares (or those `options` selects), then its code check.
pub fn run_with_progress(
    model: &Model,
    options: &RunOptions,
    progress: &mut dyn Progress,
) -> Outcome {
    // spring hangers: designed first, then every analysis runs on the structure as built
    let built;
    let (model, hangers) = match hangers::apply(model) {
        Ok(None) => (model, None),
        Ok(Some((m, h))) => {
            built = m;
            (&built, Some(Ok(h)))
        }
        Err(e) => {
            let failed = |name: &str| AnalysisOutcome {
                name: name.to_string(),
                seconds: 0.0,
                result: Err(AnalysisFailure::new(format!(
                    "no spring hanger design: {e}"
                ))),
            };
            let analyses: Vec<AnalysisOutcome> =
                model.analyses.iter().map(|r| failed(r.name())).collect();
            return Outcome {
                om3: om3::run(model, &analyses),
                equipment: equipment::run(model, &analyses),
                analyses,
                code_check: (options.code_check && model.code.is_some())
                    .then(|| CodeOutcome::Failed(format!("no spring hanger design: {e}"))),
                screening: Vec::new(),
                timings: Vec::new(),
                nonlinear: Vec::new(),
                dynamic_support_state: None,
                hangers: Some(Err(e)),
                cold_spring: None,
            };
        }
    };
    let selected: Vec<&AnalysisRequest> = model
        .analyses
        .iter()
        .filter(|r| {
            options
                .analyses
                .as_ref()
                .is_none_or(|names| names.iter().any(|n| n == r.name()))
        })
        .collect();
    let with_code = options.code_check && model.code.is_some();
    let total = selected.len() as u64 + u64::from(with_code);
    let mut timings = Vec::new();
    // nonlinear supports: one prepared model for every static case, and the dynamic
    // analyses about the support state of the first operating case
    let mut nl = nonlinear::NonlinearRun::new(&model.structure);
    // the load cases of the code check join the linear static analyses' solve
    let code_cases = if with_code && nl.is_none() {
        code::needed_load_cases(model)
    } else {
        Vec::new()
    };
    let mut statics = StaticBatch::new(&selected, &code_cases);
    let mut dynamic: Option<Result<(pipedyn_fem::Structure, String), String>> = None;
    let memory_available = memory::available();
    // The joint static solve is independent of the dynamic analyses: when both are asked
    // for, it runs on a worker of the thread pool while they run here (it is mostly
    // serial work — mesh, assembly, symbolic analysis, recovery — and so is much of theirs),
    // and the static analyses take their results from it afterwards. The results are the
    // same bits either way: no solve reads another's.
    let overlap = nl.is_none()
        && statics.batched()
        && selected
            .iter()
            .any(|r| !matches!(r, AnalysisRequest::Static { .. }));
    // One request, solved: its outcome and timing lines. A linear static analysis takes its
    // result from the joint solve (made at the first one, unless installed).
    let mut run_request = |i: usize,
                           req: &AnalysisRequest,
                           statics: &mut StaticBatch,
                           timing: &mut Timings|
     -> AnalysisOutcome {
        progress.begin(&format!("{} '{}'", kind_name(req), req.name()), total);
        progress.advance(i as u64);
        let batched = match (&nl, req) {
            (None, AnalysisRequest::Static { load_case, .. }) => {
                statics.result(model, load_case, timing)
            }
            _ => None,
        };
        let started = Instant::now();
        // a request that cannot fit is refused before it allocates (memory.rs)
        let refused = memory::check(model, req, memory_available).err();
        let result = match (batched, &mut nl, req) {
            (Some(r), _, _) => r,
            (None, _, _) if refused.is_some() => {
                Err(AnalysisFailure::new(refused.unwrap_or_default()))
            }
            (None, None, _) => run_one(model, req),
            (None, Some(run), AnalysisRequest::Static { load_case, .. }) => run
                .installed(load_case)
                .map(|r| AnalysisResult::Static(r.result.clone()))
                .map_err(AnalysisFailure::new),
            (None, Some(run), _) => {
                let d = dynamic.get_or_insert_with(|| nonlinear::dynamic_basis(model, run));
                match d {
                    Ok((s, _)) => run_on(s, req),
                    Err(e) => Err(AnalysisFailure::new(format!(
                        "no support state for the dynamic analysis: {e}"
                    ))),
                }
            }
        };
        let seconds = started.elapsed().as_secs_f64();
        timing.push((format!("analysis '{}'", req.name()), seconds));
        progress.end();
        AnalysisOutcome {
            name: req.name().to_string(),
            seconds,
            result,
        }
    };
    let deferred = |req: &AnalysisRequest| overlap && matches!(req, AnalysisRequest::Static { .. });
    // per request: its outcome (None: a static analysis waiting for the joint solve) and
    // its timing lines, in the order the sequential run gives them
    let mut slots: Vec<(Option<AnalysisOutcome>, Timings)> = Vec::with_capacity(selected.len());
    let joint = std::sync::OnceLock::new();
    let joint_cases = statics.load_cases.clone();
    rayon::in_place_scope(|scope| {
        if overlap {
            scope.spawn(|_| {
                let _ = joint.set(solve_joint(model, &joint_cases));
            });
        }
        for (i, req) in selected.iter().enumerate() {
            let mut timing = Vec::new();
            let outcome = (!deferred(req)).then(|| run_request(i, req, &mut statics, &mut timing));
            slots.push((outcome, timing));
        }
    });
    if let Some(solved) = joint.into_inner() {
        statics.install(solved, true);
    }
    // the static analyses that waited for the joint solve (or solve alone if it failed)
    let mut analyses = Vec::with_capacity(selected.len());
    for (i, (req, (slot, mut timing))) in selected.iter().zip(slots).enumerate() {
        let outcome = match slot {
            Some(o) => o,
            None => run_request(i, req, &mut statics, &mut timing),
        };
        timings.extend(timing);
        analyses.push(outcome);
    }
    // resonance screening of the declared excitations against every modal analysis' modes
    let screening = if model.excitations.is_empty() {
        Vec::new()
    } else {
        analyses
            .iter()
            .filter_map(|a| match &a.result {
                Ok(AnalysisResult::Modal(m)) => Some(screening::screen(model, &a.name, m)),
                _ => None,
            })
            .collect()
    };
    let code_check = with_code.then(|| {
        progress.begin("code check", total);
        progress.advance(total - 1);
        let started = Instant::now();
        let c = code::run(model, &analyses, statics.solved(), nl.as_mut());
        timings.push(("code check".into(), started.elapsed().as_secs_f64()));
        progress.end();
        c
    });
    let om3 = om3::run(model, &analyses);
    let equipment = equipment::run(model, &analyses);
    let cold_spring = match &code_check {
        Some(CodeOutcome::Checked { check, .. }) => {
            cold_spring_estimates(model, &analyses, statics.solved(), check)
        }
        _ => None,
    };
    Outcome {
        cold_spring,
        equipment,
        analyses,
        code_check,
        screening,
        om3,
        timings,
        nonlinear: nl.map(|r| r.cases).unwrap_or_default(),
        dynamic_support_state: dynamic.and_then(|d| d.ok()).map(|d| d.1),
        hangers,
    }
}

/// [`cold_spring::estimate`] with the reactions of the static cases the run solved (its
/// static analyses and the code check's cases solved with them, `presolved`); a case found
/// in neither (the joint solve failed) is solved here.
fn cold_spring_estimates(
    model: &Model,
    analyses: &[AnalysisOutcome],
    presolved: &[statics::StaticCaseResult],
    check: &pipedyn_stress::CodeCheck,
) -> Option<cold_spring::ColdSpringReactions> {
    if model.piping.cold_spring_strain.is_empty() {
        return None;
    }
    let solved: Vec<&statics::StaticCaseResult> = analyses
        .iter()
        .filter_map(|a| match &a.result {
            Ok(AnalysisResult::Static(r)) => Some(r),
            _ => None,
        })
        .chain(presolved)
        .collect();
    let reactions = |case: &str| {
        if let Some(r) = solved.iter().find(|r| r.load_case == case) {
            return Some(r.reactions.clone());
        }
        statics::solve(&model.structure, &[case])
            .ok()
            .and_then(|mut v| v.pop())
            .map(|r| r.reactions)
    };
    cold_spring::estimate(model, check, &reactions)
}

fn kind_name(req: &AnalysisRequest) -> &'static str {
    match req {
        AnalysisRequest::Static { .. } => "static",
        AnalysisRequest::Modal { .. } => "modal",
        AnalysisRequest::Harmonic(_) => "harmonic",
        AnalysisRequest::TimeHistory(_) => "time history",
        AnalysisRequest::ResponseSpectrum(_) => "response spectrum",
    }
}

/// K and M of the dynamic system (supports removed, snubbers active, spring hangers as
/// designed) of a model, for
/// `pipedyn export-matrices` and cross-checks with another solver.
pub fn dynamic_system(
    model: &Model,
    mass: pipedyn_fem::MassModel,
) -> Result<modal::DynamicSystem, EngineError> {
    let built = hangers::apply(model).map_err(EngineError::Request)?;
    let s = built.as_ref().map_or(&model.structure, |b| &b.0.structure);
    Ok(modal::DynamicSystem::new(s, mass)?)
}

/// Timing lines: stage name, wall seconds.
type Timings = Vec<(String, f64)>;

/// One analysis request, solved.
pub fn run_one(model: &Model, req: &AnalysisRequest) -> Result<AnalysisResult, AnalysisFailure> {
    run_on(&model.structure, req)
}

/// One analysis request on a structure (the model's, or its linearised support state).
fn run_on(
    s: &pipedyn_fem::Structure,
    req: &AnalysisRequest,
) -> Result<AnalysisResult, AnalysisFailure> {
    Ok(match req {
        AnalysisRequest::Static { load_case, .. } => {
            let mut r = statics::solve(s, &[load_case.as_str()]).map_err(AnalysisFailure::new)?;
            AnalysisResult::Static(r.remove(0))
        }
        AnalysisRequest::Modal {
            modes,
            cutoff_hz,
            mass,
            ..
        } => {
            let p = modal::ModalParams {
                modes: *modes,
                cutoff_hz: *cutoff_hz,
                mass: *mass,
            };
            AnalysisResult::Modal(modal::solve(s, &p).map_err(AnalysisFailure::new)?.0)
        }
        AnalysisRequest::Harmonic(h) => AnalysisResult::Harmonic(harmonic::run(s, h)?),
        AnalysisRequest::TimeHistory(t) => AnalysisResult::TimeHistory(time_history::run(s, t)?),
        AnalysisRequest::ResponseSpectrum(r) => {
            AnalysisResult::ResponseSpectrum(spectrum::run(s, r)?)
        }
    })
}
