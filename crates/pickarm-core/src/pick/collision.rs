//! The arm as capsules against the scenario's obstacles: the floor, the stems (vertical
//! cylinders) and boxes.
//!
//! The capsules run between consecutive frame origins of the arm's forward kinematics
//! (the D-H frames, which lie on the joint axes) and from the last one to the gripper
//! centre, all with one radius. Near the fruit being picked the gripper is meant to touch
//! the plant: the last `gripper_clearance` of the last capsule is not checked against
//! stems. Self-collision is not checked.
use nalgebra::Vector3;

use super::scenario::objects::{Obstacle, Stem};
use crate::kinematics::{KinematicsData, compute_forward_kinematics, get_frame, get_gripper_pose};
use crate::model::Model;

type V3 = Vector3<f64>;

/// What an arm hit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Struck {
    /// The floor.
    Floor,
    /// Stem of plant k (0-based).
    Stem(usize),
    /// A box, by name.
    Box(String),
}

impl std::fmt::Display for Struck {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Struck::Floor => f.write_str("the floor"),
            Struck::Stem(k) => write!(f, "the stem of plant {}", k + 1),
            Struck::Box(n) => write!(f, "{n}"),
        }
    }
}

/// A collision: the obstacle, the arm's link whose capsule touches it, and how deep.
#[derive(Debug, Clone, PartialEq)]
pub struct Hit {
    /// What was hit.
    pub obstacle: Struck,
    /// The body whose capsule touches it (the model's body name).
    pub link: String,
    /// Penetration of the capsule into the obstacle (m): the capsule radius plus the
    /// obstacle's minus their distance (for the floor, how far below it the capsule
    /// reaches).
    pub depth: f64,
}

impl Hit {
    /// `the stem of plant 3 (link `forearm_link`, 12.3 mm deep)`, the depth in `unit`.
    pub fn describe(&self, unit: crate::model::LengthUnit) -> String {
        format!(
            "{} (link `{}`, {} deep)",
            self.obstacle,
            self.link,
            unit.format(self.depth)
        )
    }
}

impl std::fmt::Display for Hit {
    /// The obstacle, link and depth in metres.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.describe(crate::model::LengthUnit::Metre))
    }
}

/// The obstacles of a scenario around one platform stop, in the robot's world, with the
/// arm's capsule radius.
#[derive(Debug, Clone)]
pub struct World {
    /// Capsule radius (m).
    pub radius: f64,
    /// Gripper end length not checked against the fruit's own stem (m).
    pub clearance: f64,
    /// Floor height, when checked.
    pub floor: Option<f64>,
    /// Stems within the arm's reach, with their plant index, sorted by x.
    stems: Vec<(usize, Stem)>,
    max_stem_radius: f64,
    /// Boxes.
    pub boxes: Vec<Obstacle>,
}

impl World {
    /// The obstacles an arm of reach `reach` based at `base` can touch: stems farther
    /// than `reach` plus the radii from the base's vertical axis are left out (plant
    /// `k` is `stems[k]`).
    pub fn new(
        radius: f64,
        clearance: f64,
        floor: Option<f64>,
        stems: &[Stem],
        boxes: Vec<Obstacle>,
        base: &V3,
        reach: f64,
    ) -> Self {
        let mut near: Vec<(usize, Stem)> = stems
            .iter()
            .enumerate()
            .filter(|(_, s)| (s.base.xy() - base.xy()).norm() <= reach + radius + s.radius)
            .map(|(k, s)| (k, *s))
            .collect();
        near.sort_by(|a, b| a.1.base.x.total_cmp(&b.1.base.x));
        Self {
            radius,
            clearance,
            floor,
            max_stem_radius: near.iter().map(|(_, s)| s.radius).fold(0.0, f64::max),
            stems: near,
            boxes,
        }
    }
}

/// Closest distance between segments `p0 p1` and `q0 q1` (Ericson, Real-Time Collision
/// Detection, 5.1.9).
pub fn segment_distance(p0: &V3, p1: &V3, q0: &V3, q1: &V3) -> f64 {
    let d1 = p1 - p0;
    let d2 = q1 - q0;
    let r = p0 - q0;
    let a = d1.dot(&d1);
    let e = d2.dot(&d2);
    let f = d2.dot(&r);
    let (s, t);
    if a <= 1e-18 && e <= 1e-18 {
        return r.norm();
    }
    if a <= 1e-18 {
        s = 0.0;
        t = (f / e).clamp(0.0, 1.0);
    } else {
        let c = d1.dot(&r);
        if e <= 1e-18 {
            t = 0.0;
            s = (-c / a).clamp(0.0, 1.0);
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s0 = if denom > 1e-18 {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t0 = (b * s0 + f) / e;
            if t0 < 0.0 {
                t0 = 0.0;
                s0 = (-c / a).clamp(0.0, 1.0);
            } else if t0 > 1.0 {
                t0 = 1.0;
                s0 = ((b - c) / a).clamp(0.0, 1.0);
            }
            s = s0;
            t = t0;
        }
    }
    ((p0 + d1 * s) - (q0 + d2 * t)).norm()
}

/// Distance from a point to an axis-aligned box (0 inside).
fn point_box(p: &V3, center: &V3, half: &V3) -> f64 {
    let d = (p - center).abs() - half;
    V3::new(d.x.max(0.0), d.y.max(0.0), d.z.max(0.0)).norm()
}

/// Distance from a segment to an axis-aligned box: the distance is convex along the
/// segment, so a golden-section search finds its minimum.
fn segment_box(a: &V3, b: &V3, center: &V3, half: &V3) -> f64 {
    let f = |t: f64| point_box(&(a + (b - a) * t), center, half);
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let g = 0.618_033_988_749_895;
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..40 {
        if f1 < f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        }
    }
    f(0.0).min(f(1.0)).min(f1).min(f2)
}

