//! Picking tasks: "will this arm pick the fruit on these plants, and how fast?"
//!
//! A scenario file ([`scenario`]) names the arm, the fruit (a CSV or a seeded greenhouse
//! row), the approach, the fixed times, the bin, home, the obstacles, the order rule
//! and the platform stops. [`compile_pick_task`] loads the arm and converts the joint
//! values and limits to SI ([`PickTask`], immutable); [`plan_picks`] decides for every
//! fruit whether and how it is picked and times the run ([`PickPlan`], whose
//! [`PickReport`] is what `pickarm pick --json` prints).
//!
//! A pick is: `detect` (when configured), `move` (joint space, time-optimal and
//! jerk-limited: Ruckig), `approach` (straight line from the pre-grasp point to the
//! fruit, orientation held), `grip`, `detach`, `retreat` (the line back), then `move` to
//! the bin and `release` when the bin is due; `platform` when the platform drives to
//! the next stop. The run starts at home and ends back at home.
use std::path::Path;

pub mod collision;
pub mod crop;
mod generate;
pub mod grasp;
pub mod line;
pub mod order;
pub mod plan;
pub mod report;
pub mod scenario;

use nalgebra::Vector3;

pub use collision::{Hit, Struck, World};
pub use crop::{Crop, NOT_REACHED_COLOR};
pub use grasp::{GraspOption, Unpicked};
pub use line::{LineMotion, follow_line};
pub use order::{MoveTimes, improve_order, joint_min_time, move_time, nearest_order};
pub use plan::{SegmentMotion, StopPlacement, TimedSegment};
pub use report::{OrderComparison, PickRecord, PickReport, SegmentKind, SegmentRecord};
pub use scenario::{
    ApproachDirection, Fruit, Obstacle, PickOrder, Scenario, Stem, load_scenario,
    parse_scenario_str,
};

use crate::kinematics::gripper_pose;
use crate::model::{JointKind, Model, ModelError, SourcePos, UrdfOptions, load_model_with};
use crate::traj::{MotionLimits, TrajError, motion_limits};
use plan::{Feasibility, Rule, Run, build_run, feasibility, placements};

/// A scenario compiled against its arm: SI joint values and motion limits.
#[derive(Debug, Clone)]
pub struct PickTask {
    /// The scenario (SI).
    pub scenario: Scenario,
    /// The arm.
    pub model: Model,
    /// Warnings from loading the arm (URDF).
    pub model_warnings: Vec<String>,
    /// Motion limits per joint after the scenario's scales and overrides.
    pub limits: Vec<MotionLimits>,
    /// Home joints (SI).
    pub home: Vec<f64>,
    /// Bin joints (SI).
    pub drop: Vec<f64>,
    /// Capsule radius of the arm's links (m).
    pub link_radius: f64,
}

