//! The physical values of an MJCF file, checked before `rapier3d-mjcf`
//! loads it (it takes them as they are: a `geom size="-1" mass="-2"` loaded,
//! and its body, of no mass, never moved).
//!
//! Every element's attributes that the loader reads as magnitudes, where
//! they are written (so a bad value in a `<default>` class is found at the
//! class), in the file and in the files it `<include>`s:
//!
//! | element | attribute | must be |
//! |---|---|---|
//! | `geom` | `size` | positive (non-negative on a `plane`, whose 0 means infinite; not checked on `mesh`, `hfield`, `sdf`, whose size the shape sets) |
//! | `geom` | `mass`, `density` | non-negative (0 is MuJoCo's massless geom) |
//! | `inertial` | `mass`, `diaginertia` | positive |
//! | `inertial` | `fullinertia` | a positive definite matrix |
//! | `joint` | `damping`, `armature`, `stiffness`, `frictionloss` | non-negative |
//! | `compiler` | `boundmass`, `boundinertia` | non-negative |
//! | any | `pos`, `quat`, `euler`, `axisangle`, `xyaxes`, `zaxis`, `fromto`, `axis`, `gravity`, `range`, `ref`, `springref` | finite |
//!
//! and every number finite. A body left without mass by its geoms is
//! refused once loaded ([`crate::build`]). The error names the file, the
//! line, the element (with its `name` and its body's) and the attribute.

use std::path::Path;

/// Attributes whose numbers need only be finite.
const FINITE: [&str; 12] = [
    "pos",
    "quat",
    "euler",
    "axisangle",
    "xyaxes",
    "zaxis",
    "fromto",
    "axis",
    "gravity",
    "range",
    "ref",
    "springref",
];

/// Most nested `<include>`s followed.
const INCLUDE_DEPTH: usize = 8;

/// The rule an attribute's numbers must meet.
#[derive(Clone, Copy)]
enum Rule {
    Finite,
    NonNegative,
    Positive,
    PositiveDefinite,
}

/// The rule for `attr` of an element `tag` (of geom type `geom_type`).
fn rule(tag: &str, attr: &str, geom_type: Option<&str>) -> Option<Rule> {
    Some(match (tag, attr) {
        ("geom", "size") => match geom_type {
            Some("mesh" | "hfield" | "sdf") => Rule::Finite,
            Some("plane") | None => Rule::NonNegative,
            _ => Rule::Positive,
        },
        ("geom", "mass" | "density")
        | ("joint", "damping" | "armature" | "stiffness" | "frictionloss")
        | ("compiler", "boundmass" | "boundinertia") => Rule::NonNegative,
        ("inertial", "mass" | "diaginertia") => Rule::Positive,
        ("inertial", "fullinertia") => Rule::PositiveDefinite,
        (_, a) if FINITE.contains(&a) => Rule::Finite,
        _ => return None,
    })
}

/// Whether `values` meet `rule`, or what they must be.
fn meets(rule: Rule, values: &[f64]) -> Result<(), &'static str> {
    if !values.iter().all(|x| x.is_finite()) {
        return Err("must be finite");
    }
    match rule {
        Rule::Finite => Ok(()),
        Rule::NonNegative if values.iter().any(|&x| x < 0.0) => Err("must not be negative"),
        Rule::Positive if values.iter().any(|&x| x <= 0.0) => Err("must be positive"),
        Rule::PositiveDefinite => {
            let [xx, yy, zz, xy, xz, yz] = <[f64; 6]>::try_from(values).map_err(|_| "must be 6 numbers")?;
            let m = nalgebra::Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
            m.cholesky().map(|_| ()).ok_or("must be a positive definite inertia (ixx iyy izz ixy ixz iyz)")
        }
        _ => Ok(()),
    }
}

/// The type of a `geom`: its own `type`, else MuJoCo's default `sphere`
/// outside `<default>` classes when it takes no class (`None`: unknown,
/// a class may set it).
fn geom_type<'a>(node: roxmltree::Node<'a, '_>) -> Option<&'a str> {
    if let Some(t) = node.attribute("type") {
        return Some(t);
    }
    let classed = node.ancestors().any(|a| {
        a.has_tag_name("default") || a.attribute("childclass").is_some() || a.attribute("class").is_some()
    });
    (!classed).then_some("sphere")
}

/// Where `node` is, for a message: `line L: <tag name="..."> in body `b``.
fn describe(doc: &roxmltree::Document<'_>, node: roxmltree::Node<'_, '_>) -> String {
    let line = doc.text_pos_at(node.range().start).row;
    let tag = node.tag_name().name();
    let name = node.attribute("name").map_or(String::new(), |n| format!(" name=\"{n}\""));
    let body = node
        .ancestors()
        .skip(1)
        .find(|a| a.has_tag_name("body"))
        .and_then(|b| b.attribute("name"))
        .map_or(String::new(), |b| format!(" in body `{b}`"));
    format!("line {line}: <{tag}{name}>{body}")
}

