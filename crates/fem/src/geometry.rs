//! Small fixed-size linear algebra for element work: 3-vectors, rotation frames and dense
//! 6×6 / 12×12 blocks. Element matrices are tiny; they live on the stack.

pub type Vec3 = [f64; 3];
pub type Mat3 = [[f64; 3]; 3];
pub type Mat6 = [[f64; 6]; 6];
pub type Mat12 = [[f64; 12]; 12];
pub type Vec12 = [f64; 12];

pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
pub fn scale(s: f64, a: Vec3) -> Vec3 {
    [s * a[0], s * a[1], s * a[2]]
}
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}
/// `a / |a|`, or `None` for a (numerically) zero vector.
pub fn unit(a: Vec3) -> Option<Vec3> {
    let n = norm(a);
    (n > 0.0 && n.is_finite()).then(|| scale(1.0 / n, a))
}

/// Rows are the local axes x, y, z expressed in global components: `local = Λ · global`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame(pub Mat3);

impl Frame {
    /// Frame with local x along `x` and local y in the plane of `x` and `reference`
    /// (Gram–Schmidt); `None` if `reference` is parallel to `x`.
    pub fn from_x_and_reference(x: Vec3, reference: Vec3) -> Option<Frame> {
        let x = unit(x)?;
        let y = unit(sub(reference, scale(dot(reference, x), x)))?;
        if norm(sub(reference, scale(dot(reference, x), x))) < 1e-9 * norm(reference) {
            return None;
        }
        let z = cross(x, y);
        Some(Frame([x, y, z]))
    }

    /// The default beam frame of the verification format (FORMAT.md, "Elements"): the local
    /// x–y plane contains global Z, or global X for an element parallel to Z.
    pub fn default_for_axis(x: Vec3) -> Option<Frame> {
        let xu = unit(x)?;
        let reference = if xu[2].abs() > 1.0 - 1e-9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 0.0, 1.0]
        };
        Frame::from_x_and_reference(xu, reference)
    }

    pub fn to_local(&self, g: Vec3) -> Vec3 {
        [dot(self.0[0], g), dot(self.0[1], g), dot(self.0[2], g)]
    }
    pub fn to_global(&self, l: Vec3) -> Vec3 {
        let m = self.0;
        [
            m[0][0] * l[0] + m[1][0] * l[1] + m[2][0] * l[2],
            m[0][1] * l[0] + m[1][1] * l[1] + m[2][1] * l[2],
            m[0][2] * l[0] + m[1][2] * l[1] + m[2][2] * l[2],
        ]
    }
}

/// Cross-product matrix: `skew(d) · v = d × v`.
pub fn skew(d: Vec3) -> Mat3 {
    [[0.0, -d[2], d[1]], [d[2], 0.0, -d[0]], [-d[1], d[0], 0.0]]
}

/// `Tᵀ · K · T` for 12×12 matrices with `T = blockdiag(Λ, Λ, Λ, Λ)` given by one frame per
/// node (a bend has a different frame at each end): transforms a local matrix to global.
/// Only T's diagonal 3×3 blocks are multiplied (a quarter of the dense product's work);
/// the terms are summed in the dense product's order, so the result is the same to the bit.
pub fn rotate_to_global(k_local: &Mat12, frames: [&Frame; 2]) -> Mat12 {
    // T[k][j] for k in j's block: Λ_b[k % 3][j % 3], b = j / 3, Λ_b the frame of node b / 2
    let lam = |b: usize| &frames[b / 2].0;
    let mut tmp = [[0.0; 12]; 12];
    // tmp = K T
    for i in 0..12 {
        for j in 0..12 {
            let (b, c) = (j / 3, j % 3);
            let l = lam(b);
            let mut s = 0.0;
            for r in 0..3 {
                s += k_local[i][3 * b + r] * l[r][c];
            }
            tmp[i][j] = s;
        }
    }
    let mut out = [[0.0; 12]; 12];
    for i in 0..12 {
        let (b, c) = (i / 3, i % 3);
        let l = lam(b);
        for j in 0..12 {
            let mut s = 0.0;
            for r in 0..3 {
                s += l[r][c] * tmp[3 * b + r][j];
            }
            out[i][j] = s;
        }
    }
    out
}

/// The 12×12 block-diagonal rotation `local = T · global`.
pub fn block_rotation(frames: [&Frame; 2]) -> Mat12 {
    let mut t = [[0.0; 12]; 12];
    for b in 0..4 {
        let f = frames[b / 2].0;
        for i in 0..3 {
            for j in 0..3 {
                t[3 * b + i][3 * b + j] = f[i][j];
            }
        }
    }
    t
}

pub fn mat12_vec(a: &Mat12, x: &Vec12) -> Vec12 {
    let mut y = [0.0; 12];
    for i in 0..12 {
        y[i] = (0..12).map(|k| a[i][k] * x[k]).sum();
    }
    y
}