/// Why a picking task cannot run.
#[derive(Debug, thiserror::Error)]
pub enum PickError {
    /// The scenario or the arm's file is wrong (exit code 2).
    #[error(transparent)]
    Input(#[from] ModelError),
    /// Ruckig refused a move (a defect: the moves are rest to rest within the limits).
    /// The message is the cause's, once: error chains (`{:#}`) print the source.
    #[error("trajectory planning failed")]
    Trajectory(#[from] TrajError),
    /// The plan's times are not finite numbers (a defect: the scenario loader holds
    /// speeds, accelerations and limit scales to [`crate::limits::MIN_RATE`]).
    #[error("the picking plan's {what} is {value}, not a finite time")]
    NonFinite {
        /// Which time.
        what: String,
        /// Its value.
        value: f64,
    },
}

/// Reads a scenario file and compiles it against its arm.
pub fn load_pick_task(path: &Path) -> Result<PickTask, PickError> {
    compile_pick_task(load_scenario(path)?)
}

/// The built-in example scenario (`models/eggplant_row.toml`): the seed paper's arm on a
/// platform along a generated eggplant row; `pickarm demo` runs it.
const EGGPLANT_ROW: &str = include_str!("../../models/eggplant_row.toml");

/// The text of a built-in scenario (`eggplant-row`), if `name` is one.
pub fn builtin_scenario_source(name: &str) -> Option<&'static str> {
    match name {
        "eggplant-row" => Some(EGGPLANT_ROW),
        _ => None,
    }
}

/// Reads a scenario given as a built-in name (`eggplant-row`) or a path, the same
/// resolution models and zones use: a built-in name wins, anything else is a path.
pub fn load_scenario_named(name_or_path: &str) -> Result<Scenario, ModelError> {
    match builtin_scenario_source(name_or_path) {
        Some(text) => parse_scenario_str(text, &format!("<builtin:{name_or_path}>"), None),
        None => load_scenario(Path::new(name_or_path)),
    }
}

/// [`load_pick_task`] for a built-in name or a path ([`load_scenario_named`]).
pub fn load_pick_task_named(name_or_path: &str) -> Result<PickTask, PickError> {
    compile_pick_task(load_scenario_named(name_or_path)?)
}

/// The default capsule radius of the arm's links: 3 % of its reach bound, within 10 to
/// 50 mm.
pub fn default_link_radius(model: &Model) -> f64 {
    (0.03 * model.reach_bound()).clamp(0.01, 0.05)
}

/// Loads the scenario's arm and converts home, bin and limit overrides to SI, checking
/// them against the arm (errors name the scenario's line and column).
pub fn compile_pick_task(scenario: Scenario) -> Result<PickTask, PickError> {
    let s = &scenario;
    let located = |pos: SourcePos, message: String| ModelError::Invalid {
        file: s.file.clone(),
        pos,
        message,
    };
    let options = UrdfOptions {
        tip: s.tip.clone(),
        base: s.base_link.clone(),
        package_paths: Vec::new(),
        tool: s.tool,
    };
    let (model, model_warnings) = load_model_with(&s.model, &options).map_err(|e| match e {
        ModelError::Options { .. } if s.tool.is_some() && s.positions.tool.is_some() => {
            located(s.positions.tool.expect("checked"), format!("[tool]: {e}"))
        }
        ModelError::UnknownModel { .. } | ModelError::Io { .. } | ModelError::Options { .. } => {
            located(s.positions.model, format!("model: {e}"))
        }
        other => other,
    })?;
    let (ls, asc) = (s.length_unit.to_si(), s.angle_unit.to_si());
    let scale = |j: &crate::model::Joint| match j.kind() {
        JointKind::Revolute => asc,
        JointKind::Prismatic => ls,
    };
    let joints = |raw: &[f64], pos: SourcePos, what: &str| -> Result<Vec<f64>, ModelError> {
        if raw.len() != model.dof() {
            return Err(located(
                pos,
                format!(
                    "{what}: the arm `{}` has {} joints, got {} values",
                    model.name(),
                    model.dof(),
                    raw.len()
                ),
            ));
        }
        let q: Vec<f64> = model
            .joints()
            .iter()
            .zip(raw)
            .map(|(j, v)| v * scale(j))
            .collect();
        for ((j, v), r) in model.joints().iter().zip(&q).zip(raw) {
            if !j.within_limits(*v) {
                let [lo, hi] = j.limits();
                return Err(located(
                    pos,
                    format!(
                        "{what}: joint `{}` = {r} is outside its range [{}, {}]",
                        j.name(),
                        crate::model::fixed_trimmed(lo / scale(j), 9),
                        crate::model::fixed_trimmed(hi / scale(j), 9)
                    ),
                ));
            }
        }
        Ok(q)
    };
    let home = joints(&s.home_raw, s.positions.home, "home joints")?;
    let drop = joints(&s.drop_raw, s.positions.drop, "drop joints")?;
    let [vs, as_, js] = s.limit_scale;
    let mut limits: Vec<MotionLimits> = motion_limits(&model)
        .iter()
        .map(|l| l.scaled_each(vs, as_, js))
        .collect();
    let names = ["max_velocity", "max_acceleration", "max_jerk"];
    for (k, raw) in s.limit_overrides_raw.iter().enumerate() {
        let Some(raw) = raw else { continue };
        let pos = s.positions.limit_overrides[k].expect("given with a position");
        if raw.len() != model.dof() {
            return Err(located(
                pos,
                format!(
                    "limits {}: the arm has {} joints, got {} values",
                    names[k],
                    model.dof(),
                    raw.len()
                ),
            )
            .into());
        }
        for ((l, j), v) in limits.iter_mut().zip(model.joints()).zip(raw) {
            let v = v * scale(j);
            *l = match k {
                0 => l.with_velocity(v),
                1 => l.with_acceleration(v),
                _ => l.with_jerk(v),
            };
        }
    }
    let link_radius = s.link_radius.unwrap_or_else(|| default_link_radius(&model));
    Ok(PickTask {
        scenario,
        model,
        model_warnings,
        limits,
        home,
        drop,
        link_radius,
    })
}

/// A timed run: the report and the segments on the timeline.
#[derive(Debug, Clone)]
pub struct PickPlan {
    /// The answer.
    pub report: PickReport,
    /// Every segment, back to back from 0 to `report.total_time`.
    pub segments: Vec<TimedSegment>,
    /// The platform stops.
    pub stops: Vec<StopPlacement>,
    /// Scenario index of each fruit in `report.order`.
    pub picked: Vec<usize>,
}

/// The state of the run at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct RunState {
    /// Joint values (SI).
    pub joints: Vec<f64>,
    /// Joint speeds (SI).
    pub speeds: Vec<f64>,
    /// World x of the robot base (m).
    pub platform_x: f64,
    /// Gripper centre, scenario world (m).
    pub gripper: Vector3<f64>,
    /// The fruit whose pick is under way (scenario index).
    pub fruit: Option<usize>,
}

