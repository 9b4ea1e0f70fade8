use super::*;
use crate::check::FieldError;

/// A small rover: four wheels on the body, a three-joint arm (yaw, pitch, roll) and its tool.
const ROVER: &str = r#"<?xml version="1.0"?>
<robot name="tester">
  <link name="body"><inertial><mass value="20"/><inertia ixx="0.3" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0.7"/></inertial></link>
  <link name="wheel_a"><inertial><mass value="1"/><inertia ixx="0.003" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003"/></inertial><collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.1" length="0.08"/></geometry></collision></link>
  <link name="wheel_b"><inertial><mass value="1"/><inertia ixx="0.003" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003"/></inertial><collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.1" length="0.08"/></geometry></collision></link>
  <link name="arm_yaw"><inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial><collision><geometry><cylinder radius="0.04" length="0.05"/></geometry></collision></link>
  <link name="arm_pitch"><inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial><collision><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.2"/></geometry></collision></link>
  <link name="arm_roll"><inertial><mass value="0.3"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/></inertial></link>
  <link name="tool"><inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial><collision><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.035" length="0.2"/></geometry></collision></link>
  <joint name="wheel_a" type="continuous"><parent link="body"/><child link="wheel_a"/><origin xyz="0 0.2 -0.1"/><axis xyz="0 1 0"/></joint>
  <joint name="wheel_b" type="continuous"><parent link="body"/><child link="wheel_b"/><origin xyz="0 -0.2 -0.1"/><axis xyz="0 1 0"/></joint>
  <joint name="yaw" type="revolute"><parent link="body"/><child link="arm_yaw"/><origin xyz="0.2 0 0.05"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="50" velocity="1"/></joint>
  <joint name="pitch" type="revolute"><parent link="arm_yaw"/><child link="arm_pitch"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="50" velocity="1"/></joint>
  <joint name="roll" type="revolute"><parent link="arm_pitch"/><child link="arm_roll"/><origin xyz="0.2 0 0"/><axis xyz="1 0 0"/><limit lower="-9" upper="9" effort="10" velocity="5"/></joint>
  <joint name="flange" type="fixed"><parent link="arm_roll"/><child link="tool"/><origin xyz="0.02 0 0"/></joint>
</robot>
"#;

fn source() -> UrdfSource {
    UrdfSource {
        path: "tester.urdf".into(),
        wheels: vec!["wheel_a".into(), "wheel_b".into()],
        arm_base: "body".into(),
        tool_link: "tool".into(),
        total_mass_kg: None,
        heading_deg: 0.0,
    }
}

/// `ROVER` with `from` (which must be in it) replaced by `to`.
fn edited(from: &str, to: &str) -> String {
    assert!(ROVER.contains(from), "the test rover has `{from}`");
    ROVER.replacen(from, to, 1)
}

/// The line (from 1) of `text`'s first line holding `marker`.
fn line_of(text: &str, marker: &str) -> usize {
    1 + text
        .lines()
        .position(|l| l.contains(marker))
        .expect("marker in the text")
}

/// The field, value and reason of a refusal.
fn refusal(text: &str, source: &UrdfSource) -> (String, String, String) {
    match read(text, "tester.urdf", source) {
        Err(ScenarioError::Invalid(FieldError {
            file,
            field,
            value,
            reason,
        })) => {
            assert_eq!(file, "tester.urdf");
            (field, value, reason)
        }
        other => panic!("expected a refusal by field, got {other:?}"),
    }
}

fn syntax_line(text: &str) -> usize {
    match read(text, "tester.urdf", &source()) {
        Err(ScenarioError::Syntax {
            file,
            line,
            message,
            ..
        }) => {
            assert_eq!(file, "tester.urdf");
            assert!(!message.is_empty());
            line
        }
        other => panic!("expected a syntax error, got {other:?}"),
    }
}

#[test]
fn rpy_is_roll_then_pitch_then_yaw_about_fixed_axes() {
    use std::f64::consts::FRAC_PI_2;
    // Roll a quarter turn about x takes y to z, then pitch a quarter about y takes z to x; the
    // other order (pitch first) would leave y where it is and roll it onto z.
    let r = frames::rotation([FRAC_PI_2, FRAC_PI_2, 0.0]);
    assert!(
        (r * DVec3::Y - DVec3::X).length() < 1e-15,
        "{:?}",
        r * DVec3::Y
    );
    // Any angles: R = Rz(yaw)·Ry(pitch)·Rx(roll).
    let (roll, pitch, yaw) = (0.3, -0.7, 1.1);
    let expected =
        DMat3::from_rotation_z(yaw) * DMat3::from_rotation_y(pitch) * DMat3::from_rotation_x(roll);
    let d = frames::rotation([roll, pitch, yaw]) - expected;
    let largest = d
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |a, b| a.max(b.abs()));
    assert!(largest < 1e-15, "differs from Rz·Ry·Rx by {largest:e}");
}

