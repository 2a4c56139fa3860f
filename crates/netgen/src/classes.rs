//! Line classes of the synthetic plant: pipe size, schedule, material, service conditions
//! and the support span that goes with the size.

/// One line class (a line of the line list): every element of a route has the same class.
#[derive(Debug, Clone, PartialEq)]
pub struct LineClass {
    /// Section name written to the model file (`"24in-STD"`).
    pub section: String,
    /// Nominal pipe size as the model file spells it (`"1-1/2"`, `"24"`).
    pub nps: &'static str,
    pub schedule: &'static str,
    /// Built-in material id of `pipedyn-model` (`"A106-B"`, `"A312-TP304"`).
    pub material: &'static str,
    /// Operating temperature of thermal state T1, °C.
    pub temperature_c: f64,
    /// Operating pressure of pressure state P1, MPa.
    pub pressure_mpa: f64,
    /// Contents density, kg/m³.
    pub fluid_density: f64,
    /// Insulation thickness, mm (0 = bare).
    pub insulation_mm: f64,
}

/// Mineral wool pipe section density, kg/m³ (the 100–140 kg/m³ range of EN 14303 preformed
/// pipe sections; the value of `examples/pump_discharge.toml`).
pub const INSULATION_DENSITY: f64 = 130.0;

/// The NPS as a number of inches (`"1-1/2"` → 1.5).
pub fn nps_inches(nps: &str) -> f64 {
    match nps {
        "1/2" => 0.5,
        "3/4" => 0.75,
        "1-1/4" => 1.25,
        "1-1/2" => 1.5,
        "2-1/2" => 2.5,
        "3-1/2" => 3.5,
        n => n.parse().unwrap_or(1.0),
    }
}

/// Long-radius elbow radius, mm: ASME B16.9 long-radius elbows have R = 1.5 × NPS (in
/// inches) for NPS ≥ 3/4. `pipedyn-model` uses the millimetre value B16.9 prints, which is
/// this value rounded; planning adds [`BEND_MARGIN`] so rounding never matters.
pub fn long_radius_mm(nps: &str) -> i64 {
    (1.5 * nps_inches(nps) * 25.4).ceil() as i64
}

/// Straight pipe kept between a bend's tangent point and the next node, mm.
pub const BEND_MARGIN: i64 = 200;

/// Suggested support span for water service, mm: ASME B31.1-2004 Table 121.5 (suggested
/// pipe support spacing, water service, ft: NPS 1: 7, 2: 10, 3: 12, 4: 14, 6: 17, 8: 19,
/// 12: 23, 16: 27, 20: 30, 24: 32), linear between the tabulated sizes.
pub fn support_span_mm(nps: &str) -> i64 {
    const TABLE: [(f64, f64); 10] = [
        (1.0, 7.0),
        (2.0, 10.0),
        (3.0, 12.0),
        (4.0, 14.0),
        (6.0, 17.0),
        (8.0, 19.0),
        (12.0, 23.0),
        (16.0, 27.0),
        (20.0, 30.0),
        (24.0, 32.0),
    ];
    let d = nps_inches(nps).clamp(1.0, 24.0);
    let ft = TABLE
        .windows(2)
        .find(|w| d <= w[1].0)
        .map(|w| w[0].1 + (w[1].1 - w[0].1) * (d - w[0].0) / (w[1].0 - w[0].0))
        .unwrap_or(32.0);
    (ft * 304.8).round() as i64
}

/// Largest element length of a class, mm: a third of the support span (every span carries at
/// least two intermediate nodes), and no longer than the mass-point piece of
/// `pipedyn-model` at its default 33 Hz mass modelling frequency (with 3 % margin for the
/// millimetre rounding of the stations), so that `mass_points = "auto"` finds nothing to add
/// and the generated node count is the solver's.
pub fn max_element_mm(class: &LineClass) -> i64 {
    let span = support_span_mm(class.nps) / 3;
    match mass_point_piece_m(class) {
        Some(piece) => span.min((0.97 * piece * 1000.0).floor() as i64),
        None => span,
    }
}

