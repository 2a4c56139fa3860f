//! Curved pipe (bend): the exact stiffness of a circular arc of uniform section, from its
//! flexibility.
//!
//! The arc is cantilevered from end i; the 6×6 flexibility of end j is the complementary
//! energy integral F = ∫ Hᵀ D H ds over the arc, H mapping the end-j forces to the section
//! resultants (N, V_y, V_z, T, M_y, M_z) in the section's own axes (tangent, in-plane normal
//! towards the centre, normal to the plane) and D = diag(1/EA, 1/GA_sy, 1/GA_sz, 1/GJ,
//! k/EI_y, k/EI_z) with the bend flexibility factor k. Przemieniecki (1968) §5.9 (curved
//! beams by the flexibility method) and §6.3 (stiffness from flexibility and equilibrium).
//! This is exact for the arc (axial, shear, torsion, bending and flexibility factor all
//! included), so a bend needs no chord subdivision for stiffness: the only discretisation
//! error is the numerical quadrature (composite 4-point Gauss on ≤ 7.5° segments, error far
//! below 1e-12 relative). Distributed loads use the same integral for the cantilever
//! deflection, giving exact fixed-end forces.
//!
//! Consistent mass of an arc piece: the straight Timoshenko consistent mass on the chord with
//! the arc's length and mass; the mesh subdivides every bend into pieces of at most 15° so
//! that the mass distribution converges (see `mesh.rs`).

use super::beam::{Beam, BeamProps};
use super::{stiffness_from_cantilever, Element};
use crate::geometry::{
    add, cross, dot, rotate_to_global, scale, spd_inverse6, sub, unit, Frame, Mat12, Mat6, Vec12,
    Vec3, GAUSS4,
};

#[derive(Debug, Clone)]
pub struct Bend {
    center: Vec3,
    radius: f64,
    /// Unit vector from the centre to end i, and the in-plane unit vector 90° ahead of it.
    a: Vec3,
    e2: Vec3,
    /// Unit normal of the bend's plane (a × e2).
    n: Vec3,
    angle: f64,
    props: BeamProps,
    flexibility: f64,
    /// [`Bend::cantilever_stiffness`], computed once (the arc quadrature and the 6×6
    /// inversion were a quarter of a design advisor's run, asked for by every assembly,
    /// load vector and force recovery of the same mesh element).
    cantilever: std::sync::OnceLock<Mat6>,
}

/// Why a bend's geometry is invalid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BendGeometryError {
    /// The end points are not at the same distance from the centre (relative difference).
    UnequalRadii(f64),
    /// The end points and the centre are collinear (0° or 180° arc), so the plane is undefined.
    Collinear,
}

impl Bend {
    pub fn new(
        ends: [Vec3; 2],
        center: Vec3,
        props: BeamProps,
        flexibility: f64,
    ) -> Result<Bend, BendGeometryError> {
        let ra = sub(ends[0], center);
        let rb = sub(ends[1], center);
        let (la, lb) = (crate::geometry::norm(ra), crate::geometry::norm(rb));
        if (la - lb).abs() > 1e-4 * la.max(lb) {
            return Err(BendGeometryError::UnequalRadii(
                (la - lb).abs() / la.max(lb),
            ));
        }
        let a = unit(ra).ok_or(BendGeometryError::Collinear)?;
        let n = unit(cross(ra, rb)).ok_or(BendGeometryError::Collinear)?;
        if crate::geometry::norm(cross(ra, rb)) < 1e-9 * la * lb {
            return Err(BendGeometryError::Collinear);
        }
        let e2 = cross(n, a);
        let angle = dot(a, scale(1.0 / lb, rb)).clamp(-1.0, 1.0).acos();
        Ok(Bend {
            center,
            radius: 0.5 * (la + lb),
            a,
            e2,
            n,
            angle,
            props,
            flexibility,
            cantilever: std::sync::OnceLock::new(),
        })
    }

    pub fn radius(&self) -> f64 {
        self.radius
    }
    /// Subtended angle, rad.
    pub fn angle(&self) -> f64 {
        self.angle
    }
    pub fn arc_length(&self) -> f64 {
        self.radius * self.angle
    }

    /// Point on the arc at angle φ from end i.
    pub fn point(&self, phi: f64) -> Vec3 {
        add(
            self.center,
            scale(
                self.radius,
                add(scale(phi.cos(), self.a), scale(phi.sin(), self.e2)),
            ),
        )
    }

    /// Section axes at angle φ: tangent (towards j), in-plane normal towards the centre, plane
    /// normal.
    pub fn section_frame(&self, phi: f64) -> Frame {
        let (s, c) = phi.sin_cos();
        let t = add(scale(-s, self.a), scale(c, self.e2));
        let y = scale(-1.0, add(scale(c, self.a), scale(s, self.e2)));
        Frame([t, y, self.n])
    }

    /// Diagonal of the section compliance D.
    fn compliance(&self) -> [f64; 6] {
        let p = &self.props;
        let shear = |a: Option<f64>| a.map_or(0.0, |a| 1.0 / (p.g * a));
        [
            1.0 / (p.e * p.area),
            shear(p.shear_area_y),
            shear(p.shear_area_z),
            1.0 / (p.g * p.j),
            self.flexibility / (p.e * p.iy),
            self.flexibility / (p.e * p.iz),
        ]
    }

