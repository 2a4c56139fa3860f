//! Reducers and expansion joints on the isometric, as piping isometrics draw them (ASME
//! Y32.2.3 / ISO 6412-2 conventions): a reducer as a trapezoid across the line, wide at its
//! large end (an eccentric one with one side flat, on its flat side); a bellows as a zigzag of
//! convolutions across the line, a tied one with its two tie rods alongside.

use super::place::Rect;
use std::fmt::Write;

/// Frame of an element drawn from `a` to `b` on the sheet (px): its centre, unit direction,
/// unit normal and length; the in-line fittings' symbols use it too.
pub(super) struct SheetFrame {
    pub c: [f64; 2],
    d: [f64; 2],
    n: [f64; 2],
    pub len: f64,
}

impl SheetFrame {
    pub fn new(a: [f64; 2], b: [f64; 2]) -> SheetFrame {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = (dx * dx + dy * dy).sqrt();
        let (d, n) = if len > 1e-9 {
            ([dx / len, dy / len], [-dy / len, dx / len])
        } else {
            ([1.0, 0.0], [0.0, 1.0])
        };
        SheetFrame {
            c: [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0],
            d,
            n,
            len,
        }
    }

    /// The point `along` the element and `across` it from the centre.
    pub fn at(&self, along: f64, across: f64) -> [f64; 2] {
        let (c, d, n) = (self.c, self.d, self.n);
        [
            c[0] + d[0] * along + n[0] * across,
            c[1] + d[1] * along + n[1] * across,
        ]
    }
}

fn bounds(points: &[[f64; 2]]) -> Rect {
    let half_stroke = 0.8;
    Rect {
        x0: points.iter().map(|p| p[0]).fold(f64::MAX, f64::min) - half_stroke,
        y0: points.iter().map(|p| p[1]).fold(f64::MAX, f64::min) - half_stroke,
        x1: points.iter().map(|p| p[0]).fold(f64::MIN, f64::max) + half_stroke,
        y1: points.iter().map(|p| p[1]).fold(f64::MIN, f64::max) + half_stroke,
    }
}

fn path(out: &mut String, class: &str, pts: &[[f64; 2]], close: bool, colour: &str) {
    let mut d = String::new();
    for (k, p) in pts.iter().enumerate() {
        d.push(if k == 0 { 'M' } else { 'L' });
        crate::num::push_fixed1(&mut d, p[0]);
        d.push(',');
        crate::num::push_fixed1(&mut d, p[1]);
    }
    if close {
        d.push('Z');
    }
    let _ = writeln!(
        out,
        r##"<path class="fitting {class}" d="{d}" fill="#ffffff" stroke="{colour}" stroke-width="1.6" stroke-linejoin="round"/>"##
    );
}

/// A reducer from `a` to `b` (px), its large end at `a` when `large_at_a`; `flat_side`
/// the side of the line (+1 along the sheet normal, −1 against) of an eccentric reducer's
/// flat side. Returns the box it covers.
pub fn reducer(
    out: &mut String,
    a: [f64; 2],
    b: [f64; 2],
    z: f64,
    large_at_a: bool,
    flat_side: Option<f64>,
    colour: &str,
) -> Rect {
    let f = SheetFrame::new(a, b);
    let (at, len) = (|along, across| f.at(along, across), f.len);
    let h = (len / 2.0).clamp(z * 0.5, z * 1.2);
    let (wa, wb) = if large_at_a {
        (z * 0.8, z * 0.45)
    } else {
        (z * 0.45, z * 0.8)
    };
    // concentric: symmetric about the line; eccentric: one side flat at the large half-width
    let (lo_a, hi_a, lo_b, hi_b) = match flat_side {
        None => (-wa, wa, -wb, wb),
        Some(s) if s >= 0.0 => {
            let top = wa.max(wb);
            (top - 2.0 * wa, top, top - 2.0 * wb, top)
        }
        Some(_) => {
            let bottom = -wa.max(wb);
            (bottom, bottom + 2.0 * wa, bottom, bottom + 2.0 * wb)
        }
    };
    let pts = [at(-h, lo_a), at(-h, hi_a), at(h, hi_b), at(h, lo_b)];
    path(out, "reducer", &pts, true, colour);
    bounds(&pts)
}

/// A bellows expansion joint from `a` to `b` (px): the convolutions, and the tie rods of a
/// tied joint. Returns the box it covers.
pub fn joint(out: &mut String, a: [f64; 2], b: [f64; 2], z: f64, tied: bool, colour: &str) -> Rect {
    let f = SheetFrame::new(a, b);
    let (at, len) = (|along, across| f.at(along, across), f.len);
    let h = (len / 2.0).clamp(z * 0.6, z * 1.4);
    let w = z * 0.7;
    // six convolutions: the zigzag between the two end collars
    let waves = 6;
    let mut pts = vec![at(-h, 0.0)];
    for k in 0..=2 * waves {
        let along = -h + 2.0 * h * k as f64 / (2 * waves) as f64;
        pts.push(at(along, if k % 2 == 0 { w } else { -w }));
    }
    pts.push(at(h, 0.0));
    path(out, "expansion_joint", &pts, false, colour);
    let mut all = pts.clone();
    if tied {
        let r = w * 1.4;
        for s in [1.0, -1.0] {
            let rod = [at(-h - z * 0.3, s * r), at(h + z * 0.3, s * r)];
            path(out, "tie_rod", &rod, false, colour);
            all.extend(rod);
        }
        for along in [-h - z * 0.3, h + z * 0.3] {
            let lug = [at(along, -w * 1.4), at(along, w * 1.4)];
            path(out, "tie_rod", &lug, false, colour);
        }
    }
    bounds(&all)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reducer_is_wide_at_its_large_end_and_flat_when_eccentric() {
        let mut s = String::new();
        let r = reducer(&mut s, [0.0, 0.0], [40.0, 0.0], 10.0, true, None, "#000");
        assert!(s.contains(r#"class="fitting reducer""#));
        // large end at x = 8 (h = 12 clamped): ±8 across; small end at 32: ±4.5
        assert!(s.contains("M8.0,-8.0L8.0,8.0L32.0,4.5L32.0,-4.5Z"), "{s}");
        assert!((r.y1 - 8.8).abs() < 1e-9);
        let mut e = String::new();
        reducer(
            &mut e,
            [0.0, 0.0],
            [40.0, 0.0],
            10.0,
            true,
            Some(1.0),
            "#000",
        );
        // the flat side at +8 from end to end
        assert!(e.contains("L8.0,8.0L32.0,8.0"), "{e}");
    }

    #[test]
    fn a_tied_joint_has_its_tie_rods() {
        let mut u = String::new();
        joint(&mut u, [0.0, 0.0], [40.0, 0.0], 10.0, false, "#000");
        assert_eq!(u.matches("expansion_joint").count(), 1);
        assert!(!u.contains("tie_rod"));
        let mut t = String::new();
        let b = joint(&mut t, [0.0, 0.0], [40.0, 0.0], 10.0, true, "#000");
        assert_eq!(t.matches("tie_rod").count(), 4, "{t}");
        assert!(b.x1 > 40.0 - 6.0 + 3.0 - 1e-9);
    }
}
