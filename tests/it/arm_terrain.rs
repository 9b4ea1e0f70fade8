//! The arm against the real terrain: its links meet the heightfield's local surface and the rocks (not
//! the terrain's reference plane), and the rock being cored is one of the terrain's rocks.

use crate::common;

use std::path::Path;

use coresim::math::DVec3;
use coresim::scenario::{
    ControllerSpec, DemSource, HeightFieldSpec, RockPlacementSpec, RockShapeSpec, RockSpec,
    Scenario, SurfaceSpec, TargetStepSpec, TerrainRockShape, TerrainRockSpec,
};

/// Height of the mesa (and of the rock) under the tool, m: 3.4 cm below the settled tool tip.
const MESA_M: f64 = 0.05;

/// A CSV DEM 6 m square at 5 cm cells, level at 0 with a mesa `MESA_M` high from x = 0.5 m eastward
/// (the rover's wheels stand on the level part; the vertical tool is over the mesa).
fn mesa_dem(path: &Path) {
    let (n, cell) = (121, 0.05);
    let row: Vec<String> = (0..n)
        .map(|ix| {
            let x = -3.0 + cell * f64::from(ix);
            if x >= 0.5 {
                format!("{MESA_M}")
            } else {
                "0".into()
            }
        })
        .collect();
    let line = row.join(",");
    let text: Vec<&str> = (0..n).map(|_| line.as_str()).collect();
    std::fs::write(path, text.join("\n")).unwrap();
}

/// The vertical coring pose under OSC without tool or rock, the tip (8.4 cm up) stepped 5 cm down at
/// 0.2 s: 1.6 cm into anything `MESA_M` high under it.
fn reaching_down() -> Scenario {
    let mut s = common::scenario("rocky8_core_vertical.ron");
    s.tool = None;
    s.rock = None;
    s.terrain.rocks.clear();
    if let ControllerSpec::Osc(o) = &mut s.arm.controller {
        o.step = Some(TargetStepSpec {
            at_s: 0.2,
            offset_m: [0.0, 0.0, -0.05],
        });
    }
    s
}

/// (lowest tool-tip height, deepest arm point into the terrain, whether the arm met it) over 2 s.
fn reach(s: &Scenario, name: &str) -> (f64, f64, bool) {
    let p = common::prepared_from(s, name);
    let (mut lowest, mut deepest, mut at) = (f64::INFINITY, 0.0_f64, DVec3::ZERO);
    let state = common::run(&p, None, 2.0, |st| {
        if st.snapshot.tool_tip.z < lowest {
            at = st.snapshot.tool_tip;
        }
        lowest = lowest.min(st.snapshot.tool_tip.z);
        deepest = deepest.max(st.snapshot.arm_in_ground_m);
    });
    eprintln!("{name}: lowest tip z {lowest:.4} m at {at:.3?}, deepest arm point {deepest:.4} m");
    (lowest, deepest, state.events.arm_ground.is_some())
}

#[test]
fn an_arm_driven_down_onto_a_heightfield_mesa_meets_the_mesa_not_the_plane_under_the_wheels() {
    let dir = common::scratch("arm_mesa");
    let dem = dir.join("mesa.csv");
    mesa_dem(&dem);
    let mut s = reaching_down();
    s.terrain.surface = SurfaceSpec::HeightField(HeightFieldSpec {
        source: DemSource::Csv {
            path: dem.display().to_string(),
            height_scale: 1.0,
        },
        cell_m: 0.05,
        center_m: [0.0, 0.0],
    });
    let (lowest, deepest, met) = reach(&s, "mesa");
    assert!(met, "the arm reached the mesa");
    assert!(deepest < 0.02, "the arm sank {deepest:.4} m into the mesa");
    // The reference plane (the ground under the wheels) is at z = 0: an arm stopped there would have
    // put its tip through the mesa, to its target 1.6 cm below the top.
    assert!(
        lowest > MESA_M - 0.005,
        "the tip went down to {lowest:.4} m, through the {MESA_M} m mesa"
    );
}

#[test]
fn an_arm_driven_down_onto_a_rock_meets_its_top() {
    let mut s = reaching_down();
    let top = MESA_M;
    s.terrain.rocks.push(TerrainRockSpec {
        at_m: [0.6, 0.14],
        yaw_deg: 0.0,
        shape: TerrainRockShape::Block {
            size_m: [0.2, 0.24, top],
            sink_m: 0.0,
        },
    });
    let (lowest, deepest, met) = reach(&s, "onto_rock");
    assert!(met, "the arm reached the rock");
    assert!(deepest < 0.02, "the arm sank {deepest:.4} m into the rock");
    assert!(lowest > top - 0.005, "the tip went down to {lowest:.4} m");
}

