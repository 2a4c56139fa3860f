//! Pass 2: FE nodes, elements, sections, materials and element masses.
//!
//! Node scheme for a bend at corner node N (the `to` of the element that carries
//! `bend`): node N is placed at the **far** tangent point, the near tangent point gets
//! label N − 2 (or `near_node`) and, with `mid = true`, the mid point of the arc gets
//! N − 1 (or `mid_node`). This is the CAESAR II convention piping engineers know. When a
//! bend's near tangent point coincides with the previous node (back-to-back bends, or a
//! bend whose near leg is exactly its tangent length) no node is generated there.
//!
//! FE element labels are 1, 2, 3 … in the order they are created (file order; a bend's
//! arc follows the straight part of its near leg).

use super::bends::{flexibility, miter_flexibility, BendGeo};
use super::ctx::{dot, norm, sub, Ctx};
use super::inline::Inline;
use super::props::{MaterialInfo, SectionInfo};
use super::runs::{Pass1, Run, GEOM_TOL};
use crate::error::{ErrorKind, ModelError};
use crate::piping::{Component, ElementPiping, MassPerLength, NodeOrigin, NodePiping};
use pipedyn_fem::{
    Element, ElementKind, LumpedMass, Material, MaterialIx, Node, NodeIx, Section, SectionIx,
    Structure,
};
use std::collections::HashMap;

pub struct Lowered {
    pub structure: Structure,
    pub elements: Vec<ElementPiping>,
    pub nodes: Vec<NodePiping>,
    /// FE element → run index.
    pub element_run: Vec<usize>,
    pub node_ix: HashMap<u32, NodeIx>,
}

/// Mass per length of a run's tube by category ([`MassPerLength::of_tube`], nominal wall).
pub fn mass_per_length(s: &SectionInfo, m: &MaterialInfo, run: &Run) -> MassPerLength {
    let (t_i, rho_i) = run.props.insulation;
    MassPerLength::of_tube(s.od, s.wall, m.density, run.props.fluid_density, t_i, rho_i)
}

struct Builder<'a> {
    ctx: &'a Ctx<'a>,
    st: Structure,
    nodes: Vec<NodePiping>,
    node_ix: HashMap<u32, NodeIx>,
    user_labels: &'a HashMap<u32, [f64; 3]>,
}

impl Builder<'_> {
    fn node(&mut self, label: u32, pos: [f64; 3], origin: NodeOrigin) -> NodeIx {
        if let Some(ix) = self.node_ix.get(&label) {
            return *ix;
        }
        let ix = NodeIx(self.st.nodes.len());
        self.st.nodes.push(Node { label, pos });
        self.nodes.push(NodePiping {
            label,
            tee: None,
            origin,
        });
        self.node_ix.insert(label, ix);
        ix
    }

    /// A generated bend node: its label must be free.
    fn generated(
        &mut self,
        corner: u32,
        label: Option<(u32, std::ops::Range<usize>)>,
        offset: u32,
        span: &std::ops::Range<usize>,
        pos: [f64; 3],
        origin: NodeOrigin,
    ) -> Result<NodeIx, ModelError> {
        let key = if offset == 2 { "near_node" } else { "mid_node" };
        let (label, sp) = match label {
            Some((l, sp)) => (l, sp),
            None => match corner.checked_sub(offset) {
                Some(l) => (l, span.clone()),
                None => {
                    return Err(self.ctx.err(
                        span.clone(),
                        ErrorKind::BadBend {
                            node: corner,
                            message: format!(
                                "cannot generate node {corner} − {offset}; give `{key}`"
                            ),
                        },
                    ))
                }
            },
        };
        if self.user_labels.contains_key(&label) || self.node_ix.contains_key(&label) {
            return Err(self.ctx.err(
                sp,
                ErrorKind::DuplicateNode {
                    node: label,
                    detail: format!(
                        " (generated for the bend at node {corner}); give another `{key}`"
                    ),
                },
            ));
        }
        Ok(self.node(label, pos, origin))
    }
}

