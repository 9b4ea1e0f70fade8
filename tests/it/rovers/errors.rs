//! Bad descriptions are refused before anything runs, naming the description's file, the field path
//! and the value.

use coresim::scenario::{
    self, JointDescription, MassPart, Rover, RoverDescription, Scenario, from_ron,
};

/// Rocky 8's description, edited by `edit`, compiled; the error's text.
fn refused(edit: impl FnOnce(&mut RoverDescription)) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/rovers/rocky8.ron");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut d: RoverDescription = from_ron(&text, "rocky8.ron").expect("the bundled one parses");
    edit(&mut d);
    let s = Scenario {
        rover: Rover::Tree {
            description: Box::new(d),
            file: Some("bad_rover.ron".into()),
        },
        ..Scenario::default()
    };
    match coresim::model::compile(&s, "scenario.ron") {
        Ok(_) => panic!("the edited description compiled"),
        Err(e) => e.to_string(),
    }
}

fn body(d: &mut RoverDescription, name: &str) -> usize {
    d.bodies.iter().position(|b| b.name == name).unwrap()
}

#[test]
fn the_bundled_description_compiles() {
    let s = scenario::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("assets/scenarios/rocky8_tree_flat.ron"),
    )
    .unwrap();
    let m = coresim::model::compile(&s, "rocky8_tree_flat.ron").unwrap();
    assert_eq!(m.layout.wheel_names, ["lf", "lm", "lr", "rf", "rm", "rr"]);
    assert_eq!(m.tree.bodies.len(), 10);
    assert!((m.mass_kg() - 62.0).abs() < 1e-12);
}

#[test]
fn a_parent_that_does_not_exist() {
    let e = refused(|d| {
        let i = body(d, "bogie_l");
        d.bodies[i].parent = Some("rocker_x".into());
    });
    assert_eq!(
        e,
        "bad_rover.ron: field `rover.bodies[3].parent` = rocker_x: names no body of the rover"
    );
}

#[test]
fn a_loop_in_the_tree() {
    let e = refused(|d| {
        let (a, b) = (body(d, "rocker_l"), body(d, "bogie_l"));
        d.bodies[a].parent = Some("bogie_l".into());
        d.bodies[b].parent = Some("rocker_l".into());
    });
    assert!(
        e.contains("`rover.bodies[1].parent` = bogie_l") && e.contains("loop"),
        "{e}"
    );
}

#[test]
fn a_body_without_mass_or_with_a_bad_inertia() {
    let e = refused(|d| {
        let i = body(d, "arm_elbow");
        d.bodies[i].mass.clear();
    });
    assert!(
        e.contains("`rover.bodies[13].mass`") && e.contains("mass > 0"),
        "{e}"
    );
    let e = refused(|d| {
        let i = body(d, "arm_elbow");
        d.bodies[i].mass = vec![MassPart::Box {
            mass_kg: -1.0,
            center_m: [0.0; 3],
            size_m: [0.1; 3],
        }];
    });
    assert_eq!(
        e,
        "bad_rover.ron: field `rover.bodies[13].mass[0].mass_kg` = -1: must be > 0"
    );
    let e = refused(|d| {
        let i = body(d, "arm_elbow");
        d.bodies[i].mass = vec![MassPart::Inertial {
            mass_kg: 1.0,
            com_m: [0.1, 0.0, 0.0],
            inertia_kgm2: [[1e-3, 0.0, 0.0], [0.0, -1e-3, 0.0], [0.0, 0.0, 1e-3]],
        }];
    });
    assert!(
        e.contains("`rover.bodies[13].mass[0].inertia_kgm2`") && e.contains("positive definite"),
        "{e}"
    );
}

#[test]
fn a_wheel_on_no_body_or_without_a_radius() {
    let e = refused(|d| d.wheels[2].body = "wheel_xx".into());
    assert_eq!(
        e,
        "bad_rover.ron: field `rover.wheels[2].body` = wheel_xx: names no body of the rover"
    );
    let e = refused(|d| d.wheels[0].radius_m = 0.0);
    assert_eq!(
        e,
        "bad_rover.ron: field `rover.wheels[0].radius_m` = 0: must be > 0"
    );
}

#[test]
fn a_mimic_of_a_mimic_or_of_itself() {
    let e = refused(|d| {
        let i = body(d, "bogie_r");
        d.bodies[i].joint = JointDescription::Mimic {
            name: "bogie_r".into(),
            of: "rocker_r".into(),
            ratio: 1.0,
            origin_m: [-0.19, 0.0, -0.07],
            axis: [0.0, 1.0, 0.0],
        };
    });
    assert!(
        e.contains("`rover.bodies[4].joint.of` = rocker_r") && e.contains("another mimic"),
        "{e}"
    );
    let e = refused(|d| {
        let i = body(d, "rocker_r");
        if let JointDescription::Mimic { of, .. } = &mut d.bodies[i].joint {
            *of = "rocker_r".into();
        }
    });
    assert!(e.contains("follows itself"), "{e}");
}

#[test]
fn an_arm_chain_that_does_not_end_at_the_tool() {
    let e = refused(|d| {
        let i = body(d, "tool");
        d.bodies[i].parent = Some("arm_wrist".into());
    });
    assert!(
        e.contains("`rover.arm.tool` = tool") && e.contains("must end at the tool"),
        "{e}"
    );
    let e = refused(|d| d.arm.joints.swap(1, 2));
    assert!(
        e.contains("`rover.arm.joints[1]` = joint3") && e.contains("chain"),
        "{e}"
    );
}

#[test]
fn a_per_joint_list_of_the_wrong_length_names_the_arm_joint_count() {
    let mut s = Scenario::default();
    s.arm.kp_nm_per_rad.pop();
    let e = coresim::model::compile(&s, "s.ron")
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "s.ron: field `arm.kp_nm_per_rad` = 4 values: needs one value per arm joint: the arm has 5 (`arm.links`)"
    );
}
