//! Time history by modal superposition: every modal equation integrated exactly for the
//! piecewise-linear load (`nigam_jennings.rs`), plus the mode-acceleration static
//! correction `(K⁻¹ − Σ φₙφₙᵀ/ωₙ²) f(t)` for the truncated modes (Craig & Kurdila §14.3;
//! Chopra §12.12; see `harmonic/basis.rs`).
//!
//! Cost: the recurrences are `O(modes × steps)`; the response is `u(tᵢ) = Σᵣ Sᵣ Yᵣ(tᵢ)` with
//! the rows `Yᵣ` = modal coordinates and load functions and the shapes `Sᵣ` = modes and
//! static corrections. Shapes are combined only at the requested DOFs and elements, and for
//! the maxima at every deck DOF, element end and support by blocked dense products
//! (`pipedyn_linalg::product_extremes`), in parallel over blocks of quantities.

use super::load::LoadPatterns;
use super::nigam_jennings::integrate_states;
use super::output::*;
use super::{step_check, TimeHistoryError, TimeHistoryParams};
use crate::harmonic::{
    dot, element_end_forces, free_eq, held_forces, support_load, supported_nodes, ModalBasis,
    StaticSolver,
};
use crate::modal::{DynamicSystem, ModalResult};
use pipedyn_fem::{Dof, Eq, Structure};
use rayon::prelude::*;

/// Solve by modal superposition on the modes of `modal` (which must come from `d`).
pub fn modal_superposition(
    s: &Structure,
    d: &DynamicSystem,
    modal: &ModalResult,
    p: &TimeHistoryParams,
) -> Result<TimeHistoryResult, TimeHistoryError> {
    p.validate(s)?;
    let basis = ModalBasis::new(modal, d, &p.damping)?;
    let loads = LoadPatterns::new(s, d, &p.forces, &p.ground)?;
    let g = loads.sample(p.dt, p.steps);
    let k = if p.static_correction {
        basis.require_flexible()?;
        Some(StaticSolver::new(s, d)?)
    } else {
        StaticSolver::new(s, d).ok()
    };
    // modal loads pₙ(tᵢ) = Σⱼ (φₙᵀPⱼ) gⱼ(tᵢ) and the recurrences, in parallel over modes
    let coef: Vec<Vec<f64>> = loads.patterns.iter().map(|pj| basis.project(pj)).collect();
    let states: Vec<[Vec<f64>; 3]> = (0..basis.len())
        .into_par_iter()
        .map(|n| {
            let pn: Vec<f64> = (0..=p.steps)
                .map(|i| coef.iter().zip(&g).map(|(c, gj)| c[n] * gj[i]).sum())
                .collect();
            integrate_states(basis.omega[n], basis.zeta[n], p.dt, &pn)
        })
        .collect();
    let mut rows: Vec<Vec<f64>> = Vec::with_capacity(states.len() + g.len());
    let mut velocities = Vec::with_capacity(states.len());
    let mut accelerations = Vec::with_capacity(states.len());
    for [q, qd, qdd] in states {
        rows.push(q);
        velocities.push(qd);
        accelerations.push(qdd);
    }
    let mut shapes: Vec<&[f64]> = basis.shapes.iter().map(|v| &v[..]).collect();
    let corrections: Vec<Vec<f64>> = match (&k, p.static_correction) {
        (Some(k), true) => loads
            .patterns
            .iter()
            .map(|pj| basis.static_correction(k, pj))
            .collect::<Result<_, _>>()?,
        _ => Vec::new(),
    };
    for (c, gj) in corrections.iter().zip(&g) {
        shapes.push(c);
        rows.push(gj.clone());
    }
    let static_fraction = match (&k, basis.require_flexible()) {
        (Some(k), Ok(())) => Some(
            loads
                .patterns
                .iter()
                .zip(&coef)
                .map(|(pj, cj)| {
                    let full = dot(pj, &k.solve(pj));
                    let modal: f64 = cj
                        .iter()
                        .zip(&basis.omega)
                        .map(|(c, w)| c * c / (w * w))
                        .sum();
                    if full > 0.0 {
                        modal / full
                    } else {
                        1.0
                    }
                })
                .collect(),
        ),
        _ => None,
    };
    let dt = p.dt;
    let histories = p
        .histories
        .iter()
        .map(|&(node, dof)| DofHistory {
            node,
            label: s.nodes[node.0].label,
            dof,
            values: match free_eq(&d.system, node, dof) {
                Some(eq) => combine(
                    &row_refs(&rows),
                    &shapes.iter().map(|sh| sh[eq]).collect::<Vec<_>>(),
                ),
                None => vec![0.0; p.steps + 1],
            },
        })
        .collect();
    let elements = p
        .elements
        .iter()
        .map(|&e| {
            let per_shape: Vec<[f64; 12]> = shapes
                .iter()
                .map(|sh| element_end_forces(&d.system, e.0, sh))
                .collect();
            let comps: Vec<Vec<f64>> = (0..12)
                .map(|c| {
                    combine(
                        &row_refs(&rows),
                        &per_shape.iter().map(|f| f[c]).collect::<Vec<_>>(),
                    )
                })
                .collect();
            let forces: Vec<[f64; 12]> = (0..=p.steps)
                .map(|i| std::array::from_fn(|c| comps[c][i]))
                .collect();
            let maxima = std::array::from_fn(|c| maximum(&comps[c], dt));
            ElementHistory {
                element: e,
                label: s.elements[e.0].label,
                forces,
                maxima,
            }
        })
        .collect();
    let row_refs: Vec<&[f64]> = rows.iter().map(|r| &r[..]).collect();
    let nodes = node_maxima(s, d, &row_refs, &shapes, dt);
    let element_envelope = element_envelope(s, d, &row_refs, &shapes, dt);
    let (supports, equilibrium) = support_maxima(
        s,
        d,
        &basis,
        &loads,
        p,
        SupportRows {
            displacement: &row_refs,
            shapes: &shapes,
            velocities: &velocities,
            accelerations: &accelerations,
            loads: &g,
        },
    );
    let f_max = basis
        .frequency_hz
        .iter()
        .copied()
        .fold(None, |a: Option<f64>, f| Some(a.map_or(f, |a| a.max(f))));
    let result = TimeHistoryResult {
        method: TimeHistoryMethod::ModalNigamJennings,
        dt,
        steps: p.steps,
        nodes,
        supports,
        histories,
        elements,
        element_envelope,
        equilibrium,
        step_check: step_check(dt, f_max, false, loads.breakpoints_off_grid(dt, p.steps)),
        check: IntegratorCheck::Modal { static_fraction },
    };
    crate::finite::guard("time history", &result).map_err(crate::harmonic::ResponseError::from)?;
    Ok(result)
}

