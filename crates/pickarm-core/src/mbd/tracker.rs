//! The tracker of joint-limit, joint-speed and floor-clearance violations during a
//! simulation, with the first crossing located by root-finding between steps (re-solving the
//! positions, or evaluating the drive).
//!
//! A joint's speed is checked against the `max_velocity` its robot link declares (the
//! `[robot]` link, or the URDF joint, of the same name); the defaults that `traj` fills
//! in are not limits a simulation is held to.
use super::data::{MechanismData, SolverOptions, get_part_pose};
use super::element::{JointId, MarkerId, PartId};
use super::error::MbdError;
use super::mechanism::Mechanism;
use super::solve::position_in_steps;
use super::stages::get_joint_rates;

use super::violations::{FLOOR_TOLERANCE, FloorSubject, LIMIT_TOLERANCE, Violation};

#[derive(Debug, Clone, Copy)]
enum Subject {
    Part(PartId),
    Marker(MarkerId),
}

#[derive(Debug, Clone)]
struct JointTrack {
    joint: JointId,
    first: Option<(f64, f64)>,
    /// |excess|, value, time, velocity, acceleration.
    extreme: (f64, f64, f64, f64, f64),
}

#[derive(Debug, Clone)]
struct SpeedTrack {
    joint: JointId,
    /// The declared speed limit (SI).
    limit: f64,
    /// The displacement motion driving the joint: its velocity is the drive's exact
    /// derivative.
    motion: Option<usize>,
    /// Time and speed at the last step.
    last: Option<(f64, f64)>,
    first: Option<f64>,
    /// Highest speed and its time.
    peak: (f64, f64),
}

#[derive(Debug, Clone)]
struct FloorTrack {
    subject: Subject,
    first: Option<f64>,
    deepest: (f64, f64),
}

/// Watches a run; owns a scratch copy of the data to re-solve between steps.
#[derive(Debug, Clone)]
pub(crate) struct Tracker {
    scratch: MechanismData,
    snap: MechanismData,
    /// The sub-state being looked at within a coarse step (allocated once, reused).
    mid: Option<MechanismData>,
    /// In-between solves done so far, against [`crate::limits::MAX_SUBSTEP_SOLVES`].
    substep_solves: usize,
    joints: Vec<JointTrack>,
    speeds: Vec<SpeedTrack>,
    floors: Vec<FloorTrack>,
    step: f64,
}

/// Largest motion of a rotational drive (rad) within one looked-at piece of a step: a
/// step over which a drive moves more is also looked at in between.
pub const SUBSTEP_ANGLE: f64 = 0.1;

/// Largest motion of a translational drive (m) within one looked-at piece of a step.
pub const SUBSTEP_LENGTH: f64 = 0.01;

/// Most pieces a step is looked at in.
const MAX_SUBSTEPS: usize = 1024;

/// Into how many pieces the step `(t0, t1]` is looked at: the drives' travel over the
/// step (sampled at 16 points), at most [`SUBSTEP_ANGLE`] or [`SUBSTEP_LENGTH`] a piece.
pub(crate) fn substeps(mech: &Mechanism, t0: f64, t1: f64) -> usize {
    const SAMPLES: usize = 16;
    let mut pieces = 1.0f64;
    for m in &mech.motions {
        let limit = match m.freedom {
            super::element::Freedom::Rotational => SUBSTEP_ANGLE,
            super::element::Freedom::Translational => SUBSTEP_LENGTH,
        };
        let h = (t1 - t0) / SAMPLES as f64;
        let mut travel = 0.0;
        let mut last: Option<f64> = None;
        for i in 0..=SAMPLES {
            let t = t0 + h * i as f64;
            let Ok([x, v, _]) = m.function.eval(t) else {
                continue;
            };
            match m.kind {
                super::element::MotionType::Displacement => {
                    if let Some(l) = last {
                        travel += (x - l).abs();
                    }
                    last = Some(x);
                }
                // The function is the velocity (or acceleration): travel from speed.
                super::element::MotionType::Velocity => travel += x.abs() * h,
                super::element::MotionType::Acceleration => travel += v.abs() * h * h,
            }
        }
        if travel.is_finite() {
            pieces = pieces.max((travel / limit).ceil());
        }
    }
    (pieces as usize).clamp(1, MAX_SUBSTEPS)
}

