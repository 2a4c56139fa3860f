//! The numbers the page renders, as one JSON document: the model echo (nodes, elements,
//! supports, load cases, combinations, analyses), the results document of results.json
//! (the same serialisation, so the page's numbers are results.json's) with its large tables
//! packed ([`crate::html::pack`]), the code-check points in columns, the time-history traces
//! and the input spectra of the response-spectrum analyses.

use super::pack;
use pipedyn_engine::{AnalysisResult, CodeOutcome, Outcome};
use pipedyn_fem::ElementKind;
use pipedyn_model::{Component, Model};
use pipedyn_units::{format_quantity, Kind};
use serde_json::{json, Map, Value};

/// Tables with more rows than this are packed (smaller ones stay plain JSON).
pub(super) const PACK_ROWS: usize = 32;

/// The page's data document, serialised as the JSON object of these keys in sorted order
/// (the order a `serde_json::Value` object writes them in, which the page had when it was
/// one); the 100,000 nodes and the elements as rows written straight from the model, not
/// as a tree of values.
#[derive(serde::Serialize)]
pub struct PageData<'a> {
    analyses_requested: Value,
    analysis_names: Vec<&'a str>,
    code: Value,
    code_points: Value,
    combinations: Value,
    date: &'a str,
    elements: Vec<ElementRow<'a>>,
    file: &'a str,
    histories: Value,
    load_cases: Vec<Value>,
    /// `[label, x, y, z]`
    nodes: Vec<(u32, f64, f64, f64)>,
    results: Value,
    spectra: Value,
    supports: Vec<Value>,
    title: &'a str,
    units: Value,
    version: &'static str,
    vertical: u8,
}

/// One element of the page, keys in sorted order (see [`PageData`]).
#[derive(serde::Serialize)]
struct ElementRow<'a> {
    bend_radius: Option<f64>,
    expansion_joint: Option<Value>,
    i: usize,
    j: usize,
    kind: &'static str,
    label: u32,
    material: Option<&'a str>,
    od: Option<f64>,
    reducer: Option<Value>,
    rigid_mass: Option<f64>,
    rigid_type: Option<&'static str>,
    section: Option<&'a str>,
    wall: Option<f64>,
}

/// The page's data document; `results`: the results document to embed (default: the
/// one of `outcome`, [`crate::results_json::results_value`]).
pub fn page_data<'a>(
    model: &'a Model,
    source: &'a str,
    outcome: &'a Outcome,
    date: &'a str,
    results: Option<Value>,
) -> PageData<'a> {
    let s = &model.structure;
    // packed while built ([`super::packer`]); pack_tree below packs what is left
    let mut results = results.unwrap_or_else(|| {
        crate::results_json::packed_results_value(model, source, outcome)
            .unwrap_or_else(|_| crate::results_json::results_value(model, source, outcome))
    });
    if let Some(code) = results.get_mut("code_check").and_then(Value::as_object_mut) {
        code.remove("points"); // in columns below
    }
    pack_tree(&mut results, "");
    let nodes = s
        .nodes
        .iter()
        .map(|n| (n.label, n.pos[0], n.pos[1], n.pos[2]))
        .collect();
    let elements = s
        .elements
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let [a, b] = e.nodes();
            let kind = match e.kind {
                ElementKind::Beam { .. } => "pipe",
                ElementKind::Bend { .. } => "bend",
                ElementKind::Rigid { .. } => "rigid",
                ElementKind::Spring { .. } => "spring",
                ElementKind::Bellows { .. } => "expansion_joint",
                ElementKind::Reducer { .. } => "reducer",
            };
            let p = model.piping.elements.get(i);
            ElementRow {
                label: e.label,
                i: a.0,
                j: b.0,
                kind,
                section: p.map(|p| p.section.as_str()),
                material: p.map(|p| p.material.as_str()),
                od: p.map(|p| p.od),
                wall: p.map(|p| p.wall),
                bend_radius: p.and_then(|p| match &p.component {
                    Component::Bend { radius, .. } => Some(*radius),
                    _ => None,
                }),
                rigid_mass: p.and_then(|p| match &p.component {
                    Component::Rigid { mass, .. } => Some(*mass),
                    _ => None,
                }),
                rigid_type: p.and_then(|p| match &p.component {
                    Component::Rigid { part, .. } => Some(part.name()),
                    _ => None,
                }),
                reducer: p.and_then(|p| match &p.component {
                    Component::Reducer(r) => Some(json!({
                        "od": [r.end_section(0).0, r.end_section(1).0],
                        "cone_angle_deg": r.cone_angle_deg,
                        "eccentric": r.flat.is_some(),
                    })),
                    _ => None,
                }),
                expansion_joint: p.and_then(|p| match &p.component {
                    Component::ExpansionJoint(j) => Some(json!({
                        "tied": j.tied,
                        "effective_area": j.effective_area,
                    })),
                    _ => None,
                }),
            }
        })
        .collect();
    let supports: Vec<Value> = model
        .piping
        .supports
        .iter()
        .map(|p| {
            json!({
                "node": p.node, "type": p.kind.name(), "snubber": p.snubber,
                "restraints": p.fe_supports.iter().filter_map(|&k| s.supports.get(k)).collect::<Vec<_>>(),
                "nonlinear": p.fe_nonlinear.iter().filter_map(|&k| s.nonlinear_supports.get(k)).collect::<Vec<_>>(),
            })
        })
        .collect();
    let load_cases: Vec<Value> = s
        .load_cases
        .iter()
        .map(|c| {
            let p = model.piping.load_cases.iter().find(|p| p.name == c.name);
            json!({
                "name": c.name, "gravity": c.gravity, "nodal_loads": c.nodal.len(),
                "thermal": !c.thermal_strain.is_empty(), "snubbers_active": c.snubbers_active,
                "temperature": p.and_then(|p| p.temperature.as_deref()),
                "pressure": p.and_then(|p| p.pressure.as_deref()),
            })
        })
        .collect();
    PageData {
        title: &model.title,
        file: source,
        date,
        version: env!("CARGO_PKG_VERSION"),
        units: units(model),
        vertical: match model.piping.vertical {
            pipedyn_model::Vertical::Y => 1,
            pipedyn_model::Vertical::Z => 2,
        },
        code: json!(model.code.as_ref().map(|c| c.summary())),
        nodes,
        elements,
        supports,
        load_cases,
        combinations: json!(model.code.as_ref().map(|c| &c.combinations)),
        analyses_requested: json!(model
            .analyses
            .iter()
            .map(super::describe::request)
            .collect::<Vec<_>>()),
        analysis_names: outcome.analyses.iter().map(|a| a.name.as_str()).collect(),
        results,
        code_points: code_points(outcome),
        histories: histories(outcome),
        spectra: super::describe::spectra(model, outcome),
    }
}

