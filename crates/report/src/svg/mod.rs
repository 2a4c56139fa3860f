//! SVG drawings: an isometric of the model (centre lines, bends, valves and flanges,
//! applied nodal loads, node numbers placed without overlaps, supports, title block, axis
//! triad), the deflected shape of each static case and mode shapes over the grey
//! undeformed model. Hand-written
//! SVG 1.1; deterministic output (no dates), so drawings can be diffed.

mod components;
mod fittings;
mod frame;
mod geometry;
mod labels;
pub mod lineup;
mod loads;
mod place;
mod projection;
mod symbols;

pub use projection::{Fit, Iso};
pub use symbols::Symbol;

use frame::esc;
use geometry::{displaced, polylines, LineKind};
use pipedyn_analysis::modal::ModalResult;
use pipedyn_analysis::statics::StaticCaseResult;
use pipedyn_fem::Structure;
use pipedyn_model::{PipingData, Vertical};
use std::fmt::Write;

/// Sheet width, px.
const WIDTH: f64 = 1600.0;
/// The placement note at the top left of the sheet: its baseline start, px, and type size.
const NOTE_X: f64 = 12.0;
const NOTE_Y: f64 = 20.0;
const NOTE_FS: f64 = 12.0;
/// Height of the band under the drawing, px.
const LEGEND_BAND: f64 = 175.0;
/// Largest mode-shape translation as a fraction of the model's drawn extent.
pub const MODE_FRACTION: f64 = 0.08;

/// What to draw on a sheet.
struct Sheet<'a> {
    s: &'a Structure,
    piping: &'a PipingData,
    title: Vec<String>,
    /// Mode shape (deck nodes) and its scale, m per unit of shape.
    shape: Option<(&'a [[f64; 6]], f64)>,
    /// Applied nodal loads drawn as arrows.
    loads: Vec<loads::Arrow>,
    /// Nodes ringed in red (the supports the design advisor added).
    marked: Vec<usize>,
}

fn axis_name(v: Vertical) -> &'static str {
    match v {
        Vertical::Y => "Y",
        Vertical::Z => "Z",
    }
}

/// The isometric drawing of the model, with the nodal loads of every load case (each text
/// names its case; magnitudes in `units`).
pub fn model_svg(
    s: &Structure,
    piping: &PipingData,
    title: &str,
    units: pipedyn_units::UnitSystem,
) -> String {
    let cases: Vec<&pipedyn_fem::LoadCase> = s.load_cases.iter().collect();
    let lines = vec![
        title.to_string(),
        "Isometric (not to scale across views)".to_string(),
        counts_line(s, piping),
        "pipedyn".to_string(),
    ];
    render(&Sheet {
        s,
        piping,
        title: lines,
        shape: None,
        loads: loads::arrows(s, &cases, units, true),
        marked: Vec::new(),
    })
}

/// "N nodes, N elements, N supports; Y up" of a drawing's title block.
fn counts_line(s: &Structure, piping: &PipingData) -> String {
    format!(
        "{} nodes, {} elements, {} supports; {} up",
        s.nodes.len(),
        s.elements.len(),
        piping.supports.len(),
        axis_name(piping.vertical)
    )
}

/// The isometric of a model modified by the design advisor with the supports it added
/// (`added`: node label and what was added there) ringed in red; the title lists them.
pub fn advice_svg(
    s: &Structure,
    piping: &PipingData,
    title: &str,
    added: &[(u32, String)],
) -> String {
    let marked = added
        .iter()
        .filter_map(|(l, _)| s.nodes.iter().position(|n| n.label == *l))
        .collect();
    let lines = vec![
        format!("{title}: supports added by pipedyn advise (red rings)"),
        if added.is_empty() {
            "nothing added".to_string()
        } else {
            let names: Vec<&str> = added.iter().map(|a| a.1.as_str()).collect();
            names.join(", ")
        },
        counts_line(s, piping),
        "pipedyn".to_string(),
    ];
    render(&Sheet {
        s,
        piping,
        title: lines,
        shape: None,
        loads: Vec::new(),
        marked,
    })
}