impl PickPlan {
    /// The run's state at time `t` (clamped to the run).
    pub fn state_at(&self, task: &PickTask, t: f64) -> RunState {
        let (joints, speeds, x, fruit) = match self.segments.as_slice() {
            [] => (
                task.home.clone(),
                vec![0.0; task.model.dof()],
                self.stops[0].x,
                None,
            ),
            segs => {
                let k = segs.partition_point(|s| s.start <= t).max(1) - 1;
                let seg = &segs[k];
                let (q, qd) = seg.state_at(t);
                let x = match &seg.motion {
                    SegmentMotion::Platform { from_x, to_x, .. } => {
                        let u = if seg.duration > 0.0 {
                            ((t - seg.start) / seg.duration).clamp(0.0, 1.0)
                        } else {
                            1.0
                        };
                        from_x + (to_x - from_x) * u
                    }
                    _ => self.stops[seg.stop].x,
                };
                (q, qd, x, Some(seg.fruit))
            }
        };
        let g = gripper_pose(&task.model, &joints).translation;
        let s = &task.scenario;
        let shift = Vector3::new(x - s.world_from_robot.translation.x, 0.0, 0.0);
        RunState {
            gripper: s.world_from_robot.transform_point(&g) + shift,
            joints,
            speeds,
            platform_x: x,
            fruit,
        }
    }

    /// `trajectory.csv`: time, joints, joint speeds, platform x and the gripper centre
    /// (scenario world) every `dt` seconds and at the end.
    pub fn trajectory_csv(&self, task: &PickTask, dt: f64) -> String {
        let names: Vec<&str> = task.model.joints().iter().map(|j| j.name()).collect();
        use crate::text::csv_text;
        let mut out = String::from("time_s");
        for n in &names {
            out.push(',');
            out.push_str(&csv_text(n));
        }
        for n in &names {
            out.push(',');
            out.push_str(&csv_text(&format!("{n}_speed")));
        }
        out.push_str(",platform_x_m,gripper_x_m,gripper_y_m,gripper_z_m\n");
        let total = self.report.total_time;
        let steps = if dt > 0.0 {
            ((total / dt).ceil() as usize).min(crate::limits::MAX_STEPS)
        } else {
            0
        };
        for i in 0..=steps {
            let t = (i as f64 * dt).min(total);
            let st = self.state_at(task, t);
            out.push_str(&format!("{t:.6}"));
            for v in st.joints.iter().chain(&st.speeds) {
                out.push_str(&format!(",{v:.9}"));
            }
            out.push_str(&format!(
                ",{:.6},{:.6},{:.6},{:.6}\n",
                st.platform_x, st.gripper.x, st.gripper.y, st.gripper.z
            ));
        }
        out
    }

