//! Response-spectrum (seismic) analysis by modal superposition.
//!
//! For a spectrum S_a along unit direction d, mode i contributes the peak response
//! Rᵢ = Γᵢ S_a(fᵢ)/ωᵢ² · Q(φᵢ), with Γᵢ = φᵢᵀ M r (unit modal mass) and Q the response
//! quantities (displacements relative to the supports, element end forces, support loads) of a
//! displacement vector (Chopra, *Dynamics of Structures*, 4th ed., §13.7). The modes are
//! combined by [`ModalCombination`], the directions by [`DirectionalCombination`].
//! Options: missing-mass correction with the ZPA (US NRC RG 1.92 Rev. 3 (2012) C.1.4.1: the
//! static response to (M r − Σ Γᵢ M φᵢ)·ZPA, combined by SRSS with the modal sum); rigid
//! response fractions αᵢ (Gupta, *Response Spectrum Method*, 1990: αᵢ = ln(fᵢ/f₁)/ln(f₂/f₁);
//! Lindley & Yow 1980, "Modal response summation for seismic qualification", 2nd ASCE Conf.
//! Civil Eng. & Nuclear Power: αᵢ = ZPA/S_a(fᵢ) above the spectral peak), periodic parts
//! √(1−αᵢ²)Rᵢ combined by the modal rule, rigid parts αᵢRᵢ and the missing-mass response
//! added algebraically, the two by SRSS (RG 1.92 Rev. 3 C.1.5); independent support motion
//! with support groups (r = static displacement for a unit translation of the group's
//! supports, others held; groups combined by SRSS or ABS, NUREG-1061 Vol. 4 §2).

mod combine;
mod damping_interp;
pub mod generators;
mod response;
mod table;

pub use combine::{
    combine_directions, combine_modes, cqc_rho, groups, DirectionalCombination, ModalCombination,
    ModalCorrelation,
};
pub use damping_interp::interpolate_damping;
pub use response::ResponseSet;
pub use table::{Abscissa, Interpolation, Ordinate, Spectrum, SpectrumError};

