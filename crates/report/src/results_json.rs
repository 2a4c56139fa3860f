//! `results.json`: every result of a run at full precision in SI, in one versioned schema
//! (`"schema": "pipedyn-results/1"`, described in docs/results-json.md), streamed to the
//! writer (a JSON value tree of 50 mode shapes of a 100,000-node model would take a
//! gigabyte).

use pipedyn_analysis::time_history::{
    Extreme, IntegratorCheck, NodeMaxima, SupportMaxima, TimeHistoryMethod, TimeHistoryResult,
    TimeStepCheck,
};
use pipedyn_engine::{AnalysisOutcome, AnalysisResult, CodeOutcome, Outcome};
use pipedyn_fem::ElemIx;
use pipedyn_model::Model;
use serde::ser::{Serialize, SerializeMap, Serializer};

/// The schema name and version every results file carries.
pub const SCHEMA: &str = "pipedyn-results/1";

/// Write the results document of `outcome` (`source`: the model file as given).
pub fn write_results_json<W: std::io::Write>(
    w: W,
    model: &Model,
    source: &str,
    outcome: &Outcome,
) -> serde_json::Result<()> {
    let doc = Doc {
        model,
        source,
        outcome,
    };
    let mut ser = serde_json::Serializer::with_formatter(w, crate::json_format::Layout::new());
    // no NaN or ±∞ leaves the program: serde_json would write them as null
    doc.serialize(crate::finite::Finite(&mut ser))
        .map_err(|e| serde::ser::Error::custom(format!("results.json: {e}")))
}

/// The results document as a string (the Python package's `to_json`); an error names a
/// non-finite number that reached the outcome ([`crate::finite`]).
pub fn results_json_string(
    model: &Model,
    source: &str,
    outcome: &Outcome,
) -> Result<String, String> {
    let mut v = Vec::new();
    write_results_json(&mut v, model, source, outcome).map_err(|e| e.to_string())?;
    String::from_utf8(v).map_err(|e| e.to_string())
}

/// The results document as a JSON value (the HTML report embeds it).
pub fn results_value(model: &Model, source: &str, outcome: &Outcome) -> serde_json::Value {
    Doc {
        model,
        source,
        outcome,
    }
    .serialize(crate::finite::Finite(serde_json::value::Serializer))
    .unwrap_or_else(|e| serde_json::json!({ "error": e.to_string() }))
}

/// [`results_value`] with its large tables packed for the HTML page as it is built
/// (`html::packer`); an error is a non-finite number or a shape the packer leaves to
/// [`results_value`].
pub(crate) fn packed_results_value(
    model: &Model,
    source: &str,
    outcome: &Outcome,
) -> serde_json::Result<serde_json::Value> {
    Doc {
        model,
        source,
        outcome,
    }
    .serialize(crate::finite::Finite(crate::html::packer::Packer))
}

struct Doc<'a> {
    model: &'a Model,
    source: &'a str,
    outcome: &'a Outcome,
}

#[derive(serde::Serialize)]
struct ModelInfo<'a> {
    title: &'a str,
    file: &'a str,
    units: String,
    nodes: usize,
    elements: usize,
}

impl Serialize for Doc<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("schema", SCHEMA)?;
        m.serialize_entry("pipedyn_version", env!("CARGO_PKG_VERSION"))?;
        m.serialize_entry(
            "model",
            &ModelInfo {
                title: &self.model.title,
                file: self.source,
                units: self.model.units.to_string(),
                nodes: self.model.structure.nodes.len(),
                elements: self.model.structure.elements.len(),
            },
        )?;
        m.serialize_entry("passed", &self.outcome.passed())?;
        m.serialize_entry("checks", &self.outcome.checks())?;
        m.serialize_entry("analyses", &Analyses(&self.outcome.analyses))?;
        match &self.outcome.code_check {
            None => m.serialize_entry("code_check", &None::<()>)?,
            Some(CodeOutcome::Checked {
                check,
                seconds,
                notes,
            }) => m.serialize_entry(
                "code_check",
                &Checked {
                    check,
                    seconds,
                    notes,
                },
            )?,
            Some(CodeOutcome::Failed(e)) => m.serialize_entry(
                "code_check",
                &FailedCheck {
                    status: "failed",
                    error: e,
                },
            )?,
        }
        m.serialize_entry("screening", &self.outcome.screening)?;
        m.serialize_entry("om3", &self.outcome.om3)?;
        m.serialize_entry("equipment", &self.outcome.equipment)?;
        m.serialize_entry(
            "nonlinear_cases",
            &crate::nonlinear::NonlinearCases(&self.outcome.nonlinear),
        )?;
        m.serialize_entry("dynamic_support_state", &self.outcome.dynamic_support_state)?;
        m.serialize_entry(
            "hangers",
            &match &self.outcome.hangers {
                None => serde_json::Value::Null,
                Some(Ok(h)) => serde_json::to_value(h).map_err(serde::ser::Error::custom)?,
                Some(Err(e)) => serde_json::json!({ "status": "failed", "error": e }),
            },
        )?;
        m.serialize_entry("cold_spring_reactions", &self.outcome.cold_spring)?;
        m.serialize_entry("timings", &self.outcome.timings)?;
        m.end()
    }
}

