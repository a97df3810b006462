//! Reading the parts of an SRDF (MoveIt's semantic robot description) the planner uses:
//! planning groups and the link pairs whose collisions are disabled.
//!
//! The XML is read with `roxmltree` (already in the build for COLLADA meshes); urdf-rs
//! only parses URDF.

use crate::error::{Error, Result};
use std::path::Path;

/// A `<group>`: the joints and links it names directly, its chains and its subgroups.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SrdfGroup {
    /// The group's name.
    pub name: String,
    /// `<chain base_link tip_link>` pairs, as `(base, tip)`.
    pub chains: Vec<(String, String)>,
    /// `<joint name>` entries (`<passive_joint>` ones are left out: they do not move).
    pub joints: Vec<String>,
    /// `<link name>` entries.
    pub links: Vec<String>,
    /// `<group name>` entries: other groups included whole.
    pub subgroups: Vec<String>,
}

/// The planning groups and allowed-collision pairs of an SRDF.
///
/// ```
/// use pathmodes::robot::Srdf;
/// let srdf = Srdf::parse(r#"<robot name="r">
///   <group name="arm"><chain base_link="base" tip_link="tool"/></group>
///   <group name="both"><group name="arm"/><joint name="grip"/></group>
///   <disable_collisions link1="base" link2="upper" reason="Adjacent"/>
/// </robot>"#, std::path::Path::new("r.srdf")).unwrap();
/// assert_eq!(srdf.groups.len(), 2);
/// assert_eq!(srdf.group("arm").unwrap().chains, [("base".to_string(), "tool".to_string())]);
/// assert_eq!(srdf.group("both").unwrap().subgroups, ["arm"]);
/// assert_eq!(srdf.disabled_collisions, [("base".to_string(), "upper".to_string())]);
/// assert!(Srdf::parse("<robot", std::path::Path::new("r.srdf")).is_err());
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Srdf {
    /// The `<robot name>`.
    pub name: String,
    /// The groups, in file order.
    pub groups: Vec<SrdfGroup>,
    /// `<disable_collisions link1 link2>` pairs, in file order.
    pub disabled_collisions: Vec<(String, String)>,
}

impl Srdf {
    /// Read the SRDF file at `path`.
    pub fn from_file(path: &Path) -> Result<Srdf> {
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, path)
    }

    /// Parse SRDF text; `path` is only used in error messages.
    pub fn parse(text: &str, path: &Path) -> Result<Srdf> {
        let parse = |message: String| Error::Parse {
            path: path.to_path_buf(),
            message,
        };
        let doc = roxmltree::Document::parse(text).map_err(|e| parse(e.to_string()))?;
        let root = doc.root_element();
        if root.tag_name().name() != "robot" {
            return Err(parse(format!(
                "the root element is <{}>, not <robot>",
                root.tag_name().name()
            )));
        }
        let attr = |node: roxmltree::Node, name: &str| -> Result<String> {
            node.attribute(name).map(str::to_string).ok_or_else(|| {
                let pos = doc.text_pos_at(node.range().start);
                parse(format!(
                    "line {}: <{}> has no {name:?} attribute",
                    pos.row,
                    node.tag_name().name()
                ))
            })
        };
        let mut srdf = Srdf {
            name: root.attribute("name").unwrap_or_default().to_string(),
            ..Default::default()
        };
        for node in root.children().filter(|n| n.is_element()) {
            match node.tag_name().name() {
                "group" => {
                    let mut group = SrdfGroup {
                        name: attr(node, "name")?,
                        ..Default::default()
                    };
                    for item in node.children().filter(|n| n.is_element()) {
                        match item.tag_name().name() {
                            "chain" => group
                                .chains
                                .push((attr(item, "base_link")?, attr(item, "tip_link")?)),
                            "joint" => group.joints.push(attr(item, "name")?),
                            "link" => group.links.push(attr(item, "name")?),
                            "group" => group.subgroups.push(attr(item, "name")?),
                            _ => {}
                        }
                    }
                    srdf.groups.push(group);
                }
                "disable_collisions" => srdf
                    .disabled_collisions
                    .push((attr(node, "link1")?, attr(node, "link2")?)),
                _ => {}
            }
        }
        Ok(srdf)
    }

    /// The group called `name`.
    pub fn group(&self, name: &str) -> Option<&SrdfGroup> {
        self.groups.iter().find(|g| g.name == name)
    }

    /// The group names, comma-separated (for error messages).
    pub fn group_names(&self) -> String {
        let names: Vec<&str> = self.groups.iter().map(|g| g.name.as_str()).collect();
        if names.is_empty() {
            "(none)".into()
        } else {
            names.join(", ")
        }
    }
}
