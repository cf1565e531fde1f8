//! A design's files for `pickarm pick` and `report`: the arm's model file (when the
//! design changes the arm) and the scenario, each the file as written with the design's
//! values put in as numbers (TOML tables edited as data, URDF origins replaced at the
//! parser's attribute positions), so they read back into the same specs the variant was
//! compiled from.
use std::path::{Path, PathBuf};

use super::arm::{ArmSource, dh_value};
use super::study::CodesignStudy;
use super::variable::VariableTarget;
use crate::design::DesignError;

/// The files of one design.
#[derive(Debug, Clone, PartialEq)]
pub struct VariantFiles {
    /// The model file's name and text, when the design changes the arm; the scenario
    /// names it (same folder).
    pub model: Option<(String, String)>,
    /// The scenario file's text.
    pub scenario: String,
}

/// The files of the design at `values` (file units); `stem` names the model file
/// (`{stem}_model.toml` or `.urdf`).
pub fn variant_files(
    study: &CodesignStudy,
    values: &[f64],
    stem: &str,
) -> Result<VariantFiles, DesignError> {
    study.variant(values)?;
    let (arm_edits, task_edits) = study.edits(values);
    let model = if arm_edits.is_empty() {
        None
    } else {
        Some(model_file(study, &study.arm.edited(&arm_edits), stem)?)
    };
    let spec = study.task.edited(&task_edits);
    let mut table: toml::Table = study
        .task
        .text
        .parse()
        .map_err(|e| DesignError::Solver(format!("{}: {e}", study.task.file)))?;
    let model_ref = match &model {
        Some((name, _)) => name.clone(),
        None => absolute(&study.base_task.scenario.model),
    };
    table.insert("model".into(), toml::Value::String(model_ref));
    if let (Some(dir), Some(toml::Value::Table(fruits))) =
        (&study.task.dir, table.get_mut("fruits"))
    {
        if let Some(toml::Value::String(f)) = fruits.get("file").cloned() {
            fruits.insert("file".into(), toml::Value::String(absolute_in(dir, &f)));
        }
    }
    if let Some(b) = &spec.base {
        let base = sub_table(&mut table, "base");
        let frame = b.get_ref();
        if let Some(t) = &frame.translation {
            base.insert("translation".into(), numbers(t.get_ref()));
        }
        if let Some(r) = &frame.rpy {
            base.insert("rpy".into(), numbers(r.get_ref()));
        }
    }
    if let Some(p) = &spec.platform {
        sub_table(&mut table, "platform")
            .insert("stops".into(), numbers(p.get_ref().stops.get_ref()));
    }
    if let Some(l) = &spec.limits {
        let l = l.get_ref();
        for (key, list) in [
            ("max_velocity", &l.max_velocity),
            ("max_acceleration", &l.max_acceleration),
        ] {
            if let Some(list) = list {
                sub_table(&mut table, "limits").insert(key.into(), numbers(list.get_ref()));
            }
        }
    }
    let header = format!(
        "# Design of study {}: {}\n# Written by `pickarm optimize`: the scenario {} with the design's values.\n",
        study.file,
        study.describe(values),
        study.task.file
    );
    let body = toml::to_string(&table).map_err(|e| DesignError::Solver(e.to_string()))?;
    Ok(VariantFiles {
        model,
        scenario: header + &body,
    })
}

/// The edited arm's model file: the TOML with the D-H values put in, or the URDF with
/// the joint origins replaced.
fn model_file(
    study: &CodesignStudy,
    arm: &ArmSource,
    stem: &str,
) -> Result<(String, String), DesignError> {
    match arm {
        ArmSource::Toml { spec, text, file } => {
            let mut table: toml::Table = text
                .parse()
                .map_err(|e| DesignError::Solver(format!("{file}: {e}")))?;
            let robot = spec.robot.as_ref().map(|r| r.get_ref());
            let links = table
                .get_mut("robot")
                .and_then(|r| r.get_mut("links"))
                .and_then(|l| l.as_array_mut());
            if let (Some(robot), Some(links)) = (robot, links) {
                for v in &study.variables {
                    let VariableTarget::Dh { link, field } = v.target else {
                        continue;
                    };
                    let value = dh_value(robot.links[link].get_ref(), field);
                    if let (Some(toml::Value::Table(t)), Some(x)) = (links.get_mut(link), value) {
                        t.insert(field.key().into(), toml::Value::Float(x));
                    }
                }
            }
            let header = format!(
                "# The arm of a design of study {} (from {file}).\n",
                study.file
            );
            let body = toml::to_string(&table).map_err(|e| DesignError::Solver(e.to_string()))?;
            Ok((format!("{stem}_model.toml"), header + &body))
        }
        ArmSource::Urdf {
            robot,
            text,
            file,
            dir,
            ..
        } => {
            // One edit per joint, however many of its fields vary.
            let mut joints: Vec<usize> = study
                .variables
                .iter()
                .filter_map(|v| match v.target {
                    VariableTarget::Origin { joint, .. } => Some(joint),
                    _ => None,
                })
                .collect();
            joints.sort_unstable();
            joints.dedup();
            let edits: Vec<(String, [f64; 3], [f64; 3])> = joints
                .iter()
                .map(|&k| {
                    let j = &robot.joints[k];
                    (j.name.clone(), j.origin_xyz, j.origin_rpy)
                })
                .collect();
            let urdf = spliced_urdf(text, &edits, dir.as_deref())
                .map_err(|e| DesignError::Solver(format!("{file}: {e}")))?;
            Ok((format!("{stem}_model.urdf"), urdf))
        }
    }
}