/// Relative excess over a speed limit tolerated before a violation is reported.
const SPEED_TOLERANCE: f64 = 1e-9;

/// The speed of joint `j` in `data` (a magnitude; from the drive when `motion` drives it).
fn joint_speed(mech: &Mechanism, data: &MechanismData, j: JointId, motion: Option<usize>) -> f64 {
    match motion {
        Some(m) => data.drive[m][1].abs(),
        None => get_joint_rates(mech, data, j).map_or(0.0, |(v, _)| v.abs()),
    }
}

/// The speed of a displacement motion at `t` (from its function), if it evaluates.
fn drive_speed(mech: &Mechanism, motion: usize, t: f64) -> Option<f64> {
    mech.motions[motion]
        .function
        .eval(t)
        .ok()
        .map(|[_, v, _]| v.abs())
        .filter(|v| v.is_finite())
}

fn copy_state(dst: &mut MechanismData, src: &MechanismData) {
    dst.time = src.time;
    dst.level = src.level;
    dst.r.copy_from_slice(&src.r);
    dst.quat.copy_from_slice(&src.quat);
    dst.rot.copy_from_slice(&src.rot);
    dst.v.copy_from_slice(&src.v);
    dst.w.copy_from_slice(&src.w);
    dst.a.copy_from_slice(&src.a);
    dst.alpha.copy_from_slice(&src.alpha);
    dst.drive.copy_from_slice(&src.drive);
    dst.base.copy_from_slice(&src.base);
    dst.disp.copy_from_slice(&src.disp);
    dst.quat_stale = src.quat_stale;
    // The LU (if any) is kept: a Jacobian from within the same step, good as a chord.
}

fn lowest(mech: &Mechanism, data: &MechanismData, s: Subject) -> f64 {
    match s {
        Subject::Marker(m) => {
            // Only the height: the third row of world_from_part applied to the origin.
            let mk = &mech.markers[m.0];
            let p = mk.part.0;
            data.r[p].z
                + data.rot[p]
                    .row(2)
                    .dot(&mk.part_from_marker.translation.transpose())
        }
        Subject::Part(p) => {
            let part = &mech.parts[p.0];
            let d = get_part_pose(data, p).compose(&part.declared_pose().inverse());
            part.geometry
                .as_ref()
                .map_or(f64::INFINITY, |g| g.transformed(&d).lowest_z())
        }
    }
}

/// The drive's peak speed near the highest sample `(peak, peak_time)`, by golden-section
/// search within one step of it (never below the sample).
fn drive_peak(mech: &Mechanism, m: usize, sample: (f64, f64), step: f64, t_end: f64) -> (f64, f64) {
    let (peak, peak_time) = sample;
    let lo = (peak_time - step).max(0.0);
    let hi = (peak_time + step).min(t_end);
    let f = |t: f64| drive_speed(mech, m, t).unwrap_or(0.0);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (lo, hi);
    for _ in 0..80 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if f(c) > f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let t = 0.5 * (a + b);
    if f(t) > peak {
        (f(t), t)
    } else {
        (peak, peak_time)
    }
}

