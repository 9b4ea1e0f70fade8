//! URDF rovers: `assets/rovers/rocky8.urdf` is the family's Rocky 8 (the compiled tree, the settled
//! wheel loads, the tool tip); a URDF written here — a four-joint arm on a four-wheel chassis, with
//! turned joint frames — compiles with its frames baked parallel and stands its whole weight on its
//! wheels.

use coresim::dynamics::Tree;
use coresim::math::{DMat3, DVec3};

use coresim::scenario::{self, JointDescription, MassPart, Rover};

use crate::common::{prepared, prepared_from, run, scratch};

/// |a − b| / |b| for vectors; 0 when both are zero.
fn rel_vec(a: DVec3, b: DVec3) -> f64 {
    let d = (a - b).length();
    if d == 0.0 { 0.0 } else { d / b.length() }
}

/// Largest entry difference over the largest entry of `b`.
fn rel_mat(a: DMat3, b: DMat3) -> f64 {
    let largest = |m: DMat3| {
        m.to_cols_array()
            .iter()
            .fold(0.0_f64, |x, y| x.max(y.abs()))
    };
    let d = largest(a - b);
    if d == 0.0 { 0.0 } else { d / largest(b) }
}

/// The largest relative difference of the trees' body masses, joint origins and axes, centres of
/// mass and inertias; the trees must have the same bodies, parents and coordinates.
fn tree_difference(a: &Tree, b: &Tree) -> f64 {
    assert_eq!(a.bodies.len(), b.bodies.len(), "body count");
    assert_eq!(a.dofs, b.dofs, "coordinate count");
    let mut worst = 0.0_f64;
    for (i, (x, y)) in a.bodies.iter().zip(&b.bodies).enumerate() {
        assert_eq!(x.parent, y.parent, "body {i}'s parent");
        assert_eq!(x.dof, y.dof, "body {i}'s coordinate and ratio");
        for d in [
            (x.mass_kg - y.mass_kg).abs() / y.mass_kg,
            rel_vec(x.origin, y.origin),
            rel_vec(x.axis, y.axis),
            rel_vec(x.com, y.com),
            rel_mat(x.inertia, y.inertia),
        ] {
            worst = worst.max(d);
        }
    }
    worst
}

#[test]
fn rocky8_from_urdf_is_the_family_rocky8() {
    let family = prepared("rocky8_flat.ron");
    let urdf = prepared("rocky8_urdf_flat.ron");
    let (f, u) = (&family.model, &urdf.model);
    assert_eq!(u.layout.wheel_names, f.layout.wheel_names);
    assert_eq!(u.layout.joint_names, f.layout.joint_names);
    let mass = (u.tree.mass_kg() - f.tree.mass_kg()).abs();
    assert!(mass <= 1e-12, "total mass differs by {mass:e} kg");

    let tree = tree_difference(&u.tree, &f.tree);
    eprintln!("tree: largest relative difference {tree:e}");
    assert!(tree <= 1e-12, "trees differ by {tree:e} (relative)");

    // Wheels, tool and the arm's ground points, m: the same to rounding.
    const M: f64 = 1e-12;
    for (w, (a, b)) in u.wheels.iter().zip(&f.wheels).enumerate() {
        assert_eq!(a.dyn_body, b.dyn_body, "wheel {w}'s body");
        assert!((a.center - b.center).length() <= M, "wheel {w} centre");
        assert!(
            (a.axle - b.axle).length() <= M,
            "wheel {w} axle {:?}",
            a.axle
        );
        assert_eq!(
            (a.radius_m, a.width_m),
            (b.radius_m, b.width_m),
            "wheel {w} size"
        );
    }
    let (a, b) = (&u.tool, &f.tool);
    assert!((a.mass_kg - b.mass_kg).abs() <= M, "tool mass");
    for (what, x, y) in [
        ("mount", a.mount, b.mount),
        ("tip", a.tip, b.tip),
        ("axis", a.axis, b.axis),
        ("com", a.com, b.com),
    ] {
        assert!((x - y).length() <= M, "tool {what}: {x:?} vs {y:?}");
    }
    assert!(rel_mat(a.inertia, b.inertia) <= M, "tool inertia");
    assert_eq!(u.arm_points.len(), f.arm_points.len(), "arm ground points");
    for (a, b) in u.arm_points.iter().zip(&f.arm_points) {
        assert_eq!(
            (&a.name, a.dyn_body, a.tool_tip),
            (&b.name, b.dyn_body, b.tool_tip)
        );
        assert!(
            (a.local - b.local).length() <= M,
            "{}: {:?} vs {:?}",
            a.name,
            a.local,
            b.local
        );
        assert!((a.radius_m - b.radius_m).abs() <= M, "{} radius", a.name);
    }

    // The settled start, a tenth of a second on (the start's own snapshot has no contact forces yet).
    let (fs, us) = (
        run(&family, None, 0.1, |_| {}).snapshot,
        run(&urdf, None, 0.1, |_| {}).snapshot,
    );
    let mut loads = 0.0_f64;
    for w in 0..f.wheels.len() {
        let (a, b) = (us.wheels[w].normal_n, fs.wheels[w].normal_n);
        assert!(b > 0.0, "wheel {w} carries the family's rover ({b} N)");
        loads = loads.max((a - b).abs() / b);
    }
    eprintln!("rest wheel loads: largest relative difference {loads:e}");
    assert!(
        loads <= 1e-9,
        "rest wheel loads differ by {loads:e} (relative)"
    );

    assert!(
        fs.tool_tip.x > 0.5,
        "the family's tool tip {:?} m is ahead",
        fs.tool_tip
    );
    let tip = (us.tool_tip - fs.tool_tip).length();
    eprintln!("tool tip: {tip:e} m apart");
    assert!(tip <= 1e-9, "tool tips {tip:e} m apart");
}

