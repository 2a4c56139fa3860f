//! Internal end forces of every deck element for many displacement vectors.
//!
//! A modal superposition (response spectrum, time history), a harmonic response or a direct
//! time integration needs the end forces of every element for many displacement vectors
//! (mode shapes, real and imaginary parts, time steps). The end forces are linear in the end
//! displacements, `f = E u` with `E = S T K`
//! ([`pipedyn_fem::element::Element::end_force_matrix`]; Przemieniecki, *Theory of Matrix
//! Structural Analysis* (1968), §6.3), so each element's `E` is built once and applied to
//! every vector, instead of rebuilding the element's stiffness for each one:
//! [`deck_end_forces`] goes element by element through a set of vectors (nothing kept), and
//! [`EndForceMatrices`] keeps every element's rows for vectors that come one at a time.
//!
//! The vectors are on the free DOFs; held DOFs are at zero (displacements relative to the
//! supports). No element equivalent loads: dynamic loads are nodal (forces, or the inertia
//! of a base excitation, which the mass matrix already puts on the nodes).

use pipedyn_fem::{Eq, System};
use rayon::prelude::*;

/// Deck elements per parallel task.
const CHUNK: usize = 256;

/// Marks a held DOF in [`DeckRows::eqs`].
const HELD: u32 = u32::MAX;

/// The end-force rows of one deck element: end i's six rows act on its first mesh piece's
/// twelve end DOFs, end j's on its last piece's (the same piece for an unsplit element).
#[derive(Debug, Clone)]
struct DeckRows {
    rows: [[f64; 12]; 12],
    /// Free equation of each end DOF of the first piece (`eqs[0]`) and the last (`eqs[1]`).
    eqs: [[u32; 12]; 2],
}

impl DeckRows {
    fn new(system: &System, e: usize) -> DeckRows {
        let range = system.mesh.pieces[e].clone();
        let piece = |me: usize| {
            let el = &system.mesh.elements[me];
            let eqs = std::array::from_fn(|k| match system.dofs.eq(el.nodes[k / 6], k % 6) {
                Eq::Free(i) => u32::try_from(i).expect("fewer than 2³² equations"),
                Eq::Held(_) => HELD,
            });
            (el.model.as_element().end_force_matrix(), eqs)
        };
        let (mut rows, first) = piece(range.start);
        let last = if range.len() == 1 {
            first
        } else {
            let (m, eqs) = piece(range.end - 1);
            rows[6..].copy_from_slice(&m[6..]);
            eqs
        };
        DeckRows {
            rows,
            eqs: [first, last],
        }
    }

    /// The twelve end displacements of one piece (`piece` 0: the first, whose rows are end
    /// i's; 1: the last, end j's) for every vector, DOF-major: `u[k·n_v + v]`.
    fn gather(&self, piece: usize, vectors: &[&[f64]], u: &mut [f64]) {
        let n_v = vectors.len();
        for (uk, &eq) in u.chunks_exact_mut(n_v).zip(&self.eqs[piece]) {
            for (x, v) in uk.iter_mut().zip(vectors) {
                *x = if eq == HELD { 0.0 } else { v[eq as usize] };
            }
        }
    }

    /// Rows `rows` of the end forces: `f[(r − rows.start)·n_v + v] = Σ_k E[r][k] · u[k·n_v + v]`,
    /// the sum in [`apply`](Self::apply)'s order (the same bits).
    #[inline(always)]
    fn product(&self, rows: std::ops::Range<usize>, u: &[f64], f: &mut [f64]) {
        let n_v = u.len() / 12;
        for (r, fr) in rows.zip(f.chunks_exact_mut(n_v)) {
            fr.fill(0.0);
            for (k, uk) in u.chunks_exact(n_v).enumerate() {
                let a = self.rows[r][k];
                for (o, x) in fr.iter_mut().zip(uk) {
                    *o += a * x;
                }
            }
        }
    }

