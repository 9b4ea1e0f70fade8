//! Force input (issue 13): force programs, haptic devices with a virtual coupling, and the UDP
//! device link. Pure and allocation-free per tick; only programs reach a run so far (through
//! `runtime::ProgramSource`), nothing is wired into the step or the CLI yet. How each piece is
//! meant to be wired:
//!
//! - [`program`]: the scenario's `pushes: [LoadSpec]` and `coresim inject --script FILE.ron`
//! compile with [`program::compile_loads`] / [`program::Program::compile`] against
//! `layout::WHEEL_NAMES`, [`program::body_names`] and the model's tick; the old `push` / `--push`
//! becomes [`program::Program::from_push`] (`push.point.into()`). `runtime::ProgramSource` then
//! evaluates each [`program::Load::value_at`] at the tick's time, turns a `Frame::Body` vector
//! into the world with the body's pose from the last snapshot, and writes `ForcePoint` loads into
//! the inputs (a wheel's contact patch as a `ForcePoint::Body` on the wheel). At most
//! `MAX_APPLIED` loads act per tick: check the program's load count when compiling the run
//! script. Record each applied load for replay.
//! - [`device`] + [`coupling`]: a runtime source holds a [`device::HapticDevice`] (scripted, the
//! UDP link, later the window) and a [`coupling::VirtualCoupling`], compiled from a
//! [`coupling::CouplingSpec`] (a scenario field or a file: point, workspace mapping, gains,
//! homing, guidance) against the device's limits. Per tick, before the step:
//! `state = device.state(t)`, `terms = coupling.update(t, &state, point)` with the coupled
//! point's world position from the last snapshot; the step applies `terms` implicitly at the
//! point (adds `h·(c + h·k)·JᵀJ` on the three axes; see [`coupling`]'s doc). After the step:
//! `coupling.feedback(force_applied)` → `device.render(feedback.force_n)`. Guidance along the
//! tool axis: `coupling.set_guidance(Some(Guidance::Line { .. }))` from the snapshot's tool pose
//! on engage.
//! - [`udp`] + [`wire`]: `--device udp:HOST:PORT` ([`udp::parse_device`]) binds a [`udp::UdpLink`].
//! Per tick: `status = link.poll(now_s)` (the pacer's monotonic clock),
//! `coupling.set_gain(status.gain)`, the device state is `status.device`; after the step
//! `link.reply(&FeedbackDatagram { .. })` with the coupling's flags, `status.sequence`, the tick,
//! the device force, the point and the GRF sum. The link's [`udp::LinkCounters`] go into the
//! summary as `device_link`.

pub mod coupling;
pub mod device;
pub mod program;
pub mod udp;
pub mod wire;
