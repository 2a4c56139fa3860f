//! One element type a file, behind the [`Element`] trait (as cpmech/pmsim's `element_trait.rs`).
//!
//! Sign conventions (all elements): the 12 end DOFs are node i's `UX UY UZ RX RY RZ` then
//! node j's, in global axes. The element's nodal force vector is `f = K u − f_eq`, the forces
//! the nodes exert on the element; `f_eq` are the work-equivalent loads of what acts along the
//! element (weight, distributed forces, thermal expansion). Internal forces reported at an end
//! are the section resultants in that end's local axes with the positive-face convention:
//! `−f_i` at end i and `+f_j` at end j (axial positive in tension, torsion right-handed about
//! local x).

mod beam;
mod bellows;
mod bend;
mod rigid;
mod spring;

pub use beam::{Beam, BeamProps};
pub use bellows::Bellows;
pub use bend::{Bend, BendGeometryError};
pub use rigid::RigidLink;
pub use spring::Spring;

use crate::geometry::{mat12_vec, vec_to_local, Frame, Mat12, Vec12, Vec3};

pub trait Element {
    /// Positions of the two end nodes, m.
    fn ends(&self) -> [Vec3; 2];

    /// Local axes at each end, used to report internal forces.
    fn frames(&self) -> [Frame; 2];

    /// Stiffness in global axes.
    fn stiffness(&self) -> Mat12;

    /// Consistent mass in global axes (zero for massless elements).
    fn consistent_mass(&self) -> Mat12;

    /// Total mass of the element, kg (lumped half to each end by the caller).
    fn mass(&self) -> f64;

    /// Work-equivalent nodal loads (global) of a uniform force `w` per unit length (global).
    fn uniform_load(&self, w: Vec3) -> Vec12;

    /// Work-equivalent nodal loads of a free thermal strain ε: `K · u_th` with `u_th` the free
    /// expansion `ε · x` of the two end points (a uniform isotropic expansion of a straight
    /// or curved bar is stress-free, so `K (u − u_th)` are the restraint forces).
    fn thermal_load(&self, strain: f64) -> Vec12 {
        if strain == 0.0 {
            return [0.0; 12];
        }
        let [a, b] = self.ends();
        let mut u = [0.0; 12];
        for k in 0..3 {
            u[k] = strain * a[k];
            u[6 + k] = strain * b[k];
        }
        mat12_vec(&self.stiffness(), &u)
    }

    /// Internal forces at both ends in each end's local axes (see the module docs) from the
    /// global end displacements `u` and the element's equivalent loads `f_eq`.
    fn end_forces(&self, u: &Vec12, f_eq: &Vec12) -> Vec12 {
        let ku = mat12_vec(&self.stiffness(), u);
        let mut f = [0.0; 12];
        for k in 0..12 {
            f[k] = ku[k] - f_eq[k];
        }
        let frames = self.frames();
        let mut local = vec_to_local(&f, [&frames[0], &frames[1]]);
        for v in local.iter_mut().take(6) {
            *v = -*v;
        }
        local
    }

    /// The internal end forces as a linear map of the global end displacements:
    /// `end_forces(u, 0) = E u` with `E = S T K` (K the global stiffness, T the rotation of
    /// each end's vectors to its local axes, S the sign of the positive-face convention,
    /// −1 on end i's six rows). Many displacement vectors (modes, the real and imaginary
    /// parts of a harmonic response) are then recovered from one build of the element
    /// (Przemieniecki, *Theory of Matrix Structural Analysis* (1968), §6.3: element forces
    /// `S = k T u` from the element stiffness in local axes).
    fn end_force_matrix(&self) -> Mat12 {
        let k = self.stiffness();
        let frames = self.frames();
        let mut e = [[0.0; 12]; 12];
        for j in 0..12 {
            let col: Vec12 = std::array::from_fn(|i| k[i][j]);
            let local = vec_to_local(&col, [&frames[0], &frames[1]]);
            for i in 0..12 {
                e[i][j] = if i < 6 { -local[i] } else { local[i] };
            }
        }
        e
    }
}

/// The stiffness of a two-node element expressed by its 6×6 stiffness `kjj` of end j
/// relative to the rigid-body motion of end i (the element cantilevered from i):
/// `f_j = kjj (u_j − R u_i)`, `f_i = −Rᵀ f_j`, with `R = [[I, −[d×]], [0, I]]`, `d = x_j − x_i`.
/// Przemieniecki, Theory of Matrix Structural Analysis (1968), §6.3 (stiffness from the
/// flexibility of a cantilevered element and the equilibrium matrix).
pub fn stiffness_from_cantilever(kjj: &[[f64; 6]; 6], d: Vec3) -> Mat12 {
    let s = crate::geometry::skew(d);
    // R (6×6)
    let mut r = [[0.0; 6]; 6];
    for i in 0..6 {
        r[i][i] = 1.0;
    }
    for i in 0..3 {
        for j in 0..3 {
            r[i][3 + j] = -s[i][j];
        }
    }
    let kr = mul6(kjj, &r);
    let rt_kr = mul6(&transpose6(&r), &kr);
    let rt_k = mul6(&transpose6(&r), kjj);
    let mut k = [[0.0; 12]; 12];
    for i in 0..6 {
        for j in 0..6 {
            k[i][j] = rt_kr[i][j];
            k[i][6 + j] = -rt_k[i][j];
            k[6 + i][j] = -kr[i][j];
            k[6 + i][6 + j] = kjj[i][j];
        }
    }
    k
}

pub(crate) fn mul6(a: &[[f64; 6]; 6], b: &[[f64; 6]; 6]) -> [[f64; 6]; 6] {
    let mut c = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            c[i][j] = (0..6).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

pub(crate) fn transpose6(a: &[[f64; 6]; 6]) -> [[f64; 6]; 6] {
    let mut t = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            t[i][j] = a[j][i];
        }
    }
    t
}