/// Longest straight piece of the class for `pipedyn-model`'s mass-point rule at 33 Hz, m
/// (`None` if its pipe size or material is not in the model's tables), with the model's own
/// tube mass per length and section; E at the 21 °C installation temperature.
pub fn mass_point_piece_m(class: &LineClass) -> Option<f64> {
    use pipedyn_model::data::{materials, pipes};
    let size = pipes::lookup(class.nps, class.schedule).ok()?;
    let (od, wall) = size.od_wall_m(pipedyn_units::UnitSystem::SI);
    let mat = materials::find(class.material)?;
    let e = mat.modulus(21.0).ok()?;
    let m = pipedyn_model::MassPerLength::of_tube(
        od,
        wall,
        mat.density,
        class.fluid_density,
        class.insulation_mm * 1e-3,
        INSULATION_DENSITY,
    );
    let i = pipedyn_fem::Section::tube("", od, wall).iy;
    let f = pipedyn_model::validate::DEFAULT_FREQUENCY_HZ;
    Some(pipedyn_model::validate::mass_point_max_piece(
        e * i,
        m.total(),
        f,
    ))
}

/// Weight of a valve with its two weld-neck flanges, kg, and its face-to-face length, mm.
/// Face-to-face: ASME B16.10, Class 300 flanged gate valves (NPS 1: 165, 2: 216, 3: 283,
/// 4: 305, 6: 403, 8: 419, 10: 457, 12: 502 mm). Weight: a synthetic benchmark value
/// W = 13 kg × NPS^1.6, scaled so that NPS 8 gives the 360 kg of the Class 300 gate valve
/// with flanges of `examples/pump_discharge.toml` (not data-sheet data).
pub fn valve(nps: &str) -> (i64, f64) {
    let d = nps_inches(nps);
    let len = match d {
        x if x <= 1.0 => 165,
        x if x <= 2.0 => 216,
        x if x <= 3.0 => 283,
        x if x <= 4.0 => 305,
        x if x <= 6.0 => 403,
        x if x <= 8.0 => 419,
        x if x <= 10.0 => 457,
        _ => 502,
    };
    (len, (13.0 * d.powf(1.6)).round())
}

/// The line classes, by level: 0 main header, 1 sub-header, 2 branch, 3 drain.
pub fn classes(level: usize, pick: usize) -> LineClass {
    // (nps, schedule, material, °C, MPa, kg/m³ contents, insulation mm)
    // Contents: water at the stated temperature, densities rounded from IAPWS-IF97
    // (Wagner & Kretzschmar, "International Steam Tables", 2nd ed., 2008): 250 °C 799,
    // 200 °C 865, 150 °C 917, 60 °C 983 kg/m³.
    const HEADERS: [(&str, &str); 4] = [("16", "STD"), ("18", "STD"), ("20", "STD"), ("24", "STD")];
    const SUBS: [(&str, &str); 4] = [("6", "40"), ("8", "40"), ("10", "40"), ("12", "STD")];
    const BRANCHES: [(&str, &str, &str); 4] = [
        ("2", "80", "A106-B"),
        ("3", "40", "A106-B"),
        ("4", "40", "A106-B"),
        ("3", "40S", "A312-TP304"),
    ];
    let (nps, schedule, material, t, p, rho, ins) = match level {
        0 => {
            let (n, s) = HEADERS[pick % HEADERS.len()];
            (n, s, "A106-B", 250.0, 4.0, 799.0, 100.0)
        }
        1 => {
            let (n, s) = SUBS[pick % SUBS.len()];
            (n, s, "A106-B", 200.0, 2.0, 865.0, 80.0)
        }
        2 => {
            let (n, s, m) = BRANCHES[pick % BRANCHES.len()];
            (n, s, m, 150.0, 1.0, 917.0, 50.0)
        }
        _ => ("1", "80", "A106-B", 60.0, 1.0, 983.0, 0.0),
    };
    LineClass {
        section: format!("{}in-{}", nps.replace('/', "_"), schedule),
        nps,
        schedule,
        material,
        temperature_c: t,
        pressure_mpa: p,
        fluid_density: rho,
        insulation_mm: ins,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn span_table_values_and_interpolation() {
        assert_eq!(support_span_mm("2"), 3048);
        assert_eq!(support_span_mm("24"), 9754);
        // NPS 10 halfway between 8 (19 ft) and 12 (23 ft): 21 ft.
        assert_eq!(support_span_mm("10"), 6401);
        assert_eq!(support_span_mm("1-1/2"), (8.5 * 304.8_f64).round() as i64);
    }

    #[test]
    fn long_radius_is_one_and_a_half_diameters() {
        assert_eq!(long_radius_mm("6"), 229); // B16.9 prints 229 mm
        assert_eq!(long_radius_mm("24"), 915); // 914.4 rounded up: planning only
    }
}