    /// Scenario-world position of fruit `i` (m).
    pub fn fruit_position(task: &PickTask, i: usize) -> Vector3<f64> {
        let s = &task.scenario;
        s.world_from_robot.transform_point(&s.fruits[i].position)
    }
}

/// Rounds of building the three orders again after one of them gave up a fruit.
pub const MAX_SEQUENCE_ROUNDS: usize = 8;

/// Decides and times the whole task: feasibility of every fruit (in parallel), the
/// three orders built and timed, the one the rule asks for (the fastest for
/// `optimized`).
pub fn plan_picks(task: &PickTask) -> Result<PickPlan, PickError> {
    let (stops, worlds) = placements(task);
    check_fixed_configurations(task, &worlds)?;
    let mut feasible = feasibility(task, &stops, &worlds);
    // A fruit one order gives up (every move to it blocked) is given up in all three,
    // and the three are built again, so they pick the same fruit and their times
    // compare; `optimized` is then the fastest of them.
    let mut rounds = 0;
    let cache = plan::MoveCache::default();
    let (given, nearest, improved) = loop {
        let ((given, nearest), improved) = rayon::join(
            || {
                rayon::join(
                    || build_run(task, &stops, &worlds, &feasible, Rule::Given, &cache),
                    || build_run(task, &stops, &worlds, &feasible, Rule::Nearest, &cache),
                )
            },
            || build_run(task, &stops, &worlds, &feasible, Rule::Improved, &cache),
        );
        let runs = (given?, nearest?, improved?);
        rounds += 1;
        let mut changed = false;
        for run in [&runs.0, &runs.1, &runs.2] {
            for (i, why) in &run.dropped {
                if matches!(feasible[*i], Feasibility::At(..)) {
                    feasible[*i] = Feasibility::No(why.clone());
                    changed = true;
                }
            }
        }
        if !changed || rounds >= MAX_SEQUENCE_ROUNDS {
            break runs;
        }
    };
    let better = |a: &Run, b: &Run| {
        if a.picked.len() != b.picked.len() {
            a.picked.len() > b.picked.len()
        } else {
            a.total <= b.total
        }
    };
    let mut optimized = &improved;
    for r in [&given, &nearest] {
        if !better(optimized, r) {
            optimized = r;
        }
    }
    let order_times = OrderComparison {
        given: given.total,
        nearest: nearest.total,
        optimized: optimized.total,
    };
    let run = match task.scenario.order {
        PickOrder::Given => &given,
        PickOrder::Nearest => &nearest,
        PickOrder::Optimized => optimized,
    };
    // Never a success with NaN or infinite times.
    let times = [("total time", run.total), ("given-order time", given.total)]
        .into_iter()
        .chain([("nearest-order time", nearest.total)])
        .chain(
            run.segments
                .iter()
                .map(|s| ("segment duration", s.duration)),
        );
    if let Some((what, value)) = times.into_iter().find(|(_, t)| !t.is_finite()) {
        return Err(PickError::NonFinite {
            what: what.to_string(),
            value,
        });
    }
    let report = assemble_report(task, &stops, &feasible, run, order_times);
    Ok(PickPlan {
        report,
        segments: run.segments.clone(),
        stops,
        picked: run.picked.iter().map(|(i, _)| *i).collect(),
    })
}

/// Home and the bin must be inside the limits (checked at compile) and clear of the
/// obstacles at every stop.
fn check_fixed_configurations(task: &PickTask, worlds: &[World]) -> Result<(), PickError> {
    let s = &task.scenario;
    let mut data = crate::kinematics::KinematicsData::new(&task.model);
    for (k, w) in worlds.iter().enumerate() {
        for (q, pos, what) in [
            (&task.home, s.positions.home, "home"),
            (&task.drop, s.positions.drop, "drop"),
        ] {
            if let Some(hit) = w.check(&task.model, &mut data, q, &[]) {
                let at = if worlds.len() > 1 {
                    format!(" at platform stop {}", k + 1)
                } else {
                    String::new()
                };
                return Err(ModelError::Invalid {
                    file: s.file.clone(),
                    pos,
                    message: format!("the {what} configuration touches {hit}{at}"),
                }
                .into());
            }
        }
    }
    Ok(())
}

