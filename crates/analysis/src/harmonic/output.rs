//! Results of a harmonic analysis: frequency-response curves at chosen node DOFs with their
//! peaks, element end-force and support-load amplitudes, and the dynamic amplification
//! factor `|X(Ω)| / |X_static|` of every quantity (Chopra §3.2, eq. 3.2.11: `R_d`).

use super::basis::free_eq;
use super::governing::GoverningEnd;
use super::recover::{element_end_forces, held_forces, support_load};
use pipedyn_fem::{Dof, ElemIx, NodeIx, Partitioned, System};
use serde::Serialize;

/// A complex amplitude: `x(t) = Re((re + i·im) e^{iΩt})`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Phasor {
    pub re: f64,
    pub im: f64,
}

impl Phasor {
    pub fn amplitude(self) -> f64 {
        self.re.hypot(self.im)
    }
    /// Phase angle, degrees, in (−180, 180]: the response lags the load by −phase.
    pub fn phase_deg(self) -> f64 {
        self.im.atan2(self.re).to_degrees()
    }
}

/// A local maximum of a frequency-response curve (a resonance peak of the sweep).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Peak {
    pub frequency_hz: f64,
    pub amplitude: f64,
}

/// The response of one node DOF over the sweep (displacement relative to the base, m/rad).
#[derive(Debug, Clone, Serialize)]
pub struct DofResponse {
    pub node: NodeIx,
    pub label: u32,
    pub dof: Dof,
    pub response: Vec<Phasor>,
    /// The static response to the load amplitudes (Ω = 0).
    pub static_value: Phasor,
    /// |u(Ω)| / |u_static|; `None` where the static response is zero (always under base
    /// displacement alone: a rigid translation).
    pub daf: Vec<Option<f64>>,
    pub peaks: Vec<Peak>,
    /// Under base motion: the absolute displacement `u + r u_g` per frequency (translations
    /// move with the ground `u_g`, rotations do not); `None` without base motion. Its ratio
    /// to the ground amplitude is the transmissibility (Chopra §3.6, eq. 3.6.4).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub absolute: Option<Vec<Phasor>>,
}

/// End-force amplitudes of one deck element (layout of the static element forces).
#[derive(Debug, Clone, Serialize)]
pub struct ElementResponse {
    pub element: ElemIx,
    pub label: u32,
    pub amplitude: Vec<[f64; 12]>,
    pub static_amplitude: [f64; 12],
    pub daf: Vec<[Option<f64>; 12]>,
}

/// Support-load amplitudes at one supported node, global axes.
#[derive(Debug, Clone, Serialize)]
pub struct SupportResponse {
    pub node: NodeIx,
    pub label: u32,
    pub amplitude: Vec<[f64; 6]>,
    pub static_amplitude: [f64; 6],
    pub daf: Vec<[Option<f64>; 6]>,
}

/// The solution's own check.
#[derive(Debug, Clone, Serialize)]
pub struct HarmonicCheck {
    /// Modes superposed (0 for the direct solution).
    pub modes: usize,
    /// `‖(K − Ω²M + iB)u − f‖/‖f‖` per frequency where the damping has a matrix form
    /// (direct: always; modal: Rayleigh damping — then it is the truncation error).
    pub residual: Option<Vec<f64>>,
}