/// The arm at one configuration as a chain of capsule axes: `points[..count]`, from the
/// base through the frame origins (repeated origins merged) to the gripper centre, and
/// the body each segment `k -> k + 1` belongs to.
struct CapsuleChain {
    points: [V3; 16],
    body: [usize; 16],
    count: usize,
}

impl CapsuleChain {
    /// The chain of the arm at the configuration `data` holds the kinematics of.
    fn new(model: &Model, data: &KinematicsData) -> Self {
        let n = model.dof();
        let mut points = [V3::zeros(); 16];
        // The body each capsule (from point k to k + 1) belongs to: frame i's origin
        // rides on body i (body 0 the base).
        let mut body = [0usize; 16];
        let mut count = 0;
        for i in 0..=n.min(14) {
            let p = get_frame(data, i).translation;
            if count == 0 || (p - points[count - 1]).norm() > 1e-9 {
                points[count] = p;
                body[count] = i;
                count += 1;
            } else {
                body[count - 1] = i;
            }
        }
        let g = get_gripper_pose(data).translation;
        if (g - points[count - 1]).norm() > 1e-9 {
            points[count] = g;
            body[count] = n;
            count += 1;
        }
        Self {
            points,
            body,
            count,
        }
    }

    /// The model's name of the body segment `seg` belongs to.
    fn link(&self, model: &Model, seg: usize) -> String {
        model
            .bodies()
            .get(self.body[seg])
            .map_or_else(|| format!("link {}", self.body[seg]), |b| b.name.clone())
    }
}

impl World {
    /// The first obstacle the arm at `q` touches, if any. `own_plants`: the plants of the
    /// fruit being picked (or moved between), whose stems the gripper end may touch.
    pub fn check(
        &self,
        model: &Model,
        data: &mut KinematicsData,
        q: &[f64],
        own_plants: &[usize],
    ) -> Option<Hit> {
        compute_forward_kinematics(model, data, q);
        let chain = CapsuleChain::new(model, data);
        let pts = &chain.points;
        let count = chain.count;
        let r = self.radius;
        if let Some(floor) = self.floor {
            // The first frame is the base: the pedestal stands on the floor.
            if let Some(k) = (1..count).find(|&k| pts[k].z - r < floor) {
                return Some(Hit {
                    obstacle: Struck::Floor,
                    link: chain.link(model, k - 1),
                    depth: floor - (pts[k].z - r),
                });
            }
        }
        for seg in 0..count.saturating_sub(1) {
            let (a, b) = (pts[seg], pts[seg + 1]);
            let last = seg + 2 == count;
            let touch = self
                .box_touched(&a, &b)
                .or_else(|| self.stem_touched(&a, &b, last, own_plants));
            if let Some((obstacle, depth)) = touch {
                return Some(Hit {
                    obstacle,
                    link: chain.link(model, seg),
                    depth,
                });
            }
        }
        None
    }

    /// The first box the capsule on `a b` touches, and how deep. The gap between the
    /// segment's bounding box and the box bounds the distance from below: at least the
    /// radius, and the capsule cannot touch (most pairs stop there).
    fn box_touched(&self, a: &V3, b: &V3) -> Option<(Struck, f64)> {
        let r = self.radius;
        self.boxes.iter().find_map(|bx| {
            let half = bx.size / 2.0;
            // A box turned against the arm's axes: the segment in the box's frame.
            let (a, b, center) = match &bx.axes {
                None => (*a, *b, bx.center),
                Some(axes) => (
                    axes.transpose() * (a - bx.center),
                    axes.transpose() * (b - bx.center),
                    V3::zeros(),
                ),
            };
            let (lo, hi) = (a.inf(&b), a.sup(&b));
            let gap = (center - half - hi)
                .sup(&(lo - center - half))
                .sup(&V3::zeros());
            if gap.norm_squared() >= r * r {
                return None;
            }
            let d = segment_box(&a, &b, &center, &half);
            (d < r).then(|| (Struck::Box(bx.name.clone()), r - d))
        })
    }

