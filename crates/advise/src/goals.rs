//! The goals of `[advise]` measured on one run of a (modified) model: each as a normalised
//! violation `v` (> 0 violated, ≤ 0 met, its size the slack), so that goals of different
//! kinds compare and the search can score an addition by how much it lowers the worst.
//!
//! - Code category c: `v = r_max / r_limit − 1`, `r_max` the worst ratio of the category
//!   (the code check's own verdict, `pipedyn_codes::verdict`), `r_limit` 1, `1/margin` or
//!   `max_ratio`.
//! - Separation from an excitation (the engine's screening, `pipedyn_engine::screening`):
//!   a mode at relative separation `s = f_m/f_e − 1` inside the band `±b` gives
//!   `v = 1 − |s|/b`; with every mode clear, `v = 1 − min |s|/b` over the modes found (< 0).
//!   A band reaching above the highest mode found is not verified: `v = UNVERIFIED`.
//! - Minimum first frequency: `v = 1 − f_1/f_min` over every modal analysis.
//! - Displacement limit at a node: `v = |u| / u_limit − 1` over the static analyses.
//! - A failed analysis or code check, or a solver check that did not pass: `v = FAILED`.

use pipedyn_engine::{AnalysisResult, CodeOutcome, Outcome};
use pipedyn_model::advise::AdviseSettings;
use pipedyn_model::Model;
use pipedyn_units::{format_quantity, Kind};
use serde::Serialize;

/// The violation given to a goal that could not be measured (a failed solve).
pub const FAILED: f64 = 1e6;
/// The violation of a separation goal whose band reaches above the highest mode found
/// (the modes there are unknown): small, so that it does not mask the other goals' scores,
/// but never met.
pub const UNVERIFIED: f64 = 0.01;

/// What a goal is about.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize)]
pub enum Goal {
    /// Every analysis solved and passed its own checks; the code check could be made.
    Solved,
    /// The worst ratio of one code category.
    Code(pipedyn_codes::Category),
    /// No mode in the separation band of this excitation.
    Separation(String),
    MinFrequency,
    Displacement(u32),
}

impl Goal {
    pub fn name(&self) -> String {
        match self {
            Goal::Solved => "every analysis solves".into(),
            Goal::Code(c) => format!("{} ratio", c.name()),
            Goal::Separation(e) => format!("separation from '{e}'"),
            Goal::MinFrequency => "minimum first frequency".into(),
            Goal::Displacement(n) => format!("displacement at {n}"),
        }
    }
}

/// One goal measured.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GoalValue {
    pub goal: Goal,
    /// Normalised violation (> 0 violated).
    pub violation: f64,
    /// What was measured, in words and the model's units.
    pub detail: String,
}

/// Every goal of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    pub goals: Vec<GoalValue>,
}

