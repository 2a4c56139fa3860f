//! CSV tables at full precision, SI units (m, rad, N, N·m, Hz).

use crate::num::{push_exp, push_int};
use pipedyn_analysis::modal::ModalResult;
use pipedyn_analysis::statics::StaticCaseResult;
use pipedyn_fem::Structure;
use std::fmt::Write;

/// (displacements.csv, reactions.csv, element_forces.csv) of one load case.
pub fn static_csv(s: &Structure, r: &StaticCaseResult) -> (String, String, String) {
    let mut d = Vec::with_capacity(90 * r.displacements.len() + 64);
    d.extend_from_slice(b"node,UX_m,UY_m,UZ_m,RX_rad,RY_rad,RZ_rad\n");
    for (n, v) in r.displacements.iter().enumerate() {
        push_int(&mut d, s.nodes[n].label);
        numbers(&mut d, v);
    }
    let mut rc = Vec::with_capacity(90 * r.reactions.len() + 64);
    rc.extend_from_slice(b"node,FX_N,FY_N,FZ_N,MX_Nm,MY_Nm,MZ_Nm\n");
    for (n, v) in &r.reactions {
        push_int(&mut rc, s.nodes[n.0].label);
        numbers(&mut rc, v);
    }
    let mut ef = Vec::with_capacity(200 * r.element_forces.len() + 64);
    ef.extend_from_slice(b"element,end,node,N_N,Vy_N,Vz_N,T_Nm,My_Nm,Mz_Nm\n");
    for (e, f) in r.element_forces.iter().enumerate() {
        let el = &s.elements[e];
        for end in 0..2 {
            push_int(&mut ef, el.label);
            ef.extend_from_slice([b",i,", b",j,"][end]);
            push_int(&mut ef, s.nodes[el.nodes()[end].0].label);
            numbers(&mut ef, &f[6 * end..6 * end + 6]);
        }
    }
    (text(d), text(rc), text(ef))
}

/// `,x` for every number (as `{:e}`), then the end of the line.
fn numbers(out: &mut Vec<u8>, v: &[f64]) {
    for &x in v {
        out.push(b',');
        push_exp(out, x);
    }
    out.push(b'\n');
}

/// The text of a table built from ASCII pieces.
fn text(b: Vec<u8>) -> String {
    String::from_utf8(b).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned())
}

/// modes.csv: frequency, period, participation and effective mass per direction.
pub fn modal_csv(r: &ModalResult) -> String {
    let mut out = String::from("mode,frequency_Hz,period_s,gamma_X,gamma_Y,gamma_Z,meff_X_kg,meff_Y_kg,meff_Z_kg,cum_X,cum_Y,cum_Z,dominant_node,dominant_dof\n");
    for m in &r.modes {
        let _ = writeln!(
            out,
            "{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{},{}",
            m.number,
            m.frequency_hz,
            m.period_s,
            m.participation[0],
            m.participation[1],
            m.participation[2],
            m.effective_mass[0],
            m.effective_mass[1],
            m.effective_mass[2],
            m.cumulative_fraction[0],
            m.cumulative_fraction[1],
            m.cumulative_fraction[2],
            m.dominant.0,
            m.dominant.1
        );
    }
    out
}

/// mode_shapes.csv: one row per mode and node (unit modal mass).
pub fn mode_shapes_csv(s: &Structure, r: &ModalResult) -> String {
    let mut out = Vec::new();
    // writing into a Vec<u8> cannot fail
    let _ = write_mode_shapes_csv(&mut out, s, r);
    String::from_utf8(out).unwrap_or_default()
}

/// [`mode_shapes_csv`] streamed into a writer (a 100,000-node model with 50 modes gives
/// 460 MB of text: written through a buffer, never held in memory).
pub fn write_mode_shapes_csv(
    w: &mut impl std::io::Write,
    s: &Structure,
    r: &ModalResult,
) -> std::io::Result<()> {
    w.write_all(b"mode,node,UX,UY,UZ,RX,RY,RZ\n")?;
    // lines gathered in a chunk of about a megabyte, written at once
    const CHUNK: usize = 1 << 20;
    let mut buf = Vec::with_capacity(CHUNK + 256);
    for (i, shape) in r.shapes.iter().enumerate() {
        for (n, v) in shape.iter().enumerate() {
            // no NaN or ±∞ leaves the program (crate::finite)
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                return Err(std::io::Error::other(format!(
                    "mode shapes: a non-finite number ({x}) in mode {} at node {}",
                    i + 1,
                    s.nodes[n].label
                )));
            }
            push_int(&mut buf, i + 1);
            buf.push(b',');
            push_int(&mut buf, s.nodes[n].label);
            numbers(&mut buf, v);
            if buf.len() >= CHUNK {
                w.write_all(&buf)?;
                buf.clear();
            }
        }
    }
    w.write_all(&buf)
}

/// `nodes.csv`: every node of the model with its position (m, global axes) and how it came
/// about (`user`, `bend near`/`bend mid` of a corner, `mass point` on a straight pipe).
pub fn nodes_csv(s: &Structure, piping: &pipedyn_model::PipingData) -> String {
    use pipedyn_model::NodeOrigin;
    use std::io::Write;
    let mut out = Vec::with_capacity(64 * s.nodes.len() + 32);
    out.extend_from_slice(b"node,X_m,Y_m,Z_m,origin\n");
    for (i, n) in s.nodes.iter().enumerate() {
        push_int(&mut out, n.label);
        for &x in &n.pos {
            out.push(b',');
            push_exp(&mut out, x);
        }
        out.push(b',');
        // writing into a Vec cannot fail
        let _ = match piping.nodes.get(i).map(|p| p.origin) {
            Some(NodeOrigin::BendNear { corner }) => {
                writeln!(out, "bend near tangent of {corner}")
            }
            Some(NodeOrigin::BendMid { corner }) => writeln!(out, "bend mid point of {corner}"),
            Some(NodeOrigin::MassPoint { from, to }) => writeln!(out, "mass point on {from}-{to}"),
            Some(NodeOrigin::User) | None => writeln!(out, "user"),
        };
    }
    text(out)
}