fn row_refs(rows: &[Vec<f64>]) -> Vec<&[f64]> {
    rows.iter().map(|r| &r[..]).collect()
}

/// The rows of the support loads: the displacement rows with their shapes (elastic and
/// spring forces), the modal velocities (damping, for the check) and accelerations
/// (inertia of mass coupled to held DOFs), and the sampled load functions (ground
/// acceleration: the inertia of the supported mass; forces: the applied load).
struct SupportRows<'a> {
    displacement: &'a [&'a [f64]],
    shapes: &'a [&'a [f64]],
    velocities: &'a [Vec<f64>],
    accelerations: &'a [Vec<f64>],
    loads: &'a [Vec<f64>],
}

/// Support-load maxima at every supported node and the equilibrium check, both as
/// combinations of rows ([`crate::support_loads`]): `R = Σ_shapes (K_sf Sᵣ, −k Sᵣ) Yᵣ +
/// Σₙ M_sf φₙ q̈ₙ + Σ_ground (M_sf r_f + M_ss r_s) a_g`. The static correction is
/// quasi-static (its acceleration is not part of the mode-acceleration method), so the
/// check's inertia is that of the modes and of the ground: `Σ M ü = Σₙ (p_k·φₙ) q̈ₙ +
/// r_kᵀ M r a_g`, the damping `Σₙ 2ζₙωₙ (r_f,kᵀ M_ff φₙ) q̇ₙ`.
fn support_maxima(
    s: &Structure,
    d: &DynamicSystem,
    basis: &ModalBasis,
    loads: &LoadPatterns,
    p: &TimeHistoryParams,
    rows: SupportRows,
) -> (Vec<SupportMaxima>, crate::support_loads::DynamicEquilibrium) {
    use crate::support_loads::{held_ground_inertia, held_inertia, node_load, MassSums};
    let sys = &d.system;
    let nodes = supported_nodes(s);
    let mut all_rows: Vec<&[f64]> = Vec::new();
    // per row: the load at every supported node
    let mut coef: Vec<Vec<[f64; 6]>> = Vec::new();
    for (row, sh) in rows.displacement.iter().zip(rows.shapes) {
        let held = held_forces(sys, &d.k, sh);
        all_rows.push(row);
        coef.push(
            nodes
                .iter()
                .map(|&n| support_load(sys, n, sh, &held))
                .collect(),
        );
    }
    let coupled = !d.m.sf.is_empty();
    if coupled {
        for (qdd, phi) in rows.accelerations.iter().zip(basis.shapes) {
            let held = held_inertia(d, phi);
            all_rows.push(qdd);
            coef.push(
                nodes
                    .iter()
                    .map(|&n| node_load(sys, n, None, &held))
                    .collect(),
            );
        }
    }
    let n_forces = p.forces.len();
    let ground_dirs: Vec<[f64; 3]> = p
        .ground
        .iter()
        .map(|gm| crate::harmonic::unit_direction(gm.direction).unwrap_or([0.0; 3]))
        .collect();
    for (j, dir) in ground_dirs.iter().enumerate() {
        let held = held_ground_inertia(d, *dir);
        all_rows.push(&rows.loads[n_forces + j]);
        coef.push(
            nodes
                .iter()
                .map(|&n| node_load(sys, n, None, &held))
                .collect(),
        );
    }
    let dt = p.dt;
    let ex = extremes(&all_rows, 6 * nodes.len(), |q, r| coef[r][q / 6][q % 6], dt);
    let supports = nodes
        .iter()
        .zip(ex.chunks_exact(6))
        .map(|(&n, ex)| SupportMaxima {
            node: n,
            label: s.nodes[n.0].label,
            loads: std::array::from_fn(|c| ex[c]),
        })
        .collect();
    // the check's four sums per direction, each a combination of rows
    let ms = MassSums::new(d);
    let support_sum: [Vec<f64>; 3] = std::array::from_fn(|k| {
        let cs: Vec<f64> = coef
            .iter()
            .map(|per| per.iter().map(|l| l[k]).sum())
            .collect();
        combine(&all_rows, &cs)
    });
    let mut inertia_rows: Vec<&[f64]> = rows.accelerations.iter().map(|r| &r[..]).collect();
    inertia_rows.extend((0..ground_dirs.len()).map(|j| &rows.loads[n_forces + j][..]));
    let inertia: [Vec<f64>; 3] = std::array::from_fn(|k| {
        let mut cs: Vec<f64> = basis.shapes.iter().map(|phi| dot(&ms.p[k], phi)).collect();
        cs.extend(
            ground_dirs
                .iter()
                .map(|dir| (0..3).map(|c| ms.rigid[k][c] * dir[c]).sum::<f64>()),
        );
        combine(&inertia_rows, &cs)
    });
    let vel_rows: Vec<&[f64]> = rows.velocities.iter().map(|r| &r[..]).collect();
    let damping: [Vec<f64>; 3] = std::array::from_fn(|k| {
        let cs: Vec<f64> = basis
            .shapes
            .iter()
            .enumerate()
            .map(|(n, phi)| 2.0 * basis.zeta[n] * basis.omega[n] * dot(&ms.p_free[k], phi))
            .collect();
        combine(&vel_rows, &cs)
    });
    let force_rows: Vec<&[f64]> = rows.loads[..n_forces].iter().map(|r| &r[..]).collect();
    let applied: [Vec<f64>; 3] = std::array::from_fn(|k| {
        let cs: Vec<f64> = loads.patterns[..n_forces]
            .iter()
            .map(|pat| translational_sum(sys, pat, k))
            .collect();
        if force_rows.is_empty() {
            vec![0.0; p.steps + 1]
        } else {
            combine(&force_rows, &cs)
        }
    });
    let mut eq = crate::support_loads::DynamicEquilibrium::default();
    for i in 0..=p.steps {
        eq.add_real(
            std::array::from_fn(|k| support_sum[k][i]),
            std::array::from_fn(|k| inertia[k][i]),
            std::array::from_fn(|k| applied[k][i]),
            std::array::from_fn(|k| damping[k][i]),
        );
    }
    (supports, eq)
}

