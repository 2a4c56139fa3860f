//! Natural frequencies and mode shapes: K φ = ω² M φ on the dynamic system (snubbers
//! active), by shift-invert Lanczos with a Sturm-sequence check (`pipedyn-linalg::eigen`);
//! then the modal data engineers use: participation factors, effective modal mass per global
//! direction and its cumulative fraction (Chopra, *Dynamics of Structures*, 4th ed., §13.2:
//! Γₙ = φₙᵀ M r / φₙᵀ M φₙ, effective mass Γₙ² for unit modal mass).

mod data;
pub mod screening;

pub use data::{influence_vector, DynamicSystem, Influence};

use crate::AnalysisError;
use pipedyn_fem::{Dof, MassModel, Structure};
use pipedyn_linalg::eigen::{self, EigenRequest, SturmCheck};
use serde::Serialize;

/// What to compute.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ModalParams {
    /// The lowest N modes.
    pub modes: Option<usize>,
    /// Every mode below this frequency, Hz (both given: whichever gives more modes).
    pub cutoff_hz: Option<f64>,
    pub mass: MassModel,
}

/// Frequencies below this are rigid-body (mechanism) modes: no real piping mode is that low.
pub const RIGID_BODY_HZ: f64 = 1e-3;

#[derive(Debug, Clone, Serialize)]
pub struct Mode {
    pub number: usize,
    pub frequency_hz: f64,
    pub omega: f64,
    pub period_s: f64,
    /// Participation factor Γ per global direction X, Y, Z (unit modal mass), kg^½.
    pub participation: [f64; 3],
    /// Effective modal mass Γ² per direction, kg.
    pub effective_mass: [f64; 3],
    /// Cumulative effective mass fraction up to this mode, per direction.
    pub cumulative_fraction: [f64; 3],
    /// Node label and DOF of the largest translation.
    pub dominant: (u32, Dof),
    pub rigid_body: bool,
}

/// The eigen solve's own check, carried into the results.
#[derive(Debug, Clone, Serialize)]
pub struct ModalCheck {
    pub sturm_shift: f64,
    pub sturm_expected_below: usize,
    pub sturm_found_below: usize,
    pub sturm_passed: bool,
    pub max_relative_residual: f64,
    pub max_orthogonality_error: f64,
    pub factorizations: usize,
    pub solves: usize,
    pub seconds: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct ModalResult {
    pub mass_model: MassModel,
    pub modes: Vec<Mode>,
    /// Mass-normalised shapes at the deck nodes, per mode (global axes).
    pub shapes: Vec<Vec<[f64; 6]>>,
    /// The same on the free DOFs of the dynamic system (for response analyses).
    #[serde(skip)]
    pub free_shapes: Vec<Vec<f64>>,
    /// Total mass per direction that a rigid base translation moves (rᵀ M r on free DOFs), kg:
    /// the base shear per unit rigid base acceleration.
    pub total_mass: [f64; 3],
    /// Mass of the free DOFs per direction, `r_fᵀ M_ff r_f` (see
    /// [`data::Influence::free_mass`]), kg: the sum of the effective masses of all modes, the
    /// denominator of the effective-mass percentages and cumulative fractions.
    pub participating_mass: [f64; 3],
    pub check: ModalCheck,
    /// What the user must know about these modes (empty: nothing). Filled by
    /// [`ModalResult::check_mass_modelling`].
    pub warnings: Vec<ModalWarning>,
}

/// A typed warning of a modal analysis, for the reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum ModalWarning {
    /// Modes above the mass modelling frequency `f_m` of the model's mass points: the
    /// mass points are spaced to resolve the modes up to `f_m` (the model's
    /// `mass_points` rule), so the frequencies and shapes of modes `first_mode..=last_mode`
    /// (up to `highest_hz`) are not resolved by the discretisation. Refine the mass points
    /// (a higher `mass_points` frequency or a modal `cutoff`) or do not use those modes.
    ModesAboveMassModelling {
        mass_modelling_hz: f64,
        first_mode: usize,
        last_mode: usize,
        highest_hz: f64,
    },
}

impl std::fmt::Display for ModalWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModalWarning::ModesAboveMassModelling {
                mass_modelling_hz,
                first_mode,
                last_mode,
                highest_hz,
            } => write!(
                f,
                "modes {first_mode} to {last_mode} (up to {highest_hz:.1} Hz) are above the mass modelling frequency {mass_modelling_hz:.1} Hz: the mass points do not resolve them (raise `mass_points` or the modal cutoff to use them)"
            ),
        }
    }
}

