//! A stop's segments on a running clock: holds, straight lines and joint moves, each
//! move planned by Ruckig and checked for collisions; a move that touches an obstacle
//! goes folded, through home or through the bin instead, and a fruit still unreachable
//! that way is reported with the collision.
use super::collision::{Hit, World};
use super::grasp::{GraspOption, Unpicked};
use super::line::LineMotion;
use super::report::SegmentKind;
use super::sequence::bin_due;
use super::task::PickTask;
use super::timeline::{SegmentMotion, TimedSegment};
use crate::kinematics::KinematicsData;
use crate::traj::{TrajError, Trajectory, plan_trajectory};

/// Joint travel (rad or m) between collision checks along a move, at the fastest joint.
pub const MOVE_CHECK_STEP: f64 = 0.01;

/// Appends segments with a running clock.
pub(super) struct Builder<'a> {
    pub(super) task: &'a PickTask,
    pub(super) data: &'a mut KinematicsData,
    pub(super) segments: Vec<TimedSegment>,
    pub(super) clock: f64,
    pub(super) current: Vec<f64>,
    pub(super) stop: usize,
    /// Blocked moves met while building, with their detour time.
    pub(super) found: Vec<(Vec<f64>, Vec<f64>, f64)>,
    /// Moves planned and checked so far (shared by the three orders' builds).
    pub(super) cache: &'a MoveCache,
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

/// A planned move: the trajectory (`None`: already there), or the obstacle it touches.
type PlannedMove = Result<Option<Trajectory>, Hit>;

/// A route's time and its legs.
type Route = (f64, Vec<Trajectory>);

/// A move that touches an obstacle: what, and the fruit it serves.
type Blocked = (usize, Unpicked);

impl Builder<'_> {
    pub(super) fn push(
        &mut self,
        kind: SegmentKind,
        duration: f64,
        fruit: usize,
        motion: SegmentMotion,
    ) {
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
        let start = self.current.clone();
        let routes = self.routes_to(to);
        let (best, last_hit) = self.fastest_clear_route(world, &start, &routes, own)?;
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
        let from = self.origin_name(&start);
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
                Ok(Err((fruit, self.blocked_move(&hit, from, what))))
            }
        }
    }

    /// The routes to `to` in the order they are tried: direct, folded, through home,
    /// through the bin (each a list of joint values to pass).
    fn routes_to(&self, to: &[f64]) -> [Vec<Vec<f64>>; 4] {
        let home = self.task.home.clone();
        let mut folded_here = home.clone();
        folded_here[0] = self.current[0];
        let mut folded_there = home.clone();
        folded_there[0] = to[0];
        [
            vec![to.to_vec()],
            vec![folded_here, folded_there, to.to_vec()],
            vec![home, to.to_vec()],
            vec![self.task.drop.clone(), to.to_vec()],
        ]
    }

    /// The fastest of `routes` from `start` whose every leg is clear (its time and
    /// legs; the direct one when it is clear, the others then not tried), and the last
    /// obstacle a route met.
    fn fastest_clear_route(
        &mut self,
        world: &World,
        start: &[f64],
        routes: &[Vec<Vec<f64>>],
        own: &[usize],
    ) -> Result<(Option<Route>, Option<Hit>), TrajError> {
        let mut last_hit: Option<Hit> = None;
        let mut best: Option<Route> = None;
        'route: for (r, route) in routes.iter().enumerate() {
            if r == 1 && best.is_some() {
                // The direct move is clear: nothing is faster.
                break;
            }
            let mut legs = Vec::with_capacity(route.len());
            self.current = start.to_vec();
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
        Ok((best, last_hit))
    }

    /// Where a move from `start` starts, for the message when it is blocked.
    fn origin_name(&self, start: &[f64]) -> &'static str {
        if start == self.task.home.as_slice() {
            "from home"
        } else if start == self.task.drop.as_slice() {
            "from the bin"
        } else {
            "from the last fruit"
        }
    }

    /// Why a fruit is given up when every route of the move `from` ... `what` touches
    /// an obstacle (`hit`, the last one met).
    fn blocked_move(&self, hit: &Hit, from: &str, what: &str) -> Unpicked {
        let unit = self.task.scenario.length_unit;
        Unpicked::Collision {
            with: hit.obstacle.to_string(),
            during: format!(
                "with link `{}` ({} deep) on every move {from} {what} tried (direct, folded, through home, through the bin)",
                hit.link,
                unit.format(hit.depth)
            ),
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
    pub(super) fn stop_sequence(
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
