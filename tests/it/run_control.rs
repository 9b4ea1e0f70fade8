//! The run-control handle the physics thread checks once per tick (what the window's keys drive): pause
//! holds simulated time, steps take exactly the ticks asked, reset brings back the start state bit for
//! bit (the tool's state too), stop ends the run at once.

use crate::common;

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use coresim::input::program::{LoadPoint, Program};
use coresim::math::DVec3;
use coresim::runtime::{self, Pacing, ProgramSource, RunControl, RunOptions};

fn options(
    ticks: u64,
    pacing: Pacing,
    control: &RunControl,
    progress: &Arc<AtomicU64>,
) -> RunOptions {
    RunOptions {
        pacing,
        progress: Some(progress.clone()),
        control: Some(control.clone()),
        ..RunOptions::new(ticks)
    }
}

#[test]
fn pause_holds_simulated_time_and_steps_take_exactly_the_ticks_asked() {
    let p = common::prepared("rocky8_flat.ron");
    let control = RunControl::new(false);
    let progress = Arc::new(AtomicU64::new(0));
    let running = runtime::run(
        Arc::new(p.model.clone()),
        p.start.clone(),
        Vec::new(),
        options(60_000, Pacing::Realtime, &control, &progress),
    )
    .unwrap();
    std::thread::sleep(Duration::from_millis(100));
    control.pause();
    // Parked: the tick it will take next is the tick it stopped at.
    let at = control.advance_and_wait(0);
    assert!(at > 0, "it ran before the pause");
    std::thread::sleep(Duration::from_millis(600));
    assert_eq!(control.advance_and_wait(0), at, "paused: no tick in 600 ms");
    assert_eq!(control.advance_and_wait(1), at + 1);
    assert_eq!(control.advance_and_wait(10), at + 11);
    assert_eq!(progress.load(Ordering::Relaxed), at + 11);
    control.resume();
    std::thread::sleep(Duration::from_millis(100));
    assert!(progress.load(Ordering::Relaxed) > at + 11, "resumed");
    control.stop();
    let outcome = running.join().unwrap();
    assert!(outcome.state.tick < 60_000, "stopped early");
    // The pause is not counted as lateness: the pacer restarted its schedule on resume (without the
    // restart the first tick after it would start 600 ms late).
    let pacing = outcome.summary.pacing.expect("paced");
    assert!(pacing.max_s < 0.5, "{pacing:?}");
}

#[test]
fn reset_restores_the_start_state_bit_for_bit() {
    // The percussive tool on its mount keeps state of its own (drill, hole): the reset must clear it too.
    let p = common::prepared("rocky8_core_vertical.ron");
    let push = Program::ramp_hold(LoadPoint::Chassis, DVec3::new(-40.0, 5.0, 0.0), 0.1, 0.2);
    let sources = || {
        let mut s = p.script.sources().unwrap();
        s.push(Box::new(ProgramSource(push.clone())));
        s
    };
    let n = 700;
    // Reference: a fresh run of n ticks.
    let fresh = runtime::run(
        Arc::new(p.model.clone()),
        p.start.clone(),
        sources(),
        RunOptions::new(n),
    )
    .unwrap()
    .join()
    .unwrap()
    .state;
    // Controlled: 1234 ticks, reset, n ticks.
    let control = RunControl::new(true);
    let progress = Arc::new(AtomicU64::new(0));
    let running = runtime::run(
        Arc::new(p.model.clone()),
        p.start.clone(),
        sources(),
        options(u64::MAX / 2, Pacing::Free, &control, &progress),
    )
    .unwrap();
    assert_eq!(control.advance_and_wait(1234), 1234);
    control.reset();
    assert_eq!(control.advance_and_wait(0), 0, "back at tick 0");
    assert_eq!(control.advance_and_wait(n), n);
    control.stop();
    let after = running.join().unwrap().state;
    assert_eq!(control.resets(), 1);
    assert_eq!(format!("{after:?}"), format!("{fresh:?}"));
}
