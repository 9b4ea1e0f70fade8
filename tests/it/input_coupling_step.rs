//! A scripted hand pulls the tool tip through the virtual coupling, with the step's implicit spring
//! (`CouplingTerms::spring` → `Inputs::add_spring`): the rover gets the spring's force, the device
//! feels minus that force times the force scale within its limit, homing keeps both at zero until
//! the proxy sits on the tool tip, and pulling hard enough drags the rover along.

use crate::common;

use std::path::Path;

use coresim::input::coupling::CouplingSpec;
use coresim::input::device::{HapticDevice, ScriptedDevice, load_trajectory};
use coresim::input::program::{LoadPoint, PointNames, body_names};
use coresim::math::DVec3;

#[test]
fn a_scripted_hand_pulls_the_tool_through_the_coupling_and_feels_the_reaction() {
    let p = common::prepared("rocky8_flat.ron");
    let model = &p.model;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/devices/push_tool.ron");
    let file = path.display().to_string();
    let mut device = ScriptedDevice::new(&load_trajectory(&path).unwrap(), &file).unwrap();
    // 2 cm of hand × 5 = 10 cm of proxy at 2000 N/m: up to 200 N on the tool, past the 105.6 N slip
    // limit; the device feels a tenth, clipped to its 12 N.
    let bodies = body_names(model);
    let names = PointNames::of(model, &bodies);
    let (point, mut coupling) = CouplingSpec::default()
        .compile("default", "coupling", &names, device.limits())
        .unwrap();
    assert_eq!(point, LoadPoint::ToolTip);
    let mut state = p.start.clone();
    let start_tip = state.snapshot.tool_tip;
    let (mut peak_rover, mut peak_device) = (0.0_f64, 0.0_f64);
    let mut slipped_while_engaged = false;
    for _ in 0..7000 {
        let t = state.time_s(model);
        let hand = device.state(t);
        let terms = coupling.update(t, &hand, state.snapshot.tool_tip);
        state.inputs.clear();
        state
            .inputs
            .add_spring(terms.spring(LoadPoint::ToolTip))
            .unwrap();
        coresim::sim::step(model, &mut state).expect("stable at 1 kHz");
        let rover = state.snapshot.spring_forces[0];
        let feedback = coupling.feedback(rover);
        device.render(feedback.force_n);
        if t < 1.0 {
            assert_eq!(
                rover,
                DVec3::ZERO,
                "no force before engaging and while homing, t = {t}"
            );
        }
        let wanted = rover * -0.1;
        if feedback.saturated {
            assert!((feedback.force_n.length() - 12.0).abs() < 1e-9);
            assert!(feedback.force_n.normalize().dot(wanted.normalize()) > 1.0 - 1e-9);
        } else {
            assert!((feedback.force_n - wanted).length() < 1e-12, "t = {t}");
        }
        peak_rover = peak_rover.max(rover.length());
        peak_device = peak_device.max(device.last_force_n().length());
        slipped_while_engaged |= state.events.slip.is_some() && hand.engaged();
    }
    assert!(
        peak_rover > 105.6,
        "the coupling pulled past the slip limit: {peak_rover} N"
    );
    assert!(
        peak_device <= 12.0 + 1e-9,
        "the device never exceeds its limit: {peak_device} N"
    );
    assert!(slipped_while_engaged, "and the rover slid");
    let moved = state.snapshot.tool_tip - start_tip;
    assert!(moved.x < -0.005, "dragged backward along −x: {moved:?}");
}