pub fn lower(
    ctx: &Ctx,
    p1: &Pass1,
    bends: &[BendGeo],
    straight: &[f64],
) -> Result<Lowered, ModelError> {
    let mut b = Builder {
        ctx,
        st: Structure::default(),
        nodes: Vec::new(),
        node_ix: HashMap::new(),
        user_labels: &p1.positions.at,
    };
    let mut elements: Vec<ElementPiping> = Vec::new();
    let mut element_run: Vec<usize> = Vec::new();
    let mut sec_ix: HashMap<(usize, u64, u64, u64), SectionIx> = HashMap::new();
    let mut mat_ix: HashMap<usize, MaterialIx> = HashMap::new();
    // lookups by corner label and by run (indexed once: a scan per run made validation
    // quadratic in the number of runs)
    let by_corner: HashMap<u32, usize> = bends
        .iter()
        .enumerate()
        .rev()
        .map(|(i, g)| (g.corner, i))
        .collect();
    let by_run: HashMap<usize, usize> = bends
        .iter()
        .enumerate()
        .rev()
        .map(|(i, g)| (g.run, i))
        .collect();
    let corner_of = |label: u32| by_corner.get(&label).map(|&i| &bends[i]);
    // A user node's FE position: its work point, or the far tangent point of its bend.
    let user_pos = |label: u32, wp: [f64; 3]| corner_of(label).map_or(wp, |g| g.far);

    for (k, run) in p1.runs.iter().enumerate() {
        let section = &p1.sections[run.props.section];
        let material = &p1.materials[run.props.material];
        let start = b.node(run.from, user_pos(run.from, run.p0), NodeOrigin::User);
        let bend = by_run.get(&k).map(|&i| &bends[i]);
        // FE material and section.
        let mix = *mat_ix.entry(run.props.material).or_insert_with(|| {
            let ix = MaterialIx(b.st.materials.len());
            b.st.materials.push(Material {
                name: material.name.clone(),
                e: material.e_cold,
                g: material.e_cold / (2.0 * (1.0 + material.poisson)),
                density: material.density,
            });
            ix
        });
        let mpl = mass_per_length(section, material, run);
        check_derived(ctx, run, section, material, &mpl)?;
        let key = (
            run.props.section,
            run.props.fluid_density.to_bits(),
            run.props.insulation.0.to_bits(),
            run.props.insulation.1.to_bits(),
        );
        let six = *sec_ix.entry(key).or_insert_with(|| {
            let ix = SectionIx(b.st.sections.len());
            let mut s = Section::tube(section.name.clone(), section.od, section.wall);
            s.added_mass_per_length = mpl.contents + mpl.insulation;
            b.st.sections.push(s);
            ix
        });
        let piping = |component: Component, length: f64| ElementPiping {
            run: (run.from, run.to),
            component,
            section: section.name.clone(),
            od: section.od,
            wall: section.wall,
            corrosion: section.corrosion,
            mill_tolerance: section.mill_tolerance,
            material: material.name.clone(),
            length,
            mass_per_length: mpl,
            temperatures: run
                .props
                .temperatures
                .iter()
                .map(|(n, (t, _))| (n.clone(), *t))
                .collect(),
            pressures: run
                .props
                .pressures
                .iter()
                .map(|(n, p)| (n.clone(), *p))
                .collect(),
            design_temperature: run.props.design_temperature,
            design_pressure: run.props.design_pressure,
        };
        let mut push = |b: &mut Builder, kind: ElementKind, pip: ElementPiping| {
            let label = b.st.elements.len() as u32 + 1;
            b.st.elements.push(Element { label, kind });
            elements.push(pip);
            element_run.push(k);
        };

        if let Some((mass, part)) = run.rigid {
            let end = b.node(run.to, user_pos(run.to, run.p1), NodeOrigin::User);
            let len = norm(sub(b.st.nodes[end.0].pos, b.st.nodes[start.0].pos));
            push(
                &mut b,
                ElementKind::Rigid {
                    nodes: [start, end],
                },
                piping(Component::Rigid { mass, part }, len),
            );
            // A rigid link carries no mass between its nodes: half at each end.
            for n in [start, end] {
                b.st.masses.push(LumpedMass {
                    node: n,
                    m: [mass / 2.0, mass / 2.0, mass / 2.0, 0.0, 0.0, 0.0],
                });
            }
            continue;
        }
        if let Some(inline) = &run.inline {
            let end = b.node(run.to, user_pos(run.to, run.p1), NodeOrigin::User);
            let len = norm(sub(b.st.nodes[end.0].pos, b.st.nodes[start.0].pos));
            match inline {
                Inline::Reducer(spec) => {
                    let (red, secs) =
                        super::inline::cone(ctx, run, spec, &p1.sections, material.density, len)?;
                    let sections = secs
                        .into_iter()
                        .map(|sec| {
                            b.st.sections.push(sec);
                            SectionIx(b.st.sections.len() - 1)
                        })
                        .collect();
                    let large = &p1.sections[spec.large];
                    let mut pip = piping(Component::Reducer(red), len);
                    pip.section = format!("{} × {}", large.name, p1.sections[spec.small].name);
                    (pip.od, pip.wall) = red.end_section(0);
                    pip.corrosion = large.corrosion;
                    pip.mill_tolerance = large.mill_tolerance;
                    pip.mass_per_length = MassPerLength {
                        pipe: red.mass.pipe / len,
                        contents: red.mass.contents / len,
                        insulation: red.mass.insulation / len,
                    };
                    push(
                        &mut b,
                        ElementKind::Reducer {
                            nodes: [start, end],
                            sections,
                            material: mix,
                        },
                        pip,
                    );
                }
                Inline::Joint(joint) => {
                    let mut pip = piping(Component::ExpansionJoint(*joint), len);
                    pip.mass_per_length = MassPerLength::default();
                    push(
                        &mut b,
                        ElementKind::Bellows {
                            nodes: [start, end],
                            rates: joint.rates,
                        },
                        pip,
                    );
                    // the joint's weight, half at each end (as a rigid element's)
                    let m = joint.mass / 2.0;
                    for n in [start, end] {
                        b.st.masses.push(LumpedMass {
                            node: n,
                            m: [m, m, m, 0.0, 0.0, 0.0],
                        });
                    }
                }
            }
            continue;
        }
        let straight_end = match bend {
            None => b.node(run.to, user_pos(run.to, run.p1), NodeOrigin::User),
            Some(g) => {
                if straight[k] <= GEOM_TOL {
                    if let Some((_, span)) = run.bend.as_ref().and_then(|s| s.near_label.clone()) {
                        return Err(ctx.err(
                            span,
                            ErrorKind::BadBend {
                                node: g.corner,
                                message: format!(
                                    "the near tangent point falls on node {}; no node is generated there, remove `near_node`",
                                    run.from
                                ),
                            },
                        ));
                    }
                    start
                } else {
                    let spec = run
                        .bend
                        .as_ref()
                        .map(|s| (s.near_label.clone(), s.span.clone()));
                    let (lab, span) = spec.unwrap_or((None, run.span.clone()));
                    b.generated(
                        g.corner,
                        lab,
                        2,
                        &span,
                        g.near,
                        NodeOrigin::BendNear { corner: g.corner },
                    )?
                }
            }
        };
        if straight_end != start {
            let len = norm(sub(b.st.nodes[straight_end.0].pos, b.st.nodes[start.0].pos));
            push(
                &mut b,
                ElementKind::Beam {
                    nodes: [start, straight_end],
                    section: six,
                    material: mix,
                    orient: None,
                },
                piping(Component::Straight, len),
            );
        }
        if let (Some(g), Some(spec)) = (bend, &run.bend) {
            let k_flex = match &g.miter {
                None => flexibility(section.od, section.wall, g.radius, spec.flanges).0,
                Some(m) => miter_flexibility(section.od, section.wall, m, spec.flanges).map_err(
                    |message| {
                        ctx.err(
                            spec.span.clone(),
                            ErrorKind::BadBend {
                                node: g.corner,
                                message,
                            },
                        )
                    },
                )?,
            };
            let component = Component::Bend {
                radius: g.radius,
                angle: g.angle,
                flanged_ends: spec.flanges,
                flexibility: k_flex,
                corner: g.corner,
                miter: g.miter,
            };
            let mut chain = vec![straight_end];
            if spec.mid {
                chain.push(b.generated(
                    g.corner,
                    spec.mid_label.clone(),
                    1,
                    &spec.span,
                    g.mid,
                    NodeOrigin::BendMid { corner: g.corner },
                )?);
            }
            chain.push(b.node(g.corner, g.far, NodeOrigin::User));
            let parts = (chain.len() - 1) as f64;
            for w in chain.windows(2) {
                push(
                    &mut b,
                    ElementKind::Bend {
                        nodes: [w[0], w[1]],
                        center: g.center,
                        section: six,
                        material: mix,
                        flexibility: k_flex,
                    },
                    piping(component.clone(), g.radius * g.angle / parts),
                );
            }
        }
    }
    // A node placed by [[node]] that no element uses would be silently dropped.
    for label in &p1.positions.order {
        if let (false, Some(span)) = (
            b.node_ix.contains_key(label),
            p1.positions.placed.get(label),
        ) {
            return Err(ctx.err(
                span.clone(),
                ErrorKind::UnknownNode {
                    node: *label,
                    hint: "it is placed by [[node]] but no element uses it",
                },
            ));
        }
    }
    Ok(Lowered {
        structure: b.st,
        elements,
        nodes: b.nodes,
        element_run,
        node_ix: b.node_ix,
    })
}

