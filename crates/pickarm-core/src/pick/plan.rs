//! The run: which fruit each platform stop picks, in which order, with which IK
//! solution, and the timeline of segments that results.
//!
//! Feasibility is decided per fruit in parallel ([`super::grasp`]): each fruit goes to
//! the first stop (in platform order) from which some grasp works. At each stop the
//! order is `given`, `nearest` or `optimized` on the move-time matrix of the fruit's
//! pre-grasp configurations; along an order, the IK solution of every fruit is chosen
//! by dynamic programming over the true cycle (moves, approach and retreat lines, bin
//! visits), so the fastest combination is taken, not the fastest solution fruit by
//! fruit. The moves are then planned by Ruckig and checked for collisions; a move that
//! touches an obstacle goes through home instead, and a fruit still unreachable that way
//! is reported with the collision. All three orders are built and timed; `optimized` is
//! the fastest of them, so it is never slower than `given` or `nearest`.
use nalgebra::Vector3;
use rayon::prelude::*;

use super::PickTask;
use super::collision::World;
use super::grasp::{GraspOption, GraspQuery, Unpicked, grasp_options};
use super::line::LineMotion;
use super::order::{MAX_MATRIX_ITEMS, MoveTimes, improve_order, move_time, nearest_order};
use super::report::SegmentKind;
use crate::kinematics::KinematicsData;
use crate::traj::{TrajError, Trajectory, plan_trajectory};

type V3 = Vector3<f64>;

/// Joint travel (rad or m) between collision checks along a move, at the fastest joint.
pub const MOVE_CHECK_STEP: f64 = 0.01;

/// 2-opt / or-opt passes of the `optimized` order.
pub const ORDER_PASSES: usize = 50;

/// What the arm does during a segment.
#[derive(Debug, Clone)]
pub enum SegmentMotion {
    /// Still at these joints (grip, detach, release, detect).
    Hold(Vec<f64>),
    /// Joint-space move.
    Move(Trajectory),
    /// Straight-line approach or retreat.
    Line(LineMotion),
    /// The platform drives between stops (world x of the base), the arm still.
    Platform {
        /// Base x at the start and the end (m).
        from_x: f64,
        /// Base x at the end (m).
        to_x: f64,
        /// The arm's joints (home).
        joints: Vec<f64>,
    },
}

/// A segment of the run on the timeline.
#[derive(Debug, Clone)]
pub struct TimedSegment {
    /// What it is.
    pub kind: SegmentKind,
    /// Start (s).
    pub start: f64,
    /// Duration (s).
    pub duration: f64,
    /// The platform stop (index into [`PickPlan::stops`]) the arm works from.
    pub stop: usize,
    /// The fruit (scenario index) whose pick the segment belongs to.
    pub fruit: usize,
    /// The motion.
    pub motion: SegmentMotion,
}

impl TimedSegment {
    /// Joints at the start and at the end.
    pub fn endpoints(&self) -> (Vec<f64>, Vec<f64>) {
        match &self.motion {
            SegmentMotion::Hold(q) | SegmentMotion::Platform { joints: q, .. } => {
                (q.clone(), q.clone())
            }
            SegmentMotion::Move(t) => {
                let s = &t.segments()[0];
                (s.from().to_vec(), s.to().to_vec())
            }
            SegmentMotion::Line(l) => (
                l.joints[0].clone(),
                l.joints.last().expect("points").clone(),
            ),
        }
    }
    /// Joints and joint speeds at time `t` within the segment (clamped to it).
    pub fn state_at(&self, t: f64) -> (Vec<f64>, Vec<f64>) {
        let local = (t - self.start).clamp(0.0, self.duration);
        match &self.motion {
            SegmentMotion::Hold(q) | SegmentMotion::Platform { joints: q, .. } => {
                (q.clone(), vec![0.0; q.len()])
            }
            SegmentMotion::Move(tr) => {
                let (q, qd, _) = tr.sample(local);
                (q, qd)
            }
            SegmentMotion::Line(l) => l.state_at(local),
        }
    }
}

