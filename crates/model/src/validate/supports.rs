//! `[[support]]`, `[[mass]]` and `[[tee]]` lowered onto the FE nodes.
//!
//! Support types (linear and bilateral unless `one_way`, signed `dofs`, `gap` or `mu` make
//! them nonlinear, see `support_behaviour.rs`):
//! - `anchor`: all six DOFs; rigid, or `stiffness` + `rotational_stiffness`.
//! - `rest`: the vertical translation.
//! - `guide`: the horizontal direction perpendicular to the pipe axis at the node; on a
//!   vertical pipe, both horizontal directions.
//! - `limit`: the axial direction of the pipe at the node (a line stop).
//! - `restraint`: the global DOFs listed in `dofs` (`["UX", "RZ"]`).
//! - `skewed`: a translation along `direction = [x, y, z]`.
//!
//! Rigid unless `stiffness` is given. `snubber = true` makes it act in dynamic analyses only.
//! The pipe axis at a node is that of the first element attached to it.

use super::ctx::{cross, norm, scale, Ctx};
use super::hangers;
use super::lower::{axes, parallel};
use super::support_behaviour;
use crate::error::{ErrorKind, ModelError};
use crate::hangers::Hanger;
use crate::piping::{SupportPiping, SupportType, TeeType, Vertical};
use crate::raw::{RawModel, RawSupport, S};
use pipedyn_fem::{Dof, LumpedMass, NodeIx, Structure, Support, SupportKind};
use pipedyn_units::Kind;
use std::collections::HashMap;

pub fn node_of(
    ctx: &Ctx,
    node_ix: &HashMap<u32, NodeIx>,
    n: &S<u32>,
    hint: &'static str,
) -> Result<NodeIx, ModelError> {
    node_ix.get(n.get_ref()).copied().ok_or_else(|| {
        ctx.err(
            n.span(),
            ErrorKind::UnknownNode {
                node: *n.get_ref(),
                hint,
            },
        )
    })
}

/// A restraint along unit direction `d`: on a global DOF when `d` is a global axis.
fn directional(d: [f64; 3], stiffness: Option<f64>) -> SupportKind {
    for i in 0..3 {
        let mut axis = [0.0; 3];
        axis[i] = 1.0;
        if parallel(d, axis) {
            return match stiffness {
                None => {
                    let mut m = [false; 6];
                    m[i] = true;
                    SupportKind::Fixed(m)
                }
                Some(k) => {
                    let mut s = [0.0; 6];
                    s[i] = k;
                    SupportKind::Elastic(s)
                }
            };
        }
    }
    SupportKind::Skewed {
        direction: d,
        stiffness,
    }
}

pub fn supports(
    ctx: &Ctx,
    raw: &RawModel,
    st: &mut Structure,
    node_ix: &HashMap<u32, NodeIx>,
    vertical: Vertical,
    hangers: &mut Vec<(Hanger, usize)>,
) -> Result<Vec<SupportPiping>, ModelError> {
    let mut out = Vec::new();
    // the pipe axis at every node, once (the elements do not change here)
    let axes = axes(st);
    for (source, s) in raw.support.iter().enumerate() {
        let r = s.get_ref();
        let node = node_of(
            ctx,
            node_ix,
            &r.node,
            "a support must be at a node of the model",
        )?;
        let label = *r.node.get_ref();
        if r.kind.get_ref() == "hanger" {
            let axis = axes[node.0];
            let (support, hanger) = hangers::lower(ctx, r, st, node, axis, vertical, s.span())?;
            out.push(SupportPiping {
                node: label,
                kind: SupportType::Hanger,
                snubber: false,
                fe_supports: vec![st.supports.len()],
                fe_nonlinear: Vec::new(),
            });
            st.supports.push(support);
            hangers.push((hanger, source));
            continue;
        }
        hangers::refuse_hanger_keys(ctx, r, r.kind.get_ref())?;
        let behaviour = support_behaviour::behaviour(ctx, r, label)?;
        let (ty, mut list, signs) = support_kinds(ctx, r, axes[node.0], vertical, label)?;
        let mut fe_nonlinear = Vec::new();
        if let Some(b) = &behaviour {
            let push = match (b.one_way, ty) {
                (true, SupportType::Rest) => Some(vertical.up()),
                (true, SupportType::Skewed) => match &r.direction {
                    Some(d) => Some(ctx.vec3(d, Kind::Dimensionless)?),
                    None => None,
                },
                _ => None,
            };
            let (linear, contacts) =
                support_behaviour::split(ctx, r, b, list, push, signs, node, source, label)?;
            list = linear;
            for c in contacts {
                fe_nonlinear.push(st.nonlinear_supports.len());
                st.nonlinear_supports.push(c);
            }
        }
        let mut fe = Vec::new();
        for kind in list {
            fe.push(st.supports.len());
            st.supports.push(Support {
                node,
                kind,
                group: r.group.clone(),
                dynamic_only: r.snubber,
                lock: None,
            });
        }
        out.push(SupportPiping {
            node: label,
            kind: ty,
            snubber: r.snubber,
            fe_supports: fe,
            fe_nonlinear,
        });
    }
    Ok(out)
}