#[derive(Debug, Clone, Serialize)]
pub struct HarmonicResult {
    pub frequencies_hz: Vec<f64>,
    pub dofs: Vec<DofResponse>,
    pub elements: Vec<ElementResponse>,
    pub supports: Vec<SupportResponse>,
    /// Every deck element, layout of the static element forces (`[end i | end j]`, N, V_y,
    /// V_z, T, M_y, M_z in the end's local axes): per component the largest amplitude
    /// `|X(Ω)|` (magnitude of the complex amplitude, phase removed) over the sweep and the
    /// frequency where it occurs (the governing frequency of that component).
    ///
    /// Phase: each component's amplitude is the peak of its own sinusoid, reached at its
    /// own instant; taking it component by component (and a resultant such as
    /// `√(M_y² + M_z²)` from the component peaks) bounds the true peak of the resultant,
    /// which is at most that and at least `1/√2` of it — conservative, exact for a
    /// response in phase (one dominant mode, undamped load in phase). Over a sweep, each
    /// component takes its own governing frequency: conservative again (the steady state
    /// is at one frequency at a time).
    pub element_envelope: Vec<[Peak; 12]>,
    /// Every deck element, `[end i, end j]`: the end forces at the end's governing
    /// frequency — the code-check envelope, method in [`super::governing`].
    pub governing: Vec<[GoverningEnd; 2]>,
    /// Σ support loads + Σ applied forces = Σ inertia + Σ damping, on the complex
    /// amplitudes at every frequency of the sweep (the sums are magnitudes).
    pub equilibrium: crate::support_loads::DynamicEquilibrium,
    pub check: HarmonicCheck,
}

impl HarmonicResult {
    /// The element-force envelope as magnitudes, per deck element `[end i | end j]`, the
    /// layout of `statics::StaticCaseResult::element_forces` (a code-check force set).
    pub fn envelope_forces(&self) -> Vec<[f64; 12]> {
        self.element_envelope
            .iter()
            .map(|e| std::array::from_fn(|k| e[k].amplitude))
            .collect()
    }

    /// The code-check force set of the sweep, per deck element `[end i | end j]` (layout of
    /// `statics::StaticCaseResult::element_forces`): each end's six amplitudes at its
    /// governing frequency ([`super::governing`]: one frequency per end, the largest
    /// complex moment vector; component amplitudes bound the in-cycle values).
    pub fn code_forces(&self) -> Vec<[f64; 12]> {
        self.governing
            .iter()
            .map(|g| std::array::from_fn(|k| g[k / 6].amplitudes[k % 6]))
            .collect()
    }
}

/// One solution of the sweep with what the support loads and the check need: the
/// displacement, its part whose inertia counts (the modes — the static correction is
/// quasi-static — or all of it for the direct solution), the excitation frequency, and the
/// free-DOF damping force summed per direction (complex).
pub(crate) struct Solution<'u> {
    pub u: (&'u [f64], &'u [f64]),
    pub inertial: (&'u [f64], &'u [f64]),
    pub omega: f64,
    pub damping: [(f64, f64); 3],
}

/// Complex recovered quantities of one solution (the static one or one frequency).
pub(crate) struct Sample {
    dofs: Vec<Phasor>,
    absolute: Vec<Phasor>,
    elements: Vec<[f64; 12]>,
    supports: Vec<[f64; 6]>,
}

pub(crate) struct Collector<'a> {
    system: &'a System,
    k: &'a Partitioned,
    d: &'a crate::modal::DynamicSystem,
    /// The base motion's held inertia, ground acceleration and displacement.
    base: super::load::BaseTerms,
    /// Σ applied forces per direction (complex).
    applied: [(f64, f64); 3],
    mass: crate::support_loads::MassSums,
    envelope: Vec<[Peak; 12]>,
    governing: Vec<[GoverningEnd; 2]>,
    equilibrium: crate::support_loads::DynamicEquilibrium,
    dofs: Vec<(NodeIx, u32, Dof, Option<usize>)>,
    elements: Vec<(ElemIx, u32)>,
    supports: Vec<(NodeIx, u32)>,
    samples: Vec<Sample>,
}

