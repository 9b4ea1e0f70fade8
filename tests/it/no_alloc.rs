//! The physics tick allocates nothing: counted by a global allocator around the ticks.

use crate::common;

use common::counting_alloc::allocations_during;

#[test]
fn a_tick_with_contacts_a_push_and_slip_does_not_allocate() {
    use coresim::math::DVec3;
    use coresim::runtime::{ForceSource, ProgramSource, tick_once};
    let p = common::prepared("rocky8_flat.ron");
    let (model, mut state) = (p.model, p.start);
    // Push hard enough to slip, so stick, slide and transitions all run while counting.
    let mut sources: Vec<Box<dyn ForceSource>> = vec![Box::new(ProgramSource(common::tool_push(
        DVec3::new(-200.0, 0.0, 0.0),
    )))];
    // The counter sees allocations at all.
    assert!(allocations_during(|| vec![0u8; 16]).0 >= 1);
    let (allocations, ()) = allocations_during(|| {
        for _ in 0..4000 {
            tick_once(&model, &mut state, &mut sources).expect("tick");
        }
    });
    assert!(
        state.events.slip.is_some(),
        "the run must reach the sliding branch"
    );
    assert_eq!(allocations, 0, "allocations during 4000 ticks");
}

#[test]
fn a_tick_with_the_coring_tool_in_the_loop_does_not_allocate() {
    let p = common::prepared("rocky8_core_horizontal.ron");
    let mut sources = p.script.sources().expect("tool");
    let (model, mut state) = (p.model, p.start);
    let (allocations, ()) = allocations_during(|| {
        for _ in 0..3000 {
            coresim::runtime::tick_once(&model, &mut state, &mut sources).expect("tick");
        }
    });
    assert_eq!(
        state.snapshot.applied_count, 1,
        "the tool was pressing while counting"
    );
    assert_eq!(
        allocations, 0,
        "allocations during 3000 ticks with the tool"
    );
}

#[test]
fn a_tick_under_the_operational_space_controller_on_the_rock_does_not_allocate() {
    let p = common::prepared("rocky8_slip_accommodation.ron");
    let mut sources = p.script.sources().expect("tool and shove");
    let (model, mut state) = (p.model, p.start);
    let (allocations, ()) = allocations_during(|| {
        for _ in 0..2500 {
            coresim::runtime::tick_once(&model, &mut state, &mut sources).expect("tick");
        }
    });
    assert!(
        state.snapshot.rock.in_contact && state.events.slip.is_some(),
        "the tool was on the rock through the slip while counting"
    );
    assert_eq!(
        allocations, 0,
        "allocations during 2500 OSC ticks on the rock"
    );
}

#[test]
fn a_tick_coring_a_terrain_rock_does_not_allocate() {
    // The cored rock is one of the terrain's rocks (a parry3d hull): the tip against its faces, the arm's
    // points against the ground and the other rocks.
    let p = common::prepared("rocky8_core_vertical.ron");
    let mut sources = p.script.sources().expect("tool");
    let (model, mut state) = (p.model, p.start);
    let (allocations, ()) = allocations_during(|| {
        for _ in 0..2000 {
            coresim::runtime::tick_once(&model, &mut state, &mut sources).expect("tick");
        }
    });
    assert!(
        state.snapshot.rock.in_contact,
        "the tool was on the rock while counting"
    );
    assert_eq!(
        allocations, 0,
        "allocations during 2000 ticks on a terrain rock"
    );
}

#[test]
fn a_whole_sampling_operation_and_its_watch_do_not_allocate() {
    // Every phase: the scheduled target, the percussive blows, the rotary-percussive model, the
    // break-off, pull-out, cap and seating loads, and the per-phase watch with its phase changes.
    let p = common::prepared("rocky8_sample_operation.ron");
    let mut sources = p.script.sources().expect("the operation's source");
    let mut watch = p.script.operation_monitor().expect("an operation");
    let ticks = p.script.ticks(&p.model);
    let (model, mut state) = (p.model, p.start);
    let (allocations, ()) = allocations_during(|| {
        for _ in 0..ticks {
            coresim::runtime::tick_once(&model, &mut state, &mut sources).expect("tick");
            watch.observe(&model, &state);
        }
    });
    assert!(!watch.stopped(), "every phase ran while counting");
    assert_eq!(
        allocations, 0,
        "allocations during the {ticks} ticks of the operation"
    );
}

#[test]
fn a_tick_with_driven_wheels_pushing_back_does_not_allocate() {
    let p = common::prepared("rocky8_slip_pushback.ron");
    assert!(p.model.drive.is_some(), "the wheels are driven");
    let mut sources = p.script.sources().expect("tool and shove");
    let (model, mut state) = (p.model, p.start);
    let (allocations, ()) = allocations_during(|| {
        for _ in 0..2500 {
            coresim::runtime::tick_once(&model, &mut state, &mut sources).expect("tick");
        }
    });
    assert!(
        state.spin.iter().any(|s| s.command_rad != 0.0),
        "a wheel was driven while counting"
    );
    assert_eq!(
        allocations, 0,
        "allocations during 2500 ticks with driven wheels"
    );
}
