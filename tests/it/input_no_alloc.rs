//! The per-tick parts of force input allocate nothing: program evaluation, the scripted device, the
//! coupling and its feedback, the UDP link's poll and reply, the pacer's lateness record, and whole
//! ticks driven by a force program (counted by a global allocator).

use crate::common;

use common::counting_alloc::allocations_during;
use coresim::input::coupling::{CouplingParams, Mapping, VirtualCoupling};
use coresim::input::device::{DeviceLimits, HapticDevice, ScriptedDevice, parse_trajectory};
use coresim::input::program::{self, PointNames, Program};
use coresim::input::udp::{LinkTiming, UdpLink};
use coresim::input::wire::{DeviceDatagram, FeedbackDatagram};
use coresim::math::{DQuat, DVec3};
use coresim::runtime::pacing::{Pacer, PacerConfig};

#[test]
fn a_tick_of_force_input_does_not_allocate() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/programs/mixed.ron");
    let model =
        coresim::model::compile(&coresim::scenario::Scenario::default(), "default").unwrap();
    let bodies = program::body_names(&model);
    let names = PointNames::of(&model, &bodies);
    let program =
        Program::compile(&program::load(&path).unwrap(), "mixed.ron", &names, 1e-3).unwrap();
    let trajectory = parse_trajectory(
        "Trajectory(waypoints: [(t_s: 0, position_m: (0, 0, 0), buttons: 1),
                               (t_s: 2, position_m: (0.02, 0.01, 0), buttons: 1)])",
        "t.ron",
    )
    .unwrap();
    let mut device = ScriptedDevice::new(&trajectory, "t.ron").unwrap();
    let params = CouplingParams {
        mapping: Mapping {
            scale: 5.0,
            offset_m: DVec3::ZERO,
            rotation: DQuat::IDENTITY,
        },
        stiffness_n_per_m: 2000.0,
        damping_ns_per_m: 10.0,
        force_scale: 0.1,
        homing_s: 0.2,
        guidance: None,
        guidance_stiffness_n_per_m: 0.0,
    };
    let mut coupling = VirtualCoupling::new(params, DeviceLimits::default()).unwrap();
    let mut link = UdpLink::bind("127.0.0.1:0".parse().unwrap(), LinkTiming::default()).unwrap();
    let client = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
    let to = link.local_addr().unwrap();
    let packet = |sequence| {
        DeviceDatagram {
            flags: 1,
            sequence,
            ..DeviceDatagram::default()
        }
        .encode()
    };
    client.send_to(&packet(1), to).unwrap();
    while link.counters().received == 0 {
        link.poll(0.0);
    }
    // The counter sees allocations at all.
    assert!(allocations_during(|| vec![0u8; 16]).0 >= 1);
    let point = DVec3::new(0.5, 0.1, 0.3);
    let period = std::time::Duration::from_millis(1);
    let mut pacer = Pacer::new(
        PacerConfig::for_period(period),
        std::time::Instant::now(),
        0,
    );
    let (allocations, sum) = allocations_during(|| {
        let mut sum = DVec3::ZERO;
        for k in 0..2000u64 {
            let t = k as f64 * 1e-3;
            pacer.record(std::time::Duration::from_nanos(k * 997 % 300_000));
            for load in &program.loads {
                sum += load.value_at(t).force;
            }
            let state = device.state(t);
            let terms = coupling.update(t, &state, point);
            let feedback = coupling.feedback(terms.force(point, DVec3::ZERO));
            device.render(feedback.force_n);
            client.send_to(&packet(k + 2), to).unwrap(); // the device's side: one per tick
            let status = link.poll(t);
            coupling.set_gain(status.gain);
            link.reply(&FeedbackDatagram {
                sequence: status.sequence.unwrap_or(0),
                tick: k,
                force_n: feedback.force_n,
                ..FeedbackDatagram::default()
            });
        }
        sum
    });
    assert!(sum.length() > 0.0, "the program was acting");
    assert!(coupling.active(), "the coupling was rendering");
    assert!(device.last_force_n().length() > 0.0);
    assert_eq!(link.counters().replies, 2000);
    assert!(pacer.report().late_ticks > 0, "the lateness record ran");
    assert_eq!(
        allocations, 0,
        "allocations during 2000 ticks of force input"
    );
}

#[test]
fn ticks_driven_by_the_mixed_program_do_not_allocate() {
    let prepared = common::prepared("rocky8_flat.ron");
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/programs/mixed.ron");
    let bodies = program::body_names(&prepared.model);
    let names = PointNames::of(&prepared.model, &bodies);
    let spec = program::load(&path).unwrap();
    let program = Program::compile(&spec, "mixed.ron", &names, prepared.model.dt_s).unwrap();
    let mut state = prepared.start.clone();
    let mut sources: Vec<Box<dyn coresim::runtime::ForceSource>> =
        vec![Box::new(coresim::runtime::ProgramSource(program))];
    let mut most_loads = 0;
    let (allocations, ()) = allocations_during(|| {
        for _ in 0..5000 {
            coresim::runtime::tick_once(&prepared.model, &mut state, &mut sources).expect("tick");
            most_loads = most_loads.max(state.snapshot.applied_count);
        }
    });
    assert!(most_loads >= 3, "several loads acted at once: {most_loads}");
    assert_eq!(
        allocations, 0,
        "allocations during 5000 ticks of the mixed program"
    );
}
