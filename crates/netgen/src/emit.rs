//! From the plan to numbered nodes and elements (the intermediate form written to TOML).
//!
//! User node labels are multiples of 10 in the order the lines are walked (the main header
//! first, then every route in breadth-first order of its tee), so that a bend at corner N
//! can take the CAESAR II default labels N − 2 (near tangent) and N − 1 (mid point).

use crate::classes::{max_element_mm, LineClass};
use crate::route::{interior, stations, End, Mark, Route, Sup, Tee};
use std::collections::VecDeque;

/// One `[[element]]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    pub from: u32,
    pub to: u32,
    /// Offset in the canonical frame `(x, up, h)`, mm.
    pub d: [i64; 3],
    pub class: usize,
    /// The element arrives at a bend corner; `true` = with a mid node.
    pub bend: Option<bool>,
    /// A rigid element (valve) of this weight, kg.
    pub rigid_kg: Option<f64>,
}

/// The numbered network.
#[derive(Debug, Clone, Default)]
pub struct Numbered {
    /// The placed start node and its position (canonical frame, mm).
    pub start: (u32, [i64; 3]),
    pub elements: Vec<Element>,
    pub supports: Vec<(u32, Sup)>,
    pub tees: Vec<(u32, Tee)>,
    pub masses: Vec<(u32, f64)>,
    /// Work point of every user node (canonical frame, mm), in label order.
    pub positions: Vec<(u32, [i64; 3])>,
    /// Number of valves.
    pub valves: usize,
}

impl Numbered {
    /// Model every valve as a straight element with half its weight lumped at each end.
    pub fn valves_as_masses(&mut self) {
        for e in &mut self.elements {
            if let Some(kg) = e.rigid_kg.take() {
                self.masses.push((e.from, kg / 2.0));
                self.masses.push((e.to, kg / 2.0));
            }
        }
        // One `[[mass]]` per node: sum what lands on the same node, first-seen order.
        let mut merged: Vec<(u32, f64)> = Vec::with_capacity(self.masses.len());
        let mut slot: std::collections::HashMap<u32, usize> = std::collections::HashMap::new();
        for &(node, kg) in &self.masses {
            match slot.get(&node) {
                Some(&i) => merged[i].1 += kg,
                None => {
                    slot.insert(node, merged.len());
                    merged.push((node, kg));
                }
            }
        }
        self.masses = merged;
    }

    /// Number of bends (corners).
    pub fn bends(&self) -> usize {
        self.elements.iter().filter(|e| e.bend.is_some()).count()
    }
}

/// Number the nodes of `root` (which starts at an anchored node at `start`) and of every
/// route branching off it.
pub fn number(root: &Route, start: [i64; 3], classes: &[LineClass]) -> Numbered {
    let mut out = Numbered::default();
    let mut next = 10u32;
    let mut alloc = || {
        let l = next;
        next += 10;
        l
    };
    let first = alloc();
    out.start = (first, start);
    out.positions.push((first, start));
    out.supports.push((first, Sup::Anchor));
    let mut queue: VecDeque<(&Route, u32, [i64; 3])> = VecDeque::new();
    queue.push_back((root, first, start));
    while let Some((route, label, pos)) = queue.pop_front() {
        let nps = classes[route.class].nps;
        let max_el = max_element_mm(&classes[route.class]);
        let (mut cur, mut p) = (label, pos);
        let n = route.legs.len();
        for (i, leg) in route.legs.iter().enumerate() {
            let (a, b) = interior(nps, leg.len, i > 0, i + 1 < n);
            let mut prev = 0;
            for s in stations(leg, a, b, max_el) {
                let to = alloc();
                let d = leg.dir.times(s.at - prev);
                let corner = s.at == leg.len && i + 1 < n;
                out.elements.push(Element {
                    from: cur,
                    to,
                    d,
                    class: route.class,
                    bend: corner.then_some(leg.mid_bend),
                    rigid_kg: s.rigid_kg,
                });
                p = [p[0] + d[0], p[1] + d[1], p[2] + d[2]];
                out.positions.push((to, p));
                for (_, m) in leg.marks.iter().filter(|m| m.0 == s.at) {
                    match m {
                        Mark::Support(k) => out.supports.push((to, *k)),
                        Mark::Tee(t, child) => {
                            out.tees.push((to, *t));
                            queue.push_back((child, to, p));
                        }
                        Mark::Mass(kg) => out.masses.push((to, *kg)),
                        Mark::Valve { .. } => {}
                    }
                }
                cur = to;
                prev = s.at;
            }
        }
        if route.end == End::Anchor {
            out.supports.push((cur, Sup::Anchor));
        }
    }
    out.valves = out.elements.iter().filter(|e| e.rigid_kg.is_some()).count();
    out
}
