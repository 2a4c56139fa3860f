//! Direct integration by Newmark's average-acceleration method, γ = 1/2, β = 1/4
//! (Newmark, "A method of computation for structural dynamics", J. Eng. Mech. Div. ASCE
//! 85(EM3), 1959; Chopra §5.4 and Table 5.4.2 for linear systems): unconditionally stable,
//! no amplitude decay, period elongation `(ωΔt/2)/atan(ωΔt/2) − 1`.
//!
//! With Rayleigh damping `C = αM + βK` (Chopra §11.4.1) the effective stiffness
//! `K̂ = K + γ/(βΔt) C + M/(βΔt²)` is a combination of K and M on their common pattern,
//! factored once (Cholesky) and reused at every step:
//! `K̂ u_{i+1} = f_{i+1} + M(a₁u_i + a₂u̇_i + a₃ü_i) + C(b₁u_i + b₂u̇_i + b₃ü_i)` with
//! `a₁ = 1/(βΔt²)`, `a₂ = 1/(βΔt)`, `a₃ = 1/(2β) − 1`, `b₁ = γ/(βΔt)`, `b₂ = γ/β − 1`,
//! `b₃ = Δt(γ/(2β) − 1)`; then `u̇_{i+1} = γ/(βΔt)(u_{i+1} − u_i) + (1 − γ/β)u̇_i +
//! Δt(1 − γ/(2β))ü_i` and `ü_{i+1} = (u_{i+1} − u_i)/(βΔt²) − u̇_i/(βΔt) − (1/(2β) − 1)ü_i`.
//!
//! Checks: the equilibrium residual `‖Mü + Cu̇ + Ku − f‖/‖f‖` at a few steps, and the energy
//! balance `W_ext = E_kin + E_strain + E_damping` which the trapezoidal rule satisfies
//! exactly step by step (average the equilibrium equations at i and i+1 and multiply by
//! `Δu = Δt(u̇_i + u̇_{i+1})/2`; Hughes, *The Finite Element Method*, §9.3.3).

use super::load::LoadPatterns;
use super::output::*;
use super::{step_check, TimeHistoryError, TimeHistoryParams};
use crate::harmonic::{dot, free_eq, held_forces, support_load, supported_nodes, ResponseError};
use crate::modal::{DynamicSystem, ModalResult};
use crate::support_loads::{held_ground_inertia, held_inertia, DynamicEquilibrium, MassSums};
use pipedyn_fem::{Eq, NodeIx, Structure};
use pipedyn_linalg::{Cholesky, LinalgError, SymSparse};

const GAMMA: f64 = 0.5;
const BETA: f64 = 0.25;
/// Steps at which the equilibrium residual is evaluated (evenly spread).
const RESIDUAL_SAMPLES: usize = 10;

