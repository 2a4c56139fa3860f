//! Allowable stresses and the temperatures and pressures of an element in a combination.
//!
//! - Basic allowable S at a temperature: the user's `[[code.allowable]]` table of the
//!   element's material when given, else the built-in table (B31.3 / B31.1 Table A-1, see
//!   `pipedyn_codes::allowables`), straight-line interpolated.
//! - S_h: at the hottest metal temperature of the combination's thermal states (B31.3
//!   para. 302.3.5(d), "at the maximum metal temperature expected during the displacement
//!   cycle"); for sustained and occasional combinations the element's design temperature
//!   takes precedence when given.
//! - S_c: at the coldest of the installation temperature and the states' temperatures
//!   ("minimum metal temperature").
//! - Pressure: the largest of the element's pressures in the combination's pressure states.

use crate::error::{at_with, StressError};
use pipedyn_codes::allowables::basic_allowable;
use pipedyn_codes::b31_3::pressure::YMaterial;
use pipedyn_model::code::{builtin_allowables as builtin, CodeSettings, Combination};
use pipedyn_model::{ElementPiping, Model};

/// Allowable data of a material at one temperature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MaterialAllowable {
    /// Basic allowable S, Pa.
    pub s: f64,
    /// Specified minimum tensile strength, Pa.
    pub s_u: f64,
    /// Specified minimum yield strength, Pa.
    pub s_y: f64,
    pub ferrous: bool,
}

/// Table 304.1.1 material class of an element's material (user materials: ferritic when
/// declared ferrous, else "other ductile").
pub fn y_class(settings: &CodeSettings, id: &str) -> YMaterial {
    if let Some((_, u)) = settings.allowables.iter().find(|(m, _)| m == id) {
        return if u.ferrous {
            YMaterial::Ferritic
        } else {
            YMaterial::OtherDuctile
        };
    }
    builtin(id).map_or(YMaterial::OtherDuctile, |b| b.1)
}

/// S, S_u, S_y of element `e`'s material at `temp_c`.
pub fn allowable(
    settings: &CodeSettings,
    e: &ElementPiping,
    temp_c: f64,
) -> Result<MaterialAllowable, StressError> {
    let place = || format!("element {}-{} at {temp_c:.1} °C", e.run.0, e.run.1);
    if let Some((_, u)) = settings.allowables.iter().find(|(m, _)| *m == e.material) {
        return Ok(MaterialAllowable {
            s: u.at(temp_c).map_err(at_with(place))?,
            s_u: u.s_u,
            s_y: u.s_y,
            ferrous: u.ferrous,
        });
    }
    let Some((m, _)) = builtin(&e.material) else {
        return Err(StressError::NoAllowables {
            from: e.run.0,
            to: e.run.1,
            material: e.material.clone(),
        });
    };
    let a = basic_allowable(m, settings.edition, temp_c).map_err(at_with(place))?;
    Ok(MaterialAllowable {
        s: a.s,
        s_u: a.s_u,
        s_y: a.s_y,
        ferrous: m.ferrous(),
    })
}

/// Element temperature in a thermal state (installation temperature when the element
/// gives none for it).
fn temp_in(model: &Model, e: &ElementPiping, state: &str) -> f64 {
    e.temperatures
        .iter()
        .find(|(s, _)| s == state)
        .map_or(model.piping.installation_temperature, |(_, t)| *t)
}

/// (cold, hot) metal temperatures of element `e` over the combination's thermal states.
pub fn temperatures(model: &Model, e: &ElementPiping, c: &Combination) -> (f64, f64) {
    let t0 = model.piping.installation_temperature;
    let mut cold = t0;
    let mut hot = t0;
    for s in &c.thermal_states {
        let t = temp_in(model, e, s);
        cold = cold.min(t);
        hot = hot.max(t);
    }
    (cold, hot)
}

/// Hot temperature for sustained/occasional allowables: design temperature if given, else
/// the hottest of the combination's states (all states when it names none).
pub fn sustained_temperature(model: &Model, e: &ElementPiping, c: &Combination) -> f64 {
    if let Some(t) = e.design_temperature {
        return t;
    }
    if c.thermal_states.is_empty() {
        return e
            .temperatures
            .iter()
            .map(|(_, t)| *t)
            .fold(model.piping.installation_temperature, f64::max);
    }
    temperatures(model, e, c).1
}

/// Largest pressure of element `e` over the combination's pressure states, Pa.
pub fn pressure(e: &ElementPiping, c: &Combination) -> f64 {
    c.pressure_states
        .iter()
        .filter_map(|s| e.pressures.iter().find(|(n, _)| n == s).map(|(_, p)| *p))
        .fold(0.0, f64::max)
}
