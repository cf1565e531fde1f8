//! The order of a stop's fruit and the IK solution of each along it: the order is
//! `given`, `nearest` or `optimized` on the move-time matrix of the fruit's pre-grasp
//! configurations; along an order, the solution of every fruit is chosen by dynamic
//! programming over the true cycle (moves, approach and retreat lines, bin visits), so
//! the fastest combination is taken, not the fastest solution fruit by fruit.
use super::grasp::GraspOption;
use super::order::{MAX_MATRIX_ITEMS, MoveTimes, improve_order, move_time, nearest_order};
use super::task::PickTask;
use crate::traj::MotionLimits;

/// 2-opt / or-opt passes of the `optimized` order.
pub const ORDER_PASSES: usize = 50;

/// The order rules the run is built with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Rule {
    Given,
    Nearest,
    Improved,
}

/// The order of a stop's items (indices into `opts`) under a rule, on the move-time
/// matrix of each item's first option's pre-grasp configuration.
pub(super) fn order_items(task: &PickTask, opts: &[Vec<&GraspOption>], rule: Rule) -> Vec<usize> {
    let n = opts.len();
    if rule == Rule::Given {
        return (0..n).collect();
    }
    if n > MAX_MATRIX_ITEMS {
        // Nearest neighbour without the matrix.
        let rep = |k: usize| opts[k][0].pre_grasp.as_slice();
        let mut left: Vec<usize> = (0..n).collect();
        let mut out = Vec::with_capacity(n);
        let mut cur: &[f64] = &task.home;
        while !left.is_empty() {
            let (pos, _) = left
                .iter()
                .enumerate()
                .map(|(p, &k)| (p, move_time(cur, rep(k), &task.limits)))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .expect("non-empty");
            let k = left.remove(pos);
            cur = rep(k);
            out.push(k);
        }
        return out;
    }
    let reps: Vec<&[f64]> = opts.iter().map(|o| o[0].pre_grasp.as_slice()).collect();
    let times = MoveTimes::new(&task.home, &reps, &task.limits);
    let mut order = nearest_order(&times);
    if rule == Rule::Improved {
        improve_order(&times, &mut order, ORDER_PASSES);
    }
    order
}

/// Time of one pick at an option, the moves excluded: detect, approach, grip, detach,
/// retreat.
fn pick_time(task: &PickTask, o: &GraspOption) -> f64 {
    let s = &task.scenario;
    s.detect + s.grip + s.detach + 2.0 * o.approach.duration()
}

/// Whether the arm goes to the bin after the `k`-th pick of a stop (1-based).
pub(super) fn bin_due(task: &PickTask, k: usize, of: usize) -> bool {
    let every = task.scenario.drop_every;
    every > 0 && (k % every == 0 || k == of)
}

/// The option of each item along `order` minimising the stop's total time (dynamic
/// programming over the options: moves between them, bin visits, line times), and that
/// time.
pub(super) fn choose_options(
    task: &PickTask,
    order: &[usize],
    opts: &[Vec<&GraspOption>],
    detours: &Detours,
) -> (f64, Vec<usize>) {
    let m = order.len();
    if m == 0 {
        return (0.0, Vec::new());
    }
    let s = &task.scenario;
    let mv = |a: &[f64], b: &[f64]| detours.move_time(a, b, &task.limits);
    let post = |k: usize, o: &GraspOption| {
        if bin_due(task, k, m) {
            mv(&o.pre_grasp, &task.drop) + s.release
        } else {
            0.0
        }
    };
    let next_start = |k: usize, o: &'_ GraspOption| -> Vec<f64> {
        if bin_due(task, k, m) {
            task.drop.clone()
        } else {
            o.pre_grasp.clone()
        }
    };
    let first = &opts[order[0]];
    let mut cost: Vec<f64> = first
        .iter()
        .map(|o| mv(&task.home, &o.pre_grasp) + pick_time(task, o) + post(1, o))
        .collect();
    let mut back: Vec<Vec<usize>> = vec![vec![0; first.len()]];
    for k in 1..m {
        let (prev, cur) = (&opts[order[k - 1]], &opts[order[k]]);
        let starts: Vec<Vec<f64>> = prev.iter().map(|o| next_start(k, o)).collect();
        let mut next = vec![f64::INFINITY; cur.len()];
        let mut ptr = vec![0; cur.len()];
        for (p, o) in cur.iter().enumerate() {
            let own = pick_time(task, o) + post(k + 1, o);
            for (q, start) in starts.iter().enumerate() {
                let c = cost[q] + mv(start, &o.pre_grasp) + own;
                if c < next[p] {
                    next[p] = c;
                    ptr[p] = q;
                }
            }
        }
        cost = next;
        back.push(ptr);
    }
    let last = &opts[order[m - 1]];
    let (mut best, mut total) = (0, f64::INFINITY);
    for (q, o) in last.iter().enumerate() {
        let end = next_start(m, o);
        let c = cost[q] + mv(&end, &task.home);
        if c < total {
            total = c;
            best = q;
        }
    }
    let mut choice = vec![0; m];
    choice[m - 1] = best;
    for k in (1..m).rev() {
        choice[k - 1] = back[k][choice[k]];
    }
    (total, choice)
}

/// Rounds of choosing the options again with the detour times found.
pub const DETOUR_ROUNDS: usize = 4;

/// Moves found blocked, with the time of the detour taken instead (`f64::INFINITY` when
/// none gets through), keyed by the exact joint values of both ends.
#[derive(Debug, Default)]
pub(super) struct Detours {
    times: std::collections::HashMap<Vec<u64>, f64>,
}

fn detour_key(from: &[f64], to: &[f64]) -> Vec<u64> {
    from.iter().chain(to).map(|v| v.to_bits()).collect()
}

impl Detours {
    /// Adds what a build found; whether any of it is new.
    pub(super) fn learn(&mut self, found: &mut Vec<(Vec<f64>, Vec<f64>, f64)>) -> bool {
        let mut new = false;
        for (a, b, t) in found.drain(..) {
            new |= self.times.insert(detour_key(&a, &b), t).is_none();
        }
        new
    }
    /// The time of the move from `a` to `b`: its detour's if it is known blocked.
    fn move_time(&self, a: &[f64], b: &[f64], limits: &[MotionLimits]) -> f64 {
        if self.times.is_empty() {
            return move_time(a, b, limits);
        }
        self.times
            .get(&detour_key(a, b))
            .copied()
            .unwrap_or_else(|| move_time(a, b, limits))
    }
}