impl Tracker {
    /// Starts watching a run whose data has just been assembled.
    pub(crate) fn new(mech: &Mechanism, data: &MechanismData) -> Self {
        let joints = (0..mech.joints.len())
            .filter(|&k| {
                let j = &mech.joints[k];
                j.freedom.is_some() && (j.limits[0].is_finite() || j.limits[1].is_finite())
            })
            .map(|k| JointTrack {
                joint: JointId(k),
                first: None,
                extreme: (0.0, 0.0, 0.0, 0.0, 0.0),
            })
            .collect();
        let speeds = match mech.robot.as_ref() {
            None => Vec::new(),
            Some(robot) => (0..mech.joints.len())
                .filter_map(|k| {
                    let j = &mech.joints[k];
                    j.freedom?;
                    let limit = robot.joints()[robot.joint_index(&j.name)?].max_velocity()?;
                    let motion = mech.motion_of(JointId(k)).map(|m| m.0).filter(|&m| {
                        mech.motions[m].kind == super::element::MotionType::Displacement
                    });
                    Some(SpeedTrack {
                        joint: JointId(k),
                        limit,
                        motion,
                        last: None,
                        first: None,
                        peak: (0.0, 0.0),
                    })
                })
                .collect(),
        };
        let mut floors = Vec::new();
        if mech.floor.is_some() {
            for p in 1..mech.parts.len() {
                if mech.parts[p].geometry.is_some() {
                    floors.push(FloorTrack {
                        subject: Subject::Part(PartId(p)),
                        first: None,
                        deepest: (0.0, 0.0),
                    });
                }
            }
            for (k, m) in mech.markers.iter().enumerate() {
                if m.part != PartId::GROUND {
                    floors.push(FloorTrack {
                        subject: Subject::Marker(MarkerId(k)),
                        first: None,
                        deepest: (0.0, 0.0),
                    });
                }
            }
        }
        Self {
            scratch: data.clone(),
            snap: data.clone(),
            mid: None,
            substep_solves: 0,
            joints,
            speeds,
            floors,
            step: 0.0,
        }
    }

    /// Remembers the state of the last step (call before advancing `data`).
    pub(crate) fn snapshot(&mut self, data: &MechanismData) {
        copy_state(&mut self.snap, data);
    }

    /// Finds the first time in `(snap.time, t1]` where `g` turns positive.
    fn crossing<G>(
        &mut self,
        mech: &Mechanism,
        t1: f64,
        opts: &SolverOptions,
        g: G,
    ) -> Result<f64, MbdError>
    where
        G: Fn(&Mechanism, &MechanismData) -> f64,
    {
        let t0 = self.snap.time;
        let eval = |t: f64, this: &mut Self| -> Result<f64, MbdError> {
            copy_state(&mut this.scratch, &this.snap);
            // The recursive solver leaves only rotation matrices; Newton needs quaternions.
            this.scratch.sync_quaternions();
            // From the last step's state: over a coarse step Newton may need to get
            // there in sub-steps (continuation), as the run itself does.
            position_in_steps(mech, &mut this.scratch, t, opts, 0)?;
            Ok(g(mech, &this.scratch))
        };
        let (mut a, mut b) = (t0, t1);
        let mut fa = eval(a, self)?;
        let mut fb = eval(b, self)?;
        if !(fa <= 0.0 && fb > 0.0) {
            return Ok(t1);
        }
        let mut side = 0;
        for _ in 0..200 {
            let mut c = (a * fb - b * fa) / (fb - fa);
            if !(c > a && c < b) {
                c = 0.5 * (a + b);
            }
            let fc = eval(c, self)?;
            if fc > 0.0 {
                b = c;
                fb = fc;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            } else {
                a = c;
                fa = fc;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            }
            if b - a <= 1e-13 * (1.0 + b.abs()) || fc == 0.0 {
                break;
            }
        }
        Ok(b)
    }

