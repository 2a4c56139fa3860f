//! `[[equipment]]`: equipment nozzle load checks (criteria and sources in
//! `crate::equipment`). Each nozzle sits at a node whose supports hold all six DOFs —
//! rigidly (an anchor) or by springs (a flexible anchor: the nozzle's flexibility) — so the
//! reaction there is the load the pipe puts on the nozzle; its size comes from `nps` or
//! `diameter`; its role must be one of the standard's. The combined check resolves the loads
//! at the reference nozzle: the one with `reference = true`, else the only exhaust (NEMA
//! SM23) or discharge (API 617) nozzle, else — with one nozzle — that nozzle; two or more
//! nozzles without one are an error at the equipment. API 610 and user tables: the
//! allowables and the pump centre in `equipment_table.rs`.

use super::ctx::{cross, dot, norm, Ctx};
use super::dyn_common::{bad, choice, conflict, direction};
use super::equipment_table;
use super::lower::Lowered;
use super::supports::node_of;
use crate::equipment::{Equipment, Nozzle, Orientation, Role, Standard, INCH};
use crate::error::{ErrorKind, ModelError};
use crate::piping::{SupportPiping, Vertical};
use crate::raw::equipment::{RawEquipment, RawNozzle};
use crate::raw::{RawModel, S};
use pipedyn_fem::SupportKind;
use pipedyn_units::Kind;

const STANDARDS: [(&str, Standard); 4] = [
    ("NEMA SM23", Standard::NemaSm23),
    ("API 617", Standard::Api617),
    ("API 610", Standard::Api610),
    ("user", Standard::User),
];
const NEMA_ROLES: [(&str, Role); 3] = [
    ("inlet", Role::Inlet),
    ("extraction", Role::Extraction),
    ("exhaust", Role::Exhaust),
];
const API_ROLES: [(&str, Role); 3] = [
    ("suction", Role::Suction),
    ("discharge", Role::Discharge),
    ("sidestream", Role::Sidestream),
];
const PUMP_ROLES: [(&str, Role); 2] = [("suction", Role::Suction), ("discharge", Role::Discharge)];
const USER_ROLES: [(&str, Role); 7] = [
    ("inlet", Role::Inlet),
    ("extraction", Role::Extraction),
    ("exhaust", Role::Exhaust),
    ("suction", Role::Suction),
    ("discharge", Role::Discharge),
    ("sidestream", Role::Sidestream),
    ("nozzle", Role::Nozzle),
];
pub(super) const ORIENTATIONS: [(&str, Orientation); 3] = [
    ("top", Orientation::Top),
    ("side", Orientation::Side),
    ("end", Orientation::End),
];

pub fn equipment(
    ctx: &Ctx,
    raw: &RawModel,
    low: &Lowered,
    sup: &[SupportPiping],
    vertical: Vertical,
) -> Result<Vec<Equipment>, ModelError> {
    let mut out: Vec<Equipment> = Vec::new();
    let mut used: Vec<u32> = Vec::new();
    for e in &raw.equipment {
        let eq = one(ctx, e, low, sup, vertical, &mut used)?;
        if out.iter().any(|o| o.name == eq.name) {
            return Err(ctx.err(
                e.get_ref().name.span(),
                ErrorKind::DuplicateName {
                    what: "equipment",
                    name: eq.name,
                },
            ));
        }
        out.push(eq);
    }
    Ok(out)
}

fn one(
    ctx: &Ctx,
    e: &S<RawEquipment>,
    low: &Lowered,
    sup: &[SupportPiping],
    vertical: Vertical,
    used: &mut Vec<u32>,
) -> Result<Equipment, ModelError> {
    let r = e.get_ref();
    let standard = choice(ctx, &r.standard, "equipment standard", &STANDARDS)?;
    let axes = shaft_axes(ctx, &r.shaft, vertical, standard)?;
    if r.nozzle.is_empty() {
        return Err(conflict(
            ctx,
            e.span(),
            "equipment needs at least one [[equipment.nozzle]]",
        ));
    }
    let mut nozzles = Vec::new();
    let mut explicit = Vec::new();
    for n in &r.nozzle {
        let label = *n.get_ref().node.get_ref();
        if used.contains(&label) {
            return Err(conflict(
                ctx,
                n.get_ref().node.span(),
                format!("node {label} is already an equipment nozzle"),
            ));
        }
        used.push(label);
        if n.get_ref().reference.as_ref().is_some_and(|b| *b.get_ref()) {
            explicit.push(nozzles.len());
        }
        nozzles.push(nozzle(ctx, n, standard, low, sup)?);
    }
    let tabled = matches!(standard, Standard::Api610 | Standard::User);
    let centre = equipment_table::centre(ctx, e, standard)?;
    let reference = if tabled {
        if let Some(&i) = explicit.first() {
            let span = r.nozzle[i]
                .get_ref()
                .reference
                .as_ref()
                .map_or(e.span(), |b| b.span());
            return Err(bad(ctx, span, "`reference` applies to NEMA SM23 and API 617 (their combined check); API 610 resolves the loads at the pump `centre`"));
        }
        equipment_table::allowables(ctx, e, standard, &mut nozzles)?;
        equipment_table::pump_nozzles(ctx, e, standard, &nozzles)?
    } else {
        equipment_table::no_table_keys(ctx, e, standard)?;
        match explicit.as_slice() {
            [i] => *i,
            [] => {
                let role = standard.reference_role();
                let of_role: Vec<usize> = (0..nozzles.len())
                    .filter(|&i| nozzles[i].role == role)
                    .collect();
                match (of_role.as_slice(), nozzles.len()) {
                    ([i], _) => *i,
                    (_, 1) => 0,
                    ([], _) => return Err(conflict(ctx, e.span(), format!("the combined check of {} resolves the loads of all nozzles at the {} nozzle: give a nozzle role = \"{}\", or mark one `reference = true`", standard.name(), role.name(), role.name()))),
                    _ => return Err(conflict(ctx, e.span(), format!("{} {} nozzles: mark the one the combined loads are resolved at `reference = true`", of_role.len(), role.name()))),
                }
            }
            _ => {
                return Err(conflict(
                    ctx,
                    e.span(),
                    "more than one nozzle has `reference = true`",
                ))
            }
        }
    };
    Ok(Equipment {
        name: r.name.get_ref().clone(),
        standard,
        axes,
        nozzles,
        reference,
        centre,
    })
}

