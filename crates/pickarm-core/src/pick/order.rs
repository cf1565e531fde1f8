//! Move times and the pick order.
//!
//! A rest-to-rest, time-synchronised jerk-limited move lasts as long as its slowest
//! joint alone would (each joint can be slowed to any longer duration), and a joint's
//! minimum time over a distance `d` under `v, a, j` has a closed form (the seven-phase
//! S-curve): with `j` reaching `a` (`v j >= a^2`), `d >= v (v/a + a/j)` cruises:
//! `T = d/v + v/a + a/j`; else the peak speed `u` solves `d = u (u/a + a/j)` when `u >=
//! a^2/j`: `T = 2 (u/a + a/j)`; else `T = (32 d / j)^(1/3)`. With `v j < a^2` the
//! acceleration peaks at `sqrt(v j)`: `T = d/v + 2 sqrt(v/j)` when `d >= 2 v sqrt(v/j)`,
//! else the no-cruise case. This is Ruckig's duration for rest-to-rest moves (tested
//! against it), at a few flops per joint, so a 1000-fruit move-time matrix costs
//! milliseconds.
//!
//! The order: `given`; `nearest` (greedy, from the start configuration, by move time);
//! `optimized`: nearest neighbour then 2-opt and or-opt on the move-time matrix.
use crate::traj::MotionLimits;

/// Minimum rest-to-rest duration (s) of one joint moving `d` (any sign) under `l`.
pub fn joint_min_time(d: f64, l: &MotionLimits) -> f64 {
    let d = d.abs();
    if d == 0.0 {
        return 0.0;
    }
    let (v, a, j) = (l.velocity, l.acceleration, l.jerk);
    let no_cruise_no_plateau = (32.0 * d / j).cbrt();
    if v * j >= a * a {
        if d >= v * (v / a + a / j) {
            return d / v + v / a + a / j;
        }
        // Peak speed u below v: d = u^2/a + u a/j.
        let b = a / j;
        let u = 0.5 * a * (-b + (b * b + 4.0 * d / a).sqrt());
        if u >= a * a / j {
            return 2.0 * (u / a + a / j);
        }
        no_cruise_no_plateau
    } else {
        let tj = (v / j).sqrt();
        if d >= 2.0 * v * tj {
            return d / v + 2.0 * tj;
        }
        no_cruise_no_plateau
    }
}

/// Minimum rest-to-rest time-synchronised duration (s) from `from` to `to`.
pub fn move_time(from: &[f64], to: &[f64], limits: &[MotionLimits]) -> f64 {
    from.iter()
        .zip(to)
        .zip(limits)
        .map(|((a, b), l)| joint_min_time(b - a, l))
        .fold(0.0, f64::max)
}

/// Move times between a start (node 0, home) and `n` items (nodes 1..=n), symmetric
/// (a rest-to-rest move takes as long either way).
#[derive(Debug, Clone)]
pub struct MoveTimes {
    n: usize,
    t: Vec<f64>,
}

/// Above this many items per stop the matrix is not built and `optimized` keeps the
/// nearest-neighbour order (the matrix would take `8 (n+1)^2` bytes).
pub const MAX_MATRIX_ITEMS: usize = 4000;

impl MoveTimes {
    /// The matrix from the start `home` and each item's configuration.
    pub fn new(home: &[f64], items: &[&[f64]], limits: &[MotionLimits]) -> Self {
        let n = items.len();
        let node = |k: usize| if k == 0 { home } else { items[k - 1] };
        let mut t = vec![0.0; (n + 1) * (n + 1)];
        for i in 0..=n {
            for j in i + 1..=n {
                let v = move_time(node(i), node(j), limits);
                t[i * (n + 1) + j] = v;
                t[j * (n + 1) + i] = v;
            }
        }
        Self { n, t }
    }

    /// A matrix of given times (row-major, `(n+1)^2`, node 0 the start).
    pub fn from_matrix(n: usize, t: Vec<f64>) -> Self {
        assert_eq!(t.len(), (n + 1) * (n + 1), "matrix size");
        Self { n, t }
    }

