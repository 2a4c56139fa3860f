//! Code stresses of one combination at one point, per category and code family.
//!
//! B31.3 (2018/2020/2022): sustained, occasional and hydrotest stresses by para. 320.2
//! eq. (23a) on the corroded section (`longitudinal_stress_z`); limits S_h·W
//! (para. 302.3.5(c)), 1.33 S_h (para. 302.3.6(a)), S_y (para. 345.4.2(c)). Expansion by
//! para. 319.4.4 eq. (17) on the nominal section; limit eq. (1a), or the liberal eq. (1b)
//! with the point's largest sustained S_L when `[code] liberal` is on.
//! B31.1-2020: eqs. (15), (16) with k, (17) with S_A + f(S_h − S_L), para. 104.8; hydrotest
//! by eq. (15)'s longitudinal stress at the test pressure ≤ 0.9 S_y (para. 102.3.3(B)).

use crate::allow::{allowable, pressure, sustained_temperature, temperatures};
use crate::error::{at_with, StressError};
use crate::points::Point;
use pipedyn_codes::b31_1::{self, OccasionalDuration};
use pipedyn_codes::b31_1_pressure;
use pipedyn_codes::b31_3::expansion::{allowable_range, displacement_stress_range_z};
use pipedyn_codes::b31_3::pressure::hydrotest_limit;
use pipedyn_codes::b31_3::sustained::{
    longitudinal_stress_z, occasional_limit, sustained_limit, LongitudinalPressure,
};
use pipedyn_codes::stress_range_factor::{stress_range_factor, FmInput};
use pipedyn_codes::{CodeFamily, Limit, Loads, Reference};
use pipedyn_model::code::{
    CodeSettings, Combination, LongitudinalPressureForm, OccasionalDurationInput, StressCategory,
};
use pipedyn_model::Model;
use serde::Serialize;

/// The terms behind a point's stress, for the report and hand checks (Pa).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Terms {
    /// B31.3 eq. (23a): axial, bending, torsion, pressure; indices (I_i, I_o, I_t, I_a); S_h.
    Longitudinal {
        s_a: f64,
        s_b: f64,
        s_t: f64,
        s_p: f64,
        indices: [f64; 4],
        s_h: f64,
        pressure: f64,
    },
    /// B31.3 eq. (17) and its allowables.
    Range {
        s_a: f64,
        s_b: f64,
        s_t: f64,
        f: f64,
        n: f64,
        s_c: f64,
        s_h: f64,
        /// Sustained S_L used by eq. (1b) (largest over the sustained combinations).
        s_l: f64,
        /// Eq. (1a).
        s_a_1a: f64,
        /// Eq. (1b) when S_h > S_L.
        s_a_1b: Option<f64>,
    },
    /// B31.1 eqs. (15)–(17): pressure term and moment term.
    B31_1 {
        pressure_term: f64,
        moment_term: f64,
        s_h: f64,
    },
}

/// Stress and allowable of one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluated {
    pub stress: f64,
    pub limit: Limit,
    pub stress_reference: Reference,
    pub terms: Terms,
}

/// Inputs shared by all points of a combination.
pub struct Ctx<'a> {
    pub model: &'a Model,
    pub settings: &'a CodeSettings,
    pub combination: &'a Combination,
}