/// The standard's axes: x along the shaft (horizontal), y the model's vertical (up),
/// z = x × y (right-handed). API 610: x along the shaft, z up, y = z × x (right-handed:
/// x × y = z).
fn shaft_axes(
    ctx: &Ctx,
    s: &S<crate::raw::dynamics::RawDirection>,
    vertical: Vertical,
    standard: Standard,
) -> Result<[[f64; 3]; 3], ModelError> {
    let x = direction(ctx, s)?;
    let y = vertical.up();
    if dot(x, y).abs() > 1e-6 {
        return Err(bad(ctx, s.span(), "the shaft must be horizontal (the standard's y axis is the model's vertical); a vertical or inclined shaft is not covered"));
    }
    let z = cross(x, y);
    let n = norm(z);
    let z = [z[0] / n, z[1] / n, z[2] / n];
    Ok(match standard {
        // API 610: up is z; y = z × x = −(x × up)
        Standard::Api610 => [x, [0.0 - z[0], 0.0 - z[1], 0.0 - z[2]], y],
        _ => [x, y, z],
    })
}

fn nozzle(
    ctx: &Ctx,
    n: &S<RawNozzle>,
    standard: Standard,
    low: &Lowered,
    sup: &[SupportPiping],
) -> Result<Nozzle, ModelError> {
    let r = n.get_ref();
    let label = *r.node.get_ref();
    let node = node_of(
        ctx,
        &low.node_ix,
        &r.node,
        "an equipment nozzle must be at a node of the model",
    )?;
    // every DOF held by a static (non-snubber) support: rigidly, or by a spring (k > 0)
    let mut held = [false; 6];
    for p in sup.iter().filter(|p| p.node == label && !p.snubber) {
        for &k in &p.fe_supports {
            match low.structure.supports[k].kind {
                SupportKind::Fixed(d) => (0..6).for_each(|i| held[i] |= d[i]),
                SupportKind::Elastic(kv) => (0..6).for_each(|i| held[i] |= kv[i] > 0.0),
                SupportKind::Skewed { .. } => {}
            }
        }
    }
    if !held.iter().all(|&h| h) {
        return Err(bad(ctx, r.node.span(), format!("node {label} is neither an anchor nor a spring support holding all six DOFs: an equipment nozzle's loads are the reaction there (type = \"anchor\", rigid, or with `stiffness` and `rotational_stiffness` for the nozzle's flexibility)")));
    }
    let roles: &[(&str, Role)] = match standard {
        Standard::NemaSm23 => &NEMA_ROLES,
        Standard::Api617 => &API_ROLES,
        Standard::Api610 => &PUMP_ROLES,
        Standard::User => &USER_ROLES,
    };
    let role = choice(ctx, &r.role, "nozzle role", roles)?;
    let orientation = match &r.orientation {
        Some(o) => Some(choice(ctx, o, "nozzle orientation", &ORIENTATIONS)?),
        None => None,
    };
    let d_nom_in = match (&r.nps, &r.diameter) {
        (Some(q), None) => equipment_table::nps(ctx, q)?,
        (None, Some(q)) => ctx.non_negative(q, Kind::Length, "nozzle diameter", true)? / INCH,
        (Some(_), Some(_)) => {
            return Err(conflict(
                ctx,
                n.span(),
                "a nozzle gives `nps` or `diameter`, not both",
            ))
        }
        (None, None) => {
            return Err(ctx.err(
                n.span(),
                ErrorKind::MissingKey {
                    key: "nps (or diameter): the nozzle's nominal size".to_string(),
                },
            ))
        }
    };
    Ok(Nozzle {
        node,
        label,
        role,
        d_nom_in,
        orientation,
        allowable: None,
    })
}
