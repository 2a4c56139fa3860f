//! `[[support]] type = "hanger"` and `[hangers]`: spring hangers lowered onto a vertical
//! `Elastic` support (rate 0 until designed, locked in a hydrotest case), their settings and
//! the spring catalogue (the built-in generic table or a maker's table from a file). The
//! selection rule is in `crate::hangers`; the design runs in `pipedyn_engine::hangers`.

use super::ctx::Ctx;
use crate::error::{ErrorKind, ModelError};
use crate::hangers::{Catalogue, ConstantSize, Hanger, HangerSettings, HangerSpec, SpringSize};
use crate::piping::{LoadCasePiping, Vertical};
use crate::raw::hangers::{RawCatalogue, RawHangers};
use crate::raw::{Qty, RawModel, RawSupport, S};
use pipedyn_fem::{Dof, NodeIx, Structure, Support, SupportKind};
use pipedyn_units::table::STANDARD_GRAVITY;
use pipedyn_units::Kind;

/// The built-in generic table (generic numbers, said in its header).
pub const GENERIC_CATALOGUE: &str = include_str!("../data/generic_hangers.toml");

/// Default load variation limit (module docs of `crate::hangers`).
pub const DEFAULT_VARIATION: f64 = 0.25;

fn bad(ctx: &Ctx, span: std::ops::Range<usize>, node: u32, message: String) -> ModelError {
    ctx.err(span, ErrorKind::BadSupport { node, message })
}