/// Σ of the free translational components along global axis `k` of a free-DOF vector.
pub(crate) fn translational_sum(sys: &pipedyn_fem::System, v: &[f64], k: usize) -> f64 {
    (0..sys.dofs.n_nodes())
        .filter_map(|n| match sys.dofs.eq(n, k) {
            Eq::Free(i) => Some(v[i]),
            Eq::Held(_) => None,
        })
        .sum()
}

/// Envelope of every deck element's end forces: `F_e(tᵢ) = Σᵣ F_e(Sᵣ) Yᵣ(tᵢ)` (end forces
/// are linear in the displacements), reduced to the maxima of |value| by blocked products
/// without storing the history.
fn element_envelope(
    s: &Structure,
    d: &DynamicSystem,
    rows: &[&[f64]],
    shapes: &[&[f64]],
    dt: f64,
) -> Vec<[Extreme; 12]> {
    let n_el = s.elements.len();
    let per_shape = crate::end_forces::deck_end_forces(&d.system, shapes);
    debug_assert!(per_shape.iter().all(|f| f.len() == n_el));
    let ex = extremes(rows, 12 * n_el, |q, r| per_shape[r][q / 12][q % 12], dt);
    ex.chunks_exact(12)
        .map(|c| std::array::from_fn(|k| c[k]))
        .collect()
}

