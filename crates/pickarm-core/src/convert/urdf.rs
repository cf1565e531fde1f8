//! Any model as URDF: one link per part with its `<inertial>`, visual and collision
//! primitives, joint limits and velocities, the model's joint names, and the gripper
//! frame as its own link.
use std::fmt::Write;

use super::links::{Attachment, ExportLink, export_links};
use crate::mbd::Mechanism;
use crate::model::{JointKind, Model, Visual};
use crate::shape::Shape;
use crate::spatial::{Pose, rpy_from_rotation};

/// A prismatic joint without limits gets these (URDF requires limits on prismatic joints).
pub const UNLIMITED_PRISMATIC: f64 = 1e9;

/// Shortest round-trip decimal form of a number (`0.1`, `1e-17`), `0` for -0.
/// A length or angle (m, rad) as written into a file: the shortest decimal within
/// 1e-13 of it, so that values carried through a conversion's arithmetic print as the
/// source wrote them (`0.30000000000000004` as `0.3`) and FK agreement stays far below
/// the 1e-9 m the conversion checks.
pub(crate) fn num(x: f64) -> String {
    shortest_within(x, 1e-13)
}

/// A value copied rather than computed (a mass, an inertia entry, a limit, a rate): the
/// shortest decimal within 1e-12 of it relative to its size (small inertias keep their
/// digits).
pub(crate) fn num_copied(x: f64) -> String {
    shortest_within(x, 1e-12 * x.abs().max(1e-300))
}

/// The shortest decimal (fewest fractional digits) within `eps` of `x`; `0` for zero
/// (no `-0`).
pub(crate) fn shortest_within(x: f64, eps: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    for digits in 0..=17usize {
        let s = format!("{x:.digits$}");
        if let Ok(y) = s.parse::<f64>() {
            if (y - x).abs() <= eps {
                return if y == 0.0 { "0".into() } else { s };
            }
        }
    }
    format!("{x}")
}

fn v3(v: [f64; 3]) -> String {
    v.map(num).join(" ")
}