    /// H(φ): end-j forces (global) → section resultants (section axes).
    fn h_matrix(&self, phi: f64) -> Mat6 {
        let q = self.section_frame(phi).0;
        let r = sub(self.point(self.angle), self.point(phi));
        let s = crate::geometry::skew(r);
        // A = [[I, 0], [S(r), I]]; H = blockdiag(Q, Q) A
        let mut h = [[0.0; 6]; 6];
        for i in 0..3 {
            for j in 0..3 {
                h[i][j] = q[i][j];
                h[3 + i][3 + j] = q[i][j];
                h[3 + i][j] = (0..3).map(|k| q[i][k] * s[k][j]).sum();
            }
        }
        h
    }

    /// Composite Gauss points (φ, weight·ds) over the arc.
    fn quadrature(&self) -> Vec<(f64, f64)> {
        let segments = (self.angle / 7.5_f64.to_radians()).ceil().max(1.0) as usize;
        let h = self.angle / segments as f64;
        let mut pts = Vec::with_capacity(4 * segments);
        for s in 0..segments {
            for &(xi, w) in &GAUSS4 {
                pts.push(((s as f64 + xi) * h, w * h * self.radius));
            }
        }
        pts
    }

    /// 6×6 stiffness of end j cantilevered from end i (computed on first use, then kept).
    fn cantilever_stiffness(&self) -> Mat6 {
        *self
            .cantilever
            .get_or_init(|| self.arc_cantilever_stiffness())
    }

    /// The inverse of the arc's flexibility `F = ∫ Hᵀ D H ds` at end j.
    fn arc_cantilever_stiffness(&self) -> Mat6 {
        let d = self.compliance();
        let mut f = [[0.0; 6]; 6];
        for (phi, ds) in self.quadrature() {
            let h = self.h_matrix(phi);
            for i in 0..6 {
                for j in 0..6 {
                    f[i][j] += ds * (0..6).map(|k| h[k][i] * d[k] * h[k][j]).sum::<f64>();
                }
            }
        }
        spd_inverse6(&f)
            .expect("arc flexibility is positive definite for positive section properties")
    }

    /// Resultant (about p(φ), global axes) of a uniform load w on the arc from φ to the end j.
    fn load_resultant(&self, w: Vec3, phi: f64) -> [f64; 6] {
        let span = self.angle - phi;
        let force = scale(self.radius * span, w);
        let (s0, c0) = phi.sin_cos();
        let (s1, c1) = self.angle.sin_cos();
        let integral = add(
            scale(span, self.center),
            scale(
                self.radius,
                add(scale(s1 - s0, self.a), scale(c0 - c1, self.e2)),
            ),
        );
        let arm = sub(integral, scale(span, self.point(phi)));
        let moment = cross(arm, scale(self.radius, w));
        [
            force[0], force[1], force[2], moment[0], moment[1], moment[2],
        ]
    }
}

impl Element for Bend {
    fn ends(&self) -> [Vec3; 2] {
        [self.point(0.0), self.point(self.angle)]
    }
    fn frames(&self) -> [Frame; 2] {
        [self.section_frame(0.0), self.section_frame(self.angle)]
    }
    fn stiffness(&self) -> Mat12 {
        let [pi, pj] = self.ends();
        stiffness_from_cantilever(&self.cantilever_stiffness(), sub(pj, pi))
    }
    fn consistent_mass(&self) -> Mat12 {
        let [pi, pj] = self.ends();
        let chord = sub(pj, pi);
        let mid_radial = sub(self.point(0.5 * self.angle), self.center);
        let frame = Frame::from_x_and_reference(chord, scale(-1.0, mid_radial))
            .expect("a bend's chord is not radial");
        // A straight beam of the arc's length carrying the arc's mass, on the chord.
        let straight_end = add(pi, scale(self.arc_length(), unit(chord).unwrap_or(chord)));
        let beam = Beam::new([pi, straight_end], frame, self.props);
        rotate_to_global(&beam.local_consistent_mass(), [&frame, &frame])
    }
    fn mass(&self) -> f64 {
        self.props.mass_per_length * self.arc_length()
    }
    fn uniform_load(&self, w: Vec3) -> Vec12 {
        // Cantilever deflection of end j under the load: δ = ∫ Hᵀ D (Q S_w) ds.
        let d = self.compliance();
        let mut delta = [0.0; 6];
        for (phi, ds) in self.quadrature() {
            let h = self.h_matrix(phi);
            let q = self.section_frame(phi);
            let s = self.load_resultant(w, phi);
            let f = q.to_local([s[0], s[1], s[2]]);
            let m = q.to_local([s[3], s[4], s[5]]);
            let sec = [f[0], f[1], f[2], m[0], m[1], m[2]];
            for i in 0..6 {
                delta[i] += ds * (0..6).map(|k| h[k][i] * d[k] * sec[k]).sum::<f64>();
            }
        }
        // Clamp force at j that cancels δ, then the clamp force at i from equilibrium.
        let kjj = self.cantilever_stiffness();
        let p_fix: [f64; 6] =
            std::array::from_fn(|i| -(0..6).map(|k| kjj[i][k] * delta[k]).sum::<f64>());
        let total = self.load_resultant(w, 0.0);
        let [pi, pj] = self.ends();
        let arm = cross(sub(pj, pi), [p_fix[0], p_fix[1], p_fix[2]]);
        let mut f_eq = [0.0; 12];
        for k in 0..3 {
            f_eq[k] = p_fix[k] + total[k];
            f_eq[3 + k] = p_fix[3 + k] + arm[k] + total[3 + k];
            f_eq[6 + k] = -p_fix[k];
            f_eq[9 + k] = -p_fix[3 + k];
        }
        f_eq
    }
}

#[cfg(test)]
#[path = "bend_tests.rs"]
mod tests;