/// The first key of the list that the entry gives, with its span.
fn first_given<const N: usize>(
    keys: [(&'static str, Option<std::ops::Range<usize>>); N],
) -> Option<(&'static str, std::ops::Range<usize>)> {
    keys.into_iter().find_map(|(k, s)| s.map(|s| (k, s)))
}

/// Keys that only a hanger takes are refused on the other support types.
pub fn refuse_hanger_keys(ctx: &Ctx, r: &RawSupport, kind: &str) -> Result<(), ModelError> {
    let keys: [(&str, Option<std::ops::Range<usize>>); 5] = [
        ("rate", r.rate.as_ref().map(|q| q.span())),
        ("cold_load", r.cold_load.as_ref().map(|q| q.span())),
        ("constant", r.constant.as_ref().map(|q| q.span())),
        ("load", r.load.as_ref().map(|q| q.span())),
        ("variation", r.variation.as_ref().map(|q| q.span())),
    ];
    match first_given(keys) {
        Some((key, span)) => Err(bad(
            ctx,
            span,
            *r.node.get_ref(),
            format!("`{key}` applies to type = \"hanger\", not \"{kind}\""),
        )),
        None => Ok(()),
    }
}

/// A `type = "hanger"` support: its FE support (vertical, rate or 0, locked in hydrotest)
/// and the hanger as given.
/// `axis`: the pipe axis at the node ([`super::lower::axes`]).
pub fn lower(
    ctx: &Ctx,
    r: &RawSupport,
    st: &Structure,
    node: NodeIx,
    axis: Option<[f64; 3]>,
    vertical: Vertical,
    span: std::ops::Range<usize>,
) -> Result<(Support, Hanger), ModelError> {
    let label = *r.node.get_ref();
    let not_here: [(&str, Option<std::ops::Range<usize>>); 9] = [
        ("dofs", r.dofs.as_ref().map(|q| q.span())),
        ("direction", r.direction.as_ref().map(|q| q.span())),
        ("stiffness", r.stiffness.as_ref().map(|q| q.span())),
        (
            "rotational_stiffness",
            r.rotational_stiffness.as_ref().map(|q| q.span()),
        ),
        ("one_way", r.one_way.as_ref().map(|q| q.span())),
        ("gap", r.gap.as_ref().map(|q| q.span())),
        ("gap_plus", r.gap_plus.as_ref().map(|q| q.span())),
        ("gap_minus", r.gap_minus.as_ref().map(|q| q.span())),
        ("mu", r.mu.as_ref().map(|q| q.span())),
    ];
    if let Some((key, s)) = first_given(not_here) {
        let hint = if key == "stiffness" {
            " (a given spring takes `rate` and `cold_load`)"
        } else {
            ""
        };
        return Err(bad(
            ctx,
            s,
            label,
            format!("`{key}` does not apply to type = \"hanger\"{hint}"),
        ));
    }
    if r.snubber {
        return Err(bad(
            ctx,
            r.kind.span(),
            label,
            "a hanger cannot be a snubber".into(),
        ));
    }
    if axis.is_none() {
        return Err(bad(
            ctx,
            r.node.span(),
            label,
            "no pipe element is attached to the node: a hanger needs pipe weight to carry".into(),
        ));
    }
    let constant = r.constant.as_ref().map(|c| *c.get_ref()).unwrap_or(false);
    let rate = match &r.rate {
        Some(q) => Some(ctx.non_negative(q, Kind::Stiffness, "spring rate", true)?),
        None => None,
    };
    let cold = match &r.cold_load {
        Some(q) => Some(ctx.non_negative(q, Kind::Force, "cold load", true)?),
        None => None,
    };
    let load = match &r.load {
        Some(q) => Some(ctx.non_negative(q, Kind::Force, "constant support load", true)?),
        None => None,
    };
    let spec = match (constant, rate, cold, load) {
        (false, None, None, None) => HangerSpec::Design { constant: false },
        (true, None, None, None) => HangerSpec::Design { constant: true },
        (false, Some(rate), Some(cold_load), None) => HangerSpec::Variable { rate, cold_load },
        (true, None, None, Some(load)) => HangerSpec::Constant { load },
        (false, Some(_), None, _) | (false, None, Some(_), _) => {
            let s = r.rate.as_ref().or(r.cold_load.as_ref()).map(|q| q.span());
            return Err(bad(
                ctx,
                s.unwrap_or(span),
                label,
                "a given variable spring needs both `rate` and `cold_load` (leave both out to design it)"
                    .into(),
            ));
        }
        (false, _, _, Some(_)) => {
            return Err(bad(
                ctx,
                r.load.as_ref().map(|q| q.span()).unwrap_or(span),
                label,
                "`load` is the load of a constant-effort support: add `constant = true`".into(),
            ));
        }
        (true, ..) => {
            let s = r.rate.as_ref().or(r.cold_load.as_ref()).map(|q| q.span());
            return Err(bad(
                ctx,
                s.unwrap_or(span),
                label,
                "a constant-effort support has no `rate` or `cold_load` (give `load`, or nothing to design it)"
                    .into(),
            ));
        }
    };
    let variation = match &r.variation {
        Some(q) => fraction(ctx, q, "load variation")?,
        None => DEFAULT_VARIATION,
    };
    let up = vertical.up();
    let dof = Dof::ALL[(0..3).find(|&i| up[i] != 0.0).unwrap_or(1)];
    let mut k = [0.0; 6];
    if let HangerSpec::Variable { rate, .. } = spec {
        k[dof.index()] = rate;
    }
    let support = Support {
        node,
        kind: SupportKind::Elastic(k),
        group: r.group.clone(),
        dynamic_only: false,
        lock: Some(dof),
    };
    let hanger = Hanger {
        node: label,
        support: st.supports.len(),
        spec,
        variation,
        at: ctx.locate(span),
    };
    Ok((support, hanger))
}

/// A fraction in (0, 1].
fn fraction(ctx: &Ctx, q: &Qty, what: &'static str) -> Result<f64, ModelError> {
    let v = ctx.qty(q, Kind::Dimensionless)?;
    if v > 0.0 && v <= 1.0 {
        return Ok(v);
    }
    Err(ctx.err(
        q.span(),
        ErrorKind::OutOfRange {
            what,
            value: q.get_ref().as_text(),
            expected: "a fraction above 0 and at most 1 (0.25 for 25 %)",
        },
    ))
}

/// A hanger beside another vertical support of the same node (a rigid rest, an anchor or a
/// second hanger) carries nothing: refused at the hanger.
pub fn check_alone(
    ctx: &Ctx,
    raw: &RawModel,
    st: &Structure,
    hangers: &[(Hanger, usize)],
) -> Result<(), ModelError> {
    for (h, source) in hangers {
        let hs = &st.supports[h.support];
        let dof = hs.lock.map(|d| d.index()).unwrap_or(1);
        let other = st.supports.iter().enumerate().any(|(i, s)| {
            i != h.support
                && s.node == hs.node
                && !s.dynamic_only
                && match &s.kind {
                    SupportKind::Fixed(m) => m[dof],
                    SupportKind::Elastic(_) => s.lock.is_some(),
                    SupportKind::Skewed { .. } => false,
                }
        }) || st.nonlinear_supports.iter().any(|n| n.node == hs.node);
        if other {
            let r = raw.support[*source].get_ref();
            return Err(bad(
                ctx,
                r.kind.span(),
                h.node,
                "the node already has a vertical support (rigid, nonlinear or another hanger): \
                 a hanger beside it would carry no load"
                    .into(),
            ));
        }
    }
    Ok(())
}

/// `[hangers]` with the model's hangers: catalogue, ranges, design load cases.
pub fn settings(
    ctx: &Ctx,
    raw: &RawModel,
    hangers: Vec<(Hanger, usize)>,
    cases: &[LoadCasePiping],
    st: &Structure,
) -> Result<Option<HangerSettings>, ModelError> {
    let rh = raw.hangers.as_ref();
    let Some(first) = hangers.first().map(|h| raw.support[h.1].span()) else {
        if let Some(h) = rh {
            return Err(ctx.err(
                h.span(),
                ErrorKind::Conflict(
                    "`[hangers]` is given but no `[[support]]` has type = \"hanger\"".into(),
                ),
            ));
        }
        return Ok(None);
    };
    let empty = RawHangers {
        catalogue: None,
        variation: None,
        ranges: None,
        constant_effort: None,
        weight_case: None,
        operating_case: None,
    };
    let r = rh.map(|h| h.get_ref()).unwrap_or(&empty);
    let catalogue = match &r.catalogue {
        None => generic()?,
        Some(c) if c.get_ref() == "generic" => generic()?,
        Some(c) => from_file(ctx, c)?,
    };
    let variation = match &r.variation {
        Some(q) => Some(fraction(ctx, q, "load variation")?),
        None => None,
    };
    let hangers: Vec<Hanger> = hangers
        .into_iter()
        .map(|(mut h, source)| {
            if raw.support[source].get_ref().variation.is_none() {
                h.variation = variation.unwrap_or(DEFAULT_VARIATION);
            }
            h
        })
        .collect();
    let ranges: Vec<String> = match &r.ranges {
        None => ["short", "mid", "long"].map(String::from).to_vec(),
        Some(list) => {
            for s in list.get_ref() {
                if !catalogue.springs.iter().any(|x| &x.range == s.get_ref()) {
                    let known: Vec<&str> = catalogue.springs.iter().map(|x| x.range.as_str()).fold(
                        Vec::new(),
                        |mut v, x| {
                            if !v.contains(&x) {
                                v.push(x);
                            }
                            v
                        },
                    );
                    return Err(ctx.err(
                        s.span(),
                        ErrorKind::InvalidChoice {
                            what: "travel range",
                            value: s.get_ref().clone(),
                            expected: format!(
                                "a range of catalogue '{}': {}",
                                catalogue.name,
                                known.join(", ")
                            ),
                        },
                    ));
                }
            }
            list.get_ref().iter().map(|s| s.get_ref().clone()).collect()
        }
    };
    let constant_effort = r
        .constant_effort
        .as_ref()
        .map(|b| *b.get_ref())
        .unwrap_or(true);
    let weight_case = design_case(ctx, &r.weight_case, cases, "weight_case")?.or_else(|| {
        cases
            .iter()
            .zip(&st.load_cases)
            .find(|(c, lc)| {
                c.gravity
                    && c.temperature.is_none()
                    && lc.nodal.is_empty()
                    && lc.displacements.is_empty()
                    && lc.element_loads.is_empty()
                    && lc.gravity.is_some_and(|g| {
                        (g.iter().map(|x| x * x).sum::<f64>().sqrt() - STANDARD_GRAVITY).abs()
                            < 1e-9
                    })
                    && !lc.hangers_locked
                    && !c.cold_spring
            })
            .map(|(c, _)| c.name.clone())
    });
    let Some(weight_case) = weight_case else {
        return Err(ctx.err(
            first,
            ErrorKind::Conflict(
                "a hanger is designed from the restrained weight: add a load case with \
                 `gravity = true` and no temperature, forces or displacements, or name one \
                 in `[hangers] weight_case`"
                    .into(),
            ),
        ));
    };
    let operating_case =
        design_case(ctx, &r.operating_case, cases, "operating_case")?.or_else(|| {
            cases
                .iter()
                .zip(&st.load_cases)
                .find(|(c, lc)| c.gravity && c.temperature.is_some() && !lc.hangers_locked)
                .map(|(c, _)| c.name.clone())
        });
    Ok(Some(HangerSettings {
        catalogue,
        ranges,
        constant_effort,
        weight_case,
        operating_case,
        hangers,
    }))
}

/// A named design load case: it must exist and have gravity.
fn design_case(
    ctx: &Ctx,
    name: &Option<S<String>>,
    cases: &[LoadCasePiping],
    key: &'static str,
) -> Result<Option<String>, ModelError> {
    let Some(n) = name else { return Ok(None) };
    match cases.iter().find(|c| &c.name == n.get_ref()) {
        Some(c) if c.gravity => Ok(Some(c.name.clone())),
        Some(_) => Err(ctx.err(
            n.span(),
            ErrorKind::Conflict(format!(
                "`{key}` '{}' has no gravity: the hanger design needs the weight",
                n.get_ref()
            )),
        )),
        None => Err(ctx.err(
            n.span(),
            ErrorKind::UnknownLoadCase {
                name: n.get_ref().clone(),
                available: cases
                    .iter()
                    .map(|c| c.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            },
        )),
    }
}

fn generic() -> Result<Catalogue, ModelError> {
    parse_catalogue(GENERIC_CATALOGUE, "built-in generic spring table", true)
}

fn from_file(ctx: &Ctx, c: &S<String>) -> Result<Catalogue, ModelError> {
    let (path, read) = ctx.named_file(c.get_ref());
    let text = std::fs::read_to_string(&read).map_err(|e| {
        ctx.err(
            c.span(),
            ErrorKind::Io(format!("spring catalogue {}: {e}", read.display())),
        )
    })?;
    parse_catalogue(&text, &path.display().to_string(), false)
}

/// A catalogue file: rows validated (rate > 0, 0 < min < max) and, within each range and
/// among the constant sizes, sorted by load with working ranges that do not overlap.
pub fn parse_catalogue(text: &str, file: &str, builtin: bool) -> Result<Catalogue, ModelError> {
    let raw: RawCatalogue =
        toml::from_str(text).map_err(|e| super::ctx::from_toml(file, text, e))?;
    let system = super::ctx::unit_system(file, text, &raw.units)?;
    let ctx = Ctx {
        src: text,
        file,
        system,
        files_dir: None,
    };
    let mut springs: Vec<SpringSize> = Vec::new();
    for row in &raw.spring {
        let r = row.get_ref();
        let rate = ctx.non_negative(&r.rate, Kind::Stiffness, "spring rate", true)?;
        let (min_load, max_load) = load_range(&ctx, &r.min_load, &r.max_load)?;
        let range = r.range.get_ref().clone();
        if let Some(prev) = springs.iter().rev().find(|s| s.range == range) {
            order(&ctx, &prev.size, prev.max_load, min_load, &r.size)?;
        }
        springs.push(SpringSize {
            size: r.size.get_ref().clone(),
            range,
            rate,
            min_load,
            max_load,
        });
    }
    let mut constants: Vec<ConstantSize> = Vec::new();
    for row in &raw.constant {
        let r = row.get_ref();
        let (min_load, max_load) = load_range(&ctx, &r.min_load, &r.max_load)?;
        let travel = ctx.non_negative(&r.travel, Kind::Length, "constant support travel", true)?;
        if let Some(prev) = constants.last() {
            order(&ctx, &prev.size, prev.max_load, min_load, &r.size)?;
        }
        constants.push(ConstantSize {
            size: r.size.get_ref().clone(),
            min_load,
            max_load,
            travel,
        });
    }
    if springs.is_empty() && constants.is_empty() {
        return Err(ctx.err(
            raw.name.span(),
            ErrorKind::Conflict("the catalogue has no `spring` and no `constant` rows".into()),
        ));
    }
    Ok(Catalogue {
        name: raw.name.get_ref().clone(),
        source: if builtin {
            "built-in".into()
        } else {
            file.to_string()
        },
        generic: raw.generic,
        springs,
        constants,
    })
}

fn load_range(ctx: &Ctx, min: &Qty, max: &Qty) -> Result<(f64, f64), ModelError> {
    let lo = ctx.non_negative(min, Kind::Force, "minimum working load", true)?;
    let hi = ctx.qty(max, Kind::Force)?;
    if hi <= lo {
        return Err(ctx.err(
            max.span(),
            ErrorKind::OutOfRange {
                what: "maximum working load",
                value: max.get_ref().as_text(),
                expected: "above the minimum working load",
            },
        ));
    }
    Ok((lo, hi))
}

/// The next row of a range must start at or above the previous row's maximum.
fn order(
    ctx: &Ctx,
    prev: &str,
    prev_max: f64,
    min: f64,
    size: &S<String>,
) -> Result<(), ModelError> {
    if min >= prev_max {
        return Ok(());
    }
    Err(ctx.err(
        size.span(),
        ErrorKind::Conflict(format!(
            "size '{}' starts at {min} N, below the maximum {prev_max} N of size '{prev}' before it: \
             rows of a range must be sorted by load with working ranges that do not overlap",
            size.get_ref()
        )),
    ))
}
