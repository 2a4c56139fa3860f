//! The search for the cheapest set of additions that meets every goal.
//!
//! Greedy with look-ahead, then pruning (a heuristic: it does not prove the optimum):
//! 1. From the current set, evaluate every candidate not yet in it. If some make every
//!    goal pass, take the cheapest (ties: smaller worst violation, then node, then kind).
//! 2. Otherwise take the candidate with the largest reduction of the worst violation per
//!    unit cost; when none lowers the worst, the largest reduction of the total violation
//!    per cost; when none lowers either, look ahead one step: pairs made of the
//!    [`LOOKAHEAD`] best single candidates and every other one, scored the same way.
//!    A gain below [`MIN_GAIN`] per unit cost does not count.
//! 3. Stop when the goals pass, at `max_additions`, or when nothing lowers the violation.
//! 4. Prune: drop each addition (dearest first) whose removal keeps every goal met.
//!
//! Steps 1 and 2 run in full only the sets whose bound (a run without the modal analyses,
//! [`Evaluator::bounds`]) can change the choice ([`choose_bounded`]): the answer is the
//! one made with every set run in full.
//!
//! Alternatives: the same search with one addition of the best solution banned at a time.
//! Scores are compared with a relative tolerance [`TIE`] so that roundoff (e.g. of a solver
//! on another thread count) never reorders candidates; ties go to the lower node label,
//! then the kind order of [`AddKind::ALL`].

use crate::evaluator::{key, Evaluator, Key};
use crate::goals::Evaluation;
use pipedyn_model::advise::Candidate;
use std::cmp::Ordering;

/// Single candidates whose pairs the look-ahead evaluates.
pub const LOOKAHEAD: usize = 3;
/// Relative tolerance of score comparisons.
pub const TIE: f64 = 1e-9;
/// Smallest reduction of a violation per unit cost that counts as progress (0.1 % of a
/// code ratio limit or of a separation band): below it an addition is not worth its cost.
pub const MIN_GAIN: f64 = 1e-3;

/// Why a search stopped without meeting every goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Stop {
    /// No candidate (nor pair) lowers the violation any further.
    NoImprovement,
    /// `max_additions` supports were added.
    MaxAdditions,
    /// Every candidate is already in the set.
    NoCandidates,
}

/// A set found by the search, additions in the order they were chosen.
#[derive(Debug, Clone)]
pub struct Found {
    pub additions: Vec<Candidate>,
    pub eval: Evaluation,
    pub stop: Option<Stop>,
}

impl Found {
    pub fn cost(&self) -> f64 {
        self.additions.iter().map(|c| c.cost).sum::<f64>() + 0.0
    }
}

fn cmp_f(a: f64, b: f64) -> Ordering {
    if (a - b).abs() <= TIE * a.abs().max(b.abs()).max(1.0) {
        Ordering::Equal
    } else {
        a.total_cmp(&b)
    }
}

fn cmp_key(a: &[Candidate], b: &[Candidate]) -> Ordering {
    key(a).cmp(&key(b))
}

/// Reduction per cost of the worst and of the total violation.
fn gains(from: &Evaluation, to: &Evaluation, cost: f64) -> (f64, f64) {
    (
        (from.worst() - to.worst()) / cost,
        (from.total() - to.total()) / cost,
    )
}

fn cost(o: &[Candidate]) -> f64 {
    o.iter().map(|c| c.cost).sum::<f64>()
}

/// The cheapest passing option among `evals` ((option index, evaluation), in input order;
/// ties: smaller worst violation, then key).
fn feasible(options: &[Vec<Candidate>], evals: &[(usize, &Evaluation)]) -> Option<usize> {
    evals
        .iter()
        .filter(|(_, e)| e.passed())
        .min_by(|(i, a), (j, b)| {
            cmp_f(cost(&options[*i]), cost(&options[*j]))
                .then(cmp_f(a.worst(), b.worst()))
                .then(cmp_key(&options[*i], &options[*j]))
        })
        .map(|(i, _)| *i)
}

/// Gain per cost of an option: of the worst violation (`which` 0) or of the total (1).
fn gain(current: &Evaluation, e: &Evaluation, option: &[Candidate], which: usize) -> f64 {
    let g = gains(current, e, cost(option));
    if which == 0 {
        g.0
    } else {
        g.1
    }
}

/// The option of largest gain above [`MIN_GAIN`] among `evals` (in input order; ties: the
/// lower key).
fn best_gain(
    current: &Evaluation,
    options: &[Vec<Candidate>],
    evals: &[(usize, &Evaluation)],
    which: usize,
) -> Option<usize> {
    let g = |i: usize, e: &Evaluation| gain(current, e, &options[i], which);
    evals
        .iter()
        .filter(|(i, e)| g(*i, e) > MIN_GAIN)
        .max_by(|(i, a), (j, b)| {
            cmp_f(g(*i, a), g(*j, b)).then(cmp_key(&options[*j], &options[*i]))
        })
        .map(|(i, _)| *i)
}