    /// The first stem the capsule on `a b` touches, and how deep; `last`: the capsule
    /// ends at the gripper centre.
    fn stem_touched(
        &self,
        a: &V3,
        b: &V3,
        last: bool,
        own_plants: &[usize],
    ) -> Option<(Struck, f64)> {
        let (a, b) = (*a, *b);
        let r = self.radius;
        // The gripper end may touch its own plant: that stem sees the last capsule
        // shortened by the clearance (or not at all when it is shorter).
        let shortened = if last {
            let d = b - a;
            let len = d.norm();
            (len > self.clearance).then(|| a + d * ((len - self.clearance) / len))
        } else {
            Some(b)
        };
        // Only stems whose x lies within the capsule's reach (sorted by x).
        let margin = r + self.max_stem_radius;
        let (x0, x1) = (a.x.min(b.x) - margin, a.x.max(b.x) + margin);
        let first = self.stems.partition_point(|(_, s)| s.base.x < x0);
        for (k, s) in self.stems[first..]
            .iter()
            .take_while(|(_, s)| s.base.x <= x1)
        {
            let k = *k;
            let b = if own_plants.contains(&k) {
                match shortened {
                    Some(end) => end,
                    None => continue,
                }
            } else {
                b
            };
            // Quick reject by horizontal distance.
            let m = r + s.radius;
            if s.base.y < a.y.min(b.y) - m
                || s.base.y > a.y.max(b.y) + m
                || s.base.x < a.x.min(b.x) - m
                || s.base.x > a.x.max(b.x) + m
            {
                continue;
            }
            let d = segment_distance(&a, &b, &s.base, &s.top());
            if d < r + s.radius {
                return Some((Struck::Stem(k), r + s.radius - d));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_distances_against_hand_cases() {
        let z = V3::zeros();
        // Parallel segments 1 apart.
        assert!(
            (segment_distance(&z, &V3::x(), &V3::y(), &(V3::x() + V3::y())) - 1.0).abs() < 1e-15
        );
        // Crossing skew segments 2 apart in z.
        let d = segment_distance(
            &V3::new(-1.0, 0.0, 0.0),
            &V3::new(1.0, 0.0, 0.0),
            &V3::new(0.0, -1.0, 2.0),
            &V3::new(0.0, 1.0, 2.0),
        );
        assert!((d - 2.0).abs() < 1e-15);
        // Endpoint to endpoint.
        let d = segment_distance(
            &z,
            &V3::x(),
            &V3::new(3.0, 4.0, 0.0),
            &V3::new(3.0, 5.0, 0.0),
        );
        assert!((d - (4.0f64 + 16.0).sqrt()).abs() < 1e-12);
        // Segment through a box: 0; beside it: the gap.
        let (c, h) = (V3::zeros(), V3::repeat(0.5));
        assert!(segment_box(&V3::new(-2.0, 0.0, 0.0), &V3::new(2.0, 0.0, 0.0), &c, &h) < 1e-12);
        let d = segment_box(&V3::new(-2.0, 1.5, 0.0), &V3::new(2.0, 1.5, 0.0), &c, &h);
        assert!((d - 1.0).abs() < 1e-9);
    }

    /// A box given in the scenario's world axes under a base turned 90 deg is, in the
    /// arm's world, the box with its x and y edges swapped: the same touches and depths.
    #[test]
    fn a_box_turned_with_the_base_is_its_rotated_box() {
        let turn = nalgebra::Rotation3::from_axis_angle(&V3::z_axis(), 0.5 * std::f64::consts::PI);
        let world = |axes: Option<nalgebra::Matrix3<f64>>, size: V3| World {
            radius: 0.03,
            clearance: 0.0,
            floor: None,
            stems: Vec::new(),
            max_stem_radius: 0.0,
            boxes: vec![Obstacle {
                name: "b".into(),
                center: V3::new(0.4, 0.1, 0.5),
                size,
                axes,
            }],
        };
        let turned = world(Some(*turn.matrix()), V3::new(1.0, 0.2, 0.6));
        let swapped = world(None, V3::new(0.2, 1.0, 0.6));
        let mut rng = crate::rng::SplitMix64::new(5);
        let mut touches = 0;
        for _ in 0..2000 {
            let mut p = || {
                V3::new(
                    rng.uniform(-0.5, 1.2),
                    rng.uniform(-0.8, 1.0),
                    rng.uniform(0.0, 1.0),
                )
            };
            let (a, b) = (p(), p());
            let (x, y) = (turned.box_touched(&a, &b), swapped.box_touched(&a, &b));
            assert_eq!(x.is_some(), y.is_some(), "{a} {b}");
            if let (Some(x), Some(y)) = (x, y) {
                assert!((x.1 - y.1).abs() < 1e-9, "{} vs {}", x.1, y.1);
                touches += 1;
            }
        }
        assert!(touches > 100, "{touches}");
    }
}