#[derive(serde::Serialize)]
struct Checked<'a> {
    #[serde(flatten)]
    check: &'a pipedyn_stress::CodeCheck,
    seconds: &'a f64,
    notes: &'a [String],
}

#[derive(serde::Serialize)]
struct FailedCheck<'a> {
    status: &'static str,
    error: &'a str,
}

/// The analyses as an object keyed by name, in the model's order.
struct Analyses<'a>(&'a [AnalysisOutcome]);

impl Serialize for Analyses<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for a in self.0 {
            m.serialize_entry(&a.name, &Entry(a))?;
        }
        m.end()
    }
}

struct Entry<'a>(&'a AnalysisOutcome);

impl Serialize for Entry<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let a = self.0;
        let mut m = s.serialize_map(None)?;
        let kind = a.result.as_ref().map_or("failed", |r| r.kind());
        m.serialize_entry("kind", kind)?;
        m.serialize_entry("status", if a.passed() { "ok" } else { "failed" })?;
        m.serialize_entry("seconds", &a.seconds)?;
        m.serialize_entry("checks", &a.checks())?;
        match &a.result {
            Err(e) => m.serialize_entry("error", &e.message)?,
            Ok(AnalysisResult::Static(r)) => m.serialize_entry("result", r)?,
            Ok(AnalysisResult::Modal(r)) => m.serialize_entry("result", r)?,
            Ok(AnalysisResult::Harmonic(h)) => {
                m.serialize_entry("result", &h.result)?;
                m.serialize_entry("natural_frequencies_hz", &h.natural_hz())?;
                m.serialize_entry("modes", &h.modes)?;
            }
            Ok(AnalysisResult::TimeHistory(t)) => {
                m.serialize_entry("result", &ThView::of(&t.result))?;
                m.serialize_entry("modes", &t.modes)?;
            }
            Ok(AnalysisResult::ResponseSpectrum(r)) => {
                m.serialize_entry("result", &r.result)?;
                m.serialize_entry("modes", &r.modes)?;
                m.serialize_entry("mode_damping", &r.mode_damping)?;
                m.serialize_entry("excitations", &r.excitations)?;
            }
        }
        m.end()
    }
}

/// A time history without its full histories (they go to `<analysis>_histories.csv`): the
/// maxima, the element maxima and the checks.
#[derive(serde::Serialize)]
struct ThView<'a> {
    method: &'a TimeHistoryMethod,
    dt: f64,
    steps: usize,
    nodes: &'a [NodeMaxima],
    supports: &'a [SupportMaxima],
    elements: Vec<ElementMaxima<'a>>,
    element_envelope: &'a [[Extreme; 12]],
    equilibrium: &'a pipedyn_analysis::support_loads::DynamicEquilibrium,
    step_check: &'a TimeStepCheck,
    check: &'a IntegratorCheck,
}

#[derive(serde::Serialize)]
struct ElementMaxima<'a> {
    element: ElemIx,
    label: u32,
    maxima: &'a [Extreme; 12],
}

impl<'a> ThView<'a> {
    fn of(r: &'a TimeHistoryResult) -> Self {
        ThView {
            method: &r.method,
            dt: r.dt,
            steps: r.steps,
            nodes: &r.nodes,
            supports: &r.supports,
            elements: r
                .elements
                .iter()
                .map(|e| ElementMaxima {
                    element: e.element,
                    label: e.label,
                    maxima: &e.maxima,
                })
                .collect(),
            element_envelope: &r.element_envelope,
            equilibrium: &r.equilibrium,
            step_check: &r.step_check,
            check: &r.check,
        }
    }
}
