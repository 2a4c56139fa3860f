//! The response quantities of a displacement vector on the free DOFs: node displacements,
//! element end forces and support loads, flattened for combination quantity by quantity.

use crate::modal::DynamicSystem;
use pipedyn_fem::{NodeIx, Structure};
use rayon::prelude::*;
use serde::Serialize;

#[derive(Debug, Clone, Serialize)]
pub struct ResponseSet {
    /// Per deck node, global axes (relative to the supports).
    pub displacements: Vec<[f64; 6]>,
    /// Per deck element: end i (0..6) and end j (6..12), local axes.
    pub element_forces: Vec<[f64; 12]>,
    /// Support loads at every supported node (rigid supports, elastic supports, skewed
    /// restraints, snubbers; ascending node order), global axes: the held rows
    /// `K_sf u − ω² M_sf u` of each mode (plus the supported mass times the ZPA in the
    /// missing-mass response) and the spring force `−k u` of the springs
    /// ([`crate::support_loads`]).
    pub reactions: Vec<(NodeIx, [f64; 6])>,
}

impl ResponseSet {
    pub fn flatten(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(
            self.displacements.len() * 6
                + self.element_forces.len() * 12
                + self.reactions.len() * 6,
        );
        for d in &self.displacements {
            v.extend_from_slice(d);
        }
        for f in &self.element_forces {
            v.extend_from_slice(f);
        }
        for (_, r) in &self.reactions {
            v.extend_from_slice(r);
        }
        v
    }

    /// Inverse of [`flatten`](Self::flatten) for the same model.
    pub fn unflatten(s: &Structure, d: &DynamicSystem, v: &[f64]) -> ResponseSet {
        let n = s.nodes.len();
        let e = s.elements.len();
        let displacements = (0..n)
            .map(|i| std::array::from_fn(|k| v[6 * i + k]))
            .collect();
        let off = 6 * n;
        let element_forces = (0..e)
            .map(|i| std::array::from_fn(|k| v[off + 12 * i + k]))
            .collect();
        let off = off + 12 * e;
        let reactions = support_nodes(s, d)
            .into_iter()
            .enumerate()
            .map(|(i, node)| (NodeIx(node), std::array::from_fn(|k| v[off + 6 * i + k])))
            .collect();
        ResponseSet {
            displacements,
            element_forces,
            reactions,
        }
    }
}

/// Deck nodes with a support or a held DOF, ascending.
pub(crate) fn support_nodes(s: &Structure, d: &DynamicSystem) -> Vec<usize> {
    let mut nodes: Vec<usize> = d.system.dofs.held().iter().map(|h| h.0).collect();
    nodes.extend(s.supports.iter().map(|sp| sp.node.0));
    nodes.sort();
    nodes.dedup();
    nodes
}

/// Response quantities of the free-DOF displacement vector `u` (no element loads), with
/// the held rows of the support loads given (`held[slot]`).
pub(crate) fn with_held(s: &Structure, d: &DynamicSystem, u: &[f64], held: &[f64]) -> ResponseSet {
    many(s, d, &[u], &[held])
        .pop()
        .expect("one vector, one response set")
}

/// [`with_held`] for several vectors (the modes), each element's end-force matrix built
/// once for all of them ([`crate::end_forces::deck_end_forces`]).
pub(crate) fn many(
    s: &Structure,
    d: &DynamicSystem,
    us: &[&[f64]],
    helds: &[&[f64]],
) -> Vec<ResponseSet> {
    let dofs = &d.system.dofs;
    let zero_held = vec![0.0; dofs.n_held()];
    let supports = support_nodes(s, d);
    let forces = crate::end_forces::deck_end_forces(&d.system, us);
    us.par_iter()
        .zip(helds.par_iter())
        .zip(forces.into_par_iter())
        .map(|((u, held), element_forces)| {
            let mut all = dofs.expand(u, &zero_held);
            all.truncate(d.system.mesh.n_deck_nodes);
            let reactions = supports
                .iter()
                .map(|&node| {
                    (
                        NodeIx(node),
                        crate::support_loads::node_load(&d.system, NodeIx(node), Some(u), held),
                    )
                })
                .collect();
            ResponseSet {
                displacements: all,
                element_forces,
                reactions,
            }
        })
        .collect()
}