/// Integrate the model of `d` directly. `modal` (optional) supplies the highest frequency
/// for the time-step check.
pub fn newmark(
    s: &Structure,
    d: &DynamicSystem,
    modal: Option<&ModalResult>,
    p: &TimeHistoryParams,
) -> Result<TimeHistoryResult, TimeHistoryError> {
    p.validate(s)?;
    let (alpha, beta_r) = p.damping.rayleigh().ok_or(ResponseError::NoDampingMatrix {
        kind: p.damping.kind(),
    })?;
    let loads = LoadPatterns::new(s, d, &p.forces, &p.ground)?;
    let g = loads.sample(p.dt, p.steps);
    let dt = p.dt;
    let (k, m) = (&d.k.ff, &d.m.ff);
    let n = k.n();
    let (a1, a2, a3) = (1.0 / (BETA * dt * dt), 1.0 / (BETA * dt), 0.5 / BETA - 1.0);
    let (b1, b2, b3) = (
        GAMMA / (BETA * dt),
        GAMMA / BETA - 1.0,
        dt * (0.5 * GAMMA / BETA - 1.0),
    );
    // K̂ = (1 + b₁β)K + (a₁ + b₁α)M
    let k_hat = k.lin_comb(1.0 + b1 * beta_r, m, a1 + b1 * alpha)?;
    let chol = Cholesky::factor(&k_hat).map_err(|e| singular(s, d, e))?;
    let mut f = vec![0.0; n];
    loads.at(&g, 0, &mut f);
    let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
    let mut a = initial_acceleration(m, &f)?;
    let mut rec = Recorder::new(s, d, p, &loads);
    rec.record(d, 0, &g, &u, &v, &a);
    let mut equilibrium = Vec::new();
    let sample_every = (p.steps / RESIDUAL_SAMPLES).max(1);
    let (mut work, mut dissipated) = (0.0, 0.0);
    let (mut mv, mut kv) = (vec![0.0; n], vec![0.0; n]);
    let (mut x, mut y) = (vec![0.0; n], vec![0.0; n]);
    let mut f_new = vec![0.0; n];
    let mut rhs = vec![0.0; n];
    let mut tmp = vec![0.0; n];
    for i in 0..p.steps {
        loads.at(&g, i + 1, &mut f_new);
        // M(a₁u + a₂v + a₃a) + C(b₁u + b₂v + b₃a), C = αM + βK
        for j in 0..n {
            let cm = b1 * u[j] + b2 * v[j] + b3 * a[j];
            x[j] = a1 * u[j] + a2 * v[j] + a3 * a[j] + alpha * cm;
            y[j] = beta_r * cm;
        }
        m.mul_vec(&x, &mut rhs);
        k.mul_vec(&y, &mut tmp);
        for j in 0..n {
            rhs[j] += tmp[j] + f_new[j];
        }
        chol.solve_in_place(&mut rhs);
        let u_new = &rhs;
        let v_old = v.clone();
        for j in 0..n {
            let du = u_new[j] - u[j];
            let vn = b1 * du + (1.0 - GAMMA / BETA) * v[j] + dt * (1.0 - 0.5 * GAMMA / BETA) * a[j];
            a[j] = a1 * du - a2 * v[j] - a3 * a[j];
            v[j] = vn;
            work += 0.5 * (f[j] + f_new[j]) * du;
            tmp[j] = 0.5 * (v_old[j] + vn); // v̄
        }
        u.copy_from_slice(u_new);
        std::mem::swap(&mut f, &mut f_new);
        // dissipation Δt v̄ᵀ C v̄
        m.mul_vec(&tmp, &mut mv);
        k.mul_vec(&tmp, &mut kv);
        dissipated += dt * (alpha * dot(&tmp, &mv) + beta_r * dot(&tmp, &kv));
        if (i + 1) % sample_every == 0 || i + 1 == p.steps {
            equilibrium.push((i + 1, residual(k, m, alpha, beta_r, &u, &v, &a, &f)));
        }
        rec.record(d, i + 1, &g, &u, &v, &a);
    }
    let mut buf = vec![0.0; n];
    m.mul_vec(&v, &mut buf);
    let kinetic = 0.5 * dot(&v, &buf);
    k.mul_vec(&u, &mut buf);
    let strain = 0.5 * dot(&u, &buf);
    let stored = kinetic + strain + dissipated;
    let scale = work.abs().max(stored.abs());
    let energy_error = if scale > 0.0 {
        (work - stored).abs() / scale
    } else {
        0.0
    };
    let f_max = modal.and_then(|r| r.modes.iter().map(|m| m.frequency_hz).reduce(f64::max));
    let result = TimeHistoryResult {
        method: TimeHistoryMethod::NewmarkAverageAcceleration,
        dt,
        steps: p.steps,
        step_check: step_check(dt, f_max, true, loads.breakpoints_off_grid(dt, p.steps)),
        check: IntegratorCheck::Newmark {
            equilibrium,
            energy_error,
            external_work: work,
        },
        element_envelope: rec.envelope,
        equilibrium: rec.equilibrium,
        nodes: rec.nodes,
        supports: rec.supports,
        histories: rec.histories,
        elements: rec.elements,
    };
    crate::finite::guard("time history", &result).map_err(crate::harmonic::ResponseError::from)?;
    Ok(result)
}

fn singular(s: &Structure, d: &DynamicSystem, e: LinalgError) -> TimeHistoryError {
    match e {
        LinalgError::NotPositiveDefinite { index } => match d.system.dofs.locate_free(index) {
            Some((node, dof)) => ResponseError::Singular {
                node: crate::statics::node_label(s, &d.system.mesh, node),
                dof,
            }
            .into(),
            None => e.into(),
        },
        e => e.into(),
    }
}