/// Where the platform stands at a stop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StopPlacement {
    /// World x of the robot base (m).
    pub x: f64,
    /// The scenario's world content seen from the robot at this stop is shifted by
    /// `-shift` (robot world, m) from what it is at the base pose.
    pub shift: V3,
}

/// One fruit's decided fate before the run is timed.
#[derive(Debug, Clone)]
pub(crate) enum Feasibility {
    /// Pickable from this stop in these ways.
    At(usize, Vec<GraspOption>),
    /// Not pickable.
    No(Unpicked),
}

/// The stops and their obstacles.
pub(crate) fn placements(task: &PickTask) -> (Vec<StopPlacement>, Vec<World>) {
    let s = &task.scenario;
    let base_x = s.world_from_robot.translation.x;
    let xs: Vec<f64> = if s.platform_stops.is_empty() {
        vec![base_x]
    } else {
        s.platform_stops.clone()
    };
    let robot_from_world = s.world_from_robot.inverse();
    let base = task.model.world_from_base.translation;
    xs.iter()
        .map(|&x| {
            let shift = robot_from_world.transform_vector(&V3::new(x - base_x, 0.0, 0.0));
            let stems: Vec<_> = if s.stems_are_obstacles {
                s.stems
                    .iter()
                    .map(|st| super::scenario::Stem {
                        base: st.base - shift,
                        ..*st
                    })
                    .collect()
            } else {
                Vec::new()
            };
            let boxes = s
                .boxes
                .iter()
                .map(|b| super::scenario::Obstacle {
                    center: b.center - shift,
                    ..b.clone()
                })
                .collect();
            let world = World::new(
                task.link_radius,
                s.gripper_clearance,
                s.floor,
                &stems,
                boxes,
                &base,
                task.model.reach_bound(),
            );
            (StopPlacement { x, shift }, world)
        })
        .unzip()
}

/// Where each fruit can be picked (first stop that works), in parallel.
pub(crate) fn feasibility(
    task: &PickTask,
    stops: &[StopPlacement],
    worlds: &[World],
) -> Vec<Feasibility> {
    let s = &task.scenario;
    let platform = !s.platform_stops.is_empty();
    s.fruits
        .par_iter()
        .map_init(
            || KinematicsData::new(&task.model),
            |data, fruit| {
                let mut best: Option<Unpicked> = None;
                for (k, (stop, world)) in stops.iter().zip(worlds).enumerate() {
                    let query = GraspQuery {
                        position: fruit.position - stop.shift,
                        approach: fruit.approach,
                        plant: if s.stems_are_obstacles {
                            fruit.plant
                        } else {
                            None
                        },
                        world,
                    };
                    match grasp_options(task, data, &query) {
                        Ok(options) => return Feasibility::At(k, options),
                        Err(u) => {
                            if best.as_ref().is_none_or(|b| u.stage() > b.stage()) {
                                best = Some(u);
                            }
                        }
                    }
                }
                let reason = best.expect("at least one stop");
                Feasibility::No(match reason {
                    Unpicked::OutOfReach(_) | Unpicked::TooClose(_) if platform => {
                        Unpicked::NotCovered
                    }
                    other => other,
                })
            },
        )
        .collect()
}

/// The order rules the run is built with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Rule {
    Given,
    Nearest,
    Improved,
}

/// A built run under one rule.
#[derive(Debug, Clone)]
pub(crate) struct Run {
    pub segments: Vec<TimedSegment>,
    /// Picked fruit (scenario index) in order, with the option used.
    pub picked: Vec<(usize, usize)>,
    /// Fruit dropped while building (collisions on moves).
    pub dropped: Vec<(usize, Unpicked)>,
    pub total: f64,
}