/// Largest mass per length of a run (pipe, contents and insulation), kg/m: a 3 m NPS 120
/// line full of mercury carries about 1e5 kg/m.
pub const MAX_MASS_PER_LENGTH: f64 = 1e7;
/// Largest axial, bending or torsional rigidity (E·A N, E·I and G·J N·m²) of a run: a
/// 3 m OD, 300 mm wall steel pipe has E·I ≈ 2e11 N·m² × 0.7 m⁴ ≈ 1.5e11.
pub const MAX_RIGIDITY: f64 = 1e30;

/// The run's derived section quantities finite and in a physical range, located at the run:
/// the inputs are each in range, but their products (E·A, E·I, G·J, ρ·A) may not be.
fn check_derived(
    ctx: &Ctx,
    run: &Run,
    section: &SectionInfo,
    material: &MaterialInfo,
    mpl: &MassPerLength,
) -> Result<(), ModelError> {
    let s = Section::tube(&section.name, section.od, section.wall);
    let g = material.e_cold / (2.0 * (1.0 + material.poisson));
    let rigidities = [
        ("axial rigidity E·A", material.e_cold * s.area),
        ("bending rigidity E·I", material.e_cold * s.iy),
        ("torsional rigidity G·J", g * s.j),
        ("shear rigidity G·A_s", g * s.shear_area_y.unwrap_or(s.area)),
    ];
    for (what, v) in rigidities {
        if !(v.is_finite() && v > 0.0 && v <= MAX_RIGIDITY) {
            return Err(ctx.err(
                run.span.clone(),
                ErrorKind::BadValue(format!(
                    "element {} → {}: {what} = {v:e} (section '{}', material '{}') is outside the range of a physical pipe (positive, at most {MAX_RIGIDITY:e})",
                    run.from, run.to, section.name, material.name
                )),
            ));
        }
    }
    let masses = [
        ("pipe", mpl.pipe),
        ("contents", mpl.contents),
        ("insulation", mpl.insulation),
        ("total", mpl.total()),
    ];
    for (what, v) in masses {
        if !(v.is_finite() && (0.0..=MAX_MASS_PER_LENGTH).contains(&v)) {
            return Err(ctx.err(
                run.span.clone(),
                ErrorKind::BadValue(format!(
                    "element {} → {}: {what} mass per length = {v:e} kg/m is outside the range of a physical pipe (0 to {MAX_MASS_PER_LENGTH:e} kg/m); check od, wall, densities and insulation",
                    run.from, run.to
                )),
            ));
        }
    }
    Ok(())
}

