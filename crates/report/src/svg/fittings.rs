//! In-line fittings drawn as the symbols of piping isometrics (the conventions of ASME
//! Y32.2.3 / ISO 6412-2 graphical symbols for pipelines): a valve as two triangles tip to
//! tip across the line (a bow tie), a flange pair as a short double bar across the line;
//! a flanged valve is the bow tie between two flange bars.

use super::place::Rect;
use pipedyn_model::RigidPart;
use std::fmt::Write;

/// The symbol of a rigid element drawn from `a` to `b` (px), size `z` px, in `colour`, and
/// the box it covers (stroke included), kept clear of text; nothing for a plain rigid link.
pub fn draw(
    out: &mut String,
    part: RigidPart,
    a: [f64; 2],
    b: [f64; 2],
    z: f64,
    colour: &str,
) -> Option<Rect> {
    let f = super::components::SheetFrame::new(a, b);
    let (at, c, len) = (|along, across| f.at(along, across), f.c, f.len);
    let bar = |out: &mut String, along: f64, half: f64| {
        let (p, q) = (at(along, -half), at(along, half));
        let _ = write!(out, "M{:.1},{:.1}L{:.1},{:.1}", p[0], p[1], q[0], q[1]);
    };
    // Half length of the bow tie along the line: within the element on the sheet.
    let h = (len / 2.0).clamp(z * 0.6, z * 1.6);
    let w = h * 0.6;
    let (class, mut d_path) = match part {
        RigidPart::Rigid => return None,
        RigidPart::Valve | RigidPart::FlangedValve => {
            let mut p = String::new();
            for s in [1.0, -1.0] {
                let (u, v) = (at(s * h, w), at(s * h, -w));
                let _ = write!(
                    p,
                    "M{:.1},{:.1}L{:.1},{:.1}L{:.1},{:.1}Z",
                    c[0], c[1], u[0], u[1], v[0], v[1]
                );
            }
            ("valve", p)
        }
        RigidPart::FlangePair => ("flange", String::new()),
    };
    // Half extents of the symbol along and across the line.
    let (along, across) = match part {
        RigidPart::FlangedValve => (h + z * 0.35, w * 1.25),
        RigidPart::FlangePair => (z * 0.22, z * 0.8),
        _ => (h, w),
    };
    match part {
        RigidPart::FlangedValve => {
            bar(&mut d_path, h + z * 0.35, w * 1.25);
            bar(&mut d_path, -h - z * 0.35, w * 1.25);
        }
        RigidPart::FlangePair => {
            bar(&mut d_path, z * 0.22, z * 0.8);
            bar(&mut d_path, -z * 0.22, z * 0.8);
        }
        _ => {}
    }
    let _ = writeln!(
        out,
        r##"<path class="fitting {class}" d="{d_path}" fill="#ffffff" stroke="{colour}" stroke-width="1.6" stroke-linejoin="round"/>"##
    );
    let corners = [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)]
        .map(|(s, t)| at(s * along, t * across));
    let half_stroke = 0.8;
    Some(Rect {
        x0: corners.iter().map(|p| p[0]).fold(f64::MAX, f64::min) - half_stroke,
        y0: corners.iter().map(|p| p[1]).fold(f64::MAX, f64::min) - half_stroke,
        x1: corners.iter().map(|p| p[0]).fold(f64::MIN, f64::max) + half_stroke,
        y1: corners.iter().map(|p| p[1]).fold(f64::MIN, f64::max) + half_stroke,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_part_has_its_symbol() {
        let svg = |p| {
            let mut s = String::new();
            draw(&mut s, p, [0.0, 0.0], [40.0, 0.0], 8.0, "#000");
            s
        };
        assert_eq!(svg(RigidPart::Rigid), "");
        assert_eq!(
            draw(
                &mut String::new(),
                RigidPart::Rigid,
                [0.0, 0.0],
                [40.0, 0.0],
                8.0,
                "#000"
            ),
            None
        );
        let v = svg(RigidPart::Valve);
        assert!(v.contains(r#"class="fitting valve""#));
        assert_eq!(v.matches('Z').count(), 2, "two triangles: {v}");
        let fv = svg(RigidPart::FlangedValve);
        assert_eq!(fv.matches('Z').count(), 2);
        assert_eq!(
            fv.matches('M').count(),
            4,
            "two triangles and two bars: {fv}"
        );
        let f = svg(RigidPart::FlangePair);
        assert!(f.contains(r#"class="fitting flange""#));
        // two bars across the line (vertical on the sheet) 2 × 0.22 z apart
        assert!(
            f.contains("M21.8,-6.4L21.8,6.4") && f.contains("M18.2,-6.4L18.2,6.4"),
            "{f}"
        );
        // its box: the two bars, half the stroke width around
        let b = draw(
            &mut String::new(),
            RigidPart::FlangePair,
            [0.0, 0.0],
            [40.0, 0.0],
            8.0,
            "#000",
        )
        .unwrap();
        for (got, want) in [(b.x0, 17.44), (b.x1, 22.56), (b.y0, -7.2), (b.y1, 7.2)] {
            assert!((got - want).abs() < 1e-9, "{b:?}");
        }
    }
}
