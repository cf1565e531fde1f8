//! Finite-difference checks of every constraint primitive: Jacobian rows and the
//! quadratic-velocity terms `gamma`, for all seven joint types and both motion freedoms.
use nalgebra::Vector3;

use super::equations::State;
use super::{MechanismData, displace, load_mechanism_str};

/// One part per joint type, each jointed to ground (nothing is assembled: the checks
/// run at arbitrary configurations).
const ALL_JOINTS: &str = r#"name = "all"
[units]
length = "m"
angle = "deg"
[[mechanism.parts]]
name = "p1"
cm = [0.1, 0.2, 0.3]
[[mechanism.parts]]
name = "p2"
cm = [0.4, -0.1, 0.2]
[[mechanism.parts]]
name = "p3"
cm = [-0.3, 0.1, 0.5]
[[mechanism.parts]]
name = "p4"
cm = [0.2, 0.6, -0.1]
[[mechanism.parts]]
name = "p5"
cm = [-0.2, -0.4, 0.1]
[[mechanism.parts]]
name = "p6"
cm = [0.5, 0.5, 0.5]
[[mechanism.parts]]
name = "p7"
cm = [-0.5, 0.3, -0.2]
"#;

fn all_joints_text() -> String {
    let kinds = [
        "fixed",
        "revolute",
        "translational",
        "cylindrical",
        "spherical",
        "universal",
        "planar",
    ];
    let mut s = ALL_JOINTS.to_string();
    for (k, kind) in kinds.iter().enumerate() {
        let n = k + 1;
        let (x, y, z) = (0.1 * n as f64, -0.05 * n as f64, 0.2);
        s += &format!(
            "[[mechanism.markers]]\nname = \"i{n}\"\npart = \"p{n}\"\nposition = [{x}, {y}, {z}]\nrpy = [{}, {}, {}]\n\
             [[mechanism.markers]]\nname = \"j{n}\"\npart = \"ground\"\nposition = [{y}, {x}, 0.1]\nrpy = [{}, {}, {}]\n\
             [[mechanism.joints]]\nname = \"{kind}\"\ntype = \"{kind}\"\ni = \"i{n}\"\nj = \"j{n}\"\n",
            10 * n,
            20,
            -15 * n as i32,
            -5,
            7 * n,
            30
        );
    }
    s += "[[mechanism.motions]]\njoint = \"revolute\"\nfunction = \"time\"\n";
    s += "[[mechanism.motions]]\njoint = \"translational\"\nfunction = \"time\"\n";
    s += "[[mechanism.motions]]\njoint = \"cylindrical\"\nfreedom = \"translational\"\nfunction = \"time\"\n";
    s
}

fn values(mech: &super::Mechanism, d: &MechanismData) -> Vec<f64> {
    let st = State {
        r: &d.r,
        rot: &d.rot,
        v: &d.v,
        w: &d.w,
    };
    mech.equations.iter().map(|e| e.prim.value(&st)).collect()
}

#[test]
fn jacobian_and_gamma_match_finite_differences_for_every_primitive() {
    let mech = load_mechanism_str(&all_joints_text(), "all.toml").unwrap();
    assert_eq!(mech.equation_count(), 6 + 5 + 5 + 4 + 3 + 4 + 3 + 3);
    let mut base = MechanismData::new(&mech);
    let nc = base.nc;
    let off: Vec<f64> = (0..nc)
        .map(|k| 0.3 * (k as f64 * 0.77 + 0.2).sin())
        .collect();
    displace(&mut base, &off);
    let vel: Vec<f64> = (0..nc).map(|k| (k as f64 * 1.31 + 0.5).cos()).collect();
    for p in 1..base.r.len() {
        let c = 6 * (p - 1);
        base.v[p] = Vector3::new(vel[c], vel[c + 1], vel[c + 2]);
        base.w[p] = Vector3::new(vel[c + 3], vel[c + 4], vel[c + 5]);
    }
    let at = |s: f64| {
        let mut d = base.clone();
        let step: Vec<f64> = vel.iter().map(|v| v * s).collect();
        displace(&mut d, &step);
        values(&mech, &d)
    };
    let (h1, h2) = (1e-6, 1e-4);
    let (p1, m1) = (at(h1), at(-h1));
    let (p2, m2, f0) = (at(h2), at(-h2), at(0.0));
    let st = State {
        r: &base.r,
        rot: &base.rot,
        v: &base.v,
        w: &base.w,
    };
    let mut row = vec![0.0; nc];
    for (k, eq) in mech.equations.iter().enumerate() {
        row.iter_mut().for_each(|x| *x = 0.0);
        eq.prim.jacobian(&st, &mut row);
        let jv: f64 = row.iter().zip(&vel).map(|(a, b)| a * b).sum();
        let d1 = (p1[k] - m1[k]) / (2.0 * h1);
        assert!(
            (jv - d1).abs() < 1e-7,
            "{}: J v = {jv}, FD {d1}",
            mech.equation_name(k)
        );
        let d2 = (p2[k] - 2.0 * f0[k] + m2[k]) / (h2 * h2);
        let gamma = eq.prim.gamma(&st);
        assert!(
            (gamma + d2).abs() < 1e-5 * (1.0 + d2.abs()),
            "{}: gamma {gamma}, FD -{d2}",
            mech.equation_name(k)
        );
        let (r1, r2) = eq.prim.rates(&st, &base.a, &base.alpha);
        assert!((r1 - jv).abs() < 1e-12 && (r2 + gamma).abs() < 1e-12);
    }
}