/// Unit direction of the pipe axis at every node: from the first element attached to it that
/// gives one (the chord direction of a straight or rigid element; the arc tangent for a
/// bend), in one pass over the elements (a scan of the elements per support was quadratic
/// in the model's size).
pub fn axes(st: &Structure) -> Vec<Option<[f64; 3]>> {
    let mut out = vec![None; st.nodes.len()];
    for e in &st.elements {
        for n in e.nodes() {
            if out[n.0].is_none() {
                out[n.0] = element_axis(st, e, n);
            }
        }
    }
    out
}

/// The pipe axis at node `n` given by element `e`, if `e` is attached to `n` and gives one
/// (not a spring, not of zero length).
fn element_axis(st: &Structure, e: &Element, n: NodeIx) -> Option<[f64; 3]> {
    let [a, c] = e.nodes();
    if a != n && c != n {
        return None;
    }
    let pa = st.nodes[a.0].pos;
    let pc = st.nodes[c.0].pos;
    let t = match &e.kind {
        ElementKind::Bend { center, .. } => {
            let ra = sub(pa, *center);
            let rc = sub(pc, *center);
            let normal = super::ctx::cross(ra, rc);
            let r = if n == a { ra } else { rc };
            super::ctx::cross(normal, r)
        }
        ElementKind::Spring { .. } => return None,
        // a bellows' axis is its chord, as a straight element's
        _ => sub(pc, pa),
    };
    let l = norm(t);
    (l > 0.0).then(|| super::ctx::scale(t, 1.0 / l))
}

/// True when `a` and `b` are parallel unit vectors (either sense).
pub fn parallel(a: [f64; 3], b: [f64; 3]) -> bool {
    dot(a, b).abs() > 1.0 - 1e-9
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`axes`] equals the scan it replaced: for each node, the elements in order, the first
    /// attached one that gives an axis. On the bundled models with bends, springs (skewed
    /// supports to a node), rigid elements, bellows and reducers; exact equality (the same
    /// arithmetic on the same element).
    #[test]
    fn axes_equal_the_scan_of_the_elements_per_node() {
        for name in [
            "us_branch.toml",
            "hot_line_loop.toml",
            "pump_discharge.toml",
        ] {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../examples")
                .join(name);
            let src = std::fs::read_to_string(&path).expect("example");
            let m = crate::parse(&src, name).expect("valid");
            let st = &m.structure;
            let all = axes(st);
            assert_eq!(all.len(), st.nodes.len());
            let mut found = 0;
            for (i, a) in all.iter().enumerate() {
                let scan = st
                    .elements
                    .iter()
                    .find_map(|e| element_axis(st, e, NodeIx(i)));
                assert_eq!(*a, scan, "{name}: node {}", st.nodes[i].label);
                found += usize::from(a.is_some());
            }
            assert!(found > 0, "{name}");
        }
    }
}