impl ModalResult {
    pub fn frequencies(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.frequency_hz).collect()
    }

    /// Record a [`ModalWarning::ModesAboveMassModelling`] when modes lie above the mass
    /// modelling frequency `mass_modelling_hz` (Hz) the mass points were generated for;
    /// returns whether it did. A mode within 1e-9 relative of it counts as resolved.
    pub fn check_mass_modelling(&mut self, mass_modelling_hz: f64) -> bool {
        let above: Vec<&Mode> = self
            .modes
            .iter()
            .filter(|m| m.frequency_hz > mass_modelling_hz * (1.0 + 1e-9))
            .collect();
        let (Some(first), Some(last)) = (above.first(), above.last()) else {
            return false;
        };
        let w = ModalWarning::ModesAboveMassModelling {
            mass_modelling_hz,
            first_mode: first.number,
            last_mode: last.number,
            highest_hz: last.frequency_hz,
        };
        self.warnings
            .retain(|x| !matches!(x, ModalWarning::ModesAboveMassModelling { .. }));
        self.warnings.push(w);
        true
    }
}

/// Solve the eigenproblem and derive the modal data.
pub fn solve(
    s: &Structure,
    p: &ModalParams,
) -> Result<(ModalResult, DynamicSystem), AnalysisError> {
    let dynsys = DynamicSystem::new(s, p.mass)?;
    let result = solve_on(s, &dynsys, p)?;
    Ok((result, dynsys))
}

pub fn solve_on(
    s: &Structure,
    d: &DynamicSystem,
    p: &ModalParams,
) -> Result<ModalResult, AnalysisError> {
    if d.m.ff.diagonal().iter().all(|&v| v == 0.0) {
        return Err(AnalysisError::NoMass);
    }
    let n_free = d.system.n_free();
    let req = EigenRequest {
        n_modes: p.modes.map(|n| n.min(n_free)),
        max_eigenvalue: p
            .cutoff_hz
            .map(|f| (2.0 * std::f64::consts::PI * f).powi(2)),
        ..EigenRequest::default()
    };
    let sol = eigen::solve(&d.k.ff, &d.m.ff, &req)?;
    let SturmCheck {
        shift,
        expected_below,
        found_below,
        passed,
    } = sol.check;
    let directions = [0, 1, 2].map(|k| influence_vector(d, pipedyn_fem::Axis::ALL[k].unit()));
    let total_mass: [f64; 3] = std::array::from_fn(|k| directions[k].total_mass);
    let participating_mass: [f64; 3] = std::array::from_fn(|k| directions[k].free_mass);
    // each mode on its own (on the cores: at 578k DOF the 50 shapes' signs, participation
    // factors and node expansions took 0.37 s on one), then the cumulative sums in order
    struct Shaped {
        phi: Vec<f64>,
        gamma: [f64; 3],
        deck: Vec<[f64; 6]>,
        dominant: (u32, Dof),
    }
    let n_deck = d.system.mesh.n_deck_nodes;
    let held = vec![0.0; d.system.dofs.n_held()];
    let shaped: Vec<Shaped> = {
        use rayon::prelude::*;
        sol.vectors
            .into_par_iter()
            .map(|mut phi| {
                // deterministic sign: largest component positive
                let big = phi
                    .iter()
                    .fold(0.0_f64, |a, &v| if v.abs() > a.abs() { v } else { a });
                if big < 0.0 {
                    phi.iter_mut().for_each(|v| *v = -*v);
                }
                let gamma: [f64; 3] = std::array::from_fn(|k| dot(&phi, &directions[k].free_load));
                let mut node_shape = d.system.dofs.expand(&phi, &held);
                node_shape.truncate(n_deck);
                node_shape.shrink_to_fit();
                let dominant = dominant_translation(s, &node_shape);
                Shaped {
                    phi,
                    gamma,
                    deck: node_shape,
                    dominant,
                }
            })
            .collect()
    };
    let mut cumulative = [0.0; 3];
    let mut modes = Vec::with_capacity(shaped.len());
    let mut shapes = Vec::with_capacity(shaped.len());
    let mut free_shapes = Vec::with_capacity(shaped.len());
    for (i, (&lambda, m)) in sol.values.iter().zip(shaped).enumerate() {
        let Shaped {
            phi,
            gamma,
            deck,
            dominant,
        } = m;
        let omega = lambda.max(0.0).sqrt();
        let f = omega / (2.0 * std::f64::consts::PI);
        let eff = gamma.map(|g| g * g);
        for k in 0..3 {
            cumulative[k] += eff[k];
        }
        modes.push(Mode {
            number: i + 1,
            frequency_hz: f,
            omega,
            period_s: if f > 0.0 { 1.0 / f } else { f64::INFINITY },
            participation: gamma,
            effective_mass: eff,
            cumulative_fraction: std::array::from_fn(|k| {
                if participating_mass[k] > 0.0 {
                    cumulative[k] / participating_mass[k]
                } else {
                    0.0
                }
            }),
            dominant,
            rigid_body: f < RIGID_BODY_HZ,
        });
        shapes.push(deck);
        free_shapes.push(phi);
    }
    if modes.iter().any(|m| !m.period_s.is_finite()) {
        // A rigid-body mode at exactly 0 Hz: name the unsupported nodes when there are.
        d.system.check_supported(s)?;
    }
    let result = ModalResult {
        mass_model: d.mass_model,
        modes,
        shapes,
        free_shapes,
        total_mass,
        participating_mass,
        check: ModalCheck {
            sturm_shift: shift,
            sturm_expected_below: expected_below,
            sturm_found_below: found_below,
            sturm_passed: passed,
            max_relative_residual: sol.stats.max_relative_residual,
            max_orthogonality_error: sol.stats.max_orthogonality_error,
            factorizations: sol.stats.factorizations,
            solves: sol.stats.solves,
            seconds: sol.stats.seconds,
        },
        warnings: Vec::new(),
    };
    crate::finite::guard("modal", &result)?;
    Ok(result)
}

pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn dominant_translation(s: &Structure, shape: &[[f64; 6]]) -> (u32, Dof) {
    let mut best = (0.0, 0, Dof::UX);
    for (n, u) in shape.iter().enumerate() {
        for k in 0..3 {
            if u[k].abs() > best.0 {
                best = (u[k].abs(), n, Dof::ALL[k]);
            }
        }
    }
    (s.nodes.get(best.1).map_or(0, |n| n.label), best.2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three modes at 10, 40 and 124 Hz against a 33 Hz mass modelling frequency: modes 2
    /// and 3 are flagged, with the highest frequency; at 200 Hz nothing is.
    #[test]
    fn modes_above_the_mass_modelling_frequency_are_flagged() {
        let mode = |number: usize, f: f64| Mode {
            number,
            frequency_hz: f,
            omega: 2.0 * std::f64::consts::PI * f,
            period_s: 1.0 / f,
            participation: [0.0; 3],
            effective_mass: [0.0; 3],
            cumulative_fraction: [0.0; 3],
            dominant: (10, Dof::UX),
            rigid_body: false,
        };
        let mut r = ModalResult {
            mass_model: MassModel::Lumped,
            modes: vec![mode(1, 10.0), mode(2, 40.0), mode(3, 124.0)],
            shapes: vec![],
            free_shapes: vec![],
            total_mass: [0.0; 3],
            participating_mass: [0.0; 3],
            check: ModalCheck {
                sturm_shift: 0.0,
                sturm_expected_below: 0,
                sturm_found_below: 0,
                sturm_passed: true,
                max_relative_residual: 0.0,
                max_orthogonality_error: 0.0,
                factorizations: 0,
                solves: 0,
                seconds: 0.0,
            },
            warnings: vec![],
        };
        assert!(!r.check_mass_modelling(200.0));
        assert!(r.warnings.is_empty());
        assert!(r.check_mass_modelling(33.0));
        assert_eq!(
            r.warnings,
            vec![ModalWarning::ModesAboveMassModelling {
                mass_modelling_hz: 33.0,
                first_mode: 2,
                last_mode: 3,
                highest_hz: 124.0
            }]
        );
        assert!(r.warnings[0].to_string().contains("modes 2 to 3"));
        // checking again replaces, never duplicates
        assert!(r.check_mass_modelling(33.0));
        assert_eq!(r.warnings.len(), 1);
    }
}