/// `Σᵣ cᵣ Yᵣ` over all steps.
fn combine(rows: &[&[f64]], c: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; rows[0].len()];
    for (row, &cr) in rows.iter().zip(c) {
        if cr != 0.0 {
            out.iter_mut()
                .zip(row.iter())
                .for_each(|(o, &y)| *o += cr * y);
        }
    }
    out
}

fn maximum(h: &[f64], dt: f64) -> Extreme {
    let mut e = Extreme::ZERO;
    for (i, &v) in h.iter().enumerate() {
        e.update(v, i as f64 * dt);
    }
    e
}

/// Maxima at every deck node DOF (held DOFs: zero), by [`extremes`].
fn node_maxima(
    s: &Structure,
    d: &DynamicSystem,
    rows: &[&[f64]],
    shapes: &[&[f64]],
    dt: f64,
) -> Vec<NodeMaxima> {
    let n_deck = d.system.mesh.n_deck_nodes;
    let eqs: Vec<usize> = (0..n_deck)
        .flat_map(|n| (0..6).map(move |k| (n, k)))
        .filter_map(|(n, k)| match d.system.dofs.eq(n, k) {
            Eq::Free(i) => Some(i),
            Eq::Held(_) => None,
        })
        .collect();
    let extremes = extremes(rows, eqs.len(), |q, r| shapes[r][eqs[q]], dt);
    let mut it = extremes.into_iter();
    (0..n_deck)
        .map(|n| NodeMaxima {
            node: pipedyn_fem::NodeIx(n),
            label: s.nodes[n].label,
            dofs: std::array::from_fn(|k| match d.system.dofs.eq(n, Dof::ALL[k].index()) {
                Eq::Free(_) => it.next().expect("one extreme per free deck DOF"),
                Eq::Held(_) => Extreme::ZERO,
            }),
        })
        .collect()
}

/// Maxima of |x_q(tᵢ)| for `n_q` quantities `x_q(tᵢ) = Σᵣ c(q, r) Yᵣ(tᵢ)`: the dense
/// product (quantities × rows) · (rows × steps) by blocks of faer's GEMM, each block reduced
/// to the maxima at once (`pipedyn_linalg::product_extremes`), so the full response is never
/// stored.
fn extremes(
    rows: &[&[f64]],
    n_q: usize,
    c: impl Fn(usize, usize) -> f64 + Sync,
    dt: f64,
) -> Vec<Extreme> {
    pipedyn_linalg::product_extremes(n_q, c, rows)
        .into_iter()
        .map(|e| Extreme {
            value: e.value,
            time: e.step as f64 * dt,
        })
        .collect()
}