    /// Looks at step `k` (data solved through forces at its time).
    ///
    /// A coarse step (the drives move more than [`SUBSTEP_ANGLE`] or [`SUBSTEP_LENGTH`]
    /// within it) is also looked at in between, at positions re-solved from the last
    /// step, so that a limit or the floor passed and left again within the step is not
    /// missed.
    pub(crate) fn check(
        &mut self,
        mech: &Mechanism,
        data: &MechanismData,
        k: usize,
        opts: &SolverOptions,
    ) -> Result<(), MbdError> {
        let t = data.time;
        if k > 0 {
            let t0 = self.snap.time;
            let m = substeps(mech, t0, t);
            self.step = (t - t0) / m as f64;
            if m > 1 {
                self.substep_solves += m - 1;
                let max = crate::limits::MAX_SUBSTEP_SOLVES;
                if self.substep_solves > max {
                    return Err(MbdError::Options(format!(
                        "the joint-limit and floor checks of this run need more than {max} in-between solves, the limit (see the README's Limits section): at t = {t} s the drives move {m} times 0.1 rad or 10 mm within one step; use more steps or a shorter end time"
                    )));
                }
                // `mid` is solved from `snap` (the sub-state before it) and looked at;
                // then it becomes `snap` and the old one the buffer of the next.
                let mut mid = self.mid.take().unwrap_or_else(|| self.snap.clone());
                for j in 1..m {
                    let tj = t0 + (t - t0) * j as f64 / m as f64;
                    copy_state(&mut mid, &self.snap);
                    mid.sync_quaternions();
                    position_in_steps(mech, &mut mid, tj, opts, 0)?;
                    self.check_state(mech, &mid, false, false, opts)?;
                    std::mem::swap(&mut self.snap, &mut mid);
                }
                self.mid = Some(mid);
                // The last piece, (t_(m-1), t], is looked at below.
            }
        }
        self.check_state(mech, data, k == 0, true, opts)
    }

    /// Looks at one state: `first` for the first step (nothing before it), `rates` when
    /// velocities are solved in `data` (a step, not a position-only sub-step).
    fn check_state(
        &mut self,
        mech: &Mechanism,
        data: &MechanismData,
        first: bool,
        rates: bool,
        opts: &SolverOptions,
    ) -> Result<(), MbdError> {
        let k = usize::from(!first);
        self.check_joint_limits(mech, data, k, rates, opts)?;
        self.check_speeds(mech, data, rates);
        self.check_floor(mech, data, k, opts)
    }

    /// Joint limits at this state: the first crossing (root-found between steps) and the
    /// most extreme displacement of each joint.
    fn check_joint_limits(
        &mut self,
        mech: &Mechanism,
        data: &MechanismData,
        k: usize,
        rates: bool,
        opts: &SolverOptions,
    ) -> Result<(), MbdError> {
        let t = data.time;
        for idx in 0..self.joints.len() {
            let jid = self.joints[idx].joint;
            let [lo, hi] = mech.joints[jid.0].limits;
            let x = data.disp[jid.0];
            let excess = if x > hi {
                x - hi
            } else if x < lo {
                lo - x
            } else {
                0.0
            };
            if excess <= LIMIT_TOLERANCE {
                continue;
            }
            if self.joints[idx].first.is_none() {
                let limit = if x > hi { hi } else { lo };
                let time = if k == 0 {
                    t
                } else {
                    let sign = if x > hi { 1.0 } else { -1.0 };
                    self.crossing(mech, t, opts, move |_, d| {
                        sign * (d.disp[jid.0] - limit) - LIMIT_TOLERANCE
                    })?
                };
                self.joints[idx].first = Some((time, limit));
            }
            if excess > self.joints[idx].extreme.0 {
                let (v, a) = if rates {
                    get_joint_rates(mech, data, jid).unwrap_or((0.0, 0.0))
                } else {
                    (0.0, 0.0)
                };
                self.joints[idx].extreme = (excess, x, t, v, a);
            }
        }
        Ok(())
    }

