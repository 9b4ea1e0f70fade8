//! A run can be saved and resumed bit for bit (issue 8, item 8): the state saved part-way through a run,
//! continued, restored and continued again gives the same snapshots and the same bits of everything the
//! dynamics integrates; the step's scratch is not state; with the tool in the loop the run state is the
//! `State` and the tool source's state together, and a saved and restored run is the run straight
//! through.

use crate::common;

use std::sync::{Arc, Mutex};

use coresim::math::DVec3;
use coresim::model::Model;
use coresim::runtime::{ForceSource, ProgramSource, ToolSource, tick_once};
use coresim::sim::snapshot::Snapshot;
use coresim::sim::{Inputs, LoadError, State};

/// Bits of everything the dynamics integrates.
fn state_bits(state: &State) -> Vec<u64> {
    let b = &state.base;
    [b.position.x, b.position.y, b.position.z]
        .into_iter()
        .chain(b.rotation.to_array())
        .chain(state.q)
        .chain(state.v)
        .map(f64::to_bits)
        .collect()
}

/// `ticks` more ticks from `state` with `sources`: the snapshots and the final state's bits.
fn continue_run(
    model: &Model,
    state: &mut State,
    sources: &mut [Box<dyn ForceSource>],
    ticks: u64,
) -> (Vec<Snapshot>, Vec<u64>) {
    let mut snaps = Vec::new();
    for _ in 0..ticks {
        tick_once(model, state, sources).expect("tick");
        snaps.push(state.snapshot);
    }
    (snaps, state_bits(state))
}

#[test]
fn save_continue_restore_continue_is_bit_identical_with_a_push() {
    // A backward push at the tool tip ramped to 150 N from 0.5 s over 2 s: the rover slips at ≈ 1.9 s,
    // inside the continued stretch, so stick, slide and their switch are all replayed. The push is a
    // function of time alone: the State is the whole run state.
    let p = common::prepared("rocky8_flat.ron");
    let model = &p.model;
    let push = common::tool_push(DVec3::new(-150.0, 20.0, 0.0));
    let mut sources: Vec<Box<dyn ForceSource>> = vec![Box::new(ProgramSource(push))];
    let mut state = p.start.clone();
    continue_run(model, &mut state, &mut sources, 1500);
    let saved = state.clone();
    let first = continue_run(model, &mut state, &mut sources, 1000);
    assert!(
        saved.events.slip.is_none() && state.events.slip.is_some(),
        "the continued stretch must include the slip; slip at {:?}",
        state.events.slip
    );
    let mut restored = saved.clone();
    let second = continue_run(model, &mut restored, &mut sources, 1000);
    assert!(first.0 == second.0, "snapshots differ after restore");
    assert_eq!(first.1, second.1, "state bits differ after restore");

    // The step's scratch is not state: the saved fields written over a state with another history
    // (and other scratch) continue the same.
    let mut other = State::new(model);
    continue_run(model, &mut other, &mut sources, 700);
    other.tick = saved.tick;
    other.base = saved.base;
    other.q = saved.q;
    other.v = saved.v;
    other.friction = saved.friction;
    other.inputs = saved.inputs;
    other.events = saved.events;
    other.snapshot = saved.snapshot;
    let third = continue_run(model, &mut other, &mut sources, 1000);
    assert!(
        first.0 == third.0,
        "snapshots differ: scratch carried state"
    );
    assert_eq!(first.1, third.1, "state bits differ: scratch carried state");
}

/// A force source the test keeps a handle on, so the tool's state can be saved between ticks (a boxed
/// trait object cannot be cloned).
struct Shared(Arc<Mutex<ToolSource>>);

impl ForceSource for Shared {
    fn apply(
        &mut self,
        model: &Model,
        time_s: f64,
        last: &Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError> {
        self.0
            .lock()
            .expect("not poisoned")
            .apply(model, time_s, last, inputs)
    }
}

#[test]
fn save_continue_restore_continue_is_bit_identical_with_the_tool_in_the_loop() {
    // Honeybee rotary-friction at 155 N on the extended arm: from 0.5 s the tool presses on; the rover
    // slides back and pulls the tool out of the hole during the continued stretch. The run state is the
    // State *and* the tool source (drill, drive and mount state, the hole, whether it left the rock).
    let scenario = common::honeybee_ideal_force();
    let p = common::prepared_from(&scenario, "honeybee");
    let model = &p.model;
    let spec = scenario.tool.as_ref().expect("the scenario names a tool");
    let tool = Arc::new(Mutex::new(
        ToolSource::new(spec, scenario.tool_start_s).expect("valid tool"),
    ));
    let mut sources: Vec<Box<dyn ForceSource>> = vec![Box::new(Shared(tool.clone()))];
    let (n, m) = (900, 2000);
    let mut state = p.start.clone();
    continue_run(model, &mut state, &mut sources, n);
    let saved = (state.clone(), tool.lock().expect("not poisoned").clone());
    let first = continue_run(model, &mut state, &mut sources, m);
    let lost_rock = first.0.iter().position(|s| s.applied_count == 0);
    assert!(
        first.0[0].applied_count == 1 && lost_rock.is_some(),
        "the continued stretch must core and include the tool leaving the rock"
    );

    // The State alone is not the run: with the tool as it was left at the end, the replay differs.
    let mut state_only = saved.0.clone();
    let stale = continue_run(model, &mut state_only, &mut sources, m);
    assert!(
        stale.0 != first.0,
        "restoring the State without the tool's state replayed the same: the test would not see it"
    );

    // State and tool restored: bit-identical.
    let mut restored = saved.0.clone();
    *tool.lock().expect("not poisoned") = saved.1.clone();
    let second = continue_run(model, &mut restored, &mut sources, m);
    assert!(first.0 == second.0, "snapshots differ after restore");
    assert_eq!(first.1, second.1, "state bits differ after restore");

    // And both are the run the runtime's own sources give, straight through.
    let mut straight = p.start.clone();
    let mut runtime_sources = p.script.sources().expect("valid tool");
    continue_run(model, &mut straight, &mut runtime_sources, n);
    let reference = continue_run(model, &mut straight, &mut runtime_sources, m);
    assert!(
        first.0 == reference.0,
        "a run saved and restored differs from the same run straight through"
    );
    assert_eq!(first.1, reference.1);
}
