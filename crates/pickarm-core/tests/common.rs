//! Shared fixtures.
use pickarm_core::model::{JointKind, Model, builtin_model, load_model_str};
use pickarm_core::rng::SplitMix64;

pub fn eggplant() -> Model {
    builtin_model("eggplant").unwrap()
}

/// A random configuration inside the joint limits (unlimited joints in [-pi, pi]).
pub fn random_q(model: &Model, rng: &mut SplitMix64) -> Vec<f64> {
    model
        .joints()
        .iter()
        .map(|j| {
            let [lo, hi] = j.limits();
            let (lo, hi) = match j.kind() {
                JointKind::Revolute => {
                    (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI))
                }
                JointKind::Prismatic => (lo.max(-1.0), hi.min(1.0)),
            };
            rng.uniform(lo, hi)
        })
        .collect()
}

/// A 4-DOF arm of the same family with every generalisation the closed form handles:
/// shoulder offset a1, pedestal d1, lateral offsets d2..d4, joint offsets, a rotated and
/// shifted base, and a tool with in-plane translation and a tilted approach axis.
pub fn general_family_arm() -> Model {
    load_model_str(
        r#"
name = "general"
[units]
length = "mm"
angle = "deg"
[robot]
base = { translation = [100, -50, 300], rpy = [0, 0, 25] }
tool = { translation = [20, 0, 15], rpy = [0, 70, 0] }
[[robot.links]]
name = "waist"
a = 40
alpha = 90
d = 120
theta = 10
limits = [-180, 180]
[[robot.links]]
name = "shoulder"
a = 420
d = 30
theta = -5
limits = [-170, 170]
[[robot.links]]
name = "elbow"
a = 310
d = -12
theta = 20
limits = [-170, 170]
[[robot.links]]
name = "wrist"
a = 150
alpha = 90
d = 8
limits = [-170, 170]
"#,
        "general.toml",
    )
    .unwrap()
}

/// A chain in modified (Craig) D-H with a prismatic joint, for FK/Jacobian checks.
pub fn modified_with_prismatic() -> Model {
    load_model_str(
        r#"
name = "craig"
[units]
length = "m"
angle = "rad"
[robot]
convention = "modified"
tool = { translation = [0.05, 0.01, 0.1], rpy = [0.1, 0.2, 0.3] }
[[robot.links]]
name = "j1"
[[robot.links]]
name = "j2"
alpha = -1.5707963267948966
a = 0.1
d = 0.05
[[robot.links]]
name = "slide"
type = "prismatic"
alpha = 1.5707963267948966
a = 0.02
theta = 0.3
limits = [0, 0.5]
[[robot.links]]
name = "j4"
alpha = 0.7
a = 0.15
d = 0.02
"#,
        "craig.toml",
    )
    .unwrap()
}

/// A scratch folder for one test, `pickarm-core-test-<pid>-<name>` in the temporary
/// directory, removed with everything in it when dropped (at the end of the test,
/// passed or failed). Derefs to its path.
#[derive(Debug)]
pub struct TempDir(std::path::PathBuf);

impl TempDir {
    /// A fresh empty folder.
    pub fn new(name: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("pickarm-core-test-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Self(dir)
    }

    /// The folder.
    pub fn path(&self) -> &std::path::Path {
        &self.0
    }

    /// Writes `text` to the file `name` in the folder and returns its path.
    pub fn write(&self, name: &str, text: &str) -> std::path::PathBuf {
        let p = self.0.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }
}

impl std::ops::Deref for TempDir {
    type Target = std::path::Path;
    fn deref(&self) -> &std::path::Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}
