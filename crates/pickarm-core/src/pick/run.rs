//! One run under one order rule: stop after stop, the fruit ordered, their options
//! chosen, the stop's segments built, and the build repeated with the detours found
//! until none is new; a fruit none of whose options gets through is given up.
use super::collision::World;
use super::grasp::{GraspOption, Unpicked};
use super::moves::{Builder, MoveCache};
use super::report::SegmentKind;
use super::sequence::{DETOUR_ROUNDS, Detours, Rule, choose_options, order_items};
use super::stops::Feasibility;
use super::task::PickTask;
use super::timeline::{SegmentMotion, StopPlacement, TimedSegment};
use crate::kinematics::KinematicsData;
use crate::traj::TrajError;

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
        let visit = StopVisit {
            index: k,
            world,
            from_x: platform_x,
            to_x: stops[k].x,
        };
        let start = b.clock;
        if let Some((time, segments, current, chosen)) =
            build_stop(&mut b, &visit, feasible, rule, &mut dropped)?
        {
            b.segments.extend(segments);
            b.clock = start + time;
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

/// A platform stop as the run reaches it: its index and obstacles, and the platform's x
/// before and at it.
struct StopVisit<'a> {
    index: usize,
    world: &'a World,
    from_x: f64,
    to_x: f64,
}

/// The fastest build of one stop's picks, none when every fruit of the stop is given up
/// (those are added to `dropped`). The builder is left as it was: the caller appends
/// the build.
///
/// Moves found blocked and their detour times: the options are chosen again with the
/// true times until no new detour turns up (at most [`DETOUR_ROUNDS`]), and the fastest
/// build is kept.
fn build_stop(
    b: &mut Builder,
    visit: &StopVisit,
    feasible: &[Feasibility],
    rule: Rule,
    dropped: &mut Vec<(usize, Unpicked)>,
) -> Result<Option<StopBuild>, TrajError> {
    let task = b.task;
    let mut items = stop_items(feasible, visit.index);
    let mut detours = Detours::default();
    let mut rounds = 0;
    let mark = (b.segments.len(), b.clock, b.current.clone(), b.stop);
    let mut best: Option<StopBuild> = None;
    while !items.is_empty() {
        let opts: Vec<Vec<&GraspOption>> = items
            .iter()
            .map(|(i, cs)| cs.iter().map(|&c| option(feasible, *i, c)).collect())
            .collect();
        let order = order_items(task, &opts, rule);
        let choice = choose_options(task, &order, &opts, &detours).1;
        b.stop = visit.index;
        if visit.to_x != visit.from_x {
            push_platform_drive(b, visit, items[order[0]].0);
        }
        let sequence: Vec<(usize, &GraspOption)> = order
            .iter()
            .zip(&choice)
            .map(|(&o, &c)| (items[o].0, opts[o][c]))
            .collect();
        let outcome = b.stop_sequence(visit.world, &sequence)?;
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
                if ban_option(&mut items, order[pos], choice[pos]) {
                    dropped.push((fruit, why));
                }
                // A fruit given up changes the stop: earlier builds are stale.
                best = None;
            }
        }
    }
    Ok(best)
}

/// The stop's fruit (scenario index) and the options still allowed for each (indices
/// into its feasibility list): an option none of whose moves gets through (direct,
/// folded or through home) is banned, and a fruit without options is given up.
fn stop_items(feasible: &[Feasibility], stop: usize) -> Vec<(usize, Vec<usize>)> {
    feasible
        .iter()
        .enumerate()
        .filter_map(|(i, f)| match f {
            Feasibility::At(s, o) if *s == stop => Some((i, (0..o.len()).collect())),
            _ => None,
        })
        .collect()
}

/// Option `c` of feasible fruit `i`.
fn option(feasible: &[Feasibility], i: usize, c: usize) -> &GraspOption {
    match &feasible[i] {
        Feasibility::At(_, o) => &o[c],
        Feasibility::No(_) => unreachable!("only feasible fruit are sequenced"),
    }
}

/// Bans the `c`-th allowed option of item `o`; whether that gave the fruit up (no
/// option left, the item removed).
fn ban_option(items: &mut Vec<(usize, Vec<usize>)>, o: usize, c: usize) -> bool {
    items[o].1.remove(c);
    if items[o].1.is_empty() {
        items.remove(o);
        return true;
    }
    false
}

/// The platform driving to the stop, the arm at home, counted to the stop's first
/// fruit.
fn push_platform_drive(b: &mut Builder, visit: &StopVisit, fruit: usize) {
    let task = b.task;
    let d = (visit.to_x - visit.from_x).abs();
    b.push(
        SegmentKind::Platform,
        d / task.scenario.platform_speed,
        fruit,
        SegmentMotion::Platform {
            from_x: visit.from_x,
            to_x: visit.to_x,
            joints: task.home.clone(),
        },
    );
}

/// A stop built: its time, its segments, where the arm ends, (fruit, option) picked.
type StopBuild = (f64, Vec<TimedSegment>, Vec<f64>, Vec<(usize, usize)>);