/// The best next step among `options` (each a set of additions to make together) with their
/// evaluations: a feasible one (cheapest), else the largest gain; `None` without a gain.
fn choose(current: &Evaluation, options: &[Vec<Candidate>], evals: &[Evaluation]) -> Option<usize> {
    let all: Vec<(usize, &Evaluation)> = evals.iter().enumerate().collect();
    feasible(options, &all)
        .or_else(|| best_gain(current, options, &all, 0))
        .or_else(|| best_gain(current, options, &all, 1))
}

/// Sets run in full together while [`choose_bounded`] looks for the best gain: a fixed
/// number (not the number of threads), so that the sets run, and the evaluation count, are
/// the same on any machine.
pub const FULL_BATCH: usize = 2;

/// The next step from `current` among `options` (`sets` = path + each option), with its
/// full evaluation: [`choose_bounded`], or without bounds (the evaluator's option, or a
/// model with other dynamic analyses) every set run in full and [`choose`].
fn next_step(
    ev: &mut Evaluator,
    current: &Evaluation,
    options: &[Vec<Candidate>],
    sets: &[Vec<Candidate>],
) -> Option<(usize, Evaluation)> {
    if !ev.bounded() {
        let evals = ev.many(sets);
        return choose(current, options, &evals).map(|i| (i, evals[i].clone()));
    }
    choose_bounded(ev, current, options, sets)
}

/// [`choose`] on the full evaluations of `sets` (`path` + each option), running in full
/// only the sets whose bound ([`Evaluator::bounds`]: worst and total violation are lower
/// bounds of the full ones, and a bound that fails means a full evaluation that fails)
/// can change the answer:
/// - feasible: only a set whose bound passes can pass; all of those are run in full;
/// - gain (of the worst, then of the total): the full gain of a set is at most the gain of
///   its bound. The sets are run in the order of their bound's gain, [`FULL_BATCH`] at a
///   time, until the next bound's gain is below the best full gain found (by more than
///   [`TIE`]): no set left can reach it. The answer is `choose`'s over the sets run in
///   full, in input order — the sets left out are below the chosen one by more than the
///   tie tolerance, so the choice over all sets is the same.
///
/// Returns the chosen option with its full evaluation.
fn choose_bounded(
    ev: &mut Evaluator,
    current: &Evaluation,
    options: &[Vec<Candidate>],
    sets: &[Vec<Candidate>],
) -> Option<(usize, Evaluation)> {
    let bounds = ev.bounds(sets);
    let pick =
        |ix: &[usize]| -> Vec<Vec<Candidate>> { ix.iter().map(|&i| sets[i].clone()).collect() };
    // the options run in full so far, by index
    let mut full: Vec<Option<Evaluation>> = vec![None; sets.len()];
    let run = |ev: &mut Evaluator, ix: &[usize], full: &mut Vec<Option<Evaluation>>| {
        for (&i, e) in ix.iter().zip(ev.many(&pick(ix))) {
            full[i] = Some(e);
        }
    };
    let listed = |full: &[Option<Evaluation>]| -> Vec<(usize, Evaluation)> {
        full.iter()
            .enumerate()
            .filter_map(|(i, e)| e.clone().map(|e| (i, e)))
            .collect()
    };
    let maybe: Vec<usize> = (0..sets.len()).filter(|&i| bounds[i].passed()).collect();
    run(ev, &maybe, &mut full);
    let done = listed(&full);
    let refs: Vec<(usize, &Evaluation)> = done.iter().map(|(i, e)| (*i, e)).collect();
    if let Some(i) = feasible(options, &refs) {
        return full[i].clone().map(|e| (i, e));
    }
    for which in [0, 1] {
        let g = |i: usize, e: &Evaluation| gain(current, e, &options[i], which);
        let mut order: Vec<usize> = (0..sets.len())
            .filter(|&i| g(i, &bounds[i]) > MIN_GAIN)
            .collect();
        order.sort_by(|&i, &j| {
            g(j, &bounds[j])
                .total_cmp(&g(i, &bounds[i]))
                .then(cmp_key(&options[i], &options[j]))
        });
        loop {
            let done = listed(&full);
            let best = done
                .iter()
                .map(|(i, e)| g(*i, e))
                .filter(|&x| x > MIN_GAIN)
                .reduce(f64::max);
            let rest: Vec<usize> = order
                .iter()
                .copied()
                .filter(|&i| full[i].is_none())
                .collect();
            let Some(&first) = rest.first() else { break };
            if best.is_some_and(|b| cmp_f(g(first, &bounds[first]), b) == Ordering::Less) {
                break;
            }
            let batch: Vec<usize> = rest.iter().take(FULL_BATCH).copied().collect();
            run(ev, &batch, &mut full);
        }
        let done = listed(&full);
        let refs: Vec<(usize, &Evaluation)> = done.iter().map(|(i, e)| (*i, e)).collect();
        if let Some(i) = best_gain(current, options, &refs, which) {
            return full[i].clone().map(|e| (i, e));
        }
    }
    None
}

