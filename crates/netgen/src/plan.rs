//! The plant: a main header on a pipe rack, sub-headers that drop from it to a lower rack
//! level, branches from the sub-headers down to equipment nozzles, and drains.
//!
//! Layout (canonical frame `(x, up, h)`, mm; see [`crate::route`]):
//!
//! - The main header rises from a grade nozzle (anchor, spring support, riser guide) to the
//!   rack at [`RACK`], then runs along ±x in rows. A row is [`SEGMENTS_PER_ROW`] straight
//!   segments of 5–8 stations (rests on every station, guides on every other one, a line
//!   stop mid-segment) joined by 3-D expansion loops (up, out in h, along x, back, down).
//!   Rows are [`ROW_PITCH`] apart in h and joined by a turn leg; the last segment ends in a
//!   drop to a grade nozzle (anchor).
//! - About three stations in four carry a tee to a sub-header (sides alternate): a drop
//!   to [`SUB_RACK`], a run along ±h with 4–10 branch tees, and a drop to an equipment
//!   nozzle (anchor) with a guide or snubber and a valve.
//! - A branch runs along ±x (rest, sometimes an instrument mass and a drain), drops with a
//!   valve and a guide or spring to a nozzle height, turns and ends at an anchor.
//! - A drain (weldolet) is a short vertical NPS 1 stub with its valve and a free end.
//!
//! Same-side sub-headers are at least two stations (10 m) apart and branches reach at most
//! 4.4 m along x, so no two lines of the plant meet except at their tees.

use crate::classes::{
    classes, long_radius_mm, max_element_mm, support_span_mm, valve, LineClass, BEND_MARGIN,
};
use crate::rng::Rng;
use crate::route::{interior, stations, Dir, End, Leg, Mark, Route, Sup, Tee, BEND_MESH_NODES};

/// Rack elevation of the main header, mm.
pub const RACK: i64 = 7000;
/// Elevation of the sub-headers, mm.
pub const SUB_RACK: i64 = 5500;
/// Elevation of the grade nozzles of the main header and the sub-headers, mm.
pub const GRADE_NOZZLE: i64 = 1000;
/// Straight segments (joined by expansion loops) per row of the main header.
pub const SEGMENTS_PER_ROW: usize = 6;
/// Distance between rows of the main header, mm (twice the longest sub-header, 40 m, and
/// a 10 m aisle).
pub const ROW_PITCH: i64 = 90_000;
/// Nodes kept for closing the header (last segment end, drop, anchor).
const RESERVE: usize = 30;

/// Class indices: 0 header, 1..=4 sub-headers, 5..=8 branches, 9 drains.
pub fn class_table(header_pick: usize) -> Vec<LineClass> {
    let mut v = vec![classes(0, header_pick)];
    v.extend((0..4).map(|i| classes(1, i)));
    v.extend((0..4).map(|i| classes(2, i)));
    v.push(classes(3, 0));
    v
}

pub struct Planner {
    rng: Rng,
    pub classes: Vec<LineClass>,
    target: usize,
    est: usize,
    tee_side: i64,
    /// [`max_element_mm`] of every class.
    max_el: Vec<i64>,
}

impl Planner {
    pub fn new(seed: u64, target: usize) -> Planner {
        let mut rng = Rng::new(seed);
        let pick = rng.range(0, 3) as usize;
        let classes = class_table(pick);
        let max_el = classes.iter().map(max_element_mm).collect();
        Planner {
            rng,
            classes,
            target,
            est: 0,
            tee_side: 1,
            max_el,
        }
    }