    /// Items (without the start).
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether there are no items.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Time between nodes `i` and `j` (0 = start, item k = node k + 1).
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.t[i * (self.n + 1) + j]
    }

    /// Time of the closed tour start -> items in `order` (0-based items) -> start.
    pub fn tour_time(&self, order: &[usize]) -> f64 {
        let mut prev = 0;
        let mut sum = 0.0;
        for &k in order {
            sum += self.get(prev, k + 1);
            prev = k + 1;
        }
        sum + self.get(prev, 0)
    }
}

/// Greedy nearest neighbour from the start: always the item with the least move time
/// from the current one (ties to the lower index).
pub fn nearest_order(times: &MoveTimes) -> Vec<usize> {
    let n = times.len();
    let mut left: Vec<bool> = vec![true; n];
    let mut out = Vec::with_capacity(n);
    let mut cur = 0;
    for _ in 0..n {
        let mut best = (f64::INFINITY, usize::MAX);
        for (k, free) in left.iter().enumerate() {
            if *free {
                let c = times.get(cur, k + 1);
                // The first free fruit is taken even when every time is infinite
                // or NaN (never an index out of range).
                if c < best.0 || best.1 == usize::MAX {
                    best = (c, k);
                }
            }
        }
        left[best.1] = false;
        out.push(best.1);
        cur = best.1 + 1;
    }
    out
}