    /// Joint speeds at this state against `max_velocity`: the first crossing (by
    /// bisection on a drive's own speed, else linear between steps) and the peak.
    fn check_speeds(&mut self, mech: &Mechanism, data: &MechanismData, rates: bool) {
        let t = data.time;
        for track in &mut self.speeds {
            if !rates && track.motion.is_none() {
                continue;
            }
            let speed = joint_speed(mech, data, track.joint, track.motion);
            let limit = track.limit * (1.0 + SPEED_TOLERANCE);
            if speed > limit && track.first.is_none() {
                track.first = Some(match (track.last, track.motion) {
                    (None, _) => t,
                    (Some((t0, _)), Some(m)) => {
                        // Bisection on the drive's own speed: exact.
                        let (mut a, mut b) = (t0, t);
                        for _ in 0..100 {
                            let c = 0.5 * (a + b);
                            if drive_speed(mech, m, c).is_some_and(|v| v > limit) {
                                b = c;
                            } else {
                                a = c;
                            }
                            if b - a <= 1e-13 * (1.0 + b.abs()) {
                                break;
                            }
                        }
                        b
                    }
                    (Some((t0, s0)), None) if speed > s0 => {
                        t0 + (t - t0) * (limit - s0) / (speed - s0)
                    }
                    (Some(_), None) => t,
                });
            }
            if speed > track.peak.0 {
                track.peak = (speed, t);
            }
            track.last = Some((t, speed));
        }
    }

    /// Floor clearance at this state: the first time below the floor (root-found
    /// between steps) and the deepest point of each part and marker.
    fn check_floor(
        &mut self,
        mech: &Mechanism,
        data: &MechanismData,
        k: usize,
        opts: &SolverOptions,
    ) -> Result<(), MbdError> {
        let t = data.time;
        if let Some(floor) = mech.floor {
            for idx in 0..self.floors.len() {
                let s = self.floors[idx].subject;
                let depth = floor - lowest(mech, data, s);
                if depth <= FLOOR_TOLERANCE {
                    continue;
                }
                if self.floors[idx].first.is_none() {
                    let time = if k == 0 {
                        t
                    } else {
                        self.crossing(mech, t, opts, move |m, d| {
                            floor - lowest(m, d, s) - FLOOR_TOLERANCE
                        })?
                    };
                    self.floors[idx].first = Some(time);
                }
                if depth > self.floors[idx].deepest.0 {
                    self.floors[idx].deepest = (depth, t);
                }
            }
        }
        Ok(())
    }

    /// The violations found, by first time. A joint's extreme is refined by a
    /// quadratic through the sample nearest to it.
    pub(crate) fn finish(self, mech: &Mechanism) -> Vec<Violation> {
        let mut out = Vec::new();
        for j in &self.joints {
            let Some((time, limit)) = j.first else {
                continue;
            };
            let (_, x, t, v, a) = j.extreme;
            let (mut extreme, mut extreme_time) = (x, t);
            if a != 0.0 {
                let tau = -v / a;
                if tau.abs() <= self.step {
                    extreme = x + v * tau + 0.5 * a * tau * tau;
                    extreme_time = t + tau;
                }
            }
            out.push(Violation::JointLimit {
                joint: mech.joints[j.joint.0].name.clone(),
                time,
                limit,
                extreme,
                extreme_time,
            });
        }
        for sp in &self.speeds {
            let Some(time) = sp.first else { continue };
            let (mut peak, mut peak_time) = sp.peak;
            if let (Some(m), Some((t_end, _))) = (sp.motion, sp.last) {
                (peak, peak_time) = drive_peak(mech, m, (peak, peak_time), self.step, t_end);
            }
            out.push(Violation::Speed {
                joint: mech.joints[sp.joint.0].name.clone(),
                time,
                limit: sp.limit,
                peak,
                peak_time,
            });
        }
        for f in &self.floors {
            let Some(time) = f.first else { continue };
            let (subject, name, part) = match f.subject {
                Subject::Part(p) => (
                    FloorSubject::Part,
                    mech.parts[p.0].name.clone(),
                    mech.parts[p.0].name.clone(),
                ),
                Subject::Marker(m) => {
                    let mk = &mech.markers[m.0];
                    (
                        FloorSubject::Marker,
                        mk.name.clone(),
                        mech.parts[mk.part.0].name.clone(),
                    )
                }
            };
            out.push(Violation::Floor {
                subject,
                name,
                part,
                time,
                depth: f.deepest.0,
                deepest_time: f.deepest.1,
            });
        }
        out.sort_by(|a, b| a.time().total_cmp(&b.time()));
        out
    }
}