impl<'a> Collector<'a> {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        s: &pipedyn_fem::Structure,
        d: &'a crate::modal::DynamicSystem,
        dofs: &[(NodeIx, Dof)],
        elements: &[ElemIx],
        supports: &[NodeIx],
        base: super::load::BaseTerms,
        applied: [(f64, f64); 3],
    ) -> Collector<'a> {
        let system = &d.system;
        Collector {
            system,
            k: &d.k,
            d,
            base,
            applied,
            mass: crate::support_loads::MassSums::new(d),
            envelope: vec![
                [Peak {
                    frequency_hz: 0.0,
                    amplitude: 0.0
                }; 12];
                s.elements.len()
            ],
            governing: vec![[GoverningEnd::ZERO; 2]; s.elements.len()],
            equilibrium: Default::default(),
            dofs: dofs
                .iter()
                .map(|&(n, d)| (n, s.nodes[n.0].label, d, free_eq(system, n, d)))
                .collect(),
            elements: elements
                .iter()
                .map(|&e| (e, s.elements[e.0].label))
                .collect(),
            supports: supports.iter().map(|&n| (n, s.nodes[n.0].label)).collect(),
            samples: Vec::new(),
        }
    }

    /// Recover the chosen quantities of one solution and keep them; `frequency_hz: None`
    /// for the static reference (no envelope, no check).
    pub fn record(&mut self, sol: &Solution, frequency_hz: Option<f64>) {
        let sys = self.system;
        let u = sol.u;
        let dofs: Vec<Phasor> = self
            .dofs
            .iter()
            .map(|d| match d.3 {
                Some(i) => Phasor {
                    re: u.0[i],
                    im: u.1[i],
                },
                None => Phasor { re: 0.0, im: 0.0 },
            })
            .collect();
        let elements = self
            .elements
            .iter()
            .map(|(e, _)| {
                let (a, b) = (
                    element_end_forces(sys, e.0, u.0),
                    element_end_forces(sys, e.0, u.1),
                );
                std::array::from_fn(|k| a[k].hypot(b[k]))
            })
            .collect();
        // held rows K_sf u − Ω² M_sf u_inertial + (M_sf r_f + M_ss r_s) A
        let w2 = sol.omega * sol.omega;
        let (base_held, base_accel) = self.base.at(w2);
        let held = |x: &[f64], xi: &[f64], base: &[f64]| {
            let mut h = held_forces(sys, self.k, x);
            if !self.d.m.sf.is_empty() {
                let m = crate::support_loads::held_inertia(self.d, xi);
                h.iter_mut().zip(&m).for_each(|(a, b)| *a -= w2 * b);
            }
            h.iter_mut().zip(base).for_each(|(a, b)| *a += b);
            h
        };
        let h_re = held(u.0, sol.inertial.0, &base_held.0);
        let h_im = held(u.1, sol.inertial.1, &base_held.1);
        let mut sum = [(0.0, 0.0); 3];
        let supports = self
            .supports
            .iter()
            .map(|(n, _)| {
                let a = support_load(sys, *n, u.0, &h_re);
                let b = support_load(sys, *n, u.1, &h_im);
                for k in 0..3 {
                    sum[k].0 += a[k];
                    sum[k].1 += b[k];
                }
                std::array::from_fn(|k| a[k].hypot(b[k]))
            })
            .collect();
        if let Some(f) = frequency_hz {
            let parts = crate::end_forces::deck_end_forces(sys, &[u.0, u.1]);
            for (e, (a, b)) in parts[0].iter().zip(&parts[1]).enumerate() {
                for end in 0..2 {
                    let r = 6 * end..6 * end + 6;
                    self.governing[e][end].offer(f, &a[r.clone()], &b[r]);
                }
                for (k, p) in self.envelope[e].iter_mut().enumerate() {
                    let amp = a[k].hypot(b[k]);
                    if amp > p.amplitude {
                        *p = Peak {
                            frequency_hz: f,
                            amplitude: amp,
                        };
                    }
                }
            }
            // Σ M ü_tot = −Ω² p_k·u_inertial + r_kᵀ M r A
            let dotp = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
            let inertia: [(f64, f64); 3] = std::array::from_fn(|k| {
                let rigid = |part: fn(&(f64, f64)) -> f64| -> f64 {
                    (0..3)
                        .map(|c| self.mass.rigid[k][c] * part(&base_accel[c]))
                        .sum()
                };
                (
                    -w2 * dotp(&self.mass.p[k], sol.inertial.0) + rigid(|x| x.0),
                    -w2 * dotp(&self.mass.p[k], sol.inertial.1) + rigid(|x| x.1),
                )
            });
            let imbalance = (0..3)
                .map(|k| {
                    let re = sum[k].0 + self.applied[k].0 - inertia[k].0 - sol.damping[k].0;
                    let im = sum[k].1 + self.applied[k].1 - inertia[k].1 - sol.damping[k].1;
                    re.hypot(im)
                })
                .fold(0.0, f64::max);
            let mag = |v: [(f64, f64); 3]| v.map(|(a, b)| a.hypot(b));
            self.equilibrium.add(
                mag(sum),
                mag(inertia),
                mag(self.applied),
                mag(sol.damping),
                imbalance,
            );
        }
        // absolute = relative + the ground's translation (sweep only: Ω > 0)
        let absolute = if self.base.any && w2 > 0.0 {
            self.dofs
                .iter()
                .zip(&dofs)
                .map(|(d, rel)| {
                    let k = d.2.index();
                    if k < 3 {
                        let g = self.base.ground_displacement(k, w2);
                        Phasor {
                            re: rel.re + g.0,
                            im: rel.im + g.1,
                        }
                    } else {
                        *rel
                    }
                })
                .collect()
        } else {
            Vec::new()
        };
        self.samples.push(Sample {
            dofs,
            absolute,
            elements,
            supports,
        });
    }

    /// The first recorded sample is the static reference, the others the sweep.
    pub fn finish(mut self, frequencies_hz: Vec<f64>, check: HarmonicCheck) -> HarmonicResult {
        let st = self.samples.remove(0);
        let sw = &self.samples;
        let dofs = self
            .dofs
            .iter()
            .enumerate()
            .map(|(j, &(node, label, dof, _))| {
                let response: Vec<Phasor> = sw.iter().map(|s| s.dofs[j]).collect();
                let amp: Vec<f64> = response.iter().map(|p| p.amplitude()).collect();
                let a_st = st.dofs[j].amplitude();
                DofResponse {
                    node,
                    label,
                    dof,
                    daf: amp.iter().map(|&a| daf(a, a_st)).collect(),
                    peaks: peaks(&frequencies_hz, &amp),
                    absolute: self
                        .base
                        .any
                        .then(|| sw.iter().map(|s| s.absolute[j]).collect()),
                    response,
                    static_value: st.dofs[j],
                }
            })
            .collect();
        let elements = self
            .elements
            .iter()
            .enumerate()
            .map(|(j, &(element, label))| {
                let f_st = st.elements[j];
                let amplitude: Vec<[f64; 12]> = sw.iter().map(|s| s.elements[j]).collect();
                ElementResponse {
                    element,
                    label,
                    daf: amplitude
                        .iter()
                        .map(|a| std::array::from_fn(|k| daf(a[k], f_st[k])))
                        .collect(),
                    amplitude,
                    static_amplitude: f_st,
                }
            })
            .collect();
        let supports = self
            .supports
            .iter()
            .enumerate()
            .map(|(j, &(node, label))| {
                let r_st = st.supports[j];
                let amplitude: Vec<[f64; 6]> = sw.iter().map(|s| s.supports[j]).collect();
                SupportResponse {
                    node,
                    label,
                    daf: amplitude
                        .iter()
                        .map(|a| std::array::from_fn(|k| daf(a[k], r_st[k])))
                        .collect(),
                    amplitude,
                    static_amplitude: r_st,
                }
            })
            .collect();
        HarmonicResult {
            frequencies_hz,
            dofs,
            elements,
            supports,
            element_envelope: self.envelope,
            governing: self.governing,
            equilibrium: self.equilibrium,
            check,
        }
    }
}

/// `a / a_static`, `None` when the static value is zero (to roundoff: below 1e-300).
fn daf(a: f64, a_static: f64) -> Option<f64> {
    (a_static > 1e-300).then(|| a / a_static)
}

/// Interior local maxima of a sampled curve.
fn peaks(f: &[f64], a: &[f64]) -> Vec<Peak> {
    (1..a.len().saturating_sub(1))
        .filter(|&i| a[i] > a[i - 1] && a[i] >= a[i + 1])
        .map(|i| Peak {
            frequency_hz: f[i],
            amplitude: a[i],
        })
        .collect()
}