use crate::modal::{dot, influence_vector, DynamicSystem, ModalResult};
use crate::AnalysisError;
use pipedyn_fem::Structure;
use pipedyn_linalg::Cholesky;
use rayon::prelude::*;
use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum RigidResponse {
    Gupta {
        f1: f64,
        f2: f64,
    },
    /// Uses each spectrum's `lindley_zpa`.
    Lindley,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum GroupCombination {
    Srss,
    Abs,
}

/// Spectra moving one set of supports: `group: None` = the supports without a group (all of
/// them when the model has no support groups).
#[derive(Debug, Clone, Serialize)]
pub struct Excitation {
    pub group: Option<String>,
    pub spectra: Vec<Spectrum>,
}

#[derive(Debug, Clone, Serialize)]
pub struct RsParams {
    /// Damping ratio of every mode (CQC and double sum; the spectra are at this damping).
    pub damping: f64,
    pub modal_combination: ModalCombination,
    pub directional_combination: DirectionalCombination,
    pub excitations: Vec<Excitation>,
    pub rigid_response: Option<RigidResponse>,
    pub group_combination: GroupCombination,
    /// Mode-dependent damping: the ratio of each mode (at least as many as modes), used by
    /// CQC/double sum and to read each spectrum at the mode's ratio from its `damped`
    /// tables (every spectrum must have them). `None`: `damping` for every mode.
    pub mode_damping: Option<Vec<f64>>,
}

#[derive(Debug, Clone, Serialize)]
pub struct RsResult {
    /// Combined peak response (magnitudes).
    pub response: ResponseSet,
    pub modes_used: usize,
    /// Per direction excited: the fraction of the mass in the modes (Σ (φᵢᵀ M_ff r_f)² /
    /// r_fᵀ M_ff r_f for a rigid base translation, as the modal table; Σ Γᵢ² over the moved
    /// mass for a support group).
    pub mass_fraction: Vec<f64>,
    /// Equilibrium of the support loads with the inertia, mode by mode and for the
    /// missing-mass response of every rigid-base spectrum (before the combinations, which
    /// do not preserve sums): per mode `Σ R = −ω² Σ M u` ([`crate::support_loads`]).
    /// `None` when every excitation moves a support group (no rigid base).
    pub equilibrium: Option<crate::support_loads::DynamicEquilibrium>,
}

/// One excitation source along one direction: its modal responses and residual response.
struct Source {
    direction: [f64; 3],
    grouped: bool,
    /// Per mode the factor Γᵢ S_a,ᵢ / ωᵢ² of the mode's shape responses (the modal peak
    /// response of quantity q is `factor[i] · shape_responses[i][q]`; never copied out).
    factor: Vec<f64>,
    /// Rigid fractions αᵢ.
    alpha: Vec<f64>,
    /// Missing-mass response (already scaled by the ZPA).
    residual: Option<Vec<f64>>,
    mass_fraction: f64,
}

pub fn solve(
    s: &Structure,
    modal: &ModalResult,
    d: &DynamicSystem,
    p: &RsParams,
) -> Result<RsResult, AnalysisError> {
    let n_modes = modal.modes.len();
    if n_modes == 0 {
        return Err(AnalysisError::Invalid(
            "response spectrum: the modal analysis has no modes".into(),
        ));
    }
    let freq: Vec<f64> = modal.modes.iter().map(|m| m.frequency_hz).collect();
    let zeta = match &p.mode_damping {
        None => vec![p.damping; n_modes],
        Some(z) if z.len() >= n_modes => z[..n_modes].to_vec(),
        Some(z) => {
            return Err(AnalysisError::Invalid(format!(
                "response spectrum: {} mode damping ratios for {n_modes} modes",
                z.len()
            )))
        }
    };
    // per mode the held rows K_sf φ − ω² M_sf φ: the elastic force and the inertia of the
    // mass coupled to the supports (consistent mass), ü_tot = −ω² u in the mode; the modes
    // in parallel
    let helds: Vec<Vec<f64>> = modal
        .free_shapes
        .par_iter()
        .zip(modal.modes.par_iter())
        .map(|(phi, m)| {
            let mut held = crate::support_loads::held_elastic(d, phi);
            let inertia = crate::support_loads::held_inertia(d, phi);
            let w2 = m.omega * m.omega;
            held.iter_mut()
                .zip(&inertia)
                .for_each(|(h, i)| *h -= w2 * i);
            held
        })
        .collect();
    let phis: Vec<&[f64]> = modal.free_shapes.iter().map(|v| v.as_slice()).collect();
    let held_refs: Vec<&[f64]> = helds.iter().map(|v| v.as_slice()).collect();
    let shape_responses: Vec<Vec<f64>> = response::many(s, d, &phis, &held_refs)
        .into_par_iter()
        .map(|r| r.flatten())
        .collect();
    let n_q = shape_responses.first().map_or(0, |q| q.len());
    let reaction_offset = 6 * s.nodes.len() + 12 * s.elements.len();
    let sum_reactions = |v: &[f64]| -> [f64; 3] {
        let mut out = [0.0; 3];
        for c in v[reaction_offset..n_q].chunks_exact(6) {
            for k in 0..3 {
                out[k] += c[k];
            }
        }
        out
    };
    let mass_sums = crate::support_loads::MassSums::new(d);
    // φᵢ · p_k (the free DOFs' translational mass sums), shared by every source's
    // equilibrium check
    let p_dots: Vec<[f64; 3]> = modal
        .free_shapes
        .par_iter()
        .map(|phi| std::array::from_fn(|k| dot(&mass_sums.p[k], phi)))
        .collect();
    let mut equilibrium: Option<crate::support_loads::DynamicEquilibrium> = None;
    let has_groups = p.excitations.iter().any(|e| e.group.is_some());
    let needs_k = has_groups
        || p.excitations
            .iter()
            .any(|e| e.spectra.iter().any(|sp| sp.missing_mass_zpa.is_some()));
    let chol = if needs_k {
        Some(Cholesky::factor(&d.k.ff)?)
    } else {
        None
    };
    let mut sources = Vec::new();
    for ex in &p.excitations {
        for sp in &ex.spectra {
            // `captured`: the mass fraction of the modes. For a rigid base translation it is
            // measured on the free DOFs' own inertia load M_ff r_f over r_fᵀ M_ff r_f, as in
            // the modal table (bounded by 1; with consistent mass the load with the support
            // coupling would give fractions above 1). Support groups: Σ Γ² over the group's
            // moved mass.
            let (load, captured) = if has_groups {
                let (load, moved_mass) = group_load(
                    s,
                    d,
                    chol.as_ref().expect("factored"),
                    ex.group.as_deref(),
                    sp.direction,
                );
                let g2: f64 = modal
                    .free_shapes
                    .iter()
                    .map(|phi| dot(phi, &load).powi(2))
                    .sum();
                (
                    load,
                    if moved_mass > 0.0 {
                        g2 / moved_mass
                    } else {
                        0.0
                    },
                )
            } else {
                let inf = influence_vector(d, sp.direction);
                let g2: f64 = modal
                    .free_shapes
                    .par_iter()
                    .map(|phi| dot(phi, &inf.free_load).powi(2))
                    .collect::<Vec<f64>>()
                    .iter()
                    .sum();
                let frac = if inf.free_mass > 0.0 {
                    g2 / inf.free_mass
                } else {
                    0.0
                };
                (inf.load, frac)
            };
            let gamma: Vec<f64> = modal
                .free_shapes
                .par_iter()
                .map(|phi| dot(phi, &load))
                .collect();
            let mut sa = Vec::with_capacity(n_modes);
            let mut factors = Vec::with_capacity(n_modes);
            for i in 0..n_modes {
                let w = modal.modes[i].omega;
                let a = if p.mode_damping.is_some() {
                    sp.acceleration_damped(freq[i], zeta[i]).ok_or_else(|| {
                        AnalysisError::Invalid(format!(
                            "response spectrum: mode {} has damping {:.3} %, outside the damping ratios of the spectrum's tables (or it has none)",
                            i + 1,
                            zeta[i] * 100.0
                        ))
                    })?
                } else {
                    sp.acceleration(freq[i])
                };
                sa.push(a);
                factors.push(if w > 0.0 { gamma[i] * a / (w * w) } else { 0.0 });
            }
            if ex.group.is_none() && !has_groups {
                let eq = equilibrium.get_or_insert_with(Default::default);
                for i in 0..n_modes {
                    let w2 = modal.modes[i].omega.powi(2);
                    let factor = if w2 > 0.0 { gamma[i] * sa[i] / w2 } else { 0.0 };
                    let inertia: [f64; 3] = std::array::from_fn(|k| -w2 * factor * p_dots[i][k]);
                    let reactions = sum_reactions(&shape_responses[i]).map(|x| factors[i] * x);
                    eq.add_real(reactions, inertia, [0.0; 3], [0.0; 3]);
                }
            }
            let alpha = rigid_fractions(p.rigid_response, sp, &freq, &sa);
            let residual = match (sp.missing_mass_zpa, ex.group.is_none() && !has_groups) {
                (Some(zpa), true) => {
                    let r = missing_mass(
                        s,
                        d,
                        chol.as_ref().expect("factored"),
                        modal,
                        MissingMass {
                            load: &load,
                            gamma: &gamma,
                            direction: sp.direction,
                            zpa,
                        },
                    );
                    // Σ M ü_tot of the rigid part: −zpa (r_kᵀ M r − Σ Γᵢ p_k·φᵢ)
                    let inertia: [f64; 3] = std::array::from_fn(|k| {
                        let rigid: f64 = (0..3)
                            .map(|c| mass_sums.rigid[k][c] * sp.direction[c])
                            .sum();
                        let modal_part: f64 =
                            p_dots.iter().zip(&gamma).map(|(pd, g)| g * pd[k]).sum();
                        -zpa * (rigid - modal_part)
                    });
                    equilibrium.get_or_insert_with(Default::default).add_real(
                        sum_reactions(&r),
                        inertia,
                        [0.0; 3],
                        [0.0; 3],
                    );
                    Some(r)
                }
                _ => None,
            };
            sources.push(Source {
                direction: sp.direction,
                grouped: ex.group.is_some(),
                factor: factors,
                alpha,
                residual,
                mass_fraction: captured,
            });
        }
    }
    let mut directions: Vec<[f64; 3]> = Vec::new();
    for src in &sources {
        if !directions.iter().any(|d| same_direction(*d, src.direction)) {
            directions.push(src.direction);
        }
    }
    let corr = ModalCorrelation::new(p.modal_combination, &freq, &zeta);
    let cols: Vec<&[f64]> = shape_responses.iter().map(|v| v.as_slice()).collect();
    // a direction of support groups combined by ABS takes the modal rule of the summed
    // magnitudes, not each source's periodic part
    let needed: Vec<bool> = sources
        .iter()
        .map(|s| {
            !(by_groups(&sources, s.direction) && p.group_combination == GroupCombination::Abs)
        })
        .collect();
    let periodic = periodic_parts(&corr, &sources, &needed, &cols, n_q);
    let mut per_direction: Vec<Vec<f64>> = Vec::new();
    for dir in &directions {
        let members: Vec<(&Source, &[f64])> = sources
            .iter()
            .zip(&periodic)
            .filter(|(s, _)| same_direction(s.direction, *dir))
            .map(|(s, per)| (s, per.as_slice()))
            .collect();
        let combined = if by_groups(&sources, *dir) {
            combine_groups(p, &corr, &members, &cols, freq.len())
        } else {
            combine_source(members[0].0, members[0].1, &cols)
        };
        per_direction.push(combined);
    }
    let mut total = Vec::with_capacity(n_q);
    let mut r = Vec::with_capacity(per_direction.len());
    for q in 0..n_q {
        r.clear();
        r.extend(per_direction.iter().map(|v| v[q]));
        total.push(combine_directions(p.directional_combination, &r));
    }
    let result = RsResult {
        response: ResponseSet::unflatten(s, d, &total),
        modes_used: n_modes,
        mass_fraction: sources.iter().map(|s| s.mass_fraction).collect(),
        equilibrium,
    };
    crate::finite::guard("response spectrum", &result)?;
    Ok(result)
}

/// Whether the sources along `dir` combine as support groups (several, or any grouped).
fn by_groups(sources: &[Source], dir: [f64; 3]) -> bool {
    let members: Vec<&Source> = sources
        .iter()
        .filter(|s| same_direction(s.direction, dir))
        .collect();
    members.len() > 1 || members.iter().any(|m| m.grouped)
}

fn same_direction(a: [f64; 3], b: [f64; 3]) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() < 1e-12)
}