/// The shape of mode `k` (0-based) over the undeformed model; `None` if there is no such
/// mode. The largest translation is drawn as [`MODE_FRACTION`] of the model's extent.
pub fn mode_svg(
    s: &Structure,
    piping: &PipingData,
    title: &str,
    r: &ModalResult,
    k: usize,
) -> Option<String> {
    let mode = r.modes.get(k)?;
    let shape = r.shapes.get(k)?;
    let umax = shape
        .iter()
        .map(|u| (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt())
        .fold(0.0_f64, f64::max);
    let extent = extent(s);
    let scale = if umax > 0.0 {
        MODE_FRACTION * extent / umax
    } else {
        0.0
    };
    let (node, dof) = mode.dominant;
    let lines = vec![
        format!("Mode {}: f = {:.4} Hz (T = {:.4} s)", mode.number, mode.frequency_hz, mode.period_s),
        format!(
            "dominant direction {dof} (largest translation at node {node}); effective mass X {:.1} % Y {:.1} % Z {:.1} %",
            100.0 * frac(mode.effective_mass[0], r.total_mass[0]),
            100.0 * frac(mode.effective_mass[1], r.total_mass[1]),
            100.0 * frac(mode.effective_mass[2], r.total_mass[2]),
        ),
        format!("{title}; grey: undeformed; max translation drawn as {:.0} % of the model size", MODE_FRACTION * 100.0),
        "pipedyn".to_string(),
    ];
    Some(render(&Sheet {
        s,
        piping,
        title: lines,
        shape: Some((shape, scale)),
        marked: Vec::new(),
        loads: Vec::new(),
    }))
}

/// The deflected shape of a static case over the undeformed model, drawn with the largest
/// translation at [`MODE_FRACTION`] of the model's extent; the magnification (drawn
/// displacement / true displacement) is stated on the sheet and returned.
pub fn static_svg(
    s: &Structure,
    piping: &PipingData,
    title: &str,
    r: &StaticCaseResult,
    units: pipedyn_units::UnitSystem,
) -> (String, f64) {
    let umax = r
        .displacements
        .iter()
        .map(|u| (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt())
        .fold(0.0_f64, f64::max);
    let scale = if umax > 0.0 {
        MODE_FRACTION * extent(s) / umax
    } else {
        0.0
    };
    let case: Vec<&pipedyn_fem::LoadCase> = s
        .load_cases
        .iter()
        .filter(|c| c.name == r.load_case)
        .collect();
    let lines = vec![
        format!("Load case {}: deflected shape", r.load_case),
        {
            let (u, sym) = pipedyn_units::format_quantity(umax, pipedyn_units::Kind::Length, units);
            format!("largest translation {u:.3} {sym}; displacements drawn x {scale:.1}")
        },
        format!("{title}; grey: undeformed"),
        "pipedyn".to_string(),
    ];
    let svg = render(&Sheet {
        s,
        piping,
        title: lines,
        shape: Some((&r.displacements, scale)),
        loads: loads::arrows(s, &case, units, false),
        marked: Vec::new(),
    });
    (svg, scale)
}

fn frac(a: f64, b: f64) -> f64 {
    if b > 0.0 {
        a / b
    } else {
        0.0
    }
}

/// Diagonal of the nodes' bounding box, m.
fn extent(s: &Structure) -> f64 {
    let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
    for n in &s.nodes {
        for k in 0..3 {
            lo[k] = lo[k].min(n.pos[k]);
            hi[k] = hi[k].max(n.pos[k]);
        }
    }
    if s.nodes.is_empty() {
        return 1.0;
    }
    ((0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum::<f64>())
        .sqrt()
        .max(1e-6)
}

/// `M x,y L x,y ...` at one decimal (as `{:.1}`, [`crate::num::push_fixed1`]).
fn path_d(out: &mut String, pts: impl Iterator<Item = [f64; 2]>) {
    for (i, p) in pts.enumerate() {
        out.push(if i == 0 { 'M' } else { 'L' });
        crate::num::push_fixed1(out, p[0]);
        out.push(',');
        crate::num::push_fixed1(out, p[1]);
    }
}

fn render(sh: &Sheet) -> String {
    let s = sh.s;
    let iso = Iso::new(sh.piping.vertical);
    let lines = polylines(s);
    let mut pts2: Vec<[f64; 2]> = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| iso.project(p.0)))
        .collect();
    if let Some((shape, scale)) = sh.shape {
        pts2.extend(
            lines
                .iter()
                .flat_map(|l| displaced(l, shape, scale))
                .map(|p| iso.project(p)),
        );
    }
    pts2.extend(s.nodes.iter().map(|n| iso.project(n.pos)));
    // Bottom band: axis triad, legend (up to 8 symbols, 18 px each) and title block.
    let bottom = (sh.title.len() as f64 * 20.0 + 40.0).max(LEGEND_BAND);
    let fit = Fit::new(&pts2, WIDTH, 60.0, bottom, 700.0);
    let to = |p: [f64; 3]| fit.to_svg(iso.project(p));
    let mut out = String::with_capacity(256 * s.elements.len() + 4096);
    let _ = writeln!(
        out,
        r##"<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.0} {h:.0}" font-family="sans-serif">
<rect width="100%" height="100%" fill="#ffffff"/>"##,
        w = fit.width,
        h = fit.height
    );
    let (pipe, rigid) = if sh.shape.is_some() {
        ("#b0b0b0", "#909090")
    } else {
        ("#202020", "#000000")
    };
    out.push_str("<g class=\"model\" fill=\"none\" stroke-linecap=\"round\">\n");
    for l in &lines {
        let (colour, width, dash) = match l.kind {
            LineKind::Pipe | LineKind::Bend => (pipe, 1.6, ""),
            LineKind::Rigid => (rigid, 4.0, ""),
            LineKind::Spring => (pipe, 1.2, r#" stroke-dasharray="4 3""#),
            LineKind::Joint => (pipe, 1.2, ""),
        };
        let class = match l.kind {
            LineKind::Pipe => "pipe",
            LineKind::Bend => "bend",
            LineKind::Rigid => "rigid",
            LineKind::Spring => "spring",
            LineKind::Joint => "expansion_joint",
        };
        let _ = write!(
            out,
            r#"<path class="{class}" stroke="{colour}" stroke-width="{width}"{dash} d=""#
        );
        path_d(&mut out, l.points.iter().map(|p| to(p.0)));
        out.push_str("\"/>\n");
    }
    out.push_str("</g>\n");
    if let Some((shape, scale)) = sh.shape {
        out.push_str("<g class=\"mode\" fill=\"none\" stroke=\"#c0392b\" stroke-width=\"2\">\n");
        for l in &lines {
            out.push_str("<path d=\"");
            path_d(&mut out, displaced(l, shape, scale).into_iter().map(to));
            out.push_str("\"/>\n");
        }
        out.push_str("</g>\n");
    }
    // Supports, at the undeformed position, oriented along the pipe on the drawing.
    let z = (WIDTH / (s.nodes.len() as f64).sqrt() / 4.0).clamp(4.0, 10.0);
    let mut dir = vec![[1.0, 0.0]; s.nodes.len()];
    for l in &lines {
        let (a, b) = (to(l.points[0].0), to(l.points[l.points.len() - 1].0));
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let n = (dx * dx + dy * dy).sqrt();
        if n > 0.0 {
            for &node in &l.nodes {
                dir[node] = [dx / n, dy / n];
            }
        }
    }
    let fitting_boxes = fittings_layer(&mut out, sh, &lines, &to, z, pipe);
    let sups = symbols::supports(s, sh.piping);
    out.push_str("<g class=\"supports\">\n");
    for &(node, sym) in &sups {
        symbols::draw(&mut out, sym, to(s.nodes[node].pos), dir[node], z);
    }
    out.push_str("</g>\n");
    if !sh.marked.is_empty() {
        out.push_str("<g class=\"added\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2.5\">\n");
        for &node in &sh.marked {
            let p = to(s.nodes[node].pos);
            let _ = writeln!(
                out,
                r#"<circle cx="{:.1}" cy="{:.1}" r="{:.1}"/>"#,
                p[0],
                p[1],
                2.2 * z
            );
        }
        out.push_str("</g>\n");
    }
    let mut used: Vec<Symbol> = sups.iter().map(|x| x.1).collect();
    used.sort();
    used.dedup();
    let legend_h = (used.len() as f64 + 0.8) * 18.0;
    // The sheet furniture first: the texts are then placed clear of it.
    let mut obstacles: Vec<place::Rect> = Vec::new();
    obstacles.extend(symbols::legend(
        &mut out,
        &used,
        150.0,
        fit.height - legend_h - 10.0,
        9.0,
    ));
    obstacles.push(frame::triad(&mut out, &iso, 70.0, fit.height - 70.0, 40.0));
    obstacles.push(frame::title_block(
        &mut out, fit.width, fit.height, &sh.title,
    ));
    obstacles.extend(fitting_boxes);
    obstacles.extend(sups.iter().map(|&(node, _)| {
        let p = to(s.nodes[node].pos);
        place::Rect {
            x0: p[0] - 0.6 * z,
            y0: p[1] - 0.5 * z,
            x1: p[0] + 0.6 * z,
            y1: p[1] + 1.2 * z,
        }
    }));
    let fs = (z * 1.1).clamp(5.0, 11.0);
    let sheet = place::Rect {
        x0: 0.0,
        y0: 0.0,
        x1: fit.width,
        y1: fit.height,
    };
    annotate(&mut out, sh, &to, fs, &obstacles, &sheet);
    let _ = writeln!(out, "<!-- {} -->", esc("generated by pipedyn-report"));
    out.push_str("</svg>\n");
    out
}

/// Valve and flange symbols on the rigid elements that are valves or flange pairs, and
/// the boxes they cover.
fn fittings_layer(
    out: &mut String,
    sh: &Sheet,
    lines: &[geometry::Polyline],
    to: &dyn Fn([f64; 3]) -> [f64; 2],
    z: f64,
    colour: &str,
) -> Vec<place::Rect> {
    let mut boxes = Vec::new();
    out.push_str("<g class=\"fittings\">\n");
    for (k, l) in lines.iter().enumerate() {
        let (a, b) = (to(l.points[0].0), to(l.points[l.points.len() - 1].0));
        match sh.piping.elements.get(k).map(|e| &e.component) {
            Some(pipedyn_model::Component::Rigid { part, .. }) => {
                boxes.extend(fittings::draw(out, *part, a, b, z, colour));
            }
            Some(pipedyn_model::Component::Reducer(r)) => {
                // the flat side's side of the line on the sheet: the sign of the projected
                // flat direction on the sheet normal of the line
                let flat_side = r.flat.map(|f| {
                    let (p0, p1) = (l.points[0].0, l.points[l.points.len() - 1].0);
                    let mid = [0, 1, 2].map(|q| (p0[q] + p1[q]) / 2.0);
                    let len = (0..3).map(|q| (p1[q] - p0[q]).powi(2)).sum::<f64>().sqrt();
                    let (m, t) = (to(mid), to([0, 1, 2].map(|q| mid[q] + f[q] * len)));
                    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                    (t[0] - m[0]) * -dy + (t[1] - m[1]) * dx
                });
                boxes.push(components::reducer(
                    out,
                    a,
                    b,
                    z,
                    r.large_end == 0,
                    flat_side,
                    colour,
                ));
            }
            Some(pipedyn_model::Component::ExpansionJoint(j)) => {
                boxes.push(components::joint(out, a, b, z, j.tied, colour));
            }
            _ => {}
        }
    }
    out.push_str("</g>\n");
    boxes
}

/// Length of a load arrow on the sheet, px.
const ARROW_PX: f64 = 42.0;

/// The load arrows, then every text (load magnitudes first, then node numbers) placed
/// without overlaps ([`place::place`]), clear of `obstacles` and of the arrows; a note
/// states what could not be placed.
fn annotate(
    out: &mut String,
    sh: &Sheet,
    to: &dyn Fn([f64; 3]) -> [f64; 2],
    fs: f64,
    obstacles: &[place::Rect],
    sheet: &place::Rect,
) {
    let s = sh.s;
    // (box wanted, text, class, colour if not the labels' blue)
    let mut texts: Vec<(place::Want, String, &str, Option<&str>)> = Vec::new();
    let mut blocked = obstacles.to_vec();
    out.push_str("<g class=\"loads\">\n");
    let mut edge_on = 0;
    for a in sh.loads.iter().take(loads::MAX_ARROWS) {
        let p = s.nodes[a.node].pos;
        let tip = to(p);
        let q = to([p[0] + a.dir[0], p[1] + a.dir[1], p[2] + a.dir[2]]);
        let (dx, dy) = (q[0] - tip[0], q[1] - tip[1]);
        let n = (dx * dx + dy * dy).sqrt();
        // A load along the line of sight has no direction on the sheet.
        if n < 1e-9 * (1.0 + tip[0].abs() + tip[1].abs()) {
            edge_on += 1;
            continue;
        }
        let tail = [tip[0] - dx / n * ARROW_PX, tip[1] - dy / n * ARROW_PX];
        loads::draw(out, a, tail, tip);
        blocked.extend(loads::cover(tail, tip, fs));
        let (w, h) = place::text_size(a.text.chars().count(), fs);
        texts.push((
            place::Want { at: tail, w, h },
            a.text.clone(),
            "load-text",
            Some(loads::colour(a)),
        ));
    }
    out.push_str("</g>\n");
    let n_loads = texts.len();
    let cands = labels::candidates(s, sh.piping);
    for &(i, _) in &cands {
        let label = s.nodes[i].label.to_string();
        let (w, h) = place::text_size(label.len(), fs);
        texts.push((
            place::Want {
                at: to(s.nodes[i].pos),
                w,
                h,
            },
            label,
            "node",
            None,
        ));
    }
    // The placement note's line, as long as it can come out.
    let longest = labels::Counts {
        nodes: cands.len(),
        placed: cands.len(),
        skipped_nodes: cands.len(),
        arrows: n_loads,
        skipped_texts: n_loads,
        edge_on,
        beyond: sh.loads.len().saturating_sub(loads::MAX_ARROWS),
    }
    .note(!sh.loads.is_empty());
    let (w, _) = place::text_size(longest.chars().count(), NOTE_FS);
    blocked.push(place::Rect {
        x0: 0.0,
        y0: 0.0,
        x1: NOTE_X + w,
        y1: NOTE_Y + 0.3 * NOTE_FS,
    });
    let wants: Vec<place::Want> = texts.iter().map(|t| t.0).collect();
    let placed = place::place(&wants, &blocked, sheet);
    out.push_str("<g class=\"labels\" fill=\"#1a1a8a\">\n");
    for ((_, text, class, colour), b) in texts.iter().zip(&placed.boxes) {
        if let Some(b) = b {
            // baseline at 0.8 em below the box top (digit height ≈ 0.72 em)
            let _ = writeln!(
                out,
                r#"<text class="{class}" x="{:.1}" y="{:.1}" font-size="{fs:.1}"{}>{}</text>"#,
                b.x0,
                b.y0 + 0.8 * fs,
                colour
                    .map(|c| format!(r#" fill="{c}""#))
                    .unwrap_or_default(),
                esc(text)
            );
        }
    }
    out.push_str("</g>\n");
    let skipped_nodes = placed.boxes[n_loads..]
        .iter()
        .filter(|b| b.is_none())
        .count();
    let note = labels::Counts {
        nodes: cands.len(),
        placed: cands.len() - skipped_nodes,
        skipped_nodes,
        arrows: n_loads,
        skipped_texts: placed.skipped - skipped_nodes,
        edge_on,
        beyond: sh.loads.len().saturating_sub(loads::MAX_ARROWS),
    }
    .note(!sh.loads.is_empty());
    let _ = writeln!(
        out,
        r##"<text class="label-note" x="{NOTE_X}" y="{NOTE_Y}" font-size="{NOTE_FS}" fill="#555555">{}</text>"##,
        esc(&note)
    );
}
