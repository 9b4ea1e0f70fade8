//! A force program drives the simulation: the bundled ramp at the tool reproduces the old single
//! push bit for bit (same slip, same state), a wheel load acts at the contact patch, and a
//! body-frame load turns with its body.

use crate::common;

use std::path::Path;

use coresim::input::program::{self, LoadPoint, PointNames, Program, body_names};
use coresim::math::DVec3;
use coresim::runtime::{ForceSource, ProgramSource, simulate};
use coresim::sim::State;

fn compile(text: &str, model: &coresim::model::Model) -> Program {
    let bodies = body_names(model);
    let names = PointNames::of(model, &bodies);
    Program::compile(
        &program::parse(text, "p.ron").unwrap(),
        "p.ron",
        &names,
        model.dt_s,
    )
    .unwrap()
}

fn run(p: &coresim::runtime::Prepared, source: Box<dyn ForceSource>, seconds: f64) -> State {
    let mut state = p.start.clone();
    let mut sources = vec![source];
    let ticks = (seconds * f64::from(p.model.tick_rate_hz)).round() as u64;
    simulate(&p.model, &mut state, &mut sources, ticks, |_| {}).expect("run completes");
    state
}

#[test]
fn the_bundled_ramp_program_runs_exactly_as_the_old_push() {
    let p = common::prepared("rocky8_flat.ron");
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/programs/ramp_tool.ron");
    let text = std::fs::read_to_string(path).unwrap();
    let program = compile(&text, &p.model);
    let push = Program::ramp_hold(LoadPoint::ToolTip, DVec3::new(-130.0, 0.0, 0.0), 0.5, 5.0);
    let a = run(&p, Box::new(ProgramSource(program)), 6.0);
    let b = run(&p, Box::new(ProgramSource(push)), 6.0);
    let slip = a.events.slip.expect("130 N is past the 106 N slip limit");
    assert_eq!(Some(slip), b.events.slip);
    assert_eq!(
        (a.q, a.v, a.base),
        (b.q, b.v, b.base),
        "bit-identical state"
    );
    assert_eq!(a.snapshot, b.snapshot);
}

#[test]
fn a_wheel_load_acts_at_the_contact_patch_and_a_body_frame_load_turns_with_its_body() {
    // The tool points down here, so its frame is far from the world's.
    let p = common::prepared("rocky8_tool_vertical.ron");
    let program = compile(
        "Program(loads: [
            Load(point: ContactPatch(\"lf\"), force: [Step(start_s: 0, value: (0, 0, -20))]),
            Load(point: ToolTip, frame: Body, force: [Step(start_s: 0, value: (0, 0, 5))]),
        ])",
        &p.model,
    );
    let mut state = p.start.clone();
    // One tick first: the start's snapshot has poses but no contacts yet (the source then takes the
    // point straight below the wheel centre).
    coresim::runtime::tick_once(&p.model, &mut state, &mut []).unwrap();
    let before = state.snapshot;
    let mut sources: Vec<Box<dyn ForceSource>> = vec![Box::new(ProgramSource(program))];
    coresim::runtime::tick_once(&p.model, &mut state, &mut sources).unwrap();
    let applied = &state.snapshot.applied[..state.snapshot.applied_count];
    assert_eq!(applied.len(), 2);
    let wheel = &before.wheels[0];
    assert!(wheel.in_contact);
    assert!(
        (applied[0].point - wheel.point).length() < 1e-3,
        "at the contact patch {:?}, not the centre: {:?}",
        wheel.point,
        applied[0].point
    );
    let centre = before.body_poses[p.model.layout.wheel_bodies[0]].position;
    assert!(
        (centre - applied[0].point).length() > 0.09,
        "a wheel radius from the centre"
    );
    let tool = before.body_poses[p.model.layout.tool_body].rotation;
    let expected = tool * DVec3::new(0.0, 0.0, 5.0);
    assert!((applied[1].wrench.force - expected).length() < 1e-12);
    assert!(
        (applied[1].wrench.force - DVec3::new(0.0, 0.0, 5.0)).length() > 1.0,
        "the tool frame is not the world's here: {:?}",
        applied[1].wrench.force
    );
}