/// ü₀ from `M ü₀ = f₀` (at rest). A diagonal (lumped) M is inverted where it has mass; a
/// massless DOF gets ü₀ = 0, which is harmless: with γ = 1/2, β = 1/4 the acceleration
/// enters the step only through M (b₃ = 0). A consistent M is factored.
fn initial_acceleration(m: &SymSparse, f0: &[f64]) -> Result<Vec<f64>, TimeHistoryError> {
    let diagonal_only = m
        .lower_triplets()
        .iter()
        .all(|&(i, j, v)| i == j || v == 0.0);
    if diagonal_only {
        return Ok(m
            .diagonal()
            .iter()
            .zip(f0)
            .map(|(&mi, &fi)| if mi > 0.0 { fi / mi } else { 0.0 })
            .collect());
    }
    let mut a = f0.to_vec();
    if a.iter().any(|&x| x != 0.0) {
        Cholesky::factor(m)?.solve_in_place(&mut a);
    }
    Ok(a)
}

#[allow(clippy::too_many_arguments)]
fn residual(
    k: &SymSparse,
    m: &SymSparse,
    alpha: f64,
    beta: f64,
    u: &[f64],
    v: &[f64],
    a: &[f64],
    f: &[f64],
) -> f64 {
    let n = u.len();
    let (mut ma, mut mv, mut kv, mut ku) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    m.mul_vec(a, &mut ma);
    m.mul_vec(v, &mut mv);
    k.mul_vec(v, &mut kv);
    k.mul_vec(u, &mut ku);
    let r: f64 = (0..n)
        .map(|j| ma[j] + alpha * mv[j] + beta * kv[j] + ku[j] - f[j])
        .map(|x| x * x)
        .sum::<f64>()
        .sqrt();
    let fn_ = dot(f, f).sqrt();
    let den = if fn_ > 0.0 { fn_ } else { dot(&ku, &ku).sqrt() };
    if den > 0.0 {
        r / den
    } else {
        r
    }
}

/// Collects maxima, histories, element forces, the envelope of every element and the
/// equilibrium check step by step. Support loads on held DOFs: `K_sf u + M_sf ü_tot +
/// M_ss ü_tot` with `ü_tot = ü + r a_g` ([`crate::support_loads`]); the check's damping is
/// the Rayleigh force on the free DOFs `r_f,kᵀ(αM_ff + βK_ff)u̇`.
struct Recorder {
    dt: f64,
    deck: Vec<[Option<usize>; 6]>,
    nodes: Vec<NodeMaxima>,
    supports: Vec<SupportMaxima>,
    histories: Vec<DofHistory>,
    hist_eq: Vec<Option<usize>>,
    elements: Vec<ElementHistory>,
    envelope: Vec<[Extreme; 12]>,
    /// Every element's end-force rows, built once for the recovery at every step.
    end_forces: crate::end_forces::EndForceMatrices,
    equilibrium: DynamicEquilibrium,
    mass: MassSums,
    /// `K_ff r_f,k` per direction (stiffness-proportional damping of a rigid translation).
    k_rigid: [Vec<f64>; 3],
    rayleigh: (f64, f64),
    /// Per ground motion: its index among the load functions, unit direction and held
    /// inertia per unit acceleration.
    ground: Vec<(usize, [f64; 3], Vec<f64>)>,
    /// Per force pattern: its index and translational sums.
    forces: Vec<(usize, [f64; 3])>,
}