/// A four-wheel rover (a rocker each side, coupled by the differential) with a yaw, pitch, pitch, roll
/// arm. The left rocker's frame is turned half a turn about z and the arm's a quarter turn from the
/// yaw joint out, so their joints' origins and axes, the shoulder's inertial (itself turned about x)
/// and the collision cylinders are all written in turned frames.
const FOUR_WHEELER: &str = r#"<?xml version="1.0"?>
<robot name="Four-wheeler">
  <link name="body">
    <inertial><mass value="30"/><inertia ixx="0.44" ixy="0" ixz="0" iyy="0.66" iyz="0" izz="1.0"/></inertial>
    <visual><geometry><box size="0.5 0.4 0.12"/></geometry></visual>
  </link>
  <link name="rocker_l"><inertial><origin xyz="0 0 -0.05"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial></link>
  <link name="rocker_r"><inertial><origin xyz="0 0 -0.05"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial></link>
  <link name="wheel_lf">
    <inertial><mass value="1.2"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.004"/></inertial>
    <collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.1" length="0.1"/></geometry></collision>
  </link>
  <link name="wheel_lr">
    <inertial><mass value="1.2"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.004"/></inertial>
    <collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.1" length="0.1"/></geometry></collision>
  </link>
  <link name="wheel_rf">
    <inertial><mass value="1.2"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.004"/></inertial>
    <collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.1" length="0.1"/></geometry></collision>
  </link>
  <link name="wheel_rr">
    <inertial><mass value="1.2"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.004"/></inertial>
    <collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.1" length="0.1"/></geometry></collision>
  </link>
  <link name="arm_yaw">
    <inertial><origin xyz="0 0 0.03"/><mass value="0.8"/><inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0008"/></inertial>
    <collision><origin xyz="0 0 0.03"/><geometry><cylinder radius="0.04" length="0.06"/></geometry></collision>
  </link>
  <link name="arm_shoulder">
    <!-- A cylinder along the link's -y (the rover's x): its inertia written about its own z. -->
    <inertial><origin xyz="0 -0.125 0" rpy="1.5707963267948966 0 0"/><mass value="1.2"/><inertia ixx="0.00652" ixy="0" ixz="0" iyy="0.00652" iyz="0" izz="0.00054"/></inertial>
    <collision><origin xyz="0 -0.125 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.03" length="0.25"/></geometry></collision>
  </link>
  <link name="arm_elbow">
    <inertial><origin xyz="0 -0.125 0"/><mass value="1"/><inertia ixx="0.005404" ixy="0" ixz="0" iyy="0.000392" iyz="0" izz="0.005404"/></inertial>
    <collision><origin xyz="0 -0.125 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.028" length="0.25"/></geometry></collision>
  </link>
  <link name="arm_roll">
    <inertial><origin xyz="0 -0.025 0"/><mass value="0.4"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.00025" iyz="0" izz="0.0002"/></inertial>
    <collision><origin xyz="0 -0.025 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.035" length="0.05"/></geometry></collision>
  </link>
  <link name="tool">
    <inertial><origin xyz="0 -0.1 0"/><mass value="1.5"/><inertia ixx="0.0056" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0056"/></inertial>
    <collision><origin xyz="0 -0.1 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.04" length="0.2"/></geometry></collision>
  </link>
  <!-- The left rocker's frame is turned half a turn: its x points back, its y right. -->
  <joint name="differential" type="revolute">
    <parent link="body"/><child link="rocker_l"/>
    <origin xyz="0 0.22 -0.05" rpy="0 0 3.141592653589793"/><axis xyz="0 -1 0"/>
    <limit lower="-0.4" upper="0.4" effort="0" velocity="100"/>
  </joint>
  <joint name="rocker_r" type="revolute">
    <parent link="body"/><child link="rocker_r"/>
    <origin xyz="0 -0.22 -0.05"/><axis xyz="0 1 0"/>
    <limit lower="-0.4" upper="0.4" effort="0" velocity="100"/>
    <mimic joint="differential" multiplier="-1"/>
  </joint>
  <joint name="wheel_lf" type="continuous"><parent link="rocker_l"/><child link="wheel_lf"/><origin xyz="-0.3 -0.06 -0.1"/><axis xyz="0 1 0"/></joint>
  <joint name="wheel_lr" type="continuous"><parent link="rocker_l"/><child link="wheel_lr"/><origin xyz="0.3 -0.06 -0.1"/><axis xyz="0 1 0"/></joint>
  <joint name="wheel_rf" type="continuous"><parent link="rocker_r"/><child link="wheel_rf"/><origin xyz="0.3 -0.06 -0.1"/><axis xyz="0 1 0"/></joint>
  <joint name="wheel_rr" type="continuous"><parent link="rocker_r"/><child link="wheel_rr"/><origin xyz="-0.3 -0.06 -0.1"/><axis xyz="0 1 0"/></joint>
  <!-- The arm's frames are turned a quarter turn about z: x points left, y back. -->
  <joint name="joint1" type="revolute">
    <parent link="body"/><child link="arm_yaw"/>
    <origin xyz="0.2 0.1 0.06" rpy="0 0 1.5707963267948966"/><axis xyz="0 0 1"/>
    <limit lower="-3.3" upper="3.3" effort="80" velocity="1.5"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="arm_yaw"/><child link="arm_shoulder"/>
    <origin xyz="0 0 0.06"/><axis xyz="1 0 0"/>
    <limit lower="-1.7" upper="1.7" effort="160" velocity="1.5"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="arm_shoulder"/><child link="arm_elbow"/>
    <origin xyz="0 -0.25 0"/><axis xyz="1 0 0"/>
    <limit lower="-2.7" upper="2.7" effort="110" velocity="1.5"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="arm_elbow"/><child link="arm_roll"/>
    <origin xyz="0 -0.25 0"/><axis xyz="0 -1 0"/>
    <limit lower="-17" upper="17" effort="30" velocity="10"/>
  </joint>
  <joint name="tool_flange" type="fixed"><parent link="arm_roll"/><child link="tool"/><origin xyz="0 -0.05 0"/></joint>