/// `axis`: the pipe axis at the node ([`super::lower::axes`]).
fn support_kinds(
    ctx: &Ctx,
    r: &RawSupport,
    axis: Option<[f64; 3]>,
    vertical: Vertical,
    label: u32,
) -> Result<(SupportType, Vec<SupportKind>, [i8; 3]), ModelError> {
    let kind = r.kind.get_ref().as_str();
    let mut signs = [0i8; 3];
    let bad = |span: std::ops::Range<usize>, message: String| {
        ctx.err(
            span,
            ErrorKind::BadSupport {
                node: label,
                message,
            },
        )
    };
    let k = match &r.stiffness {
        Some(q) => Some(ctx.non_negative(q, Kind::Stiffness, "support stiffness", true)?),
        None => None,
    };
    let kr = match &r.rotational_stiffness {
        Some(q) => {
            Some(ctx.non_negative(q, Kind::RotationalStiffness, "rotational stiffness", true)?)
        }
        None => None,
    };
    if kind != "restraint" {
        if let Some(d) = &r.dofs {
            return Err(bad(
                d.span(),
                format!("`dofs` applies to type = \"restraint\", not \"{kind}\""),
            ));
        }
    }
    if kind != "skewed" {
        if let Some(d) = &r.direction {
            return Err(bad(
                d.span(),
                format!("`direction` applies to type = \"skewed\", not \"{kind}\""),
            ));
        }
    }
    if kind != "anchor" && kind != "restraint" {
        if let Some(q) = &r.rotational_stiffness {
            return Err(bad(
                q.span(),
                format!("`rotational_stiffness` does not apply to type = \"{kind}\""),
            ));
        }
    }
    let up = vertical.up();
    let axis = || {
        axis.ok_or_else(|| {
            bad(
                r.node.span(),
                "no pipe element is attached to the node".to_string(),
            )
        })
    };
    let (ty, list) = match kind {
        "anchor" => {
            let sk = match (k, kr) {
                (None, None) => SupportKind::Fixed([true; 6]),
                (Some(k), Some(kr)) => SupportKind::Elastic([k, k, k, kr, kr, kr]),
                _ => {
                    return Err(bad(
                        r.kind.span(),
                        "a flexible anchor needs both `stiffness` and `rotational_stiffness`"
                            .to_string(),
                    ))
                }
            };
            (SupportType::Anchor, vec![sk])
        }
        "rest" => (SupportType::Rest, vec![directional(up, k)]),
        "guide" => {
            let a = axis()?;
            if parallel(a, up) {
                let horizontal: Vec<[f64; 3]> = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
                    .into_iter()
                    .filter(|e| !parallel(*e, up))
                    .collect();
                (
                    SupportType::Guide,
                    horizontal.into_iter().map(|d| directional(d, k)).collect(),
                )
            } else {
                let c = cross(up, a);
                let d = scale(c, 1.0 / norm(c));
                (SupportType::Guide, vec![directional(d, k)])
            }
        }
        "limit" => (SupportType::LimitStop, vec![directional(axis()?, k)]),
        "restraint" => {
            let Some(dofs) = &r.dofs else {
                return Err(bad(
                    r.kind.span(),
                    "a restraint needs `dofs`, e.g. dofs = [\"UX\", \"UZ\"]".to_string(),
                ));
            };
            let mut mask = [false; 6];
            for d in dofs.get_ref() {
                let (dof, sign) = support_behaviour::parse_dof(d.get_ref()).ok_or_else(|| {
                    ctx.err(
                        d.span(),
                        ErrorKind::UnknownDof {
                            name: d.get_ref().clone(),
                        },
                    )
                })?;
                mask[dof.index()] = true;
                if sign != 0 {
                    signs[dof.index()] = sign;
                }
            }
            if !mask.iter().any(|m| *m) {
                return Err(bad(dofs.span(), "`dofs` is empty".to_string()));
            }
            let sk = if k.is_none() && kr.is_none() {
                SupportKind::Fixed(mask)
            } else {
                let mut s = [0.0; 6];
                for (i, m) in mask.iter().enumerate() {
                    if *m {
                        s[i] = if i < 3 { k } else { kr }.ok_or_else(|| {
                            bad(
                                dofs.span(),
                                format!(
                                    "a flexible restraint on {} needs `{}`",
                                    Dof::ALL[i],
                                    if i < 3 {
                                        "stiffness"
                                    } else {
                                        "rotational_stiffness"
                                    }
                                ),
                            )
                        })?;
                    }
                }
                SupportKind::Elastic(s)
            };
            (SupportType::Restraint, vec![sk])
        }
        "skewed" => {
            let Some(dir) = &r.direction else {
                return Err(bad(
                    r.kind.span(),
                    "a skewed restraint needs `direction = [x, y, z]`".to_string(),
                ));
            };
            let d = ctx.vec3(dir, Kind::Dimensionless)?;
            let l = norm(d);
            if l == 0.0 {
                return Err(bad(
                    dir.span(),
                    "`direction` is the zero vector".to_string(),
                ));
            }
            (SupportType::Skewed, vec![directional(scale(d, 1.0 / l), k)])
        }
        other => {
            return Err(ctx.err(
                r.kind.span(),
                ErrorKind::InvalidChoice {
                    what: "support type",
                    value: other.to_string(),
                    expected: "anchor, rest, guide, limit, restraint, skewed, hanger".to_string(),
                },
            ))
        }
    };
    Ok((ty, list, signs))
}

