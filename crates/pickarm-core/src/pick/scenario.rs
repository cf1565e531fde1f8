//! Scenario files: the arm, the fruit (a CSV or a seeded greenhouse row), the approach,
//! fixed times, the bin, home, obstacles, the pick order and platform stops. TOML with
//! declared `[units]`, parsed with spans so every error names file, line and column,
//! converted to SI once here.
use std::path::{Path, PathBuf};

use nalgebra::Vector3;
use serde::Deserialize;
use toml::Spanned;

use crate::model::{
    AngleUnit, LengthUnit, Locator, ModelError, SourcePos, UnitsSpec, read_model_text,
};
use crate::spatial::Pose;

type V3 = Vector3<f64>;

// ---------------------------------------------------------------------------------
// The file as written.

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioSpec {
    name: Spanned<String>,
    model: Spanned<String>,
    #[serde(default)]
    tip: Option<Spanned<String>>,
    #[serde(default)]
    base_link: Option<Spanned<String>>,
    #[serde(default)]
    order: Option<Spanned<String>>,
    #[serde(default)]
    seed: Option<Spanned<i64>>,
    units: Spanned<UnitsSpec>,
    /// Robot base pose in the scenario's world (translation, rpy).
    #[serde(default)]
    base: Option<Spanned<FrameSpec>>,
    /// A tool frame beyond a URDF arm's tip link (translation, rpy).
    #[serde(default)]
    tool: Option<Spanned<FrameSpec>>,
    fruits: Spanned<FruitsSpec>,
    #[serde(default)]
    approach: Option<Spanned<ApproachSpec>>,
    #[serde(default)]
    times: Option<Spanned<TimesSpec>>,
    home: Spanned<JointsSpec>,
    drop: Spanned<DropSpec>,
    #[serde(default)]
    obstacles: Option<Spanned<ObstaclesSpec>>,
    #[serde(default)]
    platform: Option<Spanned<PlatformSpec>>,
    #[serde(default)]
    limits: Option<Spanned<LimitsSpec>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct FrameSpec {
    #[serde(default)]
    translation: Option<Spanned<Vec<f64>>>,
    #[serde(default)]
    rpy: Option<Spanned<Vec<f64>>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct FruitsSpec {
    #[serde(default)]
    file: Option<Spanned<String>>,
    #[serde(default)]
    row: Option<Spanned<RowSpec>>,
    /// Fruit radius (length unit), for drawing and the gripper's clearance.
    #[serde(default)]
    radius: Option<Spanned<f64>>,
    /// The crop (`eggplant`, `apple`, ...): the fruit's drawing colour.
    #[serde(default)]
    crop: Option<Spanned<String>>,
    /// A drawing colour `#rrggbb` overriding the crop's.
    #[serde(default)]
    color: Option<Spanned<String>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RowSpec {
    /// Distance of the plant row from the world origin along y (length unit).
    pub(crate) y: Spanned<f64>,
    /// First and last plant along x (length unit).
    pub(crate) x: Spanned<Vec<f64>>,
    /// Plant spacing along the row (length unit).
    pub(crate) spacing: Spanned<f64>,
    /// Stem height and radius (length unit).
    pub(crate) stem_height: Spanned<f64>,
    #[serde(default)]
    pub(crate) stem_radius: Option<Spanned<f64>>,
    /// Fruits per plant: `[min, max]`.
    pub(crate) fruits_per_plant: Spanned<Vec<i64>>,
    /// Fruit heights: `[min, max]` (length unit).
    pub(crate) height: Spanned<Vec<f64>>,
    /// Horizontal distance of a fruit from its stem: `[min, max]` (length unit).
    pub(crate) offset: Spanned<Vec<f64>>,
    #[serde(default)]
    pub(crate) seed: Option<Spanned<i64>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
enum DirectionSpec {
    Named(String),
    Vector(Vec<f64>),
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ApproachSpec {
    #[serde(default)]
    direction: Option<Spanned<DirectionSpec>>,
    #[serde(default)]
    pre_grasp: Option<Spanned<f64>>,
    #[serde(default)]
    speed: Option<Spanned<f64>>,
    #[serde(default)]
    acceleration: Option<Spanned<f64>>,
    /// Half-angle of the cone the approach may deviate within (angle unit).
    #[serde(default)]
    tolerance: Option<Spanned<f64>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct TimesSpec {
    #[serde(default)]
    detect: Option<Spanned<f64>>,
    #[serde(default)]
    grip: Option<Spanned<f64>>,
    #[serde(default)]
    detach: Option<Spanned<f64>>,
    #[serde(default)]
    release: Option<Spanned<f64>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct JointsSpec {
    joints: Spanned<Vec<f64>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct DropSpec {
    joints: Spanned<Vec<f64>>,
    #[serde(default)]
    every: Option<Spanned<i64>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ObstaclesSpec {
    /// Height of the floor (length unit); absent: no floor check.
    #[serde(default)]
    floor: Option<Spanned<f64>>,
    /// Whether the row's stems are obstacles (default true).
    #[serde(default)]
    stems: Option<Spanned<bool>>,
    #[serde(default)]
    boxes: Vec<Spanned<BoxSpec>>,
    /// Radius of the arm links' capsules (length unit); default from the arm's size.
    #[serde(default)]
    link_radius: Option<Spanned<f64>>,
    /// Length of the gripper end (length unit) not checked against the fruit's own
    /// plant (it is meant to touch it); default 60 mm.
    #[serde(default)]
    gripper_clearance: Option<Spanned<f64>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct BoxSpec {
    center: Spanned<Vec<f64>>,
    size: Spanned<Vec<f64>>,
    #[serde(default)]
    name: Option<Spanned<String>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlatformSpec {
    /// Base positions along x where the platform stops (length unit).
    stops: Spanned<Vec<f64>>,
    /// Platform speed between stops (length unit per second).
    speed: Spanned<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct LimitsSpec {
    /// Factor on every joint's velocity limit (and acceleration, jerk below).
    #[serde(default)]
    velocity_scale: Option<Spanned<f64>>,
    #[serde(default)]
    acceleration_scale: Option<Spanned<f64>>,
    #[serde(default)]
    jerk_scale: Option<Spanned<f64>>,
    /// Per-joint overrides (unit per second, ...), in joint order.
    #[serde(default)]
    max_velocity: Option<Spanned<Vec<f64>>>,
    #[serde(default)]
    max_acceleration: Option<Spanned<Vec<f64>>>,
    #[serde(default)]
    max_jerk: Option<Spanned<Vec<f64>>>,
}

// ---------------------------------------------------------------------------------
// The checked scenario, SI.

/// How the fruit are visited.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PickOrder {
    /// As listed.
    Given,
    /// Greedy nearest neighbour by move time.
    Nearest,
    /// Nearest neighbour improved by 2-opt and or-opt on the move-time matrix; never
    /// slower than `given` or `nearest`.
    Optimized,
}

/// The approach direction rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ApproachDirection {
    /// Horizontal, away from the base's vertical axis through the fruit.
    Radial,
    /// A fixed world direction (unit).
    Fixed(V3),
}

/// One fruit to pick.
#[derive(Debug, Clone, PartialEq)]
pub struct Fruit {
    /// Identifier (CSV `id`, or `p<plant>f<k>` for a generated row).
    pub id: String,
    /// Centre, world (m).
    pub position: V3,
    /// Approach direction (unit, world) when the file gives one.
    pub approach: Option<V3>,
    /// The plant (stem index) it grows on, if known.
    pub plant: Option<usize>,
}

/// A vertical stem: an obstacle and a drawn plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stem {
    /// Foot of the stem, world (m).
    pub base: V3,
    /// Height (m).
    pub height: f64,
    /// Radius (m).
    pub radius: f64,
}

/// An axis-aligned box obstacle, world (m).
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// Name for the reasons (`box 1` when the file gives none).
    pub name: String,
    /// Centre.
    pub center: V3,
    /// Edge lengths.
    pub size: V3,
}

/// A checked scenario, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Name.
    pub name: String,
    /// The arm: built-in name or path (resolved against the scenario's folder).
    pub model: String,
    /// URDF chain selection.
    pub tip: Option<String>,
    /// URDF base link.
    pub base_link: Option<String>,
    /// A tool frame beyond a URDF arm's tip link (`tip_from_tool`, SI), from `[tool]`.
    pub tool: Option<Pose>,
    /// World -> the model's world (the robot base pose on the platform at stop 0).
    pub world_from_robot: Pose,
    /// Display units of the file.
    pub length_unit: LengthUnit,
    /// Display angle unit.
    pub angle_unit: AngleUnit,
    /// The fruit.
    pub fruits: Vec<Fruit>,
    /// Fruit radius (m).
    pub fruit_radius: f64,
    /// The crop (`[fruits] crop`, default generic).
    pub crop: super::crop::Crop,
    /// The fruit's drawing colour (sRGB): `[fruits] color`, else the crop's.
    pub fruit_color: [u8; 3],
    /// Approach rule.
    pub approach: ApproachDirection,
    /// Pre-grasp distance back along the approach (m).
    pub pre_grasp: f64,
    /// Approach speed (m/s) and acceleration (m/s^2) along the straight line.
    pub approach_speed: f64,
    /// Approach acceleration (m/s^2).
    pub approach_acceleration: f64,
    /// Cone half-angle the approach may deviate within (rad).
    pub approach_tolerance: f64,
    /// Fixed times (s): detect (per fruit), grip, detach, release.
    pub detect: f64,
    /// Grip time (s).
    pub grip: f64,
    /// Detach time (s).
    pub detach: f64,
    /// Release time (s).
    pub release: f64,
    /// Home joints as written (angle unit, length unit for prismatic joints); SI once
    /// the model is known ([`super::PickPlan`]).
    pub home_raw: Vec<f64>,
    /// Bin joints as written (angle / length unit).
    pub drop_raw: Vec<f64>,
    /// Visit the bin after every N picked fruit; 0 = on-board storage (bin at the end).
    pub drop_every: usize,
    /// Stems (obstacles when `stems_are_obstacles`).
    pub stems: Vec<Stem>,
    /// Whether stems are obstacles.
    pub stems_are_obstacles: bool,
    /// Floor height (m), when checked.
    pub floor: Option<f64>,
    /// Boxes.
    pub boxes: Vec<Obstacle>,
    /// Capsule radius of the arm links (m), None = from the arm's size.
    pub link_radius: Option<f64>,
    /// Gripper end length not checked against the fruit's own plant (m).
    pub gripper_clearance: f64,
    /// Platform stops (base x offsets, m); empty = one stop at the base pose.
    pub platform_stops: Vec<f64>,
    /// Platform speed (m/s).
    pub platform_speed: f64,
    /// Order rule.
    pub order: PickOrder,
    /// Seed of everything sampled.
    pub seed: u64,
    /// Motion-limit scale factors (velocity, acceleration, jerk).
    pub limit_scale: [f64; 3],
    /// Per-joint overrides (SI after the model is known; as written here).
    pub limit_overrides_raw: [Option<Vec<f64>>; 3],
    /// Where the values checked against the model stand in the file.
    pub positions: ScenarioPositions,
    /// The scenario file's name (for messages) and folder (for relative paths).
    pub file: String,
    /// Folder of the file.
    pub dir: Option<PathBuf>,
}

/// Where the values that can only be checked once the arm is known stand in the file
/// (their errors name these lines and columns).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ScenarioPositions {
    /// `model`.
    pub model: SourcePos,
    /// `[home] joints`.
    pub home: SourcePos,
    /// `[drop] joints`.
    pub drop: SourcePos,
    /// `[limits] max_velocity`, `max_acceleration`, `max_jerk`.
    pub limit_overrides: [Option<SourcePos>; 3],
    /// `[tool]`, when given.
    pub tool: Option<SourcePos>,
}

pub use crate::limits::MAX_FRUITS;

/// Default times (s) when a scenario gives none.
pub const DEFAULT_GRIP: f64 = 0.5;
/// Default detach time (s).
pub const DEFAULT_DETACH: f64 = 1.0;
/// Default release time (s).
pub const DEFAULT_RELEASE: f64 = 0.3;

/// Reads and checks a scenario file.
pub fn load_scenario(path: &Path) -> Result<Scenario, ModelError> {
    let text = read_model_text(path)?;
    parse_scenario_str(&text, &path.display().to_string(), path.parent())
}

/// Parses and checks scenario text; `dir` resolves relative paths (model, fruit CSV).
pub fn parse_scenario_str(
    text: &str,
    file: &str,
    dir: Option<&Path>,
) -> Result<Scenario, ModelError> {
    let loc = Locator { file, text };
    let spec: ScenarioSpec = toml::from_str(text).map_err(|e| ModelError::Invalid {
        file: file.to_string(),
        pos: SourcePos::from_offset(text, e.span().map_or(0, |s| s.start)),
        message: e.message().trim().to_string(),
    })?;
    let crate::model::DisplayUnits { length, angle } =
        crate::model::check_units(&spec.units, &loc)?;
    let (ls, asc) = (length.to_si(), angle.to_si());
    // Every number of a scenario within the length limit in its length unit (1e9 mm,
    // 1e6 m): lengths beyond it lose the precision picking needs, and times, speeds and
    // angles that large are nonsense too.
    let c = Checker {
        loc: &loc,
        max_abs: crate::limits::MAX_LENGTH / ls,
    };

    let name = spec.name.get_ref().trim().to_string();
    if name.is_empty() {
        return Err(loc.at(spec.name.span(), "scenario name is empty"));
    }
    if let Some(p) = crate::text::name_problem(&name) {
        return Err(loc.at(spec.name.span(), format!("the scenario name {p}")));
    }
    let order = match spec.order.as_ref().map(|o| o.get_ref().as_str()) {
        None | Some("optimized") => PickOrder::Optimized,
        Some("given") => PickOrder::Given,
        Some("nearest") => PickOrder::Nearest,
        Some(other) => {
            return Err(loc.at(
                spec.order.as_ref().expect("present").span(),
                format!(
                    "unknown order `{other}` (expected \"given\", \"nearest\" or \"optimized\")"
                ),
            ));
        }
    };
    let seed = match &spec.seed {
        None => crate::rng::DEFAULT_SEED,
        Some(s) if *s.get_ref() >= 0 => *s.get_ref() as u64,
        Some(s) => return Err(loc.at(s.span(), "seed must not be negative")),
    };
    let frame = |f: &Option<Spanned<FrameSpec>>, what: &str| -> Result<Option<Pose>, ModelError> {
        let Some(b) = f else { return Ok(None) };
        let b = b.get_ref();
        let t = c
            .vec3(b.translation.as_ref(), &format!("{what} translation"))?
            .map(|v| v * ls);
        let r = c
            .vec3(b.rpy.as_ref(), &format!("{what} rpy"))?
            .map(|v| v * asc);
        Ok(Some(Pose::from_xyz_rpy(t, r)))
    };
    let world_from_robot = frame(&spec.base, "base")?.unwrap_or(Pose::IDENTITY);
    let tool = frame(&spec.tool, "tool")?;

    // Fruit.
    let fs = spec.fruits.get_ref();
    let fruit_radius = match &fs.radius {
        None => 0.035,
        Some(r) => c.positive(r, "fruits radius")? * ls,
    };
    let crop = match &fs.crop {
        None => super::crop::Crop::Generic,
        Some(c) => super::crop::Crop::parse(c.get_ref()).ok_or_else(|| {
            loc.at(
                c.span(),
                format!(
                    "unknown crop `{}` (expected one of {})",
                    crate::text::excerpt(c.get_ref()),
                    super::crop::CROPS.join(", ")
                ),
            )
        })?,
    };
    let fruit_color = match &fs.color {
        None => crop.color(),
        Some(c) => super::crop::parse_color(c.get_ref()).map_err(|e| loc.at(c.span(), e))?,
    };
    let mut stems = Vec::new();
    let fruits = match (&fs.file, &fs.row) {
        (Some(f), None) => {
            let rel = Path::new(f.get_ref());
            let path = match dir {
                Some(d) if rel.is_relative() => d.join(rel),
                _ => rel.to_path_buf(),
            };
            let csv_text =
                read_model_text(&path).map_err(|e| loc.at(f.span(), format!("fruit file: {e}")))?;
            parse_fruit_csv(&csv_text, &path.display().to_string(), ls)?
        }
        (None, Some(row)) => {
            let (fruits, row_stems) = super::generate::generate_row(&c, row, ls, seed)?;
            stems = row_stems;
            fruits
        }
        _ => {
            return Err(loc.at(
                spec.fruits.span(),
                "[fruits] needs exactly one of `file` (a CSV) or `[fruits.row]` (a generated row)",
            ));
        }
    };
    if fruits.is_empty() {
        return Err(loc.at(spec.fruits.span(), "the scenario has no fruit"));
    }
    if fruits.len() > MAX_FRUITS {
        return Err(loc.at(
            spec.fruits.span(),
            format!(
                "the scenario has {} fruit, more than the {MAX_FRUITS} allowed",
                fruits.len()
            ),
        ));
    }
    let fruits: Vec<Fruit> = fruits
        .into_iter()
        .map(|mut f| {
            f.position = world_from_robot.inverse().transform_point(&f.position);
            f.approach = f
                .approach
                .map(|a| world_from_robot.inverse().transform_vector(&a));
            f
        })
        .collect();
    for s in &mut stems {
        s.base = world_from_robot.inverse().transform_point(&s.base);
    }

    // Approach.
    let ap = spec.approach.as_ref().map(|a| a.get_ref());
    let approach = match ap.and_then(|a| a.direction.as_ref()) {
        None => ApproachDirection::Radial,
        Some(d) => match d.get_ref() {
            // "horizontal" is a zone file's word for the same approach.
            DirectionSpec::Named(n) if n == "radial" || n == "horizontal" => {
                ApproachDirection::Radial
            }
            DirectionSpec::Named(n) => {
                return Err(loc.at(
                    d.span(),
                    format!(
                        "unknown approach direction `{n}` (expected \"radial\" (or \"horizontal\") or [ax, ay, az])"
                    ),
                ));
            }
            DirectionSpec::Vector(v) => {
                if v.len() != 3 || !v.iter().all(|x| x.is_finite()) {
                    return Err(loc.at(
                        d.span(),
                        format!("approach direction needs 3 finite numbers, got {v:?}"),
                    ));
                }
                let a = V3::new(v[0], v[1], v[2]);
                if a.norm() < 1e-12 {
                    return Err(loc.at(d.span(), "approach direction has zero length"));
                }
                ApproachDirection::Fixed(
                    world_from_robot.inverse().transform_vector(&a.normalize()),
                )
            }
        },
    };
    // A length or time that may be 0 (speeds and scales are `rate`s, below).
    let num = |v: Option<&Spanned<f64>>,
               what: &str,
               default: f64,
               scale: f64|
     -> Result<f64, ModelError> {
        match v {
            None => Ok(default),
            Some(x) => Ok(c.non_negative(x, what)? * scale),
        }
    };
    let pre_grasp = num(
        ap.and_then(|a| a.pre_grasp.as_ref()),
        "approach pre_grasp",
        0.08,
        ls,
    )?;
    let rate = |v: Option<&Spanned<f64>>, what: &str, default: f64, scale: f64| match v {
        None => Ok(default),
        Some(x) => c.rate(x, what).map(|r| r * scale),
    };
    let approach_speed = rate(ap.and_then(|a| a.speed.as_ref()), "approach speed", 0.2, ls)?;
    let approach_acceleration = rate(
        ap.and_then(|a| a.acceleration.as_ref()),
        "approach acceleration",
        1.0,
        ls,
    )?;
    let approach_tolerance = num(
        ap.and_then(|a| a.tolerance.as_ref()),
        "approach tolerance",
        0.0,
        asc,
    )?;
    if approach_tolerance > std::f64::consts::FRAC_PI_2 {
        return Err(loc.at(
            ap.and_then(|a| a.tolerance.as_ref()).expect("given").span(),
            "approach tolerance must be at most 90 deg",
        ));
    }

    let ts = spec.times.as_ref().map(|t| t.get_ref());
    let detect = num(ts.and_then(|t| t.detect.as_ref()), "times detect", 0.0, 1.0)?;
    let grip = num(
        ts.and_then(|t| t.grip.as_ref()),
        "times grip",
        DEFAULT_GRIP,
        1.0,
    )?;
    let detach = num(
        ts.and_then(|t| t.detach.as_ref()),
        "times detach",
        DEFAULT_DETACH,
        1.0,
    )?;
    let release = num(
        ts.and_then(|t| t.release.as_ref()),
        "times release",
        DEFAULT_RELEASE,
        1.0,
    )?;

    let home_raw = c.finite_list(&spec.home.get_ref().joints, "home joints")?;
    let dr = spec.drop.get_ref();
    let drop_raw = c.finite_list(&dr.joints, "drop joints")?;
    let drop_every = match &dr.every {
        None => 1,
        Some(e) if *e.get_ref() >= 0 => *e.get_ref() as usize,
        Some(e) => {
            return Err(loc.at(
                e.span(),
                "drop every must be 0 (on-board storage) or a positive count",
            ));
        }
    };

    let ob = spec.obstacles.as_ref().map(|o| o.get_ref());
    let floor = match ob.and_then(|o| o.floor.as_ref()) {
        None => None,
        Some(f) => Some(c.finite(f, "obstacles floor")? * ls),
    };
    let stems_are_obstacles = ob
        .and_then(|o| o.stems.as_ref())
        .is_none_or(|s| *s.get_ref());
    let mut boxes = Vec::new();
    if let Some(o) = ob {
        let max = crate::limits::MAX_OBSTACLE_BOXES;
        if o.boxes.len() > max {
            return Err(loc.at(
                o.boxes[max].span(),
                crate::limits::exceeded("the number of obstacle boxes", o.boxes.len(), max),
            ));
        }
        for (k, b) in o.boxes.iter().enumerate() {
            let bs = b.get_ref();
            if let Some(n) = &bs.name {
                if n.get_ref().trim().is_empty() {
                    return Err(loc.at(
                        n.span(),
                        "box name is empty (leave `name` out for \"box N\")",
                    ));
                }
                if let Some(p) = crate::text::name_problem(n.get_ref()) {
                    return Err(loc.at(n.span(), format!("the box name {p}")));
                }
            }
            let center = c.vec3(Some(&bs.center), "box center")?.map(|v| v * ls);
            let size = c.vec3(Some(&bs.size), "box size")?.map(|v| v * ls);
            if size.iter().any(|v| *v <= 0.0) {
                return Err(loc.at(bs.size.span(), "box size must be positive"));
            }
            boxes.push(Obstacle {
                name: bs
                    .name
                    .as_ref()
                    .map_or(format!("box {}", k + 1), |n| n.get_ref().clone()),
                center: world_from_robot
                    .inverse()
                    .transform_point(&V3::from(center)),
                size: V3::from(size),
            });
        }
    }
    let link_radius = match ob.and_then(|o| o.link_radius.as_ref()) {
        None => None,
        Some(r) => Some(c.positive(r, "obstacles link_radius")? * ls),
    };
    let gripper_clearance = num(
        ob.and_then(|o| o.gripper_clearance.as_ref()),
        "obstacles gripper_clearance",
        0.06,
        ls,
    )?;

    let (platform_stops, platform_speed) = match &spec.platform {
        None => (Vec::new(), 0.0),
        Some(p) => {
            let p = p.get_ref();
            let stops: Vec<f64> = c
                .finite_list(&p.stops, "platform stops")?
                .into_iter()
                .map(|v| v * ls)
                .collect();
            if stops.is_empty() {
                return Err(loc.at(p.stops.span(), "platform stops: give at least one stop"));
            }
            (stops, c.rate(&p.speed, "platform speed")? * ls)
        }
    };
    let li = spec.limits.as_ref().map(|l| l.get_ref());
    let scale = |v: Option<&Spanned<f64>>, what: &str| rate(v, what, 1.0, 1.0);
    let limit_scale = [
        scale(
            li.and_then(|l| l.velocity_scale.as_ref()),
            "limits velocity_scale",
        )?,
        scale(
            li.and_then(|l| l.acceleration_scale.as_ref()),
            "limits acceleration_scale",
        )?,
        scale(li.and_then(|l| l.jerk_scale.as_ref()), "limits jerk_scale")?,
    ];
    let list = |v: Option<&Spanned<Vec<f64>>>,
                what: &str|
     -> Result<Option<Vec<f64>>, ModelError> {
        match v {
            None => Ok(None),
            Some(l) => {
                let vals = c.finite_list(l, what)?;
                if vals.iter().any(|x| *x <= 0.0) {
                    return Err(loc.at(l.span(), format!("{what} must be positive")));
                }
                let min = crate::limits::MIN_RATE;
                if let Some(x) = vals.iter().find(|x| **x < min) {
                    return Err(loc.at(
                            l.span(),
                            format!(
                                "{what}: {x:e} is less than the smallest accepted {min:e} (see the README's Limits section)"
                            ),
                        ));
                }
                Ok(Some(vals))
            }
        }
    };
    let limit_overrides_raw = [
        list(
            li.and_then(|l| l.max_velocity.as_ref()),
            "limits max_velocity",
        )?,
        list(
            li.and_then(|l| l.max_acceleration.as_ref()),
            "limits max_acceleration",
        )?,
        list(li.and_then(|l| l.max_jerk.as_ref()), "limits max_jerk")?,
    ];

    let at = |span: std::ops::Range<usize>| SourcePos::from_offset(text, span.start);
    let positions = ScenarioPositions {
        model: at(spec.model.span()),
        home: at(spec.home.get_ref().joints.span()),
        drop: at(dr.joints.span()),
        limit_overrides: [
            li.and_then(|l| l.max_velocity.as_ref())
                .map(|v| at(v.span())),
            li.and_then(|l| l.max_acceleration.as_ref())
                .map(|v| at(v.span())),
            li.and_then(|l| l.max_jerk.as_ref()).map(|v| at(v.span())),
        ],
        tool: spec.tool.as_ref().map(|t| at(t.span())),
    };
    let model = spec.model.get_ref().clone();
    let model = if crate::model::builtin_source(&model).is_some() {
        model
    } else {
        let rel = Path::new(&model);
        match dir {
            Some(d) if rel.is_relative() => d.join(rel).display().to_string(),
            _ => model,
        }
    };
    Ok(Scenario {
        name,
        model,
        tip: spec.tip.as_ref().map(|t| t.get_ref().clone()),
        base_link: spec.base_link.as_ref().map(|t| t.get_ref().clone()),
        tool,
        world_from_robot,
        length_unit: length,
        angle_unit: angle,
        fruits,
        fruit_radius,
        crop,
        fruit_color,
        approach,
        pre_grasp,
        approach_speed,
        approach_acceleration,
        approach_tolerance,
        detect,
        grip,
        detach,
        release,
        home_raw,
        drop_raw,
        drop_every,
        stems,
        stems_are_obstacles,
        floor: floor.map(|f| f - world_from_robot.translation.z),
        boxes,
        link_radius,
        gripper_clearance,
        platform_stops,
        platform_speed,
        order,
        seed,
        limit_scale,
        limit_overrides_raw,
        positions,
        file: file.to_string(),
        dir: dir.map(Path::to_path_buf),
    })
}

/// Value checks with located errors.
pub(crate) struct Checker<'a> {
    pub loc: &'a Locator<'a>,
    /// Largest magnitude of any number.
    pub max_abs: f64,
}

impl Checker<'_> {
    fn too_large(&self, x: f64, what: &str) -> String {
        crate::limits::exceeded(
            what,
            format!("{x:e}"),
            format!(
                "{:e} (1000 km in the scenario's length unit; every number of a scenario is held to it)",
                self.max_abs
            ),
        )
    }
    pub fn finite(&self, v: &Spanned<f64>, what: &str) -> Result<f64, ModelError> {
        let x = *v.get_ref();
        if !x.is_finite() {
            return Err(self
                .loc
                .at(v.span(), format!("{what} must be a finite number, got {x}")));
        }
        if x.abs() > self.max_abs {
            return Err(self.loc.at(v.span(), self.too_large(x, what)));
        }
        Ok(x)
    }
    pub fn positive(&self, v: &Spanned<f64>, what: &str) -> Result<f64, ModelError> {
        let x = self.finite(v, what)?;
        if x <= 0.0 {
            return Err(self
                .loc
                .at(v.span(), format!("{what} must be positive, got {x}")));
        }
        Ok(x)
    }
    /// A speed, acceleration, jerk or scale: positive and at least
    /// [`MIN_RATE`](crate::limits::MIN_RATE) in the file's units.
    pub fn rate(&self, v: &Spanned<f64>, what: &str) -> Result<f64, ModelError> {
        let x = self.positive(v, what)?;
        let min = crate::limits::MIN_RATE;
        if x < min {
            return Err(self.loc.at(
                v.span(),
                format!(
                    "{what} is {x:e}, less than the smallest accepted {min:e} (see the README's Limits section)"
                ),
            ));
        }
        Ok(x)
    }
    pub fn non_negative(&self, v: &Spanned<f64>, what: &str) -> Result<f64, ModelError> {
        let x = self.finite(v, what)?;
        if x < 0.0 {
            return Err(self
                .loc
                .at(v.span(), format!("{what} must not be negative, got {x}")));
        }
        Ok(x)
    }
    pub fn finite_list(&self, v: &Spanned<Vec<f64>>, what: &str) -> Result<Vec<f64>, ModelError> {
        if let Some(x) = v.get_ref().iter().find(|x| !x.is_finite()) {
            return Err(self
                .loc
                .at(v.span(), format!("{what}: {x} is not a finite number")));
        }
        if let Some(x) = v.get_ref().iter().find(|x| x.abs() > self.max_abs) {
            return Err(self.loc.at(v.span(), self.too_large(*x, what)));
        }
        Ok(v.get_ref().clone())
    }
    /// Exactly `n` finite numbers.
    pub fn exact(
        &self,
        v: &Spanned<Vec<f64>>,
        n: usize,
        what: &str,
    ) -> Result<Vec<f64>, ModelError> {
        let l = self.finite_list(v, what)?;
        if l.len() != n {
            return Err(self.loc.at(
                v.span(),
                format!("{what} needs {n} numbers, got {}", l.len()),
            ));
        }
        Ok(l)
    }
    pub fn vec3(&self, v: Option<&Spanned<Vec<f64>>>, what: &str) -> Result<[f64; 3], ModelError> {
        match v {
            None => Ok([0.0; 3]),
            Some(v) => {
                let l = self.exact(v, 3, what)?;
                Ok([l[0], l[1], l[2]])
            }
        }
    }
    /// `[min, max]` with min <= max.
    pub fn range(&self, v: &Spanned<Vec<f64>>, what: &str) -> Result<[f64; 2], ModelError> {
        let l = self.exact(v, 2, what)?;
        if l[0] > l[1] {
            return Err(self
                .loc
                .at(v.span(), format!("{what}: lower {} > upper {}", l[0], l[1])));
        }
        Ok([l[0], l[1]])
    }
}

/// Reads a fruit CSV: header `[id,]x,y,z` and optionally `ax,ay,az`; lengths in the
/// scenario's unit (`scale` to metres). Without an `id` column a fruit's id is its data
/// row's number (`1`, `2`, ...), so a zone file of points is a fruit file. Errors name the
/// CSV's line and column. A leading byte-order mark is skipped.
pub fn parse_fruit_csv(text: &str, file: &str, scale: f64) -> Result<Vec<Fruit>, ModelError> {
    let text = crate::csv_header::strip_bom(text);
    let err = |line: usize, column: usize, message: String| ModelError::Invalid {
        file: file.to_string(),
        pos: SourcePos { line, column },
        message,
    };
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let Some((hl, header)) = lines.next() else {
        return Err(err(
            1,
            1,
            "empty fruit file: expected a header `[id,]x,y,z[,ax,ay,az]`".into(),
        ));
    };
    let cols: Vec<String> = crate::csv_header::cells(header)
        .iter()
        .map(|c| c.text.to_ascii_lowercase())
        .collect();
    let has_id = cols.first().is_some_and(|c| c == "id");
    let with_approach = match &cols[usize::from(has_id)..]
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()[..]
    {
        ["x", "y", "z"] => false,
        ["x", "y", "z", "ax", "ay", "az"] => true,
        _ => {
            return Err(err(
                hl + 1,
                1,
                format!(
                    "header must be `[id,]x,y,z` or `[id,]x,y,z,ax,ay,az`, got `{}`",
                    crate::text::excerpt(header.trim())
                ),
            ));
        }
    };
    let mut out = Vec::new();
    let mut ids = std::collections::HashSet::new();
    for (i, line) in lines {
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != cols.len() {
            return Err(err(
                i + 1,
                1,
                format!("expected {} values, got {}", cols.len(), cells.len()),
            ));
        }
        let mut col = 1;
        let mut v = Vec::with_capacity(cells.len());
        for (k, c) in cells.iter().enumerate() {
            if k > 0 || !has_id {
                let x: f64 = c.trim().parse().map_err(|_| {
                    err(
                        i + 1,
                        col,
                        format!("`{}` is not a number", crate::text::excerpt(c.trim())),
                    )
                })?;
                if !x.is_finite() {
                    return Err(err(
                        i + 1,
                        col,
                        format!(
                            "`{}` is not a finite number",
                            crate::text::excerpt(c.trim())
                        ),
                    ));
                }
                if x.abs() * scale > crate::limits::MAX_LENGTH {
                    return Err(err(
                        i + 1,
                        col,
                        crate::limits::exceeded(
                            "a coordinate",
                            format!("{x:e}"),
                            format!(
                                "{:e} (1000 km in the scenario's length unit)",
                                crate::limits::MAX_LENGTH / scale
                            ),
                        ),
                    ));
                }
                v.push(x);
            }
            col += c.chars().count() + 1;
        }
        let id = if has_id {
            cells[0].trim().to_string()
        } else {
            (out.len() + 1).to_string()
        };
        if id.is_empty() {
            return Err(err(i + 1, 1, "empty fruit id".into()));
        }
        if let Some(p) = crate::text::name_problem(&id) {
            return Err(err(i + 1, 1, format!("the fruit id {p}")));
        }
        if !ids.insert(id.clone()) {
            return Err(err(
                i + 1,
                1,
                format!("duplicate fruit id `{}`", crate::text::excerpt(&id)),
            ));
        }
        let approach = if with_approach {
            let a = V3::new(v[3], v[4], v[5]);
            if a.norm() < 1e-12 {
                return Err(err(
                    i + 1,
                    1,
                    format!("fruit `{id}`: approach direction has zero length"),
                ));
            }
            Some(a.normalize())
        } else {
            None
        };
        out.push(Fruit {
            id,
            position: V3::new(v[0], v[1], v[2]) * scale,
            approach,
            plant: None,
        });
    }
    if out.is_empty() {
        return Err(err(
            hl + 1,
            1,
            "the fruit file has a header but no fruit rows".into(),
        ));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fruit_csv_may_start_with_a_byte_order_mark() {
        let f = parse_fruit_csv("\u{feff}id,x,y,z\na,1,2,3\n", "f.csv", 1e-3).unwrap();
        assert_eq!(f.len(), 1);
        assert_eq!(f[0].id, "a");
        assert_eq!(f[0].position, V3::new(1e-3, 2e-3, 3e-3));
        // The message shows the header as written, without the mark.
        let e = parse_fruit_csv("\u{feff}id,x,y\na,1,2\n", "f.csv", 1e-3).unwrap_err();
        assert_eq!(
            e.to_string(),
            "f.csv:1:1: header must be `[id,]x,y,z` or `[id,]x,y,z,ax,ay,az`, got `id,x,y`"
        );
        let e = parse_fruit_csv("\u{feff}id,x,y,z\na,1,zz,3\n", "f.csv", 1e-3).unwrap_err();
        assert_eq!(e.to_string(), "f.csv:2:5: `zz` is not a number");
    }

    #[test]
    fn fruit_csv_header_errors_are_unchanged() {
        for header in ["id,x,x,z", "id,x,y,z,ax", "id,x,y,z,foo", "x,y", "y,x,z"] {
            let e = parse_fruit_csv(&format!("{header}\na,1,2,3\n"), "f.csv", 1.0).unwrap_err();
            assert_eq!(
                e.to_string(),
                format!(
                    "f.csv:1:1: header must be `[id,]x,y,z` or `[id,]x,y,z,ax,ay,az`, got `{header}`"
                )
            );
        }
        let e = parse_fruit_csv("# fruit\n\nid,x,y,z\na,1,,3\n", "f.csv", 1.0).unwrap_err();
        assert_eq!(e.to_string(), "f.csv:4:5: `` is not a number");
        let e = parse_fruit_csv("ID, X,y,z\na,1,2\n", "f.csv", 1.0).unwrap_err();
        assert_eq!(e.to_string(), "f.csv:2:1: expected 4 values, got 3");
    }

    #[test]
    fn a_fruit_csv_without_ids_numbers_its_rows() {
        let f = parse_fruit_csv(
            "x,y,z
# skipped
1,2,3
4,5,6
",
            "f.csv",
            1e-3,
        )
        .unwrap();
        let ids: Vec<&str> = f.iter().map(|f| f.id.as_str()).collect();
        assert_eq!(ids, ["1", "2"]);
        assert_eq!(f[1].position, V3::new(4e-3, 5e-3, 6e-3));
        let f = parse_fruit_csv(
            "x,y,z,ax,ay,az
1,2,3,0,0,-2
",
            "f.csv",
            1.0,
        )
        .unwrap();
        assert_eq!(f[0].approach, Some(V3::new(0.0, 0.0, -1.0)));
        let e = parse_fruit_csv(
            "x,y,z
1,2,zz
",
            "f.csv",
            1.0,
        )
        .unwrap_err();
        assert_eq!(e.to_string(), "f.csv:2:5: `zz` is not a number");
    }
}