/// The URDF text with each named joint's `<origin xyz rpy>` replaced (inserted where
/// absent), and mesh files named relative to the URDF's folder made absolute (the
/// written copy lives elsewhere).
fn spliced_urdf(
    text: &str,
    edits: &[(String, [f64; 3], [f64; 3])],
    dir: Option<&Path>,
) -> Result<String, String> {
    let doc = roxmltree::Document::parse(text).map_err(|e| e.to_string())?;
    let triple = |v: [f64; 3]| format!("{} {} {}", v[0], v[1], v[2]);
    let mut patches: Vec<(std::ops::Range<usize>, String)> = Vec::new();
    for (name, xyz, rpy) in edits {
        // The robot's own joints (as the parser reads them), not a <transmission>'s.
        let joint = doc
            .root_element()
            .children()
            .find(|n| n.has_tag_name("joint") && n.attribute("name") == Some(name.as_str()))
            .ok_or_else(|| format!("no joint `{name}`"))?;
        let origin = joint.children().find(|n| n.has_tag_name("origin"));
        match origin {
            Some(o) => {
                for (attr, value) in [("xyz", *xyz), ("rpy", *rpy)] {
                    match o.attributes().find(|a| a.name() == attr) {
                        Some(a) => patches.push((a.range_value(), triple(value))),
                        None => {
                            let at = o.range().start + "<origin".len();
                            patches.push((at..at, format!(" {attr}=\"{}\"", triple(value))));
                        }
                    }
                }
            }
            None => {
                let at = joint
                    .children()
                    .find(|n| n.is_element())
                    .map_or(joint.range().end, |c| c.range().start);
                patches.push((
                    at..at,
                    format!(
                        "<origin xyz=\"{}\" rpy=\"{}\"/>",
                        triple(*xyz),
                        triple(*rpy)
                    ),
                ));
            }
        }
    }
    if let Some(dir) = dir {
        for mesh in doc.descendants().filter(|n| n.has_tag_name("mesh")) {
            let Some(a) = mesh.attributes().find(|a| a.name() == "filename") else {
                continue;
            };
            let name = a.value();
            if !name.contains("://") && Path::new(name).is_relative() {
                patches.push((a.range_value(), xml_text(&absolute_in(dir, name))));
            }
        }
    }
    patches.sort_by_key(|p| std::cmp::Reverse(p.0.start));
    let mut out = text.to_string();
    for (range, with) in patches {
        out.replace_range(range, &with);
    }
    Ok(out)
}

/// `s` safe inside an XML attribute value.
fn xml_text(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
}

/// A table of `table` (made when absent).
fn sub_table<'a>(table: &'a mut toml::Table, key: &str) -> &'a mut toml::Table {
    let entry = table
        .entry(key.to_string())
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    if !entry.is_table() {
        *entry = toml::Value::Table(toml::Table::new());
    }
    entry.as_table_mut().expect("a table")
}

/// A list of numbers as a TOML array of floats.
fn numbers(values: &[f64]) -> toml::Value {
    toml::Value::Array(values.iter().map(|v| toml::Value::Float(*v)).collect())
}

/// A built-in name as is, a path made absolute.
fn absolute(model: &str) -> String {
    if crate::model::builtin_source(model).is_some() {
        return model.to_string();
    }
    std::fs::canonicalize(model).map_or_else(|_| model.to_string(), |p| p.display().to_string())
}

/// `file` relative to `dir`, absolute.
fn absolute_in(dir: &Path, file: &str) -> String {
    let p: PathBuf = if Path::new(file).is_relative() {
        dir.join(file)
    } else {
        PathBuf::from(file)
    };
    std::fs::canonicalize(&p).map_or_else(|_| p.display().to_string(), |p| p.display().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two fields of one joint give one `<origin>`; an absent origin is inserted; a
    /// transmission's `<joint>` is left alone; relative mesh names become absolute,
    /// `package://` ones stay.
    #[test]
    fn the_spliced_urdf_edits_the_robots_own_joints_and_keeps_meshes_found() {
        let text = r#"<robot name="r">
  <link name="a"><visual><geometry><mesh filename="meshes/a.stl"/></geometry></visual></link>
  <link name="b"><visual><geometry><mesh filename="package://p/b.stl"/></geometry></visual></link>
  <transmission name="t"><joint name="j1"><origin xyz="9 9 9"/></joint></transmission>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.1" rpy="0 0 0"/></joint>
  <joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>
</robot>"#;
        let edits = vec![
            ("j1".to_string(), [0.0, 0.0, 0.25], [0.5, 0.0, 0.0]),
            ("j2".to_string(), [0.1, 0.0, 0.0], [0.0, 0.0, 0.0]),
        ];
        let out = spliced_urdf(text, &edits, Some(Path::new("/arm"))).unwrap();
        assert!(
            out.contains(r#"<joint name="j1"><origin xyz="9 9 9"/></joint>"#),
            "{out}"
        );
        assert!(
            out.contains(r#"<origin xyz="0 0 0.25" rpy="0.5 0 0"/></joint>"#),
            "{out}"
        );
        assert!(
            out.contains(r#"<origin xyz="0.1 0 0" rpy="0 0 0"/><parent link="b"/>"#),
            "{out}"
        );
        assert!(out.contains(r#"filename="/arm/meshes/a.stl""#), "{out}");
        assert!(out.contains(r#"filename="package://p/b.stl""#), "{out}");
        roxmltree::Document::parse(&out).unwrap();
    }
}
