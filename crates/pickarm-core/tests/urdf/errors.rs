//! URDF inertials, trees and names that cannot be compiled or converted are located errors.
use super::*;

/// Three links on two continuous joints and a fixed tool joint; line 4 holds the only
/// `<inertial>`, lines 7 to 9 the joints (each at column 3).
const THREE: &str = r#"<?xml version="1.0"?>
<robot name="three">
  <link name="base"/>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial></link>
  <link name="l2"/>
  <link name="tip"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
  <joint name="j3" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="0.2 0 0"/></joint>
</robot>
"#;

/// The error of [`THREE`] with each `(from, to)` replaced once.
fn three_error(edits: &[(&str, &str)]) -> String {
    let mut text = THREE.to_string();
    for (from, to) in edits {
        assert!(text.contains(from), "{from}");
        text = text.replacen(from, to, 1);
    }
    urdf_error(&text)
}

/// `<inertia>` gets the model file's checks of a part's inertia (finite, positive
/// semi-definite, triangle inequality), located at the element; `<mass>` must be finite
/// and not negative.
#[test]
fn urdf_inertials_a_body_cannot_have_are_located_errors() {
    let (model, _) = load_urdf_str(THREE, "ok.urdf", None, &UrdfOptions::default()).unwrap();
    assert_eq!(model.dof(), 2);
    let psd = "bad.urdf:4:46: link `l1`: inertia must be finite and positive semi-definite";
    assert_eq!(three_error(&[("izz=\"0.01\"", "izz=\"-5\"")]), psd);
    // Positive moments, but indefinite (eigenvalues 0.06 and -0.04).
    assert_eq!(
        three_error(&[("iyy=\"0.01\"", "iyy=\"0.01\" ixy=\"0.05\"")]),
        psd
    );
    assert_eq!(
        three_error(&[("izz=\"0.01\"", "izz=\"0.5\"")]),
        "bad.urdf:4:46: link `l1`: no rigid body has this inertia: its principal moments \
         1.0000e-2, 1.0000e-2, 5.0000e-1 kg m² break the triangle inequality (each must be at \
         most the sum of the other two; 10 % is allowed for rounding)"
    );
    assert_eq!(
        three_error(&[("value=\"1\"", "value=\"-1\"")]),
        "bad.urdf:4:42: link `l1`: mass must not be negative, got -1"
    );
    assert_eq!(
        three_error(&[("value=\"1\"", "value=\"inf\"")]),
        "bad.urdf:4:42: <mass value>: `inf` is not a finite number"
    );
    // 9 % over the triangle inequality is rounding: accepted, and the D-H file the
    // converter writes from it loads with its `[mechanism]`.
    use pickarm_core::convert::model_to_toml;
    use pickarm_core::mbd::{load_mechanism_str, mechanism_from_model};
    use pickarm_core::model::Convention;
    let text = THREE.replace("izz=\"0.01\"", "izz=\"0.0218\"");
    let (model, _) = load_urdf_str(&text, "ok.urdf", None, &UrdfOptions::default()).unwrap();
    let mech = mechanism_from_model(&model);
    let (toml, _) = model_to_toml(&model, Some(&mech), Convention::Standard).unwrap();
    load_mechanism_str(&toml, "x.toml").unwrap();
}

/// A joint from a link to itself, a link with two parent joints and a loop of joints are
/// errors at the joint that breaks the tree, naming the links and joints.
#[test]
fn urdf_joints_that_break_the_tree_are_located_errors() {
    assert_eq!(
        three_error(&[(
            "<parent link=\"l1\"/><child link=\"l2\"/>",
            "<parent link=\"l2\"/><child link=\"l2\"/>"
        )]),
        "bad.urdf:8:3: joint `j2`: parent and child are the same link `l2` (a joint connects two links)"
    );
    assert_eq!(
        three_error(&[("<child link=\"tip\"/>", "<child link=\"l1\"/>")]),
        "bad.urdf:9:3: link `l1` has two parent joints, `j1` and `j3` (a URDF is a tree)"
    );
    // l2 -> l1 -> l2: closed by j2.
    assert_eq!(
        three_error(&[("<parent link=\"base\"/>", "<parent link=\"l2\"/>")]),
        "bad.urdf:8:3: joint `j2` closes a cycle: the joints `j1`, `j2` form the loop \
         `l2` -> `l1` -> `l2` (a URDF is a tree)"
    );
    // tip -> l1 -> l2 -> tip: closed by the last of them in the file, j3.
    assert_eq!(
        three_error(&[("<parent link=\"base\"/>", "<parent link=\"tip\"/>")]),
        "bad.urdf:9:3: joint `j3` closes a cycle: the joints `j1`, `j2`, `j3` form the loop \
         `tip` -> `l1` -> `l2` -> `tip` (a URDF is a tree)"
    );
    // A loop of 40 000 links: found in linear time, 20 of them named.
    let n = 40_000;
    let mut big = String::from("<robot name=\"big\">\n<link name=\"base\"/>\n");
    for k in 0..n {
        big.push_str(&format!("<link name=\"l{k}\"/>\n"));
    }
    for k in 0..n {
        big.push_str(&format!(
            "<joint name=\"j{k}\" type=\"fixed\"><parent link=\"l{k}\"/><child link=\"l{}\"/></joint>\n",
            (k + 1) % n
        ));
    }
    big.push_str("</robot>\n");
    let e = urdf_error(&big);
    assert!(
        e.starts_with(&format!(
            "bad.urdf:{}:1: joint `j{}` closes a cycle: the joints `j0`, `j1`,",
            n + 2 + n,
            n - 1
        )),
        "{e}"
    );
    assert!(
        e.contains("... (40000 links in all) -> `l0` (a URDF is a tree)") && e.len() < 1000,
        "{e}"
    );
}

