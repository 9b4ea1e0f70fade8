//! A device on the UDP link drives the rover: a client socket on loopback sends `CSD1` datagrams of
//! a hand pulling back 2 cm, the link feeds them through the virtual coupling into the step's
//! implicit spring at the tool tip, and the `CSF1` replies carry the applied sequence, the tick, the
//! device force (minus the rover force times the force scale, within the device's limit), the tool
//! tip and the ground reaction sum, with the flags.

use crate::common;

use std::net::UdpSocket;

use coresim::input::coupling::CouplingSpec;
use coresim::input::device::DeviceLimits;
use coresim::input::program::{PointNames, body_names};
use coresim::input::udp::{LinkTiming, UdpLink};
use coresim::input::wire::{
    DEVICE_ENGAGED, DeviceDatagram, FEEDBACK_ACTIVE, FEEDBACK_SATURATED, FEEDBACK_SLIPPING,
    FeedbackDatagram,
};
use coresim::math::DVec3;
use coresim::model::LoadPoint;

#[test]
fn a_udp_device_pulls_the_tool_and_reads_the_reaction_back() {
    let p = common::prepared("rocky8_flat.ron");
    let model = &p.model;
    let bodies = body_names(model);
    let names = PointNames::of(model, &bodies);
    let limits = DeviceLimits::default();
    let (_, mut coupling) = CouplingSpec::default()
        .compile("default", "coupling", &names, limits)
        .unwrap();
    let mut link = UdpLink::bind("127.0.0.1:0".parse().unwrap(), LinkTiming::default()).unwrap();
    let client = UdpSocket::bind("127.0.0.1:0").unwrap();
    client.set_nonblocking(true).unwrap();
    let to = link.local_addr().unwrap();
    let mut state = p.start.clone();
    let mut replies: Vec<FeedbackDatagram> = Vec::new();
    let mut sent: Vec<DVec3> = Vec::new();
    let mut buf = [0u8; 256];
    let ticks = 4000;
    for k in 0..ticks {
        // The device's side: engaged from 0.2 s, pulling back 2 cm between 1 and 3 s.
        let t = k as f64 * model.dt_s;
        let pull = ((t - 1.0) / 2.0).clamp(0.0, 1.0);
        let datagram = DeviceDatagram {
            flags: if t >= 0.2 { DEVICE_ENGAGED } else { 0 },
            sequence: k + 1,
            device_time_s: t,
            position_m: DVec3::new(-0.02 * pull, 0.0, 0.0),
            velocity_mps: DVec3::X * if (1.0..3.0).contains(&t) { -0.01 } else { 0.0 },
        };
        client.send_to(&datagram.encode(), to).unwrap();
        // coresim's side, as the physics thread is to do it.
        let status = link.poll(t);
        coupling.set_gain(status.gain);
        let hand = status.device.unwrap_or_default();
        let terms = coupling.update(state.time_s(model), &hand, state.snapshot.tool_tip);
        state.inputs.clear();
        state
            .inputs
            .add_spring(terms.spring(LoadPoint::ToolTip))
            .unwrap();
        coresim::sim::step(model, &mut state).expect("stable");
        let s = &state.snapshot;
        let feedback = coupling.feedback(s.spring_forces[0]);
        let flags = [
            (coupling.active(), FEEDBACK_ACTIVE),
            (feedback.saturated, FEEDBACK_SATURATED),
            (state.events.slip.is_some(), FEEDBACK_SLIPPING),
        ]
        .iter()
        .filter(|(on, _)| *on)
        .fold(0, |acc, (_, bit)| acc | bit);
        link.reply(&FeedbackDatagram {
            flags,
            sequence: status.sequence.unwrap_or(0),
            tick: s.tick,
            force_n: feedback.force_n,
            point_m: s.tool_tip,
            ground_reaction_n: s.grf_sum(),
        });
        // What the device must feel: minus the rover force times the force scale, within its limit.
        if !feedback.saturated {
            assert!((feedback.force_n - s.spring_forces[0] * -0.1).length() < 1e-12);
        }
        assert!(feedback.force_n.length() <= limits.max_force_n + 1e-9);
        sent.push(feedback.force_n);
        // The device reads its replies.
        while let Ok((len, _)) = client.recv_from(&mut buf) {
            replies.push(FeedbackDatagram::decode(&buf[..len]).expect("a valid CSF1"));
        }
    }
    // Loopback delivery can lag a little on a loaded machine: collect the last replies.
    for _ in 0..1000 {
        if replies.len() as u64 == ticks {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
        while let Ok((len, _)) = client.recv_from(&mut buf) {
            replies.push(FeedbackDatagram::decode(&buf[..len]).unwrap());
        }
    }
    assert_eq!(
        replies.len() as u64,
        ticks,
        "one reply per tick, every one read"
    );
    assert_eq!(link.counters().stale + link.counters().malformed, 0);
    // Each reply answers its tick (the snapshot's, counted from 0) and names the newest datagram
    // applied: never one not yet sent, never going back.
    let mut last_sequence = 0;
    for (k, r) in replies.iter().enumerate() {
        assert_eq!(r.tick, k as u64);
        assert_eq!(r.force_n, sent[k], "the force crosses the wire exactly");
        assert!(
            r.sequence <= k as u64 + 1 && r.sequence >= last_sequence,
            "{r:?}"
        );
        last_sequence = r.sequence;
        assert!((r.ground_reaction_n.z - model.weight_n()).abs() < 0.05 * model.weight_n());
    }
    assert!(
        last_sequence + 100 > ticks,
        "the link kept up: {last_sequence}"
    );
    let at = |t: f64| replies[(t / model.dt_s) as usize];
    assert_eq!(at(0.1).flags & FEEDBACK_ACTIVE, 0, "not engaged yet");
    assert_eq!(
        at(0.5).flags & FEEDBACK_ACTIVE,
        0,
        "still homing (0.5 s from 0.2 s)"
    );
    assert_ne!(at(0.8).flags & FEEDBACK_ACTIVE, 0, "homed");
    // The hand pulled back (−x): the rover resists, the device is pushed forward (+x).
    let end = at(3.9);
    assert!(end.force_n.x > 1.0, "{:?}", end.force_n);
    assert!(end.point_m.is_finite());
}