/// Factor and symbol from SI to the model's units per quantity (`value × factor`).
fn units(model: &Model) -> Value {
    let mut m = Map::new();
    for (name, k) in [
        ("length", Kind::Length),
        ("force", Kind::Force),
        ("moment", Kind::Moment),
        ("stress", Kind::Pressure),
        ("mass", Kind::Mass),
        ("stiffness", Kind::Stiffness),
    ] {
        let (f, sym) = format_quantity(1.0, k, model.units);
        m.insert(name.into(), json!([f, sym]));
    }
    m.insert("system".into(), json!(model.units.to_string()));
    Value::Object(m)
}

/// Pack every large table of numbers in the tree; mode shapes keep their translations.
pub(super) fn pack_tree(v: &mut Value, key: &str) {
    if key == "shapes" {
        if let Some(modes) = v.as_array_mut() {
            for m in modes {
                if let Some(p) = pack::value_rows(m, 3) {
                    *m = p;
                }
            }
        }
        return;
    }
    match v {
        Value::Array(a) if a.len() > PACK_ROWS => {
            if let Some(p) = pack::value_rows(v, 12) {
                *v = p;
                return;
            }
            if let Value::Array(a) = v {
                for x in a {
                    pack_tree(x, "");
                }
            }
        }
        Value::Array(a) => a.iter_mut().for_each(|x| pack_tree(x, "")),
        Value::Object(o) => o.iter_mut().for_each(|(k, x)| pack_tree(x, k)),
        _ => {}
    }
}

/// The code-check points in columns (the stress table and the 3-D colour map).
fn code_points(outcome: &Outcome) -> Value {
    let Some(CodeOutcome::Checked { check, .. }) = &outcome.code_check else {
        return Value::Null;
    };
    let mut combos: Vec<&str> = Vec::new();
    let mut combo = Vec::with_capacity(check.points.len());
    for p in &check.points {
        let k = combos
            .iter()
            .position(|c| *c == p.combination)
            .unwrap_or_else(|| {
                combos.push(&p.combination);
                combos.len() - 1
            });
        combo.push(k);
    }
    let col = |f: &dyn Fn(&pipedyn_stress::PointStress) -> Value| -> Vec<Value> {
        check.points.iter().map(f).collect()
    };
    json!({
        "combinations": combos,
        "combination": combo,
        "category": col(&|p| json!(p.category)),
        "node": col(&|p| json!(p.node)),
        "element": col(&|p| json!([p.element.0, p.element.1])),
        "end": col(&|p| json!(p.end)),
        "component": col(&|p| json!(p.component)),
        "stress": col(&|p| json!(p.stress)),
        "allowable": col(&|p| json!(p.allowable)),
        "ratio": col(&|p| json!(p.ratio)),
    })
}

/// The output-node traces of every time history, keyed by analysis name.
fn histories(outcome: &Outcome) -> Value {
    let mut m = Map::new();
    for a in &outcome.analyses {
        if let Ok(AnalysisResult::TimeHistory(t)) = &a.result {
            let r = &t.result;
            let traces: Vec<Value> = r
                .histories
                .iter()
                .map(|h| json!({ "node": h.label, "dof": h.dof, "values": pack::rows(&[&h.values[..]], h.values.len()) }))
                .collect();
            m.insert(a.name.clone(), json!({ "dt": r.dt, "traces": traces }));
        }
    }
    Value::Object(m)
}