fn assemble_report(
    task: &PickTask,
    stops: &[StopPlacement],
    feasible: &[Feasibility],
    run: &Run,
    order_times: OrderComparison,
) -> PickReport {
    let s = &task.scenario;
    let position = |i: usize| {
        let p = PickPlan::fruit_position(task, i);
        [p.x, p.y, p.z]
    };
    let mut by_fruit: Vec<Vec<SegmentRecord>> = vec![Vec::new(); s.fruits.len()];
    let mut breakdown = std::collections::BTreeMap::new();
    for seg in &run.segments {
        let (from, to) = if seg.kind.is_motion() {
            let (a, b) = seg.endpoints();
            (Some(a), Some(b))
        } else {
            (None, None)
        };
        by_fruit[seg.fruit].push(SegmentRecord {
            kind: seg.kind,
            start: seg.start,
            duration: seg.duration,
            from,
            to,
        });
        *breakdown.entry(seg.kind).or_insert(0.0) += seg.duration;
    }
    let mut picks = Vec::with_capacity(s.fruits.len());
    let mut picked_set = vec![false; s.fruits.len()];
    for &(i, c) in &run.picked {
        picked_set[i] = true;
        let Feasibility::At(stop, options) = &feasible[i] else {
            unreachable!("picked fruit are feasible")
        };
        let o = &options[c];
        let fruit = s.fruits[i].position - stops[*stop].shift;
        let err = (gripper_pose(&task.model, &o.grasp).translation - fruit).norm();
        let segments = std::mem::take(&mut by_fruit[i]);
        picks.push(PickRecord {
            id: s.fruits[i].id.clone(),
            picked: true,
            reason: None,
            detail: None,
            position: position(i),
            stop: Some(*stop),
            branch: o.branch.clone(),
            joints: Some(o.grasp.clone()),
            grasp_error: Some(err),
            approach_deviation: Some(o.deviation),
            cycle_time: Some(segments.iter().map(|x| x.duration).sum()),
            segments,
        });
    }
    for (i, f) in s.fruits.iter().enumerate() {
        if picked_set[i] {
            continue;
        }
        let why = run
            .dropped
            .iter()
            .find(|(k, _)| *k == i)
            .map(|(_, u)| u.clone())
            .or_else(|| match &feasible[i] {
                Feasibility::No(u) => Some(u.clone()),
                Feasibility::At(..) => None,
            })
            .unwrap_or(Unpicked::NotCovered);
        picks.push(PickRecord {
            id: f.id.clone(),
            picked: false,
            reason: Some(why.reason()),
            detail: Some(why.detail()),
            position: position(i),
            stop: None,
            branch: None,
            joints: None,
            grasp_error: None,
            approach_deviation: None,
            cycle_time: None,
            segments: Vec::new(),
        });
    }
    let picked = run.picked.len();
    let total = run.total;
    let mut warnings = task.model_warnings.clone();
    let overridden = [0, 1, 2].map(|k| s.limit_overrides_raw[k].is_some());
    warnings.extend(crate::traj::defaulted_limits_note(&task.model, overridden));
    PickReport {
        scenario: s.name.clone(),
        model: task.model.name().to_string(),
        fruits: s.fruits.len(),
        picked,
        harvest_rate: picked as f64 / s.fruits.len().max(1) as f64,
        total_time: total,
        mean_cycle_time: (picked > 0).then(|| total / picked as f64),
        fruit_per_hour: if total > 0.0 {
            3600.0 * picked as f64 / total
        } else {
            0.0
        },
        breakdown,
        order_rule: s.order,
        order_times,
        order: run
            .picked
            .iter()
            .map(|(i, _)| s.fruits[*i].id.clone())
            .collect(),
        picks,
        warnings,
    }
}