/// The periodic part of every source, `√(1 − αᵢ²) · factorᵢ · shapeᵢ` combined by the modal
/// rule: for a quadratic rule all sources in one product
/// (`pipedyn_linalg::quadratic_forms_scaled`: the same shapes and correlation, one factor
/// per mode and source), for ABS the sum of magnitudes.
/// Sources not `needed` get an empty part.
fn periodic_parts(
    corr: &ModalCorrelation,
    sources: &[Source],
    needed: &[bool],
    cols: &[&[f64]],
    n_q: usize,
) -> Vec<Vec<f64>> {
    let scales: Vec<Vec<f64>> = sources
        .iter()
        .zip(needed)
        .filter(|(_, &n)| n)
        .map(|(src, _)| {
            (0..src.factor.len())
                .map(|i| (1.0 - src.alpha[i] * src.alpha[i]).max(0.0).sqrt() * src.factor[i])
                .collect()
        })
        .collect();
    let mut parts = match corr.quadratic() {
        Some((pm, abs)) => {
            let mut outs = vec![vec![0.0; n_q]; scales.len()];
            let scale_refs: Vec<&[f64]> = scales.iter().map(|v| v.as_slice()).collect();
            let mut out_refs: Vec<&mut [f64]> = outs.iter_mut().map(|v| v.as_mut_slice()).collect();
            pipedyn_linalg::quadratic_forms_scaled(cols, &scale_refs, &pm, abs, &mut out_refs);
            outs.iter_mut()
                .for_each(|o| o.iter_mut().for_each(|x| *x = x.max(0.0).sqrt()));
            outs
        }
        None => scales
            .iter()
            .map(|scale| modal_rule(corr, cols, scale, false, n_q))
            .collect(),
    }
    .into_iter();
    needed
        .iter()
        .map(|&n| {
            if n {
                parts.next().expect("one part per needed source")
            } else {
                Vec::new()
            }
        })
        .collect()
}