pub fn masses(
    ctx: &Ctx,
    raw: &RawModel,
    st: &mut Structure,
    node_ix: &HashMap<u32, NodeIx>,
) -> Result<(), ModelError> {
    for m in &raw.mass {
        let r = m.get_ref();
        let node = node_of(
            ctx,
            node_ix,
            &r.node,
            "a lumped mass must be at a node of the model",
        )?;
        let mass = ctx.non_negative(&r.mass, Kind::Mass, "mass", false)?;
        let inertia = match &r.inertia {
            Some(v) => ctx.vec3(v, Kind::MassMomentOfInertia)?,
            None => [0.0; 3],
        };
        if let Some(neg) = inertia.iter().position(|i| *i < 0.0) {
            return Err(ctx.err(
                r.inertia
                    .as_ref()
                    .map_or(m.span(), |v| v.get_ref()[neg].span()),
                ErrorKind::OutOfRange {
                    what: "rotational inertia",
                    value: format!("{}", inertia[neg]),
                    expected: "zero or positive",
                },
            ));
        }
        st.masses.push(LumpedMass {
            node,
            m: [mass, mass, mass, inertia[0], inertia[1], inertia[2]],
        });
    }
    Ok(())
}

pub fn tees(
    ctx: &Ctx,
    raw: &RawModel,
    st: &Structure,
    nodes: &mut [crate::piping::NodePiping],
    node_ix: &HashMap<u32, NodeIx>,
) -> Result<(), ModelError> {
    // elements joined at each node, counted once (not per tee: quadratic on large models)
    let mut degree = vec![0usize; st.nodes.len()];
    for e in &st.elements {
        for n in e.nodes() {
            if let Some(d) = degree.get_mut(n.0) {
                *d += 1;
            }
        }
    }
    for t in &raw.tee {
        let r = t.get_ref();
        let node = node_of(
            ctx,
            node_ix,
            &r.node,
            "a tee must be at a node of the model",
        )?;
        let ty = match r.kind.get_ref().as_str() {
            "welding" => TeeType::Welding,
            "reinforced" => TeeType::Reinforced,
            "unreinforced" => TeeType::Unreinforced,
            "weldolet" => TeeType::Weldolet,
            "extruded" => TeeType::Extruded,
            other => {
                return Err(ctx.err(
                    r.kind.span(),
                    ErrorKind::InvalidChoice {
                        what: "tee type",
                        value: other.to_string(),
                        expected: "welding, reinforced, unreinforced, weldolet, extruded"
                            .to_string(),
                    },
                ))
            }
        };
        let joined = degree[node.0];
        if joined < 3 {
            return Err(ctx.err(
                r.node.span(),
                ErrorKind::Conflict(format!(
                    "a tee must join three or more elements; node {} joins {joined}",
                    r.node.get_ref()
                )),
            ));
        }
        if nodes[node.0].tee.is_some() {
            return Err(ctx.err(
                r.node.span(),
                ErrorKind::DuplicateName {
                    what: "tee at node",
                    name: r.node.get_ref().to_string(),
                },
            ));
        }
        nodes[node.0].tee = Some(ty);
    }
    Ok(())
}