    fn nps(&self, class: usize) -> &'static str {
        self.classes[class].nps
    }

    fn left(&self) -> usize {
        self.target.saturating_sub(self.est + RESERVE)
    }

    /// Mesh nodes of a route (without its start node) and of all routes branching off it.
    pub fn route_nodes(&self, r: &Route) -> usize {
        let nps = self.nps(r.class);
        let n = r.legs.len();
        let mut total = (n - 1) * BEND_MESH_NODES;
        for (i, leg) in r.legs.iter().enumerate() {
            let (a, b) = interior(nps, leg.len, i > 0, i + 1 < n);
            total += stations(leg, a, b, self.max_el[r.class]).len();
            for (_, m) in &leg.marks {
                if let Mark::Tee(_, child) = m {
                    total += self.route_nodes(child);
                }
            }
        }
        total
    }

    /// The whole network: the main header route (which starts at an anchored grade nozzle
    /// at the returned position) with everything branching off it.
    pub fn plant(&mut self) -> ([i64; 3], Route) {
        let h = 0;
        let nps = self.nps(h);
        let rm = long_radius_mm(nps) + BEND_MARGIN;
        let mut header = Route {
            class: h,
            legs: Vec::new(),
            end: End::Anchor,
        };
        let mut riser = Leg::new(Dir::UP, RACK - GRADE_NOZZLE);
        riser.marks.push((900, Mark::Support(Sup::Spring(2000.0))));
        riser
            .marks
            .push(((RACK - GRADE_NOZZLE) / 2, Mark::Support(Sup::Guide)));
        header.legs.push(riser);
        self.est = 1 + self.route_nodes(&header);
        let mut sx = 1;
        'rows: loop {
            for seg in 0..SEGMENTS_PER_ROW {
                let (leg, done) = self.segment(Dir::x(sx), rm);
                header.legs.push(leg);
                if done {
                    break 'rows;
                }
                if seg + 1 < SEGMENTS_PER_ROW {
                    let side = self.rng.sign();
                    for (dir, len) in [
                        (Dir::UP, 2500),
                        (Dir::h(side), 4000),
                        (Dir::x(sx), 3000),
                        (Dir::h(-side), 4000),
                        (Dir::DOWN, 2500),
                    ] {
                        let mut l = Leg::new(dir, len);
                        if !dir.is_vertical() {
                            l.marks.push((len / 2, Mark::Support(Sup::Rest)));
                        }
                        l.mid_bend = self.rng.chance(0.3);
                        self.est += BEND_MESH_NODES + 3;
                        header.legs.push(l);
                    }
                }
            }
            let mut turn = Leg::new(Dir::h(1), ROW_PITCH);
            self.supports_along(&mut turn, nps, true, true, 2);
            self.est += BEND_MESH_NODES + (ROW_PITCH / self.max_el[h]) as usize;
            header.legs.push(turn);
            sx = -sx;
        }
        let mut drop = Leg::new(Dir::DOWN, RACK - GRADE_NOZZLE);
        drop.marks
            .push(((RACK - GRADE_NOZZLE) / 2, Mark::Support(Sup::Guide)));
        header.legs.push(drop);
        self.est = 1 + self.route_nodes(&header);
        ([0, GRADE_NOZZLE, 0], header)
    }

    /// One straight segment of the main header: stations with rests, guides, a line stop
    /// and tees to sub-headers. Returns the leg and whether the node budget is spent.
    fn segment(&mut self, dir: Dir, rm: i64) -> (Leg, bool) {
        let max_el = self.max_el[0];
        let per_pitch = |p: i64| (p / max_el + 1) as usize;
        let n_st = self.rng.range(5, 8) as usize;
        let mut at = rm + 1000;
        let mut leg = Leg::new(dir, 0);
        let mut done = false;
        let mut placed = 0;
        for j in 0..n_st {
            let pitch = self.rng.stepped(5000, 7000, 500);
            if j > 0 {
                at += pitch;
            }
            if self.left() < per_pitch(pitch) + 2 {
                done = true;
                break;
            }
            self.est += per_pitch(pitch);
            leg.marks.push((at, Mark::Support(Sup::Rest)));
            if j % 2 == 1 {
                leg.marks.push((at, Mark::Support(Sup::Guide)));
            }
            if self.rng.chance(0.75) {
                let side = self.tee_side;
                if let Some(sub) = self.sub_header(side) {
                    self.tee_side = -side;
                    let kind = if self.rng.chance(0.5) {
                        Tee::Welding
                    } else {
                        Tee::Reinforced
                    };
                    leg.marks.push((at, Mark::Tee(kind, Box::new(sub))));
                }
            }
            placed += 1;
        }
        if placed >= 3 {
            let mid = leg
                .marks
                .iter()
                .filter(|m| matches!(m.1, Mark::Support(Sup::Rest)))
                .nth(placed / 2)
                .map(|m| m.0);
            if let Some(d) = mid {
                leg.marks.push((d, Mark::Support(Sup::LineStop)));
            }
        }
        leg.len = at + 1500 + rm;
        leg.mid_bend = self.rng.chance(0.3);
        self.est += BEND_MESH_NODES + 2;
        (leg, done)
    }

    /// Rests at support-span spacing inside the leg's interior (snapped onto a mark within
    /// 400 mm), a guide on every `guide_every`-th rest and a line stop at the middle rest of
    /// a leg with three or more.
    fn supports_along(
        &mut self,
        leg: &mut Leg,
        nps: &str,
        before: bool,
        after: bool,
        guide_every: usize,
    ) {
        let (a, b) = interior(nps, leg.len, before, after);
        let span = support_span_mm(nps);
        let n = ((b - a) + span - 1) / span;
        if n <= 0 {
            return;
        }
        let occupied: Vec<i64> = leg.marks.iter().map(|m| m.0).collect();
        let mut rests = Vec::new();
        for k in 0..=n {
            let d = a + (b - a) * k / n;
            let d = occupied
                .iter()
                .copied()
                .find(|&o| (o - d).abs() <= 400)
                .unwrap_or(d);
            if !rests.contains(&d) {
                rests.push(d);
            }
        }
        let mid = rests.len() / 2;
        for (k, &d) in rests.iter().enumerate() {
            leg.marks.push((d, Mark::Support(Sup::Rest)));
            if guide_every > 0 && k % guide_every == guide_every - 1 {
                leg.marks.push((d, Mark::Support(Sup::Guide)));
            }
            if rests.len() >= 3 && k == mid {
                leg.marks.push((d, Mark::Support(Sup::LineStop)));
            }
        }
    }

    /// A sub-header leaving a header tee towards `side` (±h), or `None` if not even one
    /// branch fits the node budget.
    fn sub_header(&mut self, side: i64) -> Option<Route> {
        let class = 1 + self.rng.range(0, 3) as usize;
        let nps = self.nps(class);
        let rm = long_radius_mm(nps) + BEND_MARGIN;
        let mut route = Route {
            class,
            legs: vec![Leg::new(Dir::DOWN, RACK - SUB_RACK)],
            end: End::Anchor,
        };
        let n_want = self.rng.range(4, 10);
        let mut run = Leg::new(Dir::h(side), 0);
        let mut at = rm + 600;
        let mut bx = self.rng.sign();
        let drop_len = SUB_RACK - GRADE_NOZZLE;
        // Cost of the sub-header without branches: its legs, two bends, the drop.
        let base = 2 * BEND_MESH_NODES + 16;
        let mut cost = base;
        for i in 0..n_want {
            let pitch = self.rng.stepped(3000, 3600, 100);
            at += if i == 0 { pitch / 2 } else { pitch };
            let branch = self.branch(bx);
            let c = self.route_nodes(&branch) + (pitch / self.max_el[class]) as usize + 1;
            if self.est + cost + c > self.target.saturating_sub(RESERVE) {
                break;
            }
            cost += c;
            let kind = if self.rng.chance(0.5) {
                Tee::Weldolet
            } else {
                Tee::Welding
            };
            run.marks.push((at, Mark::Tee(kind, Box::new(branch))));
            bx = -bx;
        }
        if run.marks.is_empty() {
            return None;
        }
        run.len = at + 1000 + rm;
        self.supports_along(&mut run, nps, true, true, 3);
        route.legs.push(run);
        let mut drop = Leg::new(Dir::DOWN, drop_len);
        let (a, b) = interior(nps, drop_len, true, false);
        let guide = if self.rng.chance(0.15) {
            Sup::Snubber
        } else {
            Sup::Guide
        };
        drop.marks.push(((a + b) / 2, Mark::Support(guide)));
        if self.rng.chance(0.5) {
            let (vlen, kg) = valve(nps);
            drop.marks
                .push((b - vlen - 200, Mark::Valve { len: vlen, kg }));
        }
        drop.mid_bend = false;
        route.legs.push(drop);
        route.legs[0].mid_bend = self.rng.chance(0.3);
        route.legs[1].mid_bend = self.rng.chance(0.3);
        self.est += self.route_nodes(&route);
        Some(route)
    }

    /// A branch from a sub-header tee along `sx` (±x) down to an equipment nozzle.
    fn branch(&mut self, sx: i64) -> Route {
        let class = 5 + self.rng.range(0, 3) as usize;
        let nps = self.nps(class);
        let mut leg0 = Leg::new(Dir::x(sx), self.rng.stepped(1500, 3200, 100));
        let (a, b) = interior(nps, leg0.len, false, true);
        if leg0.len > 2000 {
            leg0.marks.push(((a + b) / 2, Mark::Support(Sup::Rest)));
        }
        if self.rng.chance(0.3) {
            let mut stub = Leg::new(Dir::DOWN, 800);
            stub.marks.push((
                450,
                Mark::Valve {
                    len: valve("1").0,
                    kg: valve("1").1,
                },
            ));
            let drain = Route {
                class: 9,
                legs: vec![stub],
                end: End::Free,
            };
            leg0.marks
                .push((a + 100, Mark::Tee(Tee::Weldolet, Box::new(drain))));
        }
        if self.rng.chance(0.15) {
            let kg = self.rng.stepped(40, 150, 10) as f64;
            leg0.marks.push((b, Mark::Mass(kg)));
        }
        leg0.mid_bend = self.rng.chance(0.3);
        let down = SUB_RACK - self.rng.stepped(800, 2000, 100);
        let mut leg1 = Leg::new(Dir::DOWN, down);
        let (a1, b1) = interior(nps, down, true, true);
        if self.rng.chance(0.6) {
            let (vlen, kg) = valve(nps);
            leg1.marks.push((a1 + 200, Mark::Valve { len: vlen, kg }));
        }
        let sup = if self.rng.chance(0.3) {
            Sup::Spring(self.rng.stepped(50, 300, 10) as f64)
        } else {
            Sup::Guide
        };
        leg1.marks.push(((a1 + b1) / 2 + 300, Mark::Support(sup)));
        let dir2 = if self.rng.chance(0.5) {
            Dir::h(self.rng.sign())
        } else {
            Dir::x(sx)
        };
        let len2 = if dir2.axis == 0 {
            self.rng.stepped(900, 1200, 100)
        } else {
            self.rng.stepped(900, 1500, 100)
        };
        Route {
            class,
            legs: vec![leg0, leg1, Leg::new(dir2, len2)],
            end: End::Anchor,
        }
    }

    /// The planner's running estimate of the mesh nodes.
    pub fn estimate(&self) -> usize {
        self.est
    }
}