/// The greedy search from no additions, never using `banned`.
pub fn greedy(ev: &mut Evaluator, banned: &[Key]) -> Found {
    let all = ev.settings.candidates.clone();
    let max = ev.settings.max_additions;
    let mut path: Vec<Candidate> = Vec::new();
    let mut current = ev.one(&path);
    loop {
        if current.passed() {
            return Found {
                additions: path,
                eval: current,
                stop: None,
            };
        }
        if path.len() >= max {
            return stop(path, current, Stop::MaxAdditions);
        }
        let free: Vec<Candidate> = all
            .iter()
            .filter(|c| !path.iter().any(|p| p.node == c.node && p.kind == c.kind))
            .filter(|c| !banned.iter().any(|b| b == &vec![(c.node, c.kind)]))
            .copied()
            .collect();
        if free.is_empty() {
            return stop(path, current, Stop::NoCandidates);
        }
        let options: Vec<Vec<Candidate>> = free.iter().map(|c| vec![*c]).collect();
        let sets: Vec<Vec<Candidate>> = options.iter().map(|o| with(&path, o)).collect();
        if let Some((i, e)) = next_step(ev, &current, &options, &sets) {
            path.extend(&options[i]);
            current = e;
            continue;
        }
        if path.len() + 2 > max {
            return stop(path, current, Stop::NoImprovement);
        }
        // look ahead: pairs of the best singles with every other candidate (the singles
        // ordered by their full evaluations)
        let evals = ev.many(&sets);
        let mut order: Vec<usize> = (0..free.len()).collect();
        order.sort_by(|&i, &j| {
            cmp_f(evals[i].worst(), evals[j].worst())
                .then(cmp_f(evals[i].total(), evals[j].total()))
                .then(cmp_key(&options[i], &options[j]))
        });
        let mut pairs: Vec<Vec<Candidate>> = Vec::new();
        for &i in order.iter().take(LOOKAHEAD) {
            for (j, c) in free.iter().enumerate() {
                let p = vec![free[i], *c];
                if j != i && !pairs.iter().any(|q| cmp_key(q, &p) == Ordering::Equal) {
                    pairs.push(p);
                }
            }
        }
        let sets: Vec<Vec<Candidate>> = pairs.iter().map(|o| with(&path, o)).collect();
        match next_step(ev, &current, &pairs, &sets) {
            Some((i, e)) => {
                path.extend(&pairs[i]);
                current = e;
            }
            None => return stop(path, current, Stop::NoImprovement),
        }
    }
}

fn with(path: &[Candidate], more: &[Candidate]) -> Vec<Candidate> {
    path.iter().chain(more).copied().collect()
}

fn stop(additions: Vec<Candidate>, eval: Evaluation, why: Stop) -> Found {
    Found {
        additions,
        eval,
        stop: Some(why),
    }
}

/// Drop every addition not needed to meet the goals, dearest first (ties: the earliest
/// chosen first).
pub fn prune(ev: &mut Evaluator, found: Found) -> Found {
    if !found.eval.passed() {
        return found;
    }
    let mut order: Vec<usize> = (0..found.additions.len()).collect();
    order.sort_by(|&i, &j| cmp_f(found.additions[j].cost, found.additions[i].cost).then(i.cmp(&j)));
    let mut keep = vec![true; found.additions.len()];
    let mut eval = found.eval;
    for i in order {
        keep[i] = false;
        let set: Vec<Candidate> = found
            .additions
            .iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(c, _)| *c)
            .collect();
        let e = ev.one(&set);
        if e.passed() {
            eval = e;
        } else {
            keep[i] = true;
        }
    }
    Found {
        additions: found
            .additions
            .into_iter()
            .zip(keep)
            .filter(|(_, k)| *k)
            .map(|(c, _)| c)
            .collect(),
        eval,
        stop: None,
    }
}

/// The best solution (or the best partial result) and up to `alternatives` other feasible
/// solutions ranked by cost.
pub fn search(ev: &mut Evaluator) -> (Found, Vec<Found>) {
    let first = greedy(ev, &[]);
    let best = prune(ev, first);
    let mut alts: Vec<Found> = Vec::new();
    if best.eval.passed() && ev.settings.alternatives > 0 {
        for a in best.additions.clone() {
            let g = greedy(ev, &[vec![(a.node, a.kind)]]);
            let f = prune(ev, g);
            let k = key(&f.additions);
            if f.eval.passed()
                && k != key(&best.additions)
                && !alts.iter().any(|x| key(&x.additions) == k)
            {
                alts.push(f);
            }
        }
        alts.sort_by(|a, b| {
            cmp_f(a.cost(), b.cost())
                .then(cmp_f(a.eval.worst(), b.eval.worst()))
                .then(cmp_key(&a.additions, &b.additions))
        });
        alts.truncate(ev.settings.alternatives);
    }
    (best, alts)
}