</robot>
"#;

const FOUR_WHEELER_SCENARIO: &str = r#"Scenario(
    name: "Four-wheeler from URDF, flat ground, arm extended forward",
    tick_rate_hz: 1000,
    gravity_mps2: 3.693,
    duration_s: 1.0,
    terrain: (slope_deg: 0.0),
    rover: Urdf(
        path: "four_wheeler.urdf",
        wheels: ["wheel_lf", "wheel_lr", "wheel_rf", "wheel_rr"],
        arm_base: "body",
        tool_link: "tool",
    ),
    arm: (
        joint_targets_deg: [0.0, 0.0, 0.0, 0.0],
        kp_nm_per_rad: [8000.0, 8000.0, 5000.0, 300.0],
        kd_nms_per_rad: [160.0, 160.0, 80.0, 1.0],
        torque_limit_nm: [80.0, 160.0, 110.0, 30.0],
    ),
    limits: (
        arm_deg: [(-190.0, 190.0), (-100.0, 100.0), (-160.0, 160.0), (-1000.0, 1000.0)],
        arm_rate_radps: [1.5, 1.5, 1.5, 10.0],
    ),
)"#;

fn near(a: [f64; 3], b: [f64; 3]) -> bool {
    (DVec3::from_array(a) - DVec3::from_array(b)).length() <= 1e-12
}

