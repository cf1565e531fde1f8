//! Multibody engine: closed-form mechanisms (four-bar, slider-crank, pendulum), the
//! paper model's verify / simulate / crosscheck, redundancy and under-driven models,
//! and the constraint Jacobian against finite differences. Fixtures here, tests in the
//! submodules.
mod closed_forms;
mod constraints;
mod formulations;
mod paper;

use std::f64::consts::{PI, TAU};

use nalgebra::Vector3;
use pickarm_core::mbd::*;
use pickarm_core::model::{ModelError, builtin_source};

// ---------------------------------------------------------------------------------
// Fixtures

/// Crank a, coupler b, rocker c, ground d (m): a Grashof crank-rocker.
const FOUR_BAR: (f64, f64, f64, f64) = (0.1, 0.35, 0.3, 0.4);

/// The open-branch output angle theta4 of the four-bar (Freudenstein, in Norton's
/// form), measured at the ground pivot D from the ground line A -> D.
fn freudenstein_theta4(theta2: f64) -> f64 {
    let (a, b, c, d) = FOUR_BAR;
    let (k1, k2, k3) = (
        d / a,
        d / c,
        (a * a - b * b + c * c + d * d) / (2.0 * a * c),
    );
    let cap_a = theta2.cos() - k1 - k2 * theta2.cos() + k3;
    let cap_b = -2.0 * theta2.sin();
    let cap_c = k1 - (k2 + 1.0) * theta2.cos() + k3;
    2.0 * (-cap_b - (cap_b * cap_b - 4.0 * cap_a * cap_c).sqrt()).atan2(2.0 * cap_a)
}

/// A four-bar of four parallel revolute joints in 3-D (3 redundant equations), with the
/// crank driven at one turn per second from 10 deg when `driven` (the parts are
/// declared at crank angle 0, so the assembly has to turn the linkage).
fn four_bar(driven: bool) -> String {
    let (a, _, c, d) = FOUR_BAR;
    let t4 = freudenstein_theta4(0.0);
    four_bar_at(a, d, (d + c * t4.cos(), c * t4.sin()), driven)
}

/// A four-bar with crank a, ground d and the coupler-rocker pin at `c_pin` at crank
/// angle 0.
fn four_bar_at(a: f64, d: f64, c_pin: (f64, f64), driven: bool) -> String {
    let (cx, cy) = c_pin;
    let motion = if driven {
        "[[mechanism.motions]]\njoint = \"A\"\nfunction = \"360d*time + 10d\"\n"
    } else {
        ""
    };
    format!(
        r#"name = "fourbar"
[units]
length = "m"
angle = "deg"
[[mechanism.parts]]
name = "crank"
mass = 1
[[mechanism.parts]]
name = "coupler"
mass = 1
[[mechanism.parts]]
name = "rocker"
mass = 1
[[mechanism.markers]]
name = "A_g"
part = "ground"
[[mechanism.markers]]
name = "A_c"
part = "crank"
[[mechanism.markers]]
name = "B_c"
part = "crank"
position = [{a}, 0, 0]
[[mechanism.markers]]
name = "B_k"
part = "coupler"
position = [{a}, 0, 0]
[[mechanism.markers]]
name = "C_k"
part = "coupler"
position = [{cx}, {cy}, 0]
[[mechanism.markers]]
name = "C_r"
part = "rocker"
position = [{cx}, {cy}, 0]
[[mechanism.markers]]
name = "D_r"
part = "rocker"
position = [{d}, 0, 0]
[[mechanism.markers]]
name = "D_g"
part = "ground"
position = [{d}, 0, 0]
[[mechanism.joints]]
name = "A"
type = "revolute"
i = "A_c"
j = "A_g"
[[mechanism.joints]]
name = "B"
type = "revolute"
i = "B_k"
j = "B_c"
[[mechanism.joints]]
name = "C"
type = "revolute"
i = "C_k"
j = "C_r"
[[mechanism.joints]]
name = "D"
type = "revolute"
i = "D_r"
j = "D_g"
{motion}
[simulation]
end = 1
steps = 200
outputs = ["C_r"]
"#
    )
}

fn eggplant() -> Mechanism {
    load_mechanism("eggplant").unwrap()
}