#[test]
fn the_vertical_coring_rock_is_a_terrain_rock_pressed_on_through_its_top_face() {
    let p = common::prepared("rocky8_core_vertical.ron");
    let rock = p.model.rock.as_ref().expect("a rock body");
    assert_eq!(rock.terrain_index(), Some(0));
    assert_eq!(
        p.model.terrain.rocks.len(),
        1,
        "one rock, not a copy beside it"
    );
    let (mut normal_err, mut force, mut n) = (0.0_f64, 0.0, 0.0);
    common::run(&p, None, p.script.duration_s, |st| {
        if st.time_s(&p.model) > 1.5 {
            let r = &st.snapshot.rock;
            assert!(r.in_contact, "the bit stays on the rock: {r:?}");
            normal_err = normal_err.max((r.normal - DVec3::Z).length());
            force += r.normal_n;
            n += 1.0;
        }
    });
    let force = force / n;
    eprintln!("terrain rock: mean normal force {force:.3} N, normal error {normal_err:.1e}");
    assert!(
        normal_err < 1e-9,
        "the contact is along the block's top normal"
    );
    // 50 N preload less the impacts' mean (0.509 N) that the tool model applies itself.
    assert!(
        (force - 49.49).abs() < 0.5,
        "rock normal force {force:.3} N"
    );
}

fn cored(shape: RockShapeSpec, placement: RockPlacementSpec) -> String {
    let mut s = common::scenario("rocky8_core_vertical.ron");
    s.rock = Some(RockSpec {
        shape,
        placement,
        ..RockSpec::default()
    });
    coresim::runtime::prepare(&s, "core.ron")
        .expect_err("refused")
        .to_string()
}

#[test]
fn a_cored_terrain_rock_that_is_not_there_or_is_placed_twice_is_refused() {
    let e = cored(RockShapeSpec::TerrainRock(3), RockPlacementSpec::AtToolTip);
    assert!(
        e.contains("field `rock.shape` = TerrainRock(3): names no rock: the terrain has 1"),
        "{e}"
    );
    let e = cored(
        RockShapeSpec::TerrainRock(0),
        RockPlacementSpec::At {
            point_m: [0.6, 0.14, 0.08],
            normal: [0.0, 0.0, 1.0],
        },
    );
    assert!(e.contains("field `rock.placement`"), "{e}");
    assert!(e.contains("where terrain.rocks[0] puts it"), "{e}");
}

#[test]
fn coring_a_slab_on_rough_ground_holds_and_the_forces_balance() {
    // `rocky8_core_rough.ron`: the rover tilted on rough ground, the tool ≈ 7° off the slab's normal.
    let p = common::prepared("rocky8_core_rough.ron");
    assert_eq!(
        p.model.rock.as_ref().and_then(|r| r.terrain_index()),
        Some(6)
    );
    let (mut rock, mut grf, mut along, mut n) = (DVec3::ZERO, DVec3::ZERO, 0.0, 0.0);
    let state = common::run(&p, None, p.script.duration_s, |st| {
        if st.time_s(&p.model) > 1.5 {
            let s = &st.snapshot;
            assert!(s.rock.in_contact && (s.rock.normal - DVec3::Z).length() < 1e-9);
            let axis = s.tool_axis;
            rock += s.rock.force;
            grf += s.grf_sum();
            along -= s.rock.force.dot(axis);
            n += 1.0;
        }
    });
    let (rock, grf, along) = (rock / n, grf / n, along / n);
    eprintln!("rough coring: rock {rock:.3?} N (along the axis {along:.3} N), ΣGRF {grf:.3?} N");
    assert!(!state.events.failed(), "50 N coring on rough ground holds");
    // Force control along the tilted tool axis: 50 N less the impacts' 0.51 N reach the slab that way.
    assert!((along - 49.49).abs() < 0.5, "along the axis {along:.3} N");
    let residual = grf + rock + p.model.gravity * p.model.mass_kg();
    assert!(
        residual.length() < 0.005 * p.model.weight_n(),
        "ΣGRF + rock + m·g = {residual:.3?} N"
    );
}