/// One source: its periodic part (by the modal rule, [`periodic_parts`]) with the rigid
/// parts and the missing mass added algebraically, the two by SRSS (RG 1.92 Rev. 3 C.1.5).
fn combine_source(src: &Source, periodic: &[f64], cols: &[&[f64]]) -> Vec<f64> {
    let n_q = periodic.len();
    let mut rigid = vec![0.0; n_q];
    for ((c, a), f) in cols.iter().zip(&src.alpha).zip(&src.factor) {
        if *a != 0.0 {
            for (o, x) in rigid.iter_mut().zip(c.iter()) {
                *o += a * f * x;
            }
        }
    }
    if let Some(res) = &src.residual {
        for (o, x) in rigid.iter_mut().zip(res) {
            *o += x;
        }
    }
    periodic
        .iter()
        .zip(&rigid)
        .map(|(p, r)| p.hypot(*r))
        .collect()
}

/// Several sources along one direction (support groups).
fn combine_groups(
    p: &RsParams,
    corr: &ModalCorrelation,
    members: &[(&Source, &[f64])],
    cols: &[&[f64]],
    n_modes: usize,
) -> Vec<f64> {
    let n_q = cols.first().map_or(0, |q| q.len());
    match p.group_combination {
        GroupCombination::Srss => {
            let each: Vec<Vec<f64>> = members
                .iter()
                .map(|(m, per)| combine_source(m, per, cols))
                .collect();
            (0..n_q)
                .map(|q| each.iter().map(|v| v[q] * v[q]).sum::<f64>().sqrt())
                .collect()
        }
        // mode by mode Σ_groups |factor · shape| = |shape| · Σ_groups |factor|, then the
        // modal rule on those magnitudes
        GroupCombination::Abs => {
            let scale: Vec<f64> = (0..n_modes)
                .map(|i| members.iter().map(|(m, _)| m.factor[i].abs()).sum())
                .collect();
            modal_rule(corr, cols, &scale, true, n_q)
        }
    }
}