#[test]
fn the_test_rover_reads_with_wheel_joints_fixed_and_the_arm_to_the_tool() {
    let d = read(ROVER, "tester.urdf", &source()).expect("reads");
    assert_eq!(d.name, "tester");
    assert_eq!(d.bodies.len(), 7);
    assert!(matches!(d.bodies[1].joint, JointDescription::Fixed { .. }));
    assert_eq!(d.wheels[0].name, "a");
    assert_eq!(d.arm.joints, ["yaw", "pitch", "roll"]);
    // The wheel centres are 0.1 m below the body's origin, radius 0.1 m: the origin is 0.2 m up.
    assert_eq!(d.chassis_origin_m, [0.0, 0.0, 0.2]);
    // The tool cylinder runs 0–0.2 m along x from the flange, 0.02 m out of the roll link.
    let tip = DVec3::from_array(d.arm.tool_tip_m) - DVec3::new(0.22, 0.0, 0.0);
    assert!(tip.length() < 1e-15, "tip off by {tip:?} m");
}

#[test]
fn malformed_xml_is_a_syntax_error_at_its_line() {
    let text = edited(r#"<link name="arm_roll">"#, r#"<link name=arm_roll>"#);
    assert_eq!(syntax_line(&text), line_of(&text, "<link name=arm_roll>"));
}

#[test]
fn a_mismatched_end_tag_is_a_syntax_error_at_its_line() {
    let text = edited(
        r#"<axis xyz="1 0 0"/><limit lower="-9" upper="9" effort="10" velocity="5"/></joint>"#,
        r#"<axis xyz="1 0 0"/><limit lower="-9" upper="9" effort="10" velocity="5"/></jont>"#,
    );
    assert_eq!(syntax_line(&text), line_of(&text, "</jont>"));
}

#[test]
fn a_missing_attribute_or_a_bad_number_or_joint_type_is_a_syntax_error_at_its_line() {
    let missing = edited(r#"<mass value="0.3"/>"#, "<mass/>");
    assert_eq!(syntax_line(&missing), line_of(&missing, "<mass/>"));
    let number = edited(
        r#"<origin xyz="0.2 0 0"/>"#,
        r#"<origin xyz="0.2 0 zero"/>"#,
    );
    assert_eq!(syntax_line(&number), line_of(&number, "zero"));
    let kind = edited(
        r#"name="pitch" type="revolute""#,
        r#"name="pitch" type="sliding""#,
    );
    assert_eq!(syntax_line(&kind), line_of(&kind, "sliding"));
}

#[test]
fn a_wheel_link_without_a_collision_cylinder_is_refused() {
    let text = edited(
        r#"<collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.1" length="0.08"/></geometry></collision></link>
  <link name="wheel_b">"#,
        r#"</link>
  <link name="wheel_b">"#,
    );
    let (field, value, reason) = refusal(&text, &source());
    assert_eq!(
        (field.as_str(), value.as_str()),
        ("rover.wheels[0]", "wheel_a")
    );
    assert!(reason.contains("<collision> cylinder"), "{reason}");
}

#[test]
fn an_unknown_wheel_link_is_refused() {
    let mut s = source();
    s.wheels[1] = "wheel_x".into();
    let (field, value, reason) = refusal(ROVER, &s);
    assert_eq!(
        (field.as_str(), value.as_str()),
        ("rover.wheels[1]", "wheel_x")
    );
    assert!(reason.contains("no link"), "{reason}");
}

#[test]
fn a_prismatic_joint_is_refused_by_name() {
    let text = edited(
        r#"name="pitch" type="revolute""#,
        r#"name="pitch" type="prismatic""#,
    );
    let (field, value, _) = refusal(&text, &source());
    assert_eq!(
        (field.as_str(), value.as_str()),
        ("joint pitch.type", "prismatic")
    );
}

#[test]
fn a_mimic_with_an_offset_is_refused() {
    let text = edited(
        r#"<axis xyz="1 0 0"/>"#,
        r#"<axis xyz="1 0 0"/><mimic joint="pitch" multiplier="2" offset="0.1"/>"#,
    );
    let (field, value, _) = refusal(&text, &source());
    assert_eq!(
        (field.as_str(), value.as_str()),
        ("joint roll.mimic.offset", "0.1")
    );
}

#[test]
fn an_arm_that_does_not_end_at_the_tool_is_refused() {
    // The tool on a revolute joint of its own.
    let text = edited(
        r#"<joint name="flange" type="fixed"><parent link="arm_roll"/><child link="tool"/><origin xyz="0.02 0 0"/></joint>"#,
        r#"<joint name="flange" type="revolute"><parent link="arm_roll"/><child link="tool"/><origin xyz="0.02 0 0"/><limit effort="1" velocity="1"/></joint>"#,
    );
    let (field, value, reason) = refusal(&text, &source());
    assert_eq!(
        (field.as_str(), value.as_str()),
        ("rover.tool_link", "tool")
    );
    assert!(reason.contains("does not end at the tool"), "{reason}");
    // An arm base that is not on the way to the tool.
    let mut s = source();
    s.arm_base = "wheel_a".into();
    let (field, value, _) = refusal(ROVER, &s);
    assert_eq!(
        (field.as_str(), value.as_str()),
        ("rover.arm_base", "wheel_a")
    );
}