/// Empty names (or names only TOML's trimming would change) are errors at the name.
#[test]
fn urdf_names_that_cannot_be_converted_are_located_errors() {
    assert_eq!(
        three_error(&[("<link name=\"l2\"/>", "<link name=\"\"/>")]),
        "bad.urdf:5:15: link name is empty"
    );
    assert_eq!(
        three_error(&[("<link name=\"l2\"/>", "<link name=\" &#9;\"/>")]),
        "bad.urdf:5:15: link name is empty"
    );
    assert_eq!(
        three_error(&[("joint name=\"j2\"", "joint name=\"\"")]),
        "bad.urdf:8:16: joint name is empty"
    );
    assert_eq!(
        three_error(&[("joint name=\"j2\"", "joint name=\"j2&#10;\"")]),
        "bad.urdf:8:16: joint name `j2\\u{a}` begins or ends with whitespace"
    );
    assert_eq!(
        three_error(&[("robot name=\"three\"", "robot name=\"\"")]),
        "bad.urdf:2:14: robot name is empty"
    );
}

/// Names with quotes, backslashes and other printable characters survive URDF -> D-H
/// file -> load, in the robot links and in the `[mechanism]` parts; a name with a
/// control character (a terminal escape, a line break, C1) is refused where it stands
/// (issue 19: names are printed in terminals, CSV headers and reports).
#[test]
fn urdf_names_with_quotes_convert_to_toml_and_control_characters_are_refused() {
    use pickarm_core::convert::model_to_toml;
    use pickarm_core::mbd::{load_mechanism_str, mass_properties_table, mechanism_from_model};
    use pickarm_core::model::{Convention, load_model_str};
    for (bad, code) in [
        ("a&#10;b", "000A"),
        ("del&#127;", "007F"),
        ("c1&#155;x", "009B"),
    ] {
        assert_eq!(
            three_error(&[("<link name=\"l2\"/>", &format!("<link name=\"{bad}\"/>"))]),
            format!(
                "bad.urdf:5:15: link name contains the control character U+{code} (names may not: they are printed in terminals, CSV and reports)"
            )
        );
    }
    let link = "a\"b c\\d e é";
    let joint = "j\"2\\ x";
    let xml = |s: &str| {
        s.replace('&', "&amp;")
            .replace('"', "&quot;")
            .replace('\n', "&#10;")
            .replace('\t', "&#9;")
            .replace('\r', "&#13;")
    };
    let text = THREE
        .replace("\"l1\"", &format!("\"{}\"", xml(link)))
        .replace("name=\"j2\"", &format!("name=\"{}\"", xml(joint)));
    let (model, _) = load_urdf_str(&text, "q.urdf", None, &UrdfOptions::default()).unwrap();
    let names: Vec<&str> = model.joints().iter().map(|j| j.name()).collect();
    assert_eq!(names, ["j1", joint]);
    let mech = mechanism_from_model(&model);
    for convention in [Convention::Standard, Convention::Modified] {
        let (toml, _) = model_to_toml(&model, Some(&mech), convention).unwrap();
        let back = load_model_str(&toml, "x.toml").unwrap();
        let names: Vec<&str> = back.joints().iter().map(|j| j.name()).collect();
        assert_eq!(names, ["j1", joint], "{toml}");
        let parts: Vec<String> =
            mass_properties_table(&load_mechanism_str(&toml, "x.toml").unwrap())
                .into_iter()
                .map(|p| p.name)
                .collect();
        assert!(parts.iter().any(|p| p == link), "{parts:?}\n{toml}");
    }
}