/// The modal rule over every response quantity: mode i's peak of quantity q is
/// `scale[i] · cols[i][q]` (`magnitudes`: its absolute value, as when groups add by ABS).
/// Quadratic rules are one dense product per block of quantities
/// (`ModalCorrelation::quadratic`, `pipedyn_linalg::quadratic_forms`); ABS sums magnitudes.
fn modal_rule(
    corr: &ModalCorrelation,
    cols: &[&[f64]],
    scale: &[f64],
    magnitudes: bool,
    n_q: usize,
) -> Vec<f64> {
    let mut out = vec![0.0; n_q];
    match corr.quadratic() {
        Some((pm, abs)) => {
            pipedyn_linalg::quadratic_forms(cols, scale, &pm, abs || magnitudes, &mut out);
            out.iter_mut().for_each(|x| *x = x.max(0.0).sqrt());
        }
        None => {
            for (c, s) in cols.iter().zip(scale) {
                for (o, x) in out.iter_mut().zip(c.iter()) {
                    *o += (s * x).abs();
                }
            }
        }
    }
    out
}

fn rigid_fractions(
    rule: Option<RigidResponse>,
    sp: &Spectrum,
    freq: &[f64],
    sa: &[f64],
) -> Vec<f64> {
    match rule {
        None => vec![0.0; freq.len()],
        Some(RigidResponse::Gupta { f1, f2 }) => freq
            .iter()
            .map(|f| ((f / f1).ln() / (f2 / f1).ln()).clamp(0.0, 1.0))
            .collect(),
        Some(RigidResponse::Lindley) => {
            let peak = sp.peak_frequency();
            let zpa = sp.lindley_zpa.unwrap_or(0.0);
            freq.iter()
                .zip(sa)
                .map(|(f, a)| {
                    if *f < peak || *a <= 0.0 {
                        0.0
                    } else {
                        (zpa / a).clamp(0.0, 1.0)
                    }
                })
                .collect()
        }
    }
}