#[test]
fn a_urdf_with_turned_frames_compiles_parallel_and_stands_on_its_wheels() {
    let dir = scratch("urdf_four_wheeler");
    std::fs::write(dir.join("four_wheeler.urdf"), FOUR_WHEELER).expect("URDF written");
    let path = dir.join("four_wheeler.ron");
    std::fs::write(&path, FOUR_WHEELER_SCENARIO).expect("scenario written");
    let s = scenario::load(&path).expect("scenario and URDF read");

    // The frames baked parallel to the rover's, m (to rounding, 1e-12).
    let Rover::Tree { description: d, .. } = &s.rover else {
        panic!("the URDF is read into a tree description")
    };
    let body = |name: &str| d.bodies.iter().find(|b| b.name == name).expect(name);
    let joint = |name: &str| match &body(name).joint {
        JointDescription::Revolute { origin_m, axis, .. }
        | JointDescription::Mimic { origin_m, axis, .. } => (*origin_m, *axis),
        JointDescription::Fixed { origin_m } => (*origin_m, [0.0; 3]),
        JointDescription::Root => panic!("{name} is the root"),
    };
    assert!(matches!(
        body("rocker_r").joint,
        JointDescription::Mimic { ratio: -1.0, .. }
    ));
    assert!(
        near(joint("rocker_l").1, [0.0, 1.0, 0.0]),
        "differential axis"
    );
    assert!(
        near(joint("wheel_lf").0, [0.3, 0.06, -0.1]),
        "front left wheel"
    );
    assert!(
        near(joint("wheel_lr").0, [-0.3, 0.06, -0.1]),
        "rear left wheel"
    );
    assert!(
        near(joint("arm_shoulder").1, [0.0, 1.0, 0.0]),
        "shoulder pitch axis"
    );
    assert!(near(joint("arm_elbow").0, [0.25, 0.0, 0.0]), "elbow joint");
    assert!(
        near(joint("arm_elbow").1, [0.0, 1.0, 0.0]),
        "elbow pitch axis"
    );
    assert!(near(joint("arm_roll").1, [1.0, 0.0, 0.0]), "roll axis");
    let [
        MassPart::Inertial {
            com_m,
            inertia_kgm2,
            ..
        },
    ] = body("arm_shoulder").mass.as_slice()
    else {
        panic!("the shoulder has one inertial")
    };
    assert!(near(*com_m, [0.125, 0.0, 0.0]), "shoulder com {com_m:?}");
    let expected = [
        [0.00054, 0.0, 0.0],
        [0.0, 0.00652, 0.0],
        [0.0, 0.0, 0.00652],
    ];
    for (row, want) in inertia_kgm2.iter().zip(&expected) {
        assert!(near(*row, *want), "shoulder inertia {inertia_kgm2:?}");
    }
    assert_eq!(d.chassis_origin_m, [0.0, 0.0, 0.25]);
    assert!(
        near(d.arm.tool_mount_m, [0.05, 0.0, 0.0]),
        "{:?}",
        d.arm.tool_mount_m
    );
    assert!(
        near(d.arm.tool_tip_m, [0.25, 0.0, 0.0]),
        "{:?}",
        d.arm.tool_tip_m
    );
    let points: Vec<(&str, &str, f64)> = d
        .arm
        .ground_points
        .iter()
        .map(|p| (p.name.as_str(), p.body.as_str(), p.radius_m))
        .collect();
    assert_eq!(
        points,
        [
            ("elbow", "arm_elbow", 0.03),
            ("roll joint", "arm_roll", 0.035),
            ("tool mount", "arm_roll", 0.04),
            ("tool middle", "arm_roll", 0.04),
        ]
    );

    // Compiled and settled: the wheels carry the whole weight.
    let p = prepared_from(&s, "four_wheeler.ron");
    assert_eq!(p.model.layout.wheel_names, ["lf", "lr", "rf", "rr"]);
    assert_eq!(
        p.model.layout.joint_names,
        ["differential", "joint1", "joint2", "joint3", "joint4"]
    );
    let mass = p.model.mass_kg();
    assert!((mass - 41.7).abs() < 1e-12, "{mass} kg");
    let state = run(&p, None, 0.1, |_| {});
    let loads: f64 = state.snapshot.wheels.iter().map(|w| w.normal_n).sum();
    let weight = p.model.weight_n();
    let err = (loads - weight).abs() / weight;
    eprintln!("four-wheeler: wheel loads {loads} N vs m·g {weight} N ({err:e} relative)");
    assert!(
        err <= 1e-4,
        "wheel loads {loads} N vs m·g {weight} N ({:.4} %)",
        100.0 * err
    );
    assert!(
        state.snapshot.wheels.iter().all(|w| w.normal_n > 0.0),
        "every wheel on the ground"
    );
}