/// Checks the MJCF text `xml` of `file` (and the files it includes,
/// relative to `base`, the main file's folder); the message names file,
/// line, element and attribute. Malformed XML is left to the loader.
pub(crate) fn check_mjcf(xml: &str, file: &Path, base: &Path) -> Result<(), String> {
    check_depth(xml, file, base, 0)
}

fn check_depth(xml: &str, file: &Path, base: &Path, depth: usize) -> Result<(), String> {
    let Ok(doc) = roxmltree::Document::parse(xml) else { return Ok(()) };
    for node in doc.descendants().filter(roxmltree::Node::is_element) {
        let tag = node.tag_name().name();
        if tag == "include" && depth < INCLUDE_DEPTH {
            if let Some(inner) = node.attribute("file") {
                let path = base.join(inner);
                if let Ok(text) = std::fs::read_to_string(&path) {
                    check_depth(&text, &path, base, depth + 1)?;
                }
            }
            continue;
        }
        let kind = if tag == "geom" { geom_type(node) } else { None };
        for attr in node.attributes() {
            let Some(r) = rule(tag, attr.name(), kind) else { continue };
            let values: Result<Vec<f64>, _> =
                attr.value().split_whitespace().map(str::parse::<f64>).collect();
            let problem = match &values {
                Ok(v) => meets(r, v).err(),
                Err(_) => Some("must be numbers"),
            };
            if let Some(problem) = problem {
                return Err(format!(
                    "{}, {}: attribute `{}` = \"{}\" {problem}",
                    file.display(),
                    describe(&doc, node),
                    attr.name(),
                    attr.value()
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::check_mjcf;
    use std::path::Path;

    fn check(xml: &str) -> Result<(), String> {
        check_mjcf(xml, Path::new("arm.xml"), Path::new("."))
    }

    #[test]
    fn bad_magnitudes_are_located_and_good_ones_pass() {
        let body = |geom: &str| {
            format!("<mujoco><worldbody>\n<body name=\"upper\">\n<joint axis=\"0 0 1\"/>\n{geom}\n</body></worldbody></mujoco>")
        };
        assert_eq!(check(&body(r#"<geom type="sphere" size="0.1" mass="2"/>"#)), Ok(()));
        assert_eq!(check(&body(r#"<geom type="plane" size="0 0 1"/>"#)), Ok(()));
        assert_eq!(check(&body(r#"<geom type="sphere" size="0.1" density="0"/>"#)), Ok(()));
        let err = check(&body(r#"<geom name="g" type="sphere" size="-1" mass="-2"/>"#)).expect_err("refused");
        assert_eq!(
            err,
            "arm.xml, line 4: <geom name=\"g\"> in body `upper`: attribute `size` = \"-1\" must be positive"
        );
        for (geom, attr, says) in [
            (r#"<geom size="0.1" mass="-2"/>"#, "mass", "must not be negative"),
            (r#"<geom type="box" size="0.1 0 0.1"/>"#, "size", "must be positive"),
            (r#"<geom size="0.1" density="nan"/>"#, "density", "must be finite"),
            (r#"<geom size="0.1" pos="0 inf 0"/>"#, "pos", "must be finite"),
            (r#"<geom size="0.1 x"/>"#, "size", "must be numbers"),
            (r#"<inertial pos="0 0 0" mass="0" diaginertia="1 1 1"/>"#, "mass", "must be positive"),
            (r#"<inertial pos="0 0 0" mass="1" diaginertia="1 -1 1"/>"#, "diaginertia", "must be positive"),
            (
                r#"<inertial pos="0 0 0" mass="1" fullinertia="1 1 1 2 0 0"/>"#,
                "fullinertia",
                "positive definite",
            ),
        ] {
            let err = check(&body(geom)).expect_err(geom);
            assert!(err.contains(&format!("attribute `{attr}`")) && err.contains(says), "{geom}: {err}");
            assert!(err.starts_with("arm.xml, line 4: <"), "{err}");
        }
        let joint = "<mujoco><worldbody><body name=\"b\"><joint damping=\"-1\"/></body></worldbody></mujoco>";
        assert!(check(joint).expect_err("refused").contains("attribute `damping`"));
        let default = "<mujoco><default><geom size=\"-0.1\"/></default></mujoco>";
        assert!(check(default).expect_err("refused").contains("<geom>: attribute `size`"));
    }
}