    /// The twelve end forces for the free-DOF vector `u`.
    fn apply(&self, u: &[f64]) -> [f64; 12] {
        let gather = |eqs: &[u32; 12]| -> [f64; 12] {
            std::array::from_fn(|k| {
                if eqs[k] == HELD {
                    0.0
                } else {
                    u[eqs[k] as usize]
                }
            })
        };
        let ui = gather(&self.eqs[0]);
        let uj = if self.eqs[1] == self.eqs[0] {
            ui
        } else {
            gather(&self.eqs[1])
        };
        std::array::from_fn(|r| {
            let x = if r < 6 { &ui } else { &uj };
            let row = &self.rows[r];
            (0..12).map(|k| row[k] * x[k]).sum()
        })
    }
}

/// End forces of every deck element (end i from its first mesh piece, end j from its
/// last; each end in its local axes N, V_y, V_z, T, M_y, M_z, as in the static results)
/// for each free-DOF vector of `vectors`: `out[v][e]`. Equal to evaluating
/// `Element::end_forces(u_e, 0)` vector by vector, to rounding (the product is summed in
/// another order); the same bits on any thread count.
pub fn deck_end_forces(system: &System, vectors: &[&[f64]]) -> Vec<Vec<[f64; 12]>> {
    let n_el = system.mesh.pieces.len();
    let n_v = vectors.len();
    if n_v == 0 {
        return Vec::new();
    }
    // element-major chunks: chunk[(e − e0)·n_v + v]
    let chunks: Vec<Vec<[f64; 12]>> = (0..n_el)
        .step_by(CHUNK)
        .collect::<Vec<_>>()
        .par_iter()
        .map(|&e0| {
            let e1 = (e0 + CHUNK).min(n_el);
            let mut out = vec![[0.0; 12]; (e1 - e0) * n_v];
            // the element's end displacements of every vector, DOF-major (u[k·n_v + v]),
            // and its end forces, row-major (f[r·n_v + v]): the product runs along the
            // vectors, contiguous, in the machine's vector units
            let mut u = vec![0.0; 12 * n_v];
            let mut f = vec![0.0; 12 * n_v];
            for (e, out) in (e0..e1).zip(out.chunks_exact_mut(n_v)) {
                let rows = DeckRows::new(system, e);
                rows.gather(0, vectors, &mut u);
                if rows.eqs[1] == rows.eqs[0] {
                    pulp::Arch::new().dispatch(|| rows.product(0..12, &u, &mut f));
                } else {
                    let (fi, fj) = f.split_at_mut(6 * n_v);
                    pulp::Arch::new().dispatch(|| rows.product(0..6, &u, fi));
                    rows.gather(1, vectors, &mut u);
                    pulp::Arch::new().dispatch(|| rows.product(6..12, &u, fj));
                }
                for (r, fr) in f.chunks_exact(n_v).enumerate() {
                    for (o, x) in out.iter_mut().zip(fr) {
                        o[r] = *x;
                    }
                }
            }
            out
        })
        .collect();
    let mut per_vector = vec![Vec::with_capacity(n_el); n_v];
    for forces in chunks.iter().flat_map(|c| c.chunks_exact(n_v)) {
        for (pv, f) in per_vector.iter_mut().zip(forces) {
            pv.push(*f);
        }
    }
    per_vector
}

/// End forces of deck element `e` for one free-DOF vector (as [`deck_end_forces`]: end i
/// from its first mesh piece, end j from its last, each in its local axes), for the few
/// elements whose histories or harmonic amplitudes are asked for.
pub(crate) fn element(system: &System, e: usize, u: &[f64]) -> [f64; 12] {
    DeckRows::new(system, e).apply(u)
}

/// Every deck element's end-force rows, kept for vectors that arrive one at a time (the
/// steps of a direct integration): about 1.3 kB per element.
#[derive(Debug, Clone)]
pub struct EndForceMatrices {
    elements: Vec<DeckRows>,
}

impl EndForceMatrices {
    pub fn new(system: &System) -> EndForceMatrices {
        EndForceMatrices {
            elements: (0..system.mesh.pieces.len())
                .into_par_iter()
                .map(|e| DeckRows::new(system, e))
                .collect(),
        }
    }

    /// End forces of deck element `e` for the free-DOF vector `u` (as [`deck_end_forces`]).
    pub fn element(&self, e: usize, u: &[f64]) -> [f64; 12] {
        self.elements[e].apply(u)
    }

    pub fn len(&self) -> usize {
        self.elements.len()
    }

    pub fn is_empty(&self) -> bool {
        self.elements.is_empty()
    }
}