impl Recorder {
    fn new(
        s: &Structure,
        d: &DynamicSystem,
        p: &TimeHistoryParams,
        loads: &LoadPatterns,
    ) -> Recorder {
        let n_deck = d.system.mesh.n_deck_nodes;
        let k_rigid = [0, 1, 2].map(|k| {
            let mut dir = [0.0; 3];
            dir[k] = 1.0;
            let (r_f, _) = crate::support_loads::rigid(d, dir);
            let mut y = vec![0.0; r_f.len()];
            d.k.ff.mul_vec(&r_f, &mut y);
            y
        });
        let n_forces = p.forces.len();
        Recorder {
            dt: p.dt,
            deck: (0..n_deck)
                .map(|n| {
                    std::array::from_fn(|k| match d.system.dofs.eq(n, k) {
                        Eq::Free(i) => Some(i),
                        Eq::Held(_) => None,
                    })
                })
                .collect(),
            nodes: (0..n_deck)
                .map(|n| NodeMaxima {
                    node: NodeIx(n),
                    label: s.nodes[n].label,
                    dofs: [Extreme::ZERO; 6],
                })
                .collect(),
            supports: supported_nodes(s)
                .into_iter()
                .map(|n| SupportMaxima {
                    node: n,
                    label: s.nodes[n.0].label,
                    loads: [Extreme::ZERO; 6],
                })
                .collect(),
            histories: p
                .histories
                .iter()
                .map(|&(node, dof)| DofHistory {
                    node,
                    label: s.nodes[node.0].label,
                    dof,
                    values: Vec::with_capacity(p.steps + 1),
                })
                .collect(),
            hist_eq: p
                .histories
                .iter()
                .map(|&(node, dof)| free_eq(&d.system, node, dof))
                .collect(),
            elements: p
                .elements
                .iter()
                .map(|&e| ElementHistory {
                    element: e,
                    label: s.elements[e.0].label,
                    forces: Vec::with_capacity(p.steps + 1),
                    maxima: [Extreme::ZERO; 12],
                })
                .collect(),
            envelope: vec![[Extreme::ZERO; 12]; s.elements.len()],
            end_forces: crate::end_forces::EndForceMatrices::new(&d.system),
            equilibrium: DynamicEquilibrium::default(),
            mass: MassSums::new(d),
            k_rigid,
            rayleigh: p.damping.rayleigh().unwrap_or((0.0, 0.0)),
            ground: p
                .ground
                .iter()
                .enumerate()
                .map(|(j, gm)| {
                    let dir = crate::harmonic::unit_direction(gm.direction).unwrap_or([0.0; 3]);
                    (n_forces + j, dir, held_ground_inertia(d, dir))
                })
                .collect(),
            forces: loads.patterns[..n_forces]
                .iter()
                .enumerate()
                .map(|(j, pat)| {
                    (
                        j,
                        std::array::from_fn(|k| super::modal::translational_sum(&d.system, pat, k)),
                    )
                })
                .collect(),
        }
    }

    fn record(
        &mut self,
        d: &DynamicSystem,
        step: usize,
        g: &[Vec<f64>],
        u: &[f64],
        v: &[f64],
        a: &[f64],
    ) {
        let t = step as f64 * self.dt;
        for (nm, eqs) in self.nodes.iter_mut().zip(&self.deck) {
            for (m, eq) in nm.dofs.iter_mut().zip(eqs) {
                if let Some(i) = eq {
                    m.update(u[*i], t);
                }
            }
        }
        let mut a_g = [0.0; 3];
        let mut held = held_forces(&d.system, &d.k, u);
        if !d.m.sf.is_empty() {
            for (h, x) in held.iter_mut().zip(held_inertia(d, a)) {
                *h += x;
            }
        }
        for (j, dir, h_g) in &self.ground {
            let ag = g[*j][step];
            for k in 0..3 {
                a_g[k] += ag * dir[k];
            }
            held.iter_mut().zip(h_g).for_each(|(h, x)| *h += ag * x);
        }
        let mut support = [0.0; 3];
        for sm in &mut self.supports {
            let f = support_load(&d.system, sm.node, u, &held);
            for (m, &v) in sm.loads.iter_mut().zip(&f) {
                m.update(v, t);
            }
            for k in 0..3 {
                support[k] += f[k];
            }
        }
        let (alpha, beta) = self.rayleigh;
        let damping: [f64; 3] = std::array::from_fn(|k| {
            alpha * dot(&self.mass.p_free[k], v) + beta * dot(&self.k_rigid[k], v)
        });
        let applied: [f64; 3] =
            std::array::from_fn(|k| self.forces.iter().map(|(j, f)| g[*j][step] * f[k]).sum());
        let inertia = self.mass.inertia(Some(a), a_g);
        self.equilibrium
            .add_real(support, inertia, applied, damping);
        for (h, eq) in self.histories.iter_mut().zip(&self.hist_eq) {
            h.values.push(eq.map_or(0.0, |i| u[i]));
        }
        for e in &mut self.elements {
            let f = self.end_forces.element(e.element.0, u);
            for (m, &v) in e.maxima.iter_mut().zip(&f) {
                m.update(v, t);
            }
            e.forces.push(f);
        }
        for (e, env) in self.envelope.iter_mut().enumerate() {
            let f = self.end_forces.element(e, u);
            for (m, &v) in env.iter_mut().zip(&f) {
                m.update(v, t);
            }
        }
    }
}
