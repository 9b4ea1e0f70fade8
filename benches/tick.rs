//! Cost of one 1 ms physics tick of the default scenario (target ≤ 30 µs on one core), at rest and
//! while a push slides the rover; the four-wheel rover and the rough ground at rest; with the tool in the loop; and under the
//! operational-space controller on the rock face (target ≤ 10 µs).

mod common;

use std::hint::black_box;

use coresim::input::program::{LoadPoint, Program};
use coresim::math::DVec3;
use coresim::runtime::{ForceSource, Prepared, ProgramSource, tick_once};
use criterion::{Criterion, criterion_group, criterion_main};

use common::bundled;

fn bench(c: &mut Criterion) {
    let Prepared { model, start, .. } = bundled("rocky8_flat.ron");
    let mut state = start.clone();
    let mut none: Vec<Box<dyn ForceSource>> = Vec::new();
    c.bench_function("tick/rest", |b| {
        b.iter(|| tick_once(black_box(&model), &mut state, &mut none).expect("tick"))
    });

    // The four-wheel member of the family at rest: a 12-coordinate tree with four wheel contacts.
    let Prepared {
        model: four,
        start: four_start,
        ..
    } = bundled("rocky8_4wheel_flat.ron");
    let mut four_state = four_start;
    c.bench_function("tick/rest_4wheel", |b| {
        b.iter(|| tick_once(black_box(&four), &mut four_state, &mut none).expect("tick"))
    });

    // The rough ground at rest: the heightfield under every wheel and the arm's points, six rocks.
    let Prepared {
        model: rough,
        start: rough_start,
        ..
    } = bundled("rocky8_rough.ron");
    let mut rough_state = rough_start;
    c.bench_function("tick/rough", |b| {
        b.iter(|| tick_once(black_box(&rough), &mut rough_state, &mut none).expect("tick"))
    });

    let push = Program::ramp_hold(LoadPoint::ToolTip, DVec3::new(-160.0, 0.0, 0.0), 0.0, 0.0);
    let mut sources: Vec<Box<dyn ForceSource>> = vec![Box::new(ProgramSource(push))];
    // Start from a rover already sliding, and rewind every 2 s so it never runs away.
    let mut start = start;
    for _ in 0..500 {
        tick_once(&model, &mut start, &mut sources).expect("tick");
    }
    let mut sliding = start.clone();
    c.bench_function("tick/sliding", |b| {
        b.iter(|| {
            if sliding.tick > start.tick + 2000 {
                sliding = start.clone();
            }
            tick_once(black_box(&model), &mut sliding, &mut sources).expect("tick")
        })
    });
}

/// One tick with the rotary-percussive tool in the loop (the tool model sub-steps inside the tick).
fn bench_coring(c: &mut Criterion) {
    let Prepared {
        model,
        script,
        start,
    } = bundled("rocky8_core_horizontal.ron");
    let mut sources = script.sources().expect("tool");
    let mut state = start;
    for _ in 0..1000 {
        tick_once(&model, &mut state, &mut sources).expect("tick");
    }
    c.bench_function("tick/coring_percussive", |b| {
        b.iter(|| tick_once(black_box(&model), &mut state, &mut sources).expect("tick"))
    });
}

/// One tick under the operational-space controller, the tool pressed on the rock (tool–rock contact,
/// force-controlled preload, the percussive tool's load through it): on the rock face ahead
/// (`tick/osc_rock`) and on a terrain rock below (`tick/osc_terrain_rock`). Target ≤ 10 µs.
fn bench_osc_rock(c: &mut Criterion) {
    for (label, name) in [
        ("tick/osc_rock", "rocky8_core_osc.ron"),
        ("tick/osc_terrain_rock", "rocky8_core_vertical.ron"),
    ] {
        let Prepared {
            model,
            script,
            start,
        } = bundled(name);
        let mut sources = script.sources().expect("tool");
        let mut state = start;
        for _ in 0..1500 {
            tick_once(&model, &mut state, &mut sources).expect("tick");
        }
        assert!(
            state.snapshot.rock.in_contact,
            "{name}: pressing on the rock"
        );
        c.bench_function(label, |b| {
            b.iter(|| tick_once(black_box(&model), &mut state, &mut sources).expect("tick"))
        });
    }
}

/// The coring tick of `tick/osc_rock` with every wheel driven (`stabilization: ArmWheels`): the
/// push-back servo and the rim's motion in each contact (`tick/osc_rock_driven_wheels`, target: at
/// most 10 % above `tick/osc_rock`).
fn bench_driven_wheels(c: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios/rocky8_core_osc.ron");
    let s = coresim::scenario::load(&path).expect("bundled scenario");
    let s = coresim::experiments::stabilize::under(&s, coresim::scenario::Strategy::ArmWheels);
    let Prepared {
        model,
        script,
        start,
    } = coresim::runtime::prepare(&s, "rocky8_core_osc.ron").expect("compiles");
    assert!(model.drive.is_some(), "the wheels are driven");
    let mut sources = script.sources().expect("tool");
    let mut state = start;
    for _ in 0..1500 {
        tick_once(&model, &mut state, &mut sources).expect("tick");
    }
    assert!(state.snapshot.rock.in_contact, "pressing on the rock");
    c.bench_function("tick/osc_rock_driven_wheels", |b| {
        b.iter(|| tick_once(black_box(&model), &mut state, &mut sources).expect("tick"))
    });
}

criterion_group!(
    benches,
    bench,
    bench_coring,
    bench_osc_rock,
    bench_driven_wheels
);
criterion_main!(benches);