/// Builds the whole run under `rule`.
pub(crate) fn build_run(
    task: &PickTask,
    stops: &[StopPlacement],
    worlds: &[World],
    feasible: &[Feasibility],
    rule: Rule,
    cache: &MoveCache,
) -> Result<Run, TrajError> {
    let mut data = KinematicsData::new(&task.model);
    let mut b = Builder {
        task,
        data: &mut data,
        segments: Vec::new(),
        clock: 0.0,
        current: task.home.clone(),
        stop: 0,
        found: Vec::new(),
        cache,
    };
    let mut picked = Vec::new();
    let mut dropped = Vec::new();
    let mut platform_x = stops[0].x;
    for (k, world) in worlds.iter().enumerate() {
        // The stop's fruit (scenario index) and the options still allowed for each
        // (indices into its feasibility list): an option none of whose moves gets
        // through (direct, folded or through home) is banned, and a fruit without
        // options is given up.
        let mut items: Vec<(usize, Vec<usize>)> = feasible
            .iter()
            .enumerate()
            .filter_map(|(i, f)| match f {
                Feasibility::At(s, o) if *s == k => Some((i, (0..o.len()).collect())),
                _ => None,
            })
            .collect();
        let option = |i: usize, c: usize| match &feasible[i] {
            Feasibility::At(_, o) => &o[c],
            Feasibility::No(_) => unreachable!("only feasible fruit are sequenced"),
        };
        // Moves found blocked and their detour times: the options are chosen again with
        // the true times until no new detour turns up (at most DETOUR_ROUNDS), and the
        // fastest build is kept.
        let mut detours = Detours::default();
        let mut rounds = 0;
        let mark = (b.segments.len(), b.clock, b.current.clone(), b.stop);
        let mut best: Option<StopBuild> = None;
        while !items.is_empty() {
            let opts: Vec<Vec<&GraspOption>> = items
                .iter()
                .map(|(i, cs)| cs.iter().map(|&c| option(*i, c)).collect())
                .collect();
            let order = order_items(task, &opts, rule);
            let choice = choose_options(task, &order, &opts, &detours).1;
            b.stop = k;
            if stops[k].x != platform_x {
                let d = (stops[k].x - platform_x).abs();
                b.push(
                    SegmentKind::Platform,
                    d / task.scenario.platform_speed,
                    items[order[0]].0,
                    SegmentMotion::Platform {
                        from_x: platform_x,
                        to_x: stops[k].x,
                        joints: task.home.clone(),
                    },
                );
            }
            let sequence: Vec<(usize, &GraspOption)> = order
                .iter()
                .zip(&choice)
                .map(|(&o, &c)| (items[o].0, opts[o][c]))
                .collect();
            let outcome = b.stop_sequence(world, &sequence)?;
            let built = (b.segments.split_off(mark.0), b.clock, b.current.clone());
            b.clock = mark.1;
            b.current = mark.2.clone();
            b.stop = mark.3;
            match outcome {
                Ok(()) => {
                    let time = built.1 - mark.1;
                    let chosen: Vec<(usize, usize)> = order
                        .iter()
                        .zip(&choice)
                        .map(|(&o, &c)| (items[o].0, items[o].1[c]))
                        .collect();
                    if best.as_ref().is_none_or(|x| time < x.0) {
                        best = Some((time, built.0, built.2, chosen));
                    }
                    rounds += 1;
                    if !detours.learn(&mut b.found) || rounds >= DETOUR_ROUNDS {
                        break;
                    }
                }
                Err((fruit, why)) => {
                    detours.learn(&mut b.found);
                    let pos = order
                        .iter()
                        .position(|&o| items[o].0 == fruit)
                        .expect("blocked fruit is sequenced");
                    let (o, c) = (order[pos], choice[pos]);
                    items[o].1.remove(c);
                    if items[o].1.is_empty() {
                        items.remove(o);
                        dropped.push((fruit, why));
                    }
                    // A fruit given up changes the stop: earlier builds are stale.
                    best = None;
                }
            }
        }
        if let Some((time, segments, current, chosen)) = best {
            b.segments.extend(segments);
            b.clock = mark.1 + time;
            b.current = current;
            b.stop = k;
            platform_x = stops[k].x;
            picked.extend(chosen);
        }
    }
    let total = b.clock;
    Ok(Run {
        segments: b.segments,
        picked,
        dropped,
        total,
    })
}

