//! Response quantities from a displacement vector on the free DOFs (held DOFs at zero
//! relative displacement): element end forces and support loads. Both are linear in the
//! displacements, so the real and imaginary parts of a harmonic response, or the modal
//! shapes of a superposition, are recovered separately and combined.

use pipedyn_fem::{NodeIx, Partitioned, System};

/// Internal end forces of deck element `e` for one free-DOF vector.
pub(crate) use crate::end_forces::element as element_end_forces;

/// Deck nodes with a support (snubbers included: the dynamic regime).
pub(crate) use crate::support_loads::supported_nodes;

/// Elastic support load on the structure at `node`: `held_force` (`K_sf u_f`, plus the
/// inertia of the supported mass when the caller adds it) on held DOFs and the force of the
/// support springs (elastic supports, skewed restraints, snubbers) on the others.
pub(crate) fn support_load(
    system: &System,
    node: NodeIx,
    u_free: &[f64],
    held_force: &[f64],
) -> [f64; 6] {
    crate::support_loads::node_load(system, node, Some(u_free), held_force)
}

/// `K_sf u_f` for every held slot.
pub(crate) fn held_forces(system: &System, k: &Partitioned, u_free: &[f64]) -> Vec<f64> {
    let mut r = vec![0.0; system.dofs.n_held()];
    k.sf_mul(u_free, &mut r);
    r
}
