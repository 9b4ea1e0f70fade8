//! Heightfield terrain and rocks in the live simulation: the plane is the special case of a heightfield,
//! a tilted heightfield is the slope, and on rough ground with rocks every wheel's force is along its
//! own local normal plus friction inside the cone.

use crate::common;

use coresim::math::DVec3;
use coresim::runtime::Prepared;
use coresim::scenario::{
    DemSource, GeneratedSpec, HeightFieldSpec, Scenario, SurfaceSpec, TerrainRockShape,
    TerrainRockSpec,
};
use coresim::sim::State;

/// The same scenario with its plane replaced by a generated heightfield of `slope_deg` (8 m square).
fn on_heightfield(mut s: Scenario, slope_deg: f64) -> Scenario {
    let heading = s.terrain.downhill_heading_deg;
    s.terrain.slope_deg = 0.0;
    s.terrain.surface = SurfaceSpec::HeightField(HeightFieldSpec {
        source: DemSource::Generated(GeneratedSpec {
            samples: [161, 161],
            slope_deg,
            downhill_heading_deg: heading,
            ..GeneratedSpec::default()
        }),
        cell_m: 0.05,
        center_m: [0.0, 0.0],
    });
    s
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Runs `p` for `seconds` with a backward push ramped in at the tool tip (the README's demo push).
fn pushed(p: &Prepared, force_n: f64, seconds: f64) -> State {
    common::run(
        p,
        Some(common::tool_push(DVec3::new(-force_n, 0.0, 0.0))),
        seconds,
        |_| {},
    )
}

#[test]
fn a_flat_heightfield_gives_the_planes_wheel_loads_and_slip_force_to_1e_6() {
    let plane = common::prepared("rocky8_flat.ron");
    let field = common::prepared("rocky8_heightfield_flat.ron");
    // At rest (before the push starts at 0.5 s).
    let (a, b) = (pushed(&plane, 0.0, 0.4), pushed(&field, 0.0, 0.4));
    for (w, name) in plane.model.layout.wheel_names.iter().enumerate() {
        let (na, nb) = (a.snapshot.wheels[w].normal_n, b.snapshot.wheels[w].normal_n);
        assert!(rel(nb, na) < 1e-6, "{name}: {nb} N vs the plane's {na} N");
    }
    // Pushed through slip: the same tick and the same applied force at slip.
    let (a, b) = (pushed(&plane, 130.0, 3.0), pushed(&field, 130.0, 3.0));
    let (sa, sb) = (
        a.events.slip.expect("plane slips"),
        b.events.slip.expect("field slips"),
    );
    assert_eq!(sa.tick, sb.tick);
    let (fa, fb) = (sa.applied_force_n.length(), sb.applied_force_n.length());
    assert!(rel(fb, fa) < 1e-6, "slip at {fb} N vs the plane's {fa} N");
    eprintln!("slip at {fb:.4} N (plane {fa:.4} N), tick {}", sb.tick);
}

#[test]
fn a_tilted_heightfield_reproduces_the_25_degree_slope_within_half_a_percent() {
    let s = common::scenario("rocky8_slope25.ron");
    let plane = common::prepared_from(&s, "slope25");
    let field = common::prepared_from(&on_heightfield(s, 25.0), "slope25 heightfield");
    let n = plane.model.terrain.normal;
    assert!((field.model.terrain.normal - n).length() < 1e-9);
    let (a, b) = (pushed(&plane, 0.0, 1.0), pushed(&field, 0.0, 1.0));
    let weight = plane.model.weight_n();
    for (w, name) in plane.model.layout.wheel_names.iter().enumerate() {
        let (wa, wb) = (&a.snapshot.wheels[w], &b.snapshot.wheels[w]);
        assert!(
            (wb.normal - n).length() < 1e-9,
            "{}: normal {:?}",
            name,
            wb.normal
        );
        assert!(
            rel(wb.normal_n, wa.normal_n) < 5e-3,
            "{}: {} N vs the plane's {} N",
            name,
            wb.normal_n,
            wa.normal_n
        );
        // The tangential (holding) force, measured against the weight: it is small on some wheels.
        let (ta, tb) = (wa.force - n * wa.normal_n, wb.force - n * wb.normal_n);
        assert!(
            (ta - tb).length() < 5e-3 * weight,
            "{}: {tb:?} vs {ta:?}",
            name
        );
    }
    // A backward (downhill) push at the tool tip: slips at the same force within 0.5 %.
    let (a, b) = (pushed(&plane, 60.0, 3.0), pushed(&field, 60.0, 3.0));
    let fa = a.events.slip.expect("plane slips").applied_force_n.length();
    let fb = b.events.slip.expect("field slips").applied_force_n.length();
    assert!(rel(fb, fa) < 5e-3, "slip at {fb} N vs the plane's {fa} N");
    eprintln!("25°: slip at {fb:.3} N on the heightfield, {fa:.3} N on the plane");
}

/// Each wheel in contact, its force along its own normal (≥ 0) plus friction within the cone.
fn check_wheels(p: &Prepared, state: &State) -> DVec3 {
    let mu = p.model.friction.static_mu;
    let mut sum = DVec3::ZERO;
    for (w, c) in state.snapshot.wheels.iter().enumerate() {
        let name = &p.model.layout.wheel_names[w];
        assert!(c.in_contact, "{name} is off the ground");
        let normal = c.force.dot(c.normal);
        assert!(
            (normal - c.normal_n).abs() < 1e-9 && normal > 0.0,
            "{name}: {normal} N"
        );
        let friction = (c.force - c.normal * normal).length();
        assert!(
            friction <= mu * normal * (1.0 + 1e-9),
            "{name}: {friction} N > μ·{normal} N"
        );
        sum += c.force;
    }
    sum
}

/// Runs bundled `name` at rest for 2 s: the ground carries m·g within 0.5 %, each wheel along its own
/// normal plus friction in the cone, and nothing slides. Returns the largest angle between two wheels'
/// normals, rad.
fn rests_on_local_normals(name: &str) -> f64 {
    let p = common::prepared(name);
    let state = pushed(&p, 0.0, 2.0);
    let sum = check_wheels(&p, &state);
    let weight = p.model.weight_n();
    assert!(
        (sum - DVec3::Z * weight).length() < 5e-3 * weight,
        "{name}: ΣF = {sum:?} N vs m·g = {weight} N"
    );
    assert!(
        state.events.slip.is_none(),
        "{name}: slid {:?}",
        state.friction.iter().map(|f| f.slid_m).collect::<Vec<_>>()
    );
    let normals: Vec<DVec3> = state.snapshot.wheels.iter().map(|c| c.normal).collect();
    let spread = normals
        .iter()
        .flat_map(|a| normals.iter().map(move |b| a.angle_between(*b)))
        .fold(0.0, f64::max);
    eprintln!(
        "{name}: ΣF = ({:.3}, {:.3}, {:.3}) N vs m·g {weight:.3} N; normals spread {:.1}°",
        sum.x,
        sum.y,
        sum.z,
        spread.to_degrees()
    );
    spread
}

#[test]
fn on_rough_ground_with_rocks_at_rest_the_ground_carries_the_weight_along_local_normals() {
    // The normals are the ground's and the rocks' own, not one plane's: they differ by degrees.
    let spread = rests_on_local_normals("rocky8_rough.ron");
    assert!(spread > 5f64.to_radians(), "normals within {spread} rad");
}

#[test]
fn on_the_dem_terrain_at_rest_the_ground_carries_the_weight_along_local_normals() {
    rests_on_local_normals("rocky8_dem.ron");
}

#[test]
fn a_wheel_on_a_wedge_rock_carries_its_load_through_the_wedge_face_normal() {
    // A wedge under the left front wheel (rover frame x = 0.38, y = 0.33): its top rises along +x at
    // 15°, so the face normal is (−sin 15°, 0, cos 15°) — by hand.
    let slope = 15f64.to_radians();
    let (h0, h1) = (0.03, 0.03 + 0.3 * slope.tan());
    let mut points = Vec::new();
    for (x, h) in [(-0.15, h0), (0.15, h1)] {
        for y in [-0.12, 0.12] {
            points.push([x, y, -0.02]);
            points.push([x, y, h]);
        }
    }
    let mut s = common::scenario("rocky8_flat.ron");
    s.terrain.rocks.push(TerrainRockSpec {
        at_m: [0.38, 0.33],
        yaw_deg: 0.0,
        shape: TerrainRockShape::Hull { points_m: points },
    });
    let p = common::prepared_from(&s, "wedge under lf");
    let state = pushed(&p, 0.0, 2.0);
    let lf = &state.snapshot.wheels[0];
    let n = DVec3::new(-slope.sin(), 0.0, slope.cos());
    assert!((lf.normal - n).length() < 1e-9, "lf normal {:?}", lf.normal);
    // The contact lies on the face: height 0.03 + (x − (0.38 − 0.15))·tan 15° there.
    let on_face = 0.03 + (lf.point.x - 0.23) * slope.tan();
    assert!(
        (lf.point.z - on_face).abs() < 2e-3,
        "contact {:?}",
        lf.point
    );
    let sum = check_wheels(&p, &state);
    let weight = p.model.weight_n();
    assert!(
        (sum - DVec3::Z * weight).length() < 5e-3 * weight,
        "ΣF = {sum:?}"
    );
    // The wedge carries a share of the weight comparable to a wheel's on flat ground.
    assert!(
        lf.normal_n > 0.5 * weight / 6.0,
        "lf carries {} N",
        lf.normal_n
    );
    eprintln!(
        "wedge: lf normal load {:.2} N along {:?}, friction {:.2} N",
        lf.normal_n,
        lf.normal,
        (lf.force - n * lf.normal_n).length()
    );
}
