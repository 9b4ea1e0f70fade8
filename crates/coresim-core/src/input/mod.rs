//! Force input: force programs, haptic devices with a virtual coupling, and the UDP
//! device link; pure and allocation-free per tick. Programs are wired (the run script's `pushes`
//! and `--push`, `coresim inject`, through `runtime::ProgramSource`); the device, the coupling and
//! the link are wired by `runtime::DeviceSource` (`--device`) like this:
//!
//! - [`program`]: compiled with [`program::compile_loads`] / [`program::Program::compile`] against
//!   the model's `layout.wheel_names`, [`program::body_names`] and the model's tick; the scenario's
//!   `push` is one load of a `RampHold` segment ([`program::LoadSpec::ramp_hold`]; in code,
//!   [`program::Program::ramp_hold`]). `runtime::ProgramSource` evaluates each
//!   [`program::Load::value_at`] at the tick's time, turns a `Frame::Body` vector into the world
//!   with the body's pose from the last snapshot, and writes `LoadPoint` loads (a wheel's contact
//!   patch as a `LoadPoint::Body` on the wheel).
//! - [`device`] + [`coupling`]: a runtime source holds a [`device::HapticDevice`] (scripted, the
//!   UDP link; the window's drag is its own spring source, `window::drag`) and a
//!   [`coupling::VirtualCoupling`] compiled from a
//!   [`coupling::CouplingSpec`] (a scenario field or a file) against the device's limits. Per
//!   tick, before the step: `hand = device.state(t)`, `terms = coupling.update(t, &hand, point)`
//!   with the coupled point's world position from the last snapshot, then
//!   `inputs.add_spring(terms.spring(site))` (the point resolved to its site) (the step's implicit spring). After the step:
//!   `feedback = coupling.feedback(snapshot.spring_forces[i])`, `device.render(feedback.force_n)`
//!   (`tests/it/input_coupling_step.rs` does exactly this). Guidance along the tool axis:
//!   `coupling.set_guidance(Some(Guidance::Line { .. }))` from the snapshot's tool pose on engage.
//! - [`udp`] + [`wire`]: `--device udp:HOST:PORT` ([`udp::parse_device`]) binds a
//!   [`udp::UdpLink`]. Per tick: `status = link.poll(now_s)` (the pacer's monotonic clock),
//!   `coupling.set_gain(status.gain)`, and `status.device` is the hand; after the step
//!   `link.reply(&FeedbackDatagram { .. })` with the coupling's flags, `status.sequence`, the tick,
//!   the device force, the point and the GRF sum. [`udp::LinkCounters`] go into the summary as
//!   `device.link`.

pub mod coupling;
pub mod device;
pub mod program;
pub mod udp;
pub mod wire;