/// Improves the closed tour start -> `order` -> start by 2-opt (reversing a run) and
/// or-opt (moving a run of 1 to 3 items, either way round) until no move shortens it or
/// `passes` passes are done. Every move is evaluated by its exact change in tour time
/// (the times are symmetric, so a reversed run costs what it did), so the tour never
/// gets longer.
pub fn improve_order(times: &MoveTimes, order: &mut Vec<usize>, passes: usize) {
    let n = order.len();
    if n < 2 {
        return;
    }
    // Tour as nodes with the start at both ends.
    let mut t: Vec<usize> = std::iter::once(0)
        .chain(order.iter().map(|k| k + 1))
        .chain(std::iter::once(0))
        .collect();
    let c = |a: usize, b: usize| times.get(a, b);
    const GAIN: f64 = 1e-12;
    for _ in 0..passes {
        let mut improved = false;
        // 2-opt: reverse t[i..=k], 1 <= i < k <= n.
        for i in 1..n {
            for k in i + 1..=n {
                let delta =
                    c(t[i - 1], t[k]) + c(t[i], t[k + 1]) - c(t[i - 1], t[i]) - c(t[k], t[k + 1]);
                if delta < -GAIN {
                    t[i..=k].reverse();
                    improved = true;
                }
            }
        }
        // Or-opt: move the run t[i..i+len] between t[j] and t[j+1] (outside the run),
        // forwards or reversed.
        for len in 1..=3.min(n - 1) {
            let mut i = 1;
            while i + len - 1 <= n {
                let (first, last) = (t[i], t[i + len - 1]);
                let (before, after) = (t[i - 1], t[i + len]);
                let removed = c(before, first) + c(last, after) - c(before, after);
                let mut best: Option<(f64, usize, bool)> = None;
                for j in 0..=n {
                    if j + 1 >= i && j < i + len {
                        continue;
                    }
                    let (p, q) = (t[j], t[j + 1]);
                    for reversed in [false, true] {
                        let (x, y) = if reversed {
                            (last, first)
                        } else {
                            (first, last)
                        };
                        let added = c(p, x) + c(y, q) - c(p, q);
                        let delta = added - removed;
                        if delta < -GAIN && best.is_none_or(|b| delta < b.0) {
                            best = Some((delta, j, reversed));
                        }
                    }
                }
                if let Some((_, j, reversed)) = best {
                    let mut run: Vec<usize> = t.drain(i..i + len).collect();
                    if reversed {
                        run.reverse();
                    }
                    let at = if j < i { j + 1 } else { j + 1 - len };
                    t.splice(at..at, run);
                    improved = true;
                } else {
                    i += 1;
                }
            }
        }
        if !improved {
            break;
        }
    }
    *order = t[1..=n].iter().map(|k| k - 1).collect();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_match_the_planner() {
        // Against Ruckig via the trajectory planner, over the four regimes.
        let cases = [
            (3.0, MotionLimits::new(1.0, 2.0, 8.0)),
            (0.3, MotionLimits::new(1.0, 2.0, 8.0)),
            (0.01, MotionLimits::new(1.0, 2.0, 8.0)),
            (2.0, MotionLimits::new(2.0, 1.0, 0.4)),
            (0.05, MotionLimits::new(2.0, 1.0, 0.4)),
            (1.5, MotionLimits::new(0.5, 4.0, 3.0)),
        ];
        for (d, l) in cases {
            let t = crate::traj::plan_trajectory(std::slice::from_ref(&l), &[vec![0.0], vec![d]])
                .unwrap()
                .duration();
            assert!(
                (joint_min_time(d, &l) - t).abs() < 1e-9 * t.max(1.0),
                "{d} {l:?}: {} vs {t}",
                joint_min_time(d, &l)
            );
        }
    }

    /// Items on a line at `xs`, the start at 0, cost = distance.
    fn line(xs: &[f64]) -> MoveTimes {
        let pos = |k: usize| if k == 0 { 0.0 } else { xs[k - 1] };
        let n = xs.len();
        let mut t = vec![0.0; (n + 1) * (n + 1)];
        for i in 0..=n {
            for j in 0..=n {
                t[i * (n + 1) + j] = (pos(i) - pos(j)).abs();
            }
        }
        MoveTimes::from_matrix(n, t)
    }

    #[test]
    fn the_known_best_tour_is_found() {
        // Points on a line: the best closed tour from 0 goes out to the far end and
        // back, 2 * max; nearest neighbour from 0 zig-zags when the points alternate
        // sides.
        let xs = [1.0, -1.5, 2.5, -3.5, 4.5, -5.5, 6.0];
        let times = line(&xs);
        let given: Vec<usize> = (0..xs.len()).collect();
        let nearest = nearest_order(&times);
        let mut best = nearest.clone();
        improve_order(&times, &mut best, 50);
        let (tg, tn, to) = (
            times.tour_time(&given),
            times.tour_time(&nearest),
            times.tour_time(&best),
        );
        // The optimum: every point on each side visited on one sweep out and back:
        // 2 * (6 + 5.5) = 23.
        assert!((to - 23.0).abs() < 1e-12, "{best:?} {to}");
        assert!(to <= tn && tn <= tg, "{to} {tn} {tg}");
        let mut sorted = best.clone();
        sorted.sort();
        assert_eq!(sorted, given, "a permutation");
        // Nearest neighbour strictly worse: from 0 it takes 1, then -2 (a tie with 4,
        // to the lower index), then 4: 1 + 3 + 6 + 4 = 14; the best is 2 (4 + 2) = 12.
        let times = line(&[1.0, -2.0, 4.0]);
        let nearest = nearest_order(&times);
        assert_eq!(nearest, vec![0, 1, 2]);
        assert!((times.tour_time(&nearest) - 14.0).abs() < 1e-12);
        let mut best = nearest.clone();
        improve_order(&times, &mut best, 50);
        assert!((times.tour_time(&best) - 12.0).abs() < 1e-12, "{best:?}");
    }

    #[test]
    fn improvement_never_lengthens_a_tour() {
        let mut rng = crate::rng::SplitMix64::new(7);
        for _ in 0..20 {
            let xs: Vec<f64> = (0..12).map(|_| rng.uniform(-3.0, 3.0)).collect();
            let ys: Vec<f64> = (0..12).map(|_| rng.uniform(-3.0, 3.0)).collect();
            let n = xs.len();
            let pos = |k: usize| {
                if k == 0 {
                    (0.0, 0.0)
                } else {
                    (xs[k - 1], ys[k - 1])
                }
            };
            let mut t = vec![0.0; (n + 1) * (n + 1)];
            for i in 0..=n {
                for j in 0..=n {
                    let (a, b) = (pos(i), pos(j));
                    t[i * (n + 1) + j] = (a.0 - b.0).hypot(a.1 - b.1);
                }
            }
            let times = MoveTimes::from_matrix(n, t);
            let mut o = nearest_order(&times);
            let before = times.tour_time(&o);
            improve_order(&times, &mut o, 50);
            assert!(times.tour_time(&o) <= before + 1e-12);
        }
    }
}
