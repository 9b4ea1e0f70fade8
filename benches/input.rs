//! Per-tick cost of force input (issue 13's target: the coupling adds ≤ 1 µs per tick): the bundled
//! mixed program, the coupling's update and feedback, a UDP poll with nothing pending, a lateness
//! record.

use std::hint::black_box;
use std::time::{Duration, Instant};

use coresim::input::coupling::{CouplingParams, Guidance, Mapping, VirtualCoupling};
use coresim::input::device::{BUTTON_ENGAGED, DeviceLimits, DeviceState};
use coresim::input::program::{self, PointNames, Program};
use coresim::input::udp::{LinkTiming, UdpLink};
use coresim::math::{DQuat, DVec3};
use coresim::runtime::pacing::{Pacer, PacerConfig};
use criterion::{Criterion, criterion_group, criterion_main};

fn force_input(c: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/programs/mixed.ron");
    let model =
        coresim::model::compile(&coresim::scenario::Scenario::default(), "default").unwrap();
    let bodies = program::body_names(&model);
    let names = PointNames::of(&model, &bodies);
    let program = Program::compile(&program::load(&path).unwrap(), "mixed", &names, 1e-3).unwrap();
    c.bench_function("input_program_mixed_5_loads", |b| {
        let mut t = 0.0;
        b.iter(|| {
            t = (t + 1e-3) % 5.0;
            let mut sum = DVec3::ZERO;
            for load in &program.loads {
                sum += load.value_at(black_box(t)).force;
            }
            black_box(sum)
        })
    });

    let params = CouplingParams {
        mapping: Mapping {
            scale: 5.0,
            offset_m: DVec3::new(1.0, 0.0, 0.5),
            rotation: DQuat::from_rotation_z(0.3),
        },
        stiffness_n_per_m: 2000.0,
        damping_ns_per_m: 10.0,
        force_scale: 0.1,
        homing_s: 0.0,
        guidance: Some(Guidance::Line {
            point_m: DVec3::new(1.0, 0.0, 0.5),
            direction: DVec3::X,
        }),
        guidance_stiffness_n_per_m: 1000.0,
    };
    let mut coupling = VirtualCoupling::new(params, DeviceLimits::default()).unwrap();
    let point = DVec3::new(1.0, 0.0, 0.5);
    coupling.update(
        0.0,
        &DeviceState {
            buttons: BUTTON_ENGAGED,
            ..DeviceState::default()
        },
        point,
    );
    c.bench_function("input_coupling_update_and_feedback", |b| {
        let mut k = 0u64;
        b.iter(|| {
            k += 1;
            let x = (k % 100) as f64 * 1e-4;
            let device = DeviceState {
                position_m: DVec3::new(x, 0.5 * x, 0.0),
                velocity_mps: DVec3::new(0.01, 0.0, 0.0),
                buttons: BUTTON_ENGAGED,
            };
            let terms = coupling.update(k as f64 * 1e-3, black_box(&device), black_box(point));
            black_box(coupling.feedback(terms.force(point, DVec3::ZERO)))
        })
    });

    let mut link = UdpLink::bind("127.0.0.1:0".parse().unwrap(), LinkTiming::default()).unwrap();
    c.bench_function("input_udp_poll_idle", |b| {
        let mut t = 0.0;
        b.iter(|| {
            t += 1e-3;
            black_box(link.poll(t))
        })
    });

    let mut pacer = Pacer::new(
        PacerConfig::for_period(Duration::from_millis(1)),
        Instant::now(),
        0,
    );
    c.bench_function("pacing_record", |b| {
        let mut k = 0u64;
        b.iter(|| {
            k += 1;
            pacer.record(black_box(Duration::from_nanos(k % 200_000)))
        })
    });
}

criterion_group!(benches, force_input);
criterion_main!(benches);