/// Global end vector (12) → per-end local 6-vectors, each end in its own frame.
pub fn vec_to_local(v: &Vec12, frames: [&Frame; 2]) -> Vec12 {
    let mut out = [0.0; 12];
    for b in 0..4 {
        let l = frames[b / 2].to_local([v[3 * b], v[3 * b + 1], v[3 * b + 2]]);
        out[3 * b..3 * b + 3].copy_from_slice(&l);
    }
    out
}

/// Per-end local 6-vectors → global 12-vector.
pub fn vec_to_global(v: &Vec12, frames: [&Frame; 2]) -> Vec12 {
    let mut out = [0.0; 12];
    for b in 0..4 {
        let g = frames[b / 2].to_global([v[3 * b], v[3 * b + 1], v[3 * b + 2]]);
        out[3 * b..3 * b + 3].copy_from_slice(&g);
    }
    out
}

/// Inverse of a symmetric positive definite 6×6 matrix by Cholesky (LLᵀ); `None` if it is
/// not positive definite.
pub fn spd_inverse6(a: &Mat6) -> Option<Mat6> {
    let mut l = [[0.0; 6]; 6];
    for j in 0..6 {
        let mut d = a[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if d <= 0.0 || !d.is_finite() {
            return None;
        }
        l[j][j] = d.sqrt();
        for i in j + 1..6 {
            let mut s = a[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = s / l[j][j];
        }
    }
    let mut inv = [[0.0; 6]; 6];
    for c in 0..6 {
        // solve L y = e_c, then Lᵀ x = y
        let mut y = [0.0; 6];
        for i in 0..6 {
            let mut s = if i == c { 1.0 } else { 0.0 };
            for k in 0..i {
                s -= l[i][k] * y[k];
            }
            y[i] = s / l[i][i];
        }
        for i in (0..6).rev() {
            let mut s = y[i];
            for k in i + 1..6 {
                s -= l[k][i] * inv[k][c];
            }
            inv[i][c] = s / l[i][i];
        }
    }
    Some(inv)
}

/// Gauss–Legendre points and weights on [0, 1] (4 points: exact for degree 7).
/// Abramowitz & Stegun, Handbook of Mathematical Functions, table 25.4.
pub const GAUSS4: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_87, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// The block-wise `Tᵀ K T` equals the dense triple product term for term (the same
    /// bits): a full non-symmetric K and a different frame at each end.
    #[test]
    fn rotate_to_global_equals_the_dense_product() {
        let k: Mat12 = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                ((i * 12 + j) as f64 * 0.37).sin() * 1e6 + (i as f64) - (j as f64)
            })
        });
        let a = Frame::from_x_and_reference([1.0, 2.0, 0.5], [0.0, 0.0, 1.0]).unwrap();
        let b = Frame::from_x_and_reference([-0.3, 1.0, 2.0], [1.0, 0.0, 0.0]).unwrap();
        let t = block_rotation([&a, &b]);
        let mut tmp = [[0.0; 12]; 12];
        for i in 0..12 {
            for j in 0..12 {
                let mut s = 0.0;
                for m in 0..12 {
                    s += k[i][m] * t[m][j];
                }
                tmp[i][j] = s;
            }
        }
        let mut dense = [[0.0; 12]; 12];
        for i in 0..12 {
            for j in 0..12 {
                let mut s = 0.0;
                for m in 0..12 {
                    s += t[m][i] * tmp[m][j];
                }
                dense[i][j] = s;
            }
        }
        assert_eq!(rotate_to_global(&k, [&a, &b]), dense);
    }

    #[test]
    fn default_frame_follows_the_format_rule() {
        // along X: x–y plane contains Z → y = Z, z = x × y = −Y
        let f = Frame::default_for_axis([2.0, 0.0, 0.0]).unwrap();
        assert_eq!(f.0, [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]);
        // vertical: reference X
        let f = Frame::default_for_axis([0.0, 0.0, 3.0]).unwrap();
        assert_eq!(f.0[1], [1.0, 0.0, 0.0]);
    }

    #[test]
    fn spd_inverse_recovers_identity() {
        let mut a = [[0.0; 6]; 6];
        for i in 0..6 {
            for j in 0..6 {
                a[i][j] = 1.0 / (1.0 + i as f64 + j as f64);
            }
            a[i][i] += 2.0;
        }
        let inv = spd_inverse6(&a).unwrap();
        for i in 0..6 {
            for j in 0..6 {
                let s: f64 = (0..6).map(|k| a[i][k] * inv[k][j]).sum();
                assert!((s - if i == j { 1.0 } else { 0.0 }).abs() < 1e-13);
            }
        }
    }
}