impl Evaluation {
    /// The largest violation (the search's primary score).
    pub fn worst(&self) -> f64 {
        self.goals
            .iter()
            .map(|g| g.violation)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Σ max(v, 0): the total violation (the secondary score).
    pub fn total(&self) -> f64 {
        self.goals.iter().map(|g| g.violation.max(0.0)).sum()
    }

    pub fn passed(&self) -> bool {
        self.goals.iter().all(|g| g.violation <= 0.0)
    }

    pub fn get(&self, goal: &Goal) -> Option<&GoalValue> {
        self.goals.iter().find(|g| &g.goal == goal)
    }

    /// A run that could not be made at all (the modified file did not validate).
    pub fn failed(message: String) -> Self {
        Evaluation {
            goals: vec![GoalValue {
                goal: Goal::Solved,
                violation: FAILED,
                detail: message,
            }],
        }
    }
}

/// Measure every goal of `settings` on `outcome` (a run of `model`).
pub fn evaluate(model: &Model, settings: &AdviseSettings, outcome: &Outcome) -> Evaluation {
    measure(model, settings, outcome, true)
}

/// The goals that need no modes (every goal but the separations and the minimum first
/// frequency) on `outcome`, a run of `model` without its modal analyses: the bound of
/// [`crate::evaluator::Evaluator::bounds`]. Each is the goal of the full run's
/// [`evaluate`], value and text, except `Solved`, which the full run can only raise (it
/// also counts the modal analyses).
pub fn evaluate_without_modes(
    model: &Model,
    settings: &AdviseSettings,
    outcome: &Outcome,
) -> Evaluation {
    measure(model, settings, outcome, false)
}

fn measure(model: &Model, settings: &AdviseSettings, outcome: &Outcome, modes: bool) -> Evaluation {
    let mut goals = Vec::new();
    let failed: Vec<String> = outcome
        .analyses
        .iter()
        .filter(|a| !a.passed())
        .map(|a| match &a.result {
            Err(e) => format!("analysis '{}' failed: {e}", a.name),
            Ok(_) => format!("analysis '{}' did not pass its solver checks", a.name),
        })
        .collect();
    goals.push(GoalValue {
        goal: Goal::Solved,
        violation: if failed.is_empty() { -1.0 } else { FAILED },
        detail: if failed.is_empty() {
            "every analysis solved".into()
        } else {
            failed.join("; ")
        },
    });
    if let Some(limit) = settings.ratio_limit {
        code(outcome, limit, &mut goals);
    }
    if modes {
        separation(model, outcome, &mut goals);
    }
    if let Some(f_min) = settings.min_frequency_hz.filter(|_| modes) {
        let first = outcome
            .analyses
            .iter()
            .filter_map(|a| match &a.result {
                Ok(AnalysisResult::Modal(m)) => m.modes.first().map(|m| m.frequency_hz),
                _ => None,
            })
            .fold(f64::INFINITY, f64::min);
        goals.push(GoalValue {
            goal: Goal::MinFrequency,
            violation: if first.is_finite() {
                1.0 - first / f_min
            } else {
                FAILED
            },
            detail: format!("first mode {first:.2} Hz (at least {f_min:.2} Hz)"),
        });
    }
    for d in &settings.displacement_limits {
        let ix = model.structure.nodes.iter().position(|n| n.label == d.node);
        let mut worst: Option<(f64, &str)> = None;
        for a in &outcome.analyses {
            if d.analysis.as_ref().is_some_and(|n| n != &a.name) {
                continue;
            }
            if let (Ok(AnalysisResult::Static(s)), Some(i)) = (&a.result, ix) {
                let u = s.displacements[i];
                let m = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
                if worst.is_none_or(|w| m > w.0) {
                    worst = Some((m, &a.name));
                }
            }
        }
        let show = |v: f64| {
            let (x, s) = format_quantity(v, Kind::Length, model.units);
            format!("{x:.1} {s}")
        };
        goals.push(match worst {
            Some((m, name)) => GoalValue {
                goal: Goal::Displacement(d.node),
                violation: m / d.limit - 1.0,
                detail: format!(
                    "{} at {} in '{name}' (limit {})",
                    show(m),
                    d.node,
                    show(d.limit)
                ),
            },
            None => GoalValue {
                goal: Goal::Displacement(d.node),
                violation: FAILED,
                detail: format!("no static result at {}", d.node),
            },
        });
    }
    Evaluation { goals }
}

fn code(outcome: &Outcome, limit: f64, goals: &mut Vec<GoalValue>) {
    match &outcome.code_check {
        Some(CodeOutcome::Checked { check, .. }) => {
            for w in &check.verdict.worst {
                goals.push(GoalValue {
                    goal: Goal::Code(w.category),
                    violation: w.worst.ratio / limit - 1.0,
                    detail: format!(
                        "{:.3} at {} (limit {limit:.3})",
                        w.worst.ratio, w.worst.point
                    ),
                });
            }
        }
        Some(CodeOutcome::Failed(e)) => goals.push(GoalValue {
            goal: Goal::Solved,
            violation: FAILED,
            detail: format!("the code check could not be made: {e}"),
        }),
        None => {}
    }
}

fn separation(model: &Model, outcome: &Outcome, goals: &mut Vec<GoalValue>) {
    for e in &model.excitations {
        let mut worst = GoalValue {
            goal: Goal::Separation(e.name.clone()),
            violation: f64::NEG_INFINITY,
            detail: String::new(),
        };
        for s in &outcome.screening {
            if let Some(err) = &s.error {
                worst.violation = FAILED;
                worst.detail = format!("screening after '{}' failed: {err}", s.analysis);
                continue;
            }
            let Some(modal) = outcome.analysis(&s.analysis).and_then(|a| match &a.result {
                Ok(AnalysisResult::Modal(m)) => Some(m),
                _ => None,
            }) else {
                continue;
            };
            for row in s.rows.iter().filter(|r| r.name == e.name) {
                let band_text = |f: &[f64]| {
                    f.iter()
                        .map(|x| format!("{x:.2}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                };
                let (v, detail) = if let Some(m) = row
                    .modes
                    .iter()
                    .max_by(|a, b| a.separation.abs().total_cmp(&b.separation.abs()).reverse())
                {
                    (
                        (1.0 - m.separation.abs() / row.band).max(1e-9),
                        format!(
                            "mode {} at {:.2} Hz within ±{:.0} % of {:.2} Hz",
                            m.mode,
                            m.frequency_hz,
                            row.band * 100.0,
                            m.excitation_hz
                        ),
                    )
                } else if let Some(top) = row
                    .frequencies_hz
                    .iter()
                    .map(|f| f * (1.0 + row.band))
                    .reduce(f64::max)
                    .filter(|&top| top > s.highest_mode_hz)
                {
                    // a band above the modes found: not verified, never a pass
                    (
                        UNVERIFIED,
                        format!(
                            "not verified: the modes of '{}' reach {:.2} Hz, below the top of the band {top:.2} Hz (raise its cutoff or modes)",
                            s.analysis, s.highest_mode_hz
                        ),
                    )
                } else {
                    // every mode clear: the closest one sets the slack
                    let mut best = (f64::INFINITY, 0usize, 0.0, 0.0);
                    for m in &modal.modes {
                        for &f in &row.frequencies_hz {
                            let s = (m.frequency_hz / f - 1.0).abs();
                            if s < best.0 {
                                best = (s, m.number, m.frequency_hz, f);
                            }
                        }
                    }
                    (
                        1.0 - best.0 / row.band,
                        format!(
                            "clear of {} Hz ±{:.0} % (closest: mode {} at {:.2} Hz, {:+.0} % from {:.2} Hz)",
                            band_text(&row.frequencies_hz),
                            row.band * 100.0,
                            best.1,
                            best.2,
                            (best.2 / best.3 - 1.0) * 100.0,
                            best.3
                        ),
                    )
                };
                if v > worst.violation {
                    worst.violation = v;
                    worst.detail = detail;
                }
            }
        }
        if worst.violation.is_finite() {
            goals.push(worst);
        }
    }
}
