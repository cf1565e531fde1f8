//! The platform stops with their obstacles, and the stop each fruit is picked from:
//! feasibility is decided per fruit in parallel ([`super::grasp`]), each fruit going to
//! the first stop (in platform order) from which some grasp works.
use nalgebra::Vector3;
use rayon::prelude::*;

use super::collision::World;
use super::grasp::{GraspOption, GraspQuery, Unpicked, grasp_options};
use super::scenario::objects::{Obstacle, Stem};
use super::task::PickTask;
use super::timeline::StopPlacement;
use crate::kinematics::KinematicsData;

type V3 = Vector3<f64>;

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
                    .map(|st| Stem {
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
                .map(|b| Obstacle {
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