/// The data of one missing-mass response.
struct MissingMass<'a> {
    load: &'a [f64],
    gamma: &'a [f64],
    direction: [f64; 3],
    zpa: f64,
}

/// Static response to the mass the modes leave out: K u = (M r − Σ Γᵢ M φᵢ)·ZPA. Its support
/// loads add, on the held rows, the inertia of what moves rigidly with the ground:
/// `−(M_sf (r_f − Σ Γᵢ φᵢ) + M_ss r_s)·ZPA` (the free DOFs' acceleration the modes leave
/// out and the mass at the supported DOFs; the sign of the response `K⁻¹ p·ZPA`, i.e. a
/// ground acceleration −ZPA — [`crate::support_loads`]).
fn missing_mass(
    s: &Structure,
    d: &DynamicSystem,
    chol: &Cholesky,
    modal: &ModalResult,
    mm: MissingMass,
) -> Vec<f64> {
    let mut res = mm.load.to_vec();
    let (mut r_f, r_s) = crate::support_loads::rigid(d, mm.direction);
    // Σ Γᵢ M φᵢ = M (Σ Γᵢ φᵢ): one product with the mass matrix instead of one per mode
    let mut modal_part = vec![0.0; res.len()];
    for (phi, g) in modal.free_shapes.iter().zip(mm.gamma) {
        for (m, v) in modal_part.iter_mut().zip(phi) {
            *m += g * v;
        }
    }
    let mut m_modal = vec![0.0; res.len()];
    d.m.ff.mul_vec(&modal_part, &mut m_modal);
    for (r, m) in res.iter_mut().zip(&m_modal) {
        *r -= m;
    }
    for (r, v) in r_f.iter_mut().zip(&modal_part) {
        *r -= v;
    }
    res.iter_mut().for_each(|r| *r *= mm.zpa);
    chol.solve_in_place(&mut res);
    let mut held = crate::support_loads::held_elastic(d, &res);
    let mut inertia = crate::support_loads::held_inertia(d, &r_f);
    d.m.ss_mul(&r_s, &mut inertia);
    held.iter_mut()
        .zip(&inertia)
        .for_each(|(h, i)| *h -= mm.zpa * i);
    response::with_held(s, d, &res, &held).flatten()
}

/// Effective load of a group's support translation: r_f = K_ff⁻¹ (k_e d − K_fs r_s), p =
/// M_ff r_f + M_fs r_s (r_s = direction on the translational held DOFs of the group's
/// supports; k_e d = the force of the group's elastic supports whose ground ends move by the
/// direction d, on their free translational DOFs).
fn group_load(
    s: &Structure,
    d: &DynamicSystem,
    chol: &Cholesky,
    group: Option<&str>,
    dir: [f64; 3],
) -> (Vec<f64>, f64) {
    let dofs = &d.system.dofs;
    let mut r_s = vec![0.0; dofs.n_held()];
    for sup in &s.supports {
        if sup.group.as_deref() != group {
            continue;
        }
        for k in 0..3 {
            if let pipedyn_fem::Eq::Held(slot) = dofs.eq(sup.node.0, k) {
                r_s[slot] = dir[k];
            }
        }
    }
    let mut r_f = vec![0.0; dofs.n_free()];
    d.k.fs_mul(&r_s, &mut r_f);
    r_f.iter_mut().for_each(|v| *v = -*v);
    for sup in s
        .supports
        .iter()
        .filter(|sup| sup.group.as_deref() == group)
    {
        if let pipedyn_fem::SupportKind::Elastic(k) = &sup.kind {
            for c in 0..3 {
                if let pipedyn_fem::Eq::Free(i) = dofs.eq(sup.node.0, c) {
                    r_f[i] += k[c] * dir[c];
                }
            }
        }
    }
    chol.solve_in_place(&mut r_f);
    let mut load = vec![0.0; r_f.len()];
    d.m.ff.mul_vec(&r_f, &mut load);
    d.m.fs_mul(&r_s, &mut load);
    let moved = dot(&r_f, &load);
    (load, moved)
}