/// The order of a stop's items (indices into `opts`) under a rule, on the move-time
/// matrix of each item's first option's pre-grasp configuration.
fn order_items(task: &PickTask, opts: &[Vec<&GraspOption>], rule: Rule) -> Vec<usize> {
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
fn bin_due(task: &PickTask, k: usize, of: usize) -> bool {
    let every = task.scenario.drop_every;
    every > 0 && (k % every == 0 || k == of)
}

/// The option of each item along `order` minimising the stop's total time (dynamic
/// programming over the options: moves between them, bin visits, line times), and that
/// time.
fn choose_options(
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
struct Detours {
    times: std::collections::HashMap<Vec<u64>, f64>,
}

fn detour_key(from: &[f64], to: &[f64]) -> Vec<u64> {
    from.iter().chain(to).map(|v| v.to_bits()).collect()
}

impl Detours {
    /// Adds what a build found; whether any of it is new.
    fn learn(&mut self, found: &mut Vec<(Vec<f64>, Vec<f64>, f64)>) -> bool {
        let mut new = false;
        for (a, b, t) in found.drain(..) {
            new |= self.times.insert(detour_key(&a, &b), t).is_none();
        }
        new
    }
    /// The time of the move from `a` to `b`: its detour's if it is known blocked.
    fn move_time(&self, a: &[f64], b: &[f64], limits: &[crate::traj::MotionLimits]) -> f64 {
        if self.times.is_empty() {
            return move_time(a, b, limits);
        }
        self.times
            .get(&detour_key(a, b))
            .copied()
            .unwrap_or_else(|| move_time(a, b, limits))
    }
}

/// Appends segments with a running clock.
struct Builder<'a> {
    task: &'a PickTask,
    data: &'a mut KinematicsData,
    segments: Vec<TimedSegment>,
    clock: f64,
    current: Vec<f64>,
    stop: usize,
    /// Blocked moves met while building, with their detour time.
    found: Vec<(Vec<f64>, Vec<f64>, f64)>,
    /// Moves planned and checked so far (shared by the three orders' builds).
    cache: &'a MoveCache,
}

/// Moves planned and checked, keyed by stop, the stems allowed to touch and the exact
/// joint values of both ends: the same move recurs across the orders and the rounds
/// of choosing options.
#[derive(Debug, Default)]
pub(crate) struct MoveCache {
    moves: std::sync::Mutex<std::collections::HashMap<Vec<u64>, PlannedMove>>,
}

impl MoveCache {
    fn get(&self, key: &[u64]) -> Option<PlannedMove> {
        self.moves.lock().ok()?.get(key).cloned()
    }
    fn put(&self, key: Vec<u64>, planned: &PlannedMove) {
        if let Ok(mut m) = self.moves.lock() {
            m.insert(key, planned.clone());
        }
    }
}

/// A stop built: its time, its segments, where the arm ends, (fruit, option) picked.
type StopBuild = (f64, Vec<TimedSegment>, Vec<f64>, Vec<(usize, usize)>);

/// A planned move: the trajectory (`None`: already there), or the obstacle it touches.
type PlannedMove = Result<Option<Trajectory>, super::collision::Hit>;

/// A move that touches an obstacle: what, and the fruit it serves.
type Blocked = (usize, Unpicked);

impl Builder<'_> {
    fn push(&mut self, kind: SegmentKind, duration: f64, fruit: usize, motion: SegmentMotion) {
        self.segments.push(TimedSegment {
            kind,
            start: self.clock,
            duration,
            stop: self.stop,
            fruit,
            motion,
        });
        self.clock += duration;
    }

    fn hold(&mut self, kind: SegmentKind, duration: f64, fruit: usize) {
        if duration > 0.0 {
            let q = self.current.clone();
            self.push(kind, duration, fruit, SegmentMotion::Hold(q));
        }
    }

    fn line(&mut self, kind: SegmentKind, motion: &LineMotion, fruit: usize) {
        self.current = motion.joints.last().expect("points").clone();
        self.push(
            kind,
            motion.duration(),
            fruit,
            SegmentMotion::Line(motion.clone()),
        );
    }

    /// A Ruckig move from the current joints to `to`, checked against the obstacles
    /// (the stems of `own` may touch the gripper end). Returns the obstacle hit.
    fn plan_move(
        &mut self,
        world: &World,
        to: &[f64],
        own: &[usize],
    ) -> Result<PlannedMove, TrajError> {
        if self.current.iter().zip(to).all(|(a, b)| a == b) {
            return Ok(Ok(None));
        }
        let key: Vec<u64> = std::iter::once(self.stop as u64)
            .chain(own.iter().map(|&k| k as u64 + 1))
            .chain(std::iter::once(0))
            .chain(self.current.iter().chain(to).map(|v| v.to_bits()))
            .collect();
        if let Some(known) = self.cache.get(&key) {
            return Ok(known);
        }
        let planned = self.plan_move_uncached(world, to, own)?;
        self.cache.put(key, &planned);
        Ok(planned)
    }

    fn plan_move_uncached(
        &mut self,
        world: &World,
        to: &[f64],
        own: &[usize],
    ) -> Result<PlannedMove, TrajError> {
        let traj = plan_trajectory(&self.task.limits, &[self.current.clone(), to.to_vec()])?;
        let vmax = self
            .task
            .limits
            .iter()
            .map(|l| l.velocity)
            .fold(0.0, f64::max);
        let steps = ((traj.duration() * vmax / MOVE_CHECK_STEP).ceil() as usize).clamp(2, 100_000);
        let mut q = vec![0.0; to.len()];
        let (mut qd, mut qdd) = (q.clone(), q.clone());
        for i in 0..=steps {
            traj.sample_into(
                traj.duration() * i as f64 / steps as f64,
                &mut q,
                &mut qd,
                &mut qdd,
            )?;
            if let Some(hit) = world.check(&self.task.model, self.data, &q, own) {
                return Ok(Err(hit));
            }
        }
        Ok(Ok(Some(traj)))
    }

    /// Moves to `to`: directly when that is clear of the obstacles; else the fastest
    /// clear one of folded (the arm folds to home's joints at its current waist angle,
    /// turns the waist folded, then unfolds), through home and through the bin.
    fn move_to(
        &mut self,
        world: &World,
        to: &[f64],
        own: &[usize],
        fruit: usize,
        what: &str,
    ) -> Result<Result<(), Blocked>, TrajError> {
        let home = self.task.home.clone();
        let mut folded_here = home.clone();
        folded_here[0] = self.current[0];
        let mut folded_there = home.clone();
        folded_there[0] = to[0];
        let routes: [Vec<Vec<f64>>; 4] = [
            vec![to.to_vec()],
            vec![folded_here, folded_there, to.to_vec()],
            vec![home, to.to_vec()],
            vec![self.task.drop.clone(), to.to_vec()],
        ];
        let start = self.current.clone();
        // Where the move starts, for the message when it is blocked.
        let from = if start == self.task.home {
            "from home"
        } else if start == self.task.drop {
            "from the bin"
        } else {
            "from the last fruit"
        };
        let mut last_hit: Option<super::collision::Hit> = None;
        let mut best: Option<(f64, Vec<Trajectory>)> = None;
        'route: for (r, route) in routes.iter().enumerate() {
            if r == 1 && best.is_some() {
                // The direct move is clear: nothing is faster.
                break;
            }
            let mut legs = Vec::with_capacity(route.len());
            self.current = start.clone();
            for via in route {
                match self.plan_move(world, via, own)? {
                    Ok(leg) => {
                        legs.extend(leg);
                        self.current = via.clone();
                    }
                    Err(hit) => {
                        last_hit = Some(hit);
                        continue 'route;
                    }
                }
            }
            let time: f64 = legs.iter().map(Trajectory::duration).sum();
            if best.as_ref().is_none_or(|b| time < b.0) {
                best = Some((time, legs));
            }
        }
        let direct = best
            .as_ref()
            .is_some_and(|b| b.1.len() <= 1 && self.plan_is_direct(&b.1, to));
        if !direct {
            self.found.push((
                start.clone(),
                to.to_vec(),
                best.as_ref().map_or(f64::INFINITY, |b| b.0),
            ));
        }
        self.current = start;
        match best {
            Some((_, legs)) => {
                for leg in legs {
                    self.push_move(leg, fruit);
                }
                Ok(Ok(()))
            }
            None => {
                let hit = last_hit.expect("a route failed on a collision");
                let unit = self.task.scenario.length_unit;
                Ok(Err((
                    fruit,
                    Unpicked::Collision {
                        with: hit.obstacle.to_string(),
                        during: format!(
                            "with link `{}` ({} deep) on every move {from} {what} tried (direct, folded, through home, through the bin)",
                            hit.link,
                            unit.format(hit.depth)
                        ),
                    },
                )))
            }
        }
    }

    /// Whether the legs are the single direct move to `to` (or none: already there).
    fn plan_is_direct(&self, legs: &[Trajectory], to: &[f64]) -> bool {
        match legs {
            [] => true,
            [t] => t.segments()[0].to() == to && t.segments()[0].from() == self.current.as_slice(),
            _ => false,
        }
    }

    fn push_move(&mut self, t: Trajectory, fruit: usize) {
        self.current = t.segments()[0].to().to_vec();
        self.push(
            SegmentKind::Move,
            t.duration(),
            fruit,
            SegmentMotion::Move(t),
        );
    }

    /// One stop's picks: from home through each fruit (with its option) back to home.
    fn stop_sequence(
        &mut self,
        world: &World,
        sequence: &[(usize, &GraspOption)],
    ) -> Result<Result<(), Blocked>, TrajError> {
        let task = self.task;
        let plant = |i: usize| {
            task.scenario.fruits[i]
                .plant
                .filter(|_| task.scenario.stems_are_obstacles)
        };
        let s = &task.scenario;
        let m = sequence.len();
        let mut prev_plant: Option<usize> = None;
        for (k, &(f, o)) in sequence.iter().enumerate() {
            let own: Vec<usize> = prev_plant.into_iter().chain(plant(f)).collect();
            self.hold(SegmentKind::Detect, s.detect, f);
            if let Err(b) = self.move_to(world, &o.pre_grasp, &own, f, "to the fruit")? {
                return Ok(Err(b));
            }
            self.line(SegmentKind::Approach, &o.approach, f);
            self.hold(SegmentKind::Grip, s.grip, f);
            self.hold(SegmentKind::Detach, s.detach, f);
            self.line(SegmentKind::Retreat, &o.approach.reversed(), f);
            prev_plant = plant(f);
            if bin_due(self.task, k + 1, m) {
                let own: Vec<usize> = prev_plant.into_iter().collect();
                let drop = self.task.drop.clone();
                if let Err(b) = self.move_to(world, &drop, &own, f, "to the bin")? {
                    return Ok(Err(b));
                }
                self.hold(SegmentKind::Release, s.release, f);
                prev_plant = None;
            }
        }
        let last = sequence.last().expect("non-empty").0;
        let own: Vec<usize> = prev_plant.into_iter().collect();
        let home = self.task.home.clone();
        if let Err(b) = self.move_to(world, &home, &own, last, "back home")? {
            return Ok(Err(b));
        }
        Ok(Ok(()))
    }
}
