//! The attribute and element readers the URDF parser is built from: each checks what it
//! reads (finite numbers within bounds, names a model file can carry) and names the
//! offending attribute's position in its error.
use nalgebra::Vector3;
use roxmltree::Node;

use crate::limits::MAX_URDF_NUMBER as MAX_NUMBER;
use crate::model::error::{Locator, ModelError};
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Reads URDF nodes of the text `loc` names, for errors located in it.
pub(super) struct Reader<'a> {
    pub(super) loc: &'a Locator<'a>,
}

impl Reader<'_> {
    pub(super) fn err(&self, node: Node, message: impl std::fmt::Display) -> ModelError {
        self.loc.at_offset(node.range().start, message)
    }

    pub(super) fn attr_err(
        &self,
        node: Node,
        attr: &str,
        message: impl std::fmt::Display,
    ) -> ModelError {
        let offset = node
            .attributes()
            .find(|a| a.name() == attr)
            .map_or(node.range().start, |a| a.range_value().start);
        self.loc.at_offset(offset, message)
    }

    /// The `name` of a `<link>`, `<joint>` or `<robot>`: not empty and without leading or
    /// trailing whitespace (model files trim names, so such a name would not survive a
    /// conversion).
    pub(super) fn name(&self, node: Node, what: &str) -> Result<String, ModelError> {
        let name = self.required(node, "name")?;
        if name.trim().is_empty() {
            return Err(self.attr_err(node, "name", format!("{what} name is empty")));
        }
        if name.trim() != name {
            return Err(self.attr_err(
                node,
                "name",
                format!(
                    "{what} name `{}` begins or ends with whitespace",
                    crate::text::excerpt(name)
                ),
            ));
        }
        if let Some(p) = crate::text::name_problem(name) {
            return Err(self.attr_err(node, "name", format!("{what} name {p}")));
        }
        Ok(name.to_string())
    }

    pub(super) fn required<'n>(
        &self,
        node: Node<'n, 'n>,
        attr: &str,
    ) -> Result<&'n str, ModelError> {
        node.attribute(attr).ok_or_else(|| {
            self.err(
                node,
                format!("<{}> needs a `{attr}` attribute", node.tag_name().name()),
            )
        })
    }

    /// Whitespace-separated finite numbers, exactly `n` of them.
    pub(super) fn numbers(
        &self,
        node: Node,
        attr: &str,
        n: usize,
    ) -> Result<Option<Vec<f64>>, ModelError> {
        let Some(text) = node.attribute(attr) else {
            return Ok(None);
        };
        let mut out = Vec::with_capacity(n);
        for item in text.split_whitespace() {
            match item.parse::<f64>() {
                Ok(v) if v.is_finite() && v.abs() > MAX_NUMBER => {
                    return Err(self.attr_err(
                        node,
                        attr,
                        format!(
                            "<{} {attr}>: {}",
                            node.tag_name().name(),
                            crate::limits::exceeded("a number", item, format!("{MAX_NUMBER:e}"))
                        ),
                    ));
                }
                Ok(v) if v.is_finite() => out.push(v),
                _ => {
                    return Err(self.attr_err(
                        node,
                        attr,
                        format!(
                            "<{} {attr}>: `{item}` is not a finite number",
                            node.tag_name().name()
                        ),
                    ));
                }
            }
        }
        if out.len() != n {
            return Err(self.attr_err(
                node,
                attr,
                format!(
                    "<{} {attr}> needs {n} numbers, got {} (`{text}`)",
                    node.tag_name().name(),
                    out.len()
                ),
            ));
        }
        Ok(Some(out))
    }

    pub(super) fn number(&self, node: Node, attr: &str) -> Result<Option<f64>, ModelError> {
        Ok(self.numbers(node, attr, 1)?.map(|v| v[0]))
    }

    pub(super) fn required_number(&self, node: Node, attr: &str) -> Result<f64, ModelError> {
        self.required(node, attr)?;
        Ok(self.number(node, attr)?.expect("present"))
    }

    pub(super) fn vec3(&self, node: Node, attr: &str, default: V3) -> Result<V3, ModelError> {
        Ok(self
            .numbers(node, attr, 3)?
            .map_or(default, |v| V3::new(v[0], v[1], v[2])))
    }

    /// `<origin xyz rpy>` of `parent`, identity when absent.
    pub(super) fn origin(&self, parent: Node) -> Result<Pose, ModelError> {
        let (xyz, rpy) = self.origin_values(parent)?;
        Ok(Pose::from_xyz_rpy(xyz, rpy))
    }

    /// The `<origin>` of `parent` as written: xyz (m) and rpy (rad), zeros when absent.
    pub(super) fn origin_values(&self, parent: Node) -> Result<([f64; 3], [f64; 3]), ModelError> {
        let Some(o) = child(parent, "origin") else {
            return Ok(([0.0; 3], [0.0; 3]));
        };
        let xyz = self.vec3(o, "xyz", V3::zeros())?;
        if xyz.amax() > crate::limits::MAX_LENGTH {
            return Err(self.attr_err(
                o,
                "xyz",
                format!(
                    "<origin xyz>: {}",
                    crate::limits::exceeded(
                        "a coordinate",
                        format!("{:e} m", xyz.amax()),
                        format!("{:e} m (1000 km)", crate::limits::MAX_LENGTH)
                    )
                ),
            ));
        }
        let rpy = self.vec3(o, "rpy", V3::zeros())?;
        Ok(([xyz.x, xyz.y, xyz.z], [rpy.x, rpy.y, rpy.z]))
    }

    pub(super) fn color(&self, material: Node) -> Result<Option<[f32; 4]>, ModelError> {
        let Some(c) = child(material, "color") else {
            return Ok(None);
        };
        Ok(self
            .numbers(c, "rgba", 4)?
            .map(|v| [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }

    pub(super) fn positive(&self, node: Node, attr: &str) -> Result<f64, ModelError> {
        let v = self.required_number(node, attr)?;
        if v <= 0.0 {
            return Err(self.attr_err(
                node,
                attr,
                format!(
                    "<{} {attr}> must be positive, got {v}",
                    node.tag_name().name()
                ),
            ));
        }
        Ok(v)
    }
}

/// The first child element of `node` named `tag`.
pub(super) fn child<'a, 'i>(node: Node<'a, 'i>, tag: &str) -> Option<Node<'a, 'i>> {
    node.children().find(|n| n.has_tag_name(tag))
}
