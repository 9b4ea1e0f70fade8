//! Bad terrain is refused with the scenario file, the field, the value and the DEM file; a rover pushed
//! to the terrain's edge stops there with a message instead of falling off the world.

use crate::common;

use std::path::Path;

use coresim::input::program::{LoadPoint, Program};
use coresim::math::DVec3;
use coresim::runtime::{ForceSource, ProgramSource, TickError, prepare, simulate};
use coresim::scenario::{self, Scenario};

/// A scenario file in `dir` naming a DEM `source` (RON), refused: the message.
fn refusal(dir: &Path, source: &str) -> String {
    let text =
        format!("Scenario(terrain: (surface: HeightField((source: {source}, cell_m: 0.1))))");
    let file = dir.join("bad_terrain.ron");
    std::fs::write(&file, text).unwrap();
    let s = scenario::load(&file).expect("parses");
    match prepare(&s, &file.display().to_string()) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("accepted: {source}"),
    }
}

#[test]
fn a_dem_that_does_not_load_is_named_with_the_scenario() {
    let dir = common::scratch("terrain_errors_missing");
    let e = refusal(&dir, r#"Png(path: "no_such_dem.png", height_scale_m: 2.0)"#);
    assert!(e.contains("bad_terrain.ron"), "{e}");
    assert!(e.contains("terrain.surface.HeightField.source.path"), "{e}");
    assert!(
        e.contains("no_such_dem.png") && e.contains("cannot read"),
        "{e}"
    );
}

#[test]
fn a_dem_of_the_wrong_size_or_kind_is_refused_with_its_size() {
    let dir = common::scratch("terrain_errors_size");
    std::fs::write(dir.join("one_row.csv"), "0.1, 0.2, 0.3\n").unwrap();
    let e = refusal(&dir, r#"Csv(path: "one_row.csv")"#);
    assert!(
        e.contains("one_row.csv") && e.contains("3 × 1 samples"),
        "{e}"
    );
    std::fs::write(dir.join("ragged.csv"), "0, 0, 0\n0, 0\n").unwrap();
    let e = refusal(&dir, r#"Csv(path: "ragged.csv")"#);
    assert!(
        e.contains("ragged.csv") && e.contains("row 2 has 2 heights"),
        "{e}"
    );
    // An 8-bit colour PNG is not a DEM.
    coresim::image_io::write_rgb_png(&dir.join("photo.png"), 4, 4, &[0; 48]).unwrap();
    let e = refusal(&dir, r#"Png(path: "photo.png", height_scale_m: 1.0)"#);
    assert!(
        e.contains("photo.png") && e.contains("must be 16-bit greyscale"),
        "{e}"
    );
}

#[test]
fn a_dem_with_a_nan_height_names_the_sample() {
    let dir = common::scratch("terrain_errors_nan");
    std::fs::write(dir.join("holes.csv"), "0, 0, 0\n0, 0, NaN\n0, 0, 0\n").unwrap();
    let e = refusal(&dir, r#"Csv(path: "holes.csv")"#);
    assert!(e.contains("holes.csv: row 2, column 3"), "{e}");
    assert!(
        e.contains("NaN") && e.contains("not a finite number"),
        "{e}"
    );
}

#[test]
fn a_rover_outside_the_terrain_is_refused() {
    let text = "Scenario(terrain: (surface: HeightField((
        source: Generated((samples: (21, 21))), cell_m: 0.1, center_m: (5.0, 0.0)))))";
    let s = scenario::parse(text, "away.ron").unwrap();
    let e = prepare(&s, "away.ron").unwrap_err().to_string();
    assert!(
        e.starts_with("away.ron: field `terrain.surface.HeightField`"),
        "{e}"
    );
    assert!(
        e.contains("wheel lf") && e.contains("outside the terrain"),
        "{e}"
    );
}

#[test]
fn a_rover_pushed_to_the_terrains_edge_stops_there_with_a_message() {
    // 2 m × 2 m of flat ground: the rear wheels (0.38 m behind the centre) reach the edge after ≈ 0.5 m.
    let mut s: Scenario = common::scenario("rocky8_heightfield_flat.ron");
    let coresim::scenario::SurfaceSpec::HeightField(h) = &mut s.terrain.surface else {
        unreachable!()
    };
    h.source = coresim::scenario::DemSource::Generated(coresim::scenario::GeneratedSpec {
        samples: [41, 41],
        ..Default::default()
    });
    let p = common::prepared_from(&s, "small.ron");
    let mut state = p.start.clone();
    let push = Program::ramp_hold(LoadPoint::Chassis, DVec3::new(-250.0, 0.0, 0.0), 0.0, 0.0);
    let mut sources: Vec<Box<dyn ForceSource>> = vec![Box::new(ProgramSource(push))];
    let err = simulate(&p.model, &mut state, &mut sources, 5000, |_| {}).unwrap_err();
    let TickError::Diverged(d) = err else {
        panic!("stopped for another reason: {err}")
    };
    let text = d.to_string();
    // A rear wheel gets there first (which one depends on the slight yaw of the off-centre arm).
    let rear = ["lr", "rr"].map(|w| format!("wheel {w} reached the terrain's edge"));
    assert!(rear.iter().any(|r| text.contains(r.as_str())), "{text}");
    assert!(text.contains("edge of the heightfield"), "{text}");
    // It slid back to the edge on the ground, not into nothing: the rear wheel centre is one radius
    // inside the west edge (x = −1 m) and the chassis is still at its height.
    let moved = state.base.position - p.start.base.position;
    assert!(moved.x < -0.4 && moved.x > -0.6, "moved {moved:?}");
    assert!(moved.z.abs() < 0.01, "chassis fell {:.4} m", moved.z);
    assert!(d.time_s > 0.2, "stopped at {} s", d.time_s);
}

#[test]
fn a_dem_path_to_an_endless_device_is_refused_not_read_into_memory() {
    let dir = common::scratch("terrain_errors_device");
    let e = refusal(&dir, r#"Csv(path: "/dev/zero")"#);
    assert!(e.contains("/dev/zero") && e.contains("larger than"), "{e}");
}
