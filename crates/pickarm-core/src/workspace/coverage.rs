//! Coverage of a required zone: the fraction of its check points the gripper reaches
//! with the required approach inside the joint limits, and why the others fail.
use nalgebra::Vector3;
use rayon::prelude::*;

use super::reach::{Approach, ApproachRequirement, ReachChecker, Reachability, UnreachableReason};
use super::section::SectionFrame;
use super::zone::{Zone, ZoneShape};
use crate::kinematics::KinematicsData;
use crate::model::Model;

/// One check point of a zone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckPoint {
    /// World position (m).
    pub position: Vector3<f64>,
    /// Coordinates in the zone's own terms: `(r, z, 0)` for a rectangle, world `(x, y, z)` otherwise (m).
    pub zone_coordinates: Vector3<f64>,
    /// A per-point approach override (world).
    pub approach: Option<Vector3<f64>>,
}

/// The unreachable check points of one reason, summarised.
#[derive(Debug, Clone, PartialEq)]
pub struct UncoveredPart {
    /// Why.
    pub reason: UnreachableReason,
    /// How many check points.
    pub count: usize,
    /// Smallest zone coordinates among them (m).
    pub min: Vector3<f64>,
    /// Largest zone coordinates among them (m).
    pub max: Vector3<f64>,
}

/// A listed zone point the arm does not reach.
#[derive(Debug, Clone, PartialEq)]
pub struct UnreachedPoint {
    /// The point's id (its `id` cell or data row number).
    pub id: String,
    /// World position (m).
    pub position: Vector3<f64>,
    /// Why.
    pub reason: UnreachableReason,
}

/// The coverage of a zone.
#[derive(Debug, Clone, PartialEq)]
pub struct CoverageReport {
    /// Check points.
    pub points: usize,
    /// Check points reached.
    pub covered: usize,
    /// `covered / points`.
    pub fraction: f64,
    /// The unreachable parts, one per reason, by decreasing count.
    pub uncovered: Vec<UncoveredPart>,
    /// Every unreachable check point with its reason.
    pub failures: Vec<(CheckPoint, UnreachableReason)>,
    /// For a zone of listed points, each unreached point by id, in file order (a
    /// fruit file's ids, so coverage and `pick` can be compared fruit by fruit).
    pub unreached_points: Vec<UnreachedPoint>,
    /// Grid step of the check (m; 0 for listed points).
    pub spacing: f64,
    /// Whether the closed form decided (exact per point) or the numeric IK.
    pub analytic: bool,
}

fn linspace(a: f64, b: f64, step: f64) -> Vec<f64> {
    let n = ((b - a) / step - 1e-9).ceil().max(0.0) as usize;
    if n == 0 {
        return vec![a];
    }
    (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect()
}

/// The check points of `zone` for `model`: a grid at `zone.spacing` including edges and
/// corners (a rectangle lies in the canonical section plane of [`SectionFrame`]), or
/// the listed points.
pub fn zone_check_points(model: &Model, zone: &Zone) -> Vec<CheckPoint> {
    let frame = SectionFrame::of_model(model);
    match &zone.shape {
        ZoneShape::Rectangle { r, z } => {
            let rs = linspace(r[0], r[1], zone.spacing);
            let zs = linspace(z[0], z[1], zone.spacing);
            let mut out = Vec::with_capacity(rs.len() * zs.len());
            for &zz in &zs {
                for &rr in &rs {
                    out.push(CheckPoint {
                        position: frame.world_point(rr, zz),
                        zone_coordinates: Vector3::new(rr, zz, 0.0),
                        approach: None,
                    });
                }
            }
            out
        }
        ZoneShape::Box { min, max } => {
            let axes: Vec<Vec<f64>> = (0..3)
                .map(|k| linspace(min[k], max[k], zone.spacing))
                .collect();
            let mut out = Vec::new();
            for &z in &axes[2] {
                for &y in &axes[1] {
                    for &x in &axes[0] {
                        let p = Vector3::new(x, y, z);
                        out.push(CheckPoint {
                            position: p,
                            zone_coordinates: p,
                            approach: None,
                        });
                    }
                }
            }
            out
        }
        ZoneShape::Points(points) => points
            .iter()
            .map(|p| CheckPoint {
                position: p.position,
                zone_coordinates: p.position,
                approach: p.approach,
            })
            .collect(),
    }
}

/// The approach requirement of `zone` in world terms for `model` (a rectangle's vector
/// is converted from section components).
pub fn zone_requirement(model: &Model, zone: &Zone) -> ApproachRequirement {
    let approach = match (&zone.shape, zone.approach) {
        (ZoneShape::Rectangle { .. }, Approach::Vector(v)) => {
            Approach::Vector(SectionFrame::of_model(model).world_vector(v.x, v.y, v.z))
        }
        (_, a) => a,
    };
    ApproachRequirement {
        approach,
        tolerance: zone.tolerance,
    }
}

/// Checks every point of `zone` (in parallel) and reports the coverage.
pub fn compute_coverage(model: &Model, zone: &Zone) -> CoverageReport {
    let points = zone_check_points(model, zone);
    let checker = ReachChecker::new(model, zone_requirement(model, zone));
    let results: Vec<Reachability> = points
        .par_iter()
        .map_init(
            || KinematicsData::new(model),
            |data, p| checker.check(data, p.position, p.approach, false),
        )
        .collect();
    let mut failures = Vec::new();
    for (p, r) in points.iter().zip(&results) {
        if let Reachability::Unreachable(reason) = r {
            failures.push((*p, *reason));
        }
    }
    let mut uncovered: Vec<UncoveredPart> = Vec::new();
    for (p, reason) in &failures {
        let c = p.zone_coordinates;
        match uncovered.iter_mut().find(|u| u.reason == *reason) {
            Some(u) => {
                u.count += 1;
                u.min = u.min.inf(&c);
                u.max = u.max.sup(&c);
            }
            None => uncovered.push(UncoveredPart {
                reason: *reason,
                count: 1,
                min: c,
                max: c,
            }),
        }
    }
    uncovered.sort_by(|a, b| b.count.cmp(&a.count).then(a.reason.cmp(&b.reason)));
    let unreached_points = match &zone.shape {
        ZoneShape::Points(listed) => listed
            .iter()
            .zip(&results)
            .filter_map(|(p, r)| match r {
                Reachability::Unreachable(reason) => Some(UnreachedPoint {
                    id: p.id.clone(),
                    position: p.position,
                    reason: *reason,
                }),
                _ => None,
            })
            .collect(),
        _ => Vec::new(),
    };
    let covered = points.len() - failures.len();
    CoverageReport {
        points: points.len(),
        covered,
        fraction: if points.is_empty() {
            1.0
        } else {
            covered as f64 / points.len() as f64
        },
        uncovered,
        failures,
        unreached_points,
        spacing: if matches!(zone.shape, ZoneShape::Points(_)) {
            0.0
        } else {
            zone.spacing
        },
        analytic: checker.is_analytic(),
    }
}

/// The covered fraction of `zone` only (no reasons; stops at nothing, but skips the
/// failure classification of [`compute_coverage`], which is what costs on failures).
pub fn coverage_fraction(model: &Model, zone: &Zone) -> f64 {
    let points = zone_check_points(model, zone);
    if points.is_empty() {
        return 1.0;
    }
    let checker = ReachChecker::new(model, zone_requirement(model, zone));
    let covered: usize = points
        .par_iter()
        .map_init(
            || KinematicsData::new(model),
            |data, p| usize::from(checker.reaches(data, p.position, p.approach)),
        )
        .sum();
    covered as f64 / points.len() as f64
}