fn origin(p: &Pose) -> String {
    let t = p.translation;
    format!(
        r#"<origin xyz="{}" rpy="{}"/>"#,
        v3([t.x, t.y, t.z]),
        v3(rpy_from_rotation(&p.rotation))
    )
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The URDF `<geometry>` element of a visual's shape (centred on the visual's origin,
/// see [`Visual`]); none for a compound, which a visual does not hold.
fn geometry(shape: &Shape) -> Option<String> {
    Some(match shape {
        Shape::Cuboid { size, .. } => format!(r#"<box size="{}"/>"#, v3([size.x, size.y, size.z])),
        Shape::Cylinder {
            from, to, radius, ..
        } => format!(
            r#"<cylinder radius="{}" length="{}"/>"#,
            num(*radius),
            num(to.z - from.z)
        ),
        Shape::Sphere { radius, .. } => format!(r#"<sphere radius="{}"/>"#, num(*radius)),
        Shape::Mesh {
            filename, scale, ..
        } => format!(
            r#"<mesh filename="{}" scale="{}"/>"#,
            xml_escape(filename),
            v3([scale.x, scale.y, scale.z])
        ),
        Shape::Compound(_) => return None,
    })
}

fn shapes(out: &mut String, tag: &str, list: &[Visual]) {
    for v in list {
        let Some(geometry) = geometry(&v.shape) else {
            continue;
        };
        let _ = writeln!(out, "    <{tag}>");
        let _ = writeln!(out, "      {}", origin(&v.origin));
        let _ = writeln!(out, "      <geometry>{geometry}</geometry>");
        if let (Some(c), "visual") = (v.color, tag) {
            let _ = writeln!(
                out,
                r#"      <material name=""><color rgba="{} {} {} {}"/></material>"#,
                c[0], c[1], c[2], c[3]
            );
        }
        let _ = writeln!(out, "    </{tag}>");
    }
}

fn link(out: &mut String, l: &ExportLink) {
    let _ = writeln!(out, r#"  <link name="{}">"#, xml_escape(&l.name));
    if let Some(i) = &l.inertial {
        let t = &i.inertia;
        let _ = writeln!(out, "    <inertial>");
        let _ = writeln!(
            out,
            r#"      <origin xyz="{}" rpy="0 0 0"/>"#,
            v3([i.cm.x, i.cm.y, i.cm.z])
        );
        let _ = writeln!(out, r#"      <mass value="{}"/>"#, num_copied(i.mass));
        let _ = writeln!(
            out,
            r#"      <inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/>"#,
            num_copied(t[(0, 0)]),
            num_copied(t[(0, 1)]),
            num_copied(t[(0, 2)]),
            num_copied(t[(1, 1)]),
            num_copied(t[(1, 2)]),
            num_copied(t[(2, 2)])
        );
        let _ = writeln!(out, "    </inertial>");
    }
    shapes(out, "visual", &l.visuals);
    shapes(out, "collision", &l.collisions);
    let _ = writeln!(out, "  </link>");
}

/// The URDF text of `model` (see the module docs). `mech` supplies the parts' mass
/// properties and shapes when its joints are the chain's (a model file's
/// `[mechanism]`); otherwise they come from the chain (URDF inertials, or made-up
/// aluminium cylinders).
pub fn model_to_urdf(model: &Model, mech: Option<&Mechanism>) -> UrdfExport {
    let (links, warnings) = export_links(model, mech);
    let mut out = String::new();
    let _ = writeln!(out, r#"<?xml version="1.0"?>"#);
    let _ = writeln!(
        out,
        "<!-- Written by pickarm {} from model `{}`; SI units (m, rad, kg). -->",
        env!("CARGO_PKG_VERSION"),
        xml_escape(model.name())
    );
    let _ = writeln!(out, r#"<robot name="{}">"#, xml_escape(model.name()));
    for l in &links {
        link(&mut out, l);
    }
    let mut joint_names: std::collections::HashSet<String> = model
        .joints()
        .iter()
        .map(|j| j.name().to_string())
        .collect();
    for l in &links {
        let Some(parent) = l.parent else { continue };
        let p = &links[parent];
        match l.attachment {
            Attachment::Chain(k) => write_chain_joint(&mut out, model, k, p, l),
            Attachment::Fixed => write_fixed_joint(&mut out, &mut joint_names, p, l),
            Attachment::Root => {}
        }
    }
    let _ = writeln!(out, "</robot>");
    UrdfExport {
        text: out,
        tip_link: links.last().expect("the gripper link").name.clone(),
        warnings,
    }
}

/// A comment before the joint of a link whose mass properties pickarm made up.
fn write_made_up_mass_note(out: &mut String, l: &ExportLink) {
    if l.mass_origin == Some(crate::mbd::MassOrigin::Default) {
        let _ = writeln!(
            out,
            "  <!-- `{}`: made-up mass properties (aluminium cylinder) -->",
            xml_escape(&l.name)
        );
    }
}

/// The `<joint>` of chain joint `k` between link `l` and its parent `p`: `continuous`
/// for an unlimited revolute joint, prismatic limits clamped to
/// [`UNLIMITED_PRISMATIC`], missing effort and velocity limits written as 0.
fn write_chain_joint(out: &mut String, model: &Model, k: usize, p: &ExportLink, l: &ExportLink) {
    let placement = p.frame.inverse().compose(&l.frame);
    let j = &model.joints()[k];
    write_made_up_mass_note(out, l);
    let unlimited = j.is_unlimited();
    let kind = match (j.kind(), unlimited) {
        (JointKind::Revolute, true) => "continuous",
        (JointKind::Revolute, false) => "revolute",
        (JointKind::Prismatic, _) => "prismatic",
    };
    let a = j.axis();
    let _ = writeln!(
        out,
        r#"  <joint name="{}" type="{kind}">"#,
        xml_escape(j.name())
    );
    let _ = writeln!(out, r#"    <parent link="{}"/>"#, xml_escape(&p.name));
    let _ = writeln!(out, r#"    <child link="{}"/>"#, xml_escape(&l.name));
    // The link frame is the joint frame; the joint axis is in it.
    let _ = writeln!(out, "    {}", origin(&placement));
    let _ = writeln!(out, r#"    <axis xyz="{}"/>"#, v3([a.x, a.y, a.z]));
    let [lo, hi] = j.limits();
    let (lo, hi) = if j.kind() == JointKind::Prismatic {
        (lo.max(-UNLIMITED_PRISMATIC), hi.min(UNLIMITED_PRISMATIC))
    } else {
        (lo, hi)
    };
    let effort = num_copied(j.max_effort().unwrap_or(0.0));
    let velocity = num_copied(j.max_velocity().unwrap_or(0.0));
    if kind == "continuous" {
        let _ = writeln!(
            out,
            r#"    <limit effort="{effort}" velocity="{velocity}"/>"#
        );
    } else {
        let _ = writeln!(
            out,
            r#"    <limit lower="{}" upper="{}" effort="{effort}" velocity="{velocity}"/>"#,
            num_copied(lo),
            num_copied(hi)
        );
    }
    let _ = writeln!(out, "  </joint>");
}

/// The fixed `<joint>` between link `l` and its parent `p`, named `{link}_fixed` with
/// `_` appended until the name is not in `joint_names` (which then holds it).
fn write_fixed_joint(
    out: &mut String,
    joint_names: &mut std::collections::HashSet<String>,
    p: &ExportLink,
    l: &ExportLink,
) {
    let placement = p.frame.inverse().compose(&l.frame);
    write_made_up_mass_note(out, l);
    let mut name = format!("{}_fixed", l.name);
    while !joint_names.insert(name.clone()) {
        name.push('_');
    }
    let _ = writeln!(
        out,
        r#"  <joint name="{}" type="fixed">"#,
        xml_escape(&name)
    );
    let _ = writeln!(out, r#"    <parent link="{}"/>"#, xml_escape(&p.name));
    let _ = writeln!(out, r#"    <child link="{}"/>"#, xml_escape(&l.name));
    let _ = writeln!(out, "    {}", origin(&placement));
    let _ = writeln!(out, "  </joint>");
}

/// A model written as URDF.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfExport {
    /// The URDF text.
    pub text: String,
    /// The name of the gripper (tool) frame's link: the chain's tip.
    pub tip_link: String,
    /// Parts that could not be placed.
    pub warnings: Vec<String>,
}