/// Stress of `loads` at point `p` for the context's category; `with_pressure` = false
/// drops S_p (the second and later terms of a scalar combination). `s_l_sus` is the
/// point's largest sustained S_L (expansion only).
pub fn evaluate(
    cx: &Ctx,
    p: &Point,
    loads: &Loads,
    with_pressure: bool,
    s_l_sus: f64,
) -> Result<Evaluated, StressError> {
    let st = cx.settings;
    let ed = st.edition;
    let c = cx.combination;
    let e = &cx.model.piping.elements[p.element];
    let place = || format!("{} {}", c.name, p.label());
    let pr = if with_pressure { pressure(e, c) } else { 0.0 };
    let b31_1 = ed.family() == CodeFamily::B31_1;
    match c.category {
        StressCategory::Sustained | StressCategory::Occasional | StressCategory::Hydrotest => {
            let t_h = sustained_temperature(cx.model, e, c);
            let a = allowable(st, e, t_h)?;
            if b31_1 {
                let zero = Loads::default();
                let r = match c.category {
                    // hydrotest: the longitudinal stress of eq. (15) at the test pressure
                    StressCategory::Sustained | StressCategory::Hydrotest => {
                        b31_1::sustained(ed, &p.section, &p.sif, loads, pr)
                    }
                    _ => b31_1::occasional(ed, &p.section, &p.sif, loads, &zero, pr),
                }
                .map_err(at_with(place))?;
                let limit = match c.category {
                    StressCategory::Sustained => b31_1::sustained_limit(ed, a.s),
                    StressCategory::Occasional => b31_1::occasional_limit(
                        ed,
                        a.s,
                        match st.occasional_duration {
                            OccasionalDurationInput::TenPercent => {
                                OccasionalDuration::LessThanTenPercent
                            }
                            OccasionalDurationInput::OnePercent => {
                                OccasionalDuration::LessThanOnePercent
                            }
                        },
                    ),
                    // para. 102.3.3(B): 0.9 S_y at test temperature
                    _ => b31_1_pressure::hydrotest_limit(ed, a.s_y),
                }
                .map_err(at_with(place))?;
                return Ok(Evaluated {
                    stress: r.stress,
                    limit,
                    stress_reference: r.reference,
                    terms: Terms::B31_1 {
                        pressure_term: r.pressure_term,
                        moment_term: r.moment_term,
                        s_h: a.s,
                    },
                });
            }
            let form = match st.longitudinal_pressure {
                LongitudinalPressureForm::ThickWall => LongitudinalPressure::ThickWall,
                LongitudinalPressureForm::ThinWall => LongitudinalPressure::ThinWall,
            };
            let r = longitudinal_stress_z(
                ed,
                &p.section,
                &p.sif,
                loads,
                pr,
                form,
                p.z_eff.map(|z| z.1),
            )
            .map_err(at_with(place))?;
            let limit = match c.category {
                StressCategory::Sustained => sustained_limit(ed, a.s, st.weld_strength_reduction),
                StressCategory::Occasional => occasional_limit(ed, a.s),
                _ => hydrotest_limit(ed, a.s_y),
            }
            .map_err(at_with(place))?;
            Ok(Evaluated {
                stress: r.s_l,
                limit,
                stress_reference: r.reference,
                terms: Terms::Longitudinal {
                    s_a: r.s_a,
                    s_b: r.s_b,
                    s_t: r.s_t,
                    s_p: r.s_p,
                    indices: r.indices,
                    s_h: a.s,
                    pressure: pr,
                },
            })
        }
        StressCategory::Expansion => {
            let (t_c, t_h) = temperatures(cx.model, e, c);
            let ac = allowable(st, e, t_c)?;
            let ah = allowable(st, e, t_h)?;
            let (n, _) = st.expansion_cycles(c);
            let fm = FmInput {
                ferrous: ah.ferrous,
                tensile_strength: ah.s_u,
                metal_temperature_c: t_h,
            };
            let f = stress_range_factor(ed, n, &fm).map_err(at_with(place))?;
            if b31_1 {
                let r = b31_1::expansion(ed, &p.section, &p.sif, loads).map_err(at_with(place))?;
                let limit =
                    b31_1::expansion_limit(ed, &f, ac.s, ah.s, s_l_sus).map_err(at_with(place))?;
                return Ok(Evaluated {
                    stress: r.stress,
                    limit,
                    stress_reference: r.reference,
                    terms: Terms::Range {
                        s_a: 0.0,
                        s_b: r.moment_term,
                        s_t: 0.0,
                        f: f.f,
                        n,
                        s_c: ac.s,
                        s_h: ah.s,
                        s_l: s_l_sus,
                        s_a_1a: f.f * (1.25 * ac.s + 0.25 * ah.s),
                        s_a_1b: Some(limit.value),
                    },
                });
            }
            let r =
                displacement_stress_range_z(ed, &p.section, &p.sif, loads, p.z_eff.map(|z| z.0))
                    .map_err(at_with(place))?;
            let l1a = allowable_range(ed, &f, ac.s, ah.s, None).map_err(at_with(place))?;
            let l1b = if ah.s > s_l_sus {
                Some(allowable_range(ed, &f, ac.s, ah.s, Some(s_l_sus)).map_err(at_with(place))?)
            } else {
                None
            };
            let limit = match (st.liberal, l1b) {
                (true, Some(l)) => l,
                _ => l1a,
            };
            Ok(Evaluated {
                stress: r.s_e,
                limit,
                stress_reference: r.reference,
                terms: Terms::Range {
                    s_a: r.s_a,
                    s_b: r.s_b,
                    s_t: r.s_t,
                    f: f.f,
                    n,
                    s_c: ac.s,
                    s_h: ah.s,
                    s_l: s_l_sus,
                    s_a_1a: l1a.value,
                    s_a_1b: l1b.map(|l| l.value),
                },
            })
        }
        StressCategory::Operating => Err(StressError::Unsupported {
            combination: c.name.clone(),
            reason: "operating combinations carry no code check".into(),
        }),
    }
}
