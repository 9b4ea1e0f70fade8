//! The coring tool's fields (`corer::params`), with the bounds `corer::validate` enforces. Listed
//! inside `tool` only when the scenario has a tool: `--set tool.preload_n=..` descends into
//! `Some(RotaryFriction((..)))` but cannot create it.

use super::{Bounds, Rows};
use crate::corer::{
    DrillParams, Drive, ImpactParams, MAX_HORN_FREQUENCY_HZ, MAX_IMPACTS_PER_REVOLUTION,
    MAX_PRELOAD_N, MAX_RPM, MAX_SUBSTEPS_PER_IMPACT, MIN_SUBSTEP_S, MountParams,
    RotaryFrictionParams, RotaryPercussiveParams, ToolSpec, UltrasonicParams,
};

const POSITIVE: Bounds = Bounds::positive();
const NON_NEGATIVE: Bounds = Bounds::non_negative();

pub(super) fn tool(r: &mut Rows, tool: Option<&ToolSpec>) {
    r.text(
        "tool",
        "None",
        "the coring tool at the tip: Some(RotaryFriction((..))), RotaryPercussive or Ultrasonic",
    );
    match tool {
        Some(ToolSpec::RotaryFriction(p)) => r.within("tool", |r| rotary_friction(r, p)),
        Some(ToolSpec::RotaryPercussive(p)) => r.within("tool", |r| rotary_percussive(r, p)),
        Some(ToolSpec::Ultrasonic(p)) => r.within("tool", |r| ultrasonic(r, p)),
        None => {}
    }
}

fn rotary_friction(r: &mut Rows, p: &RotaryFrictionParams) {
    preload_and_rpm(r, p.preload_n, p.rpm);
    r.within("drill", |r| drill(r, &p.drill));
    mount(r, p.mount.as_ref());
}

fn rotary_percussive(r: &mut Rows, p: &RotaryPercussiveParams) {
    preload_and_rpm(r, p.preload_n, p.rpm);
    r.within("drill", |r| drill(r, &p.drill));
    r.within("impact", |r| impact(r, &p.impact));
    mount(r, p.mount.as_ref());
}

fn preload_and_rpm(r: &mut Rows, preload_n: f64, rpm: f64) {
    r.value(
        "preload_n",
        &preload_n,
        POSITIVE.at_most(MAX_PRELOAD_N),
        "axial preload of the bit on the rock, felt by the arm",
    );
    r.value(
        "rpm",
        &rpm,
        POSITIVE
            .at_most(MAX_RPM)
            .and("the motor's line not too steep for the sub-step"),
        "stem speed (motor: at its rated torque)",
    );
}

fn drill(r: &mut Rows, d: &DrillParams) {
    r.value(
        "friction_coefficient",
        &d.friction_coefficient,
        POSITIVE,
        "bit–rock friction μ (f_st = μ·preload)",
    );
    r.value(
        "bit_radius_m",
        &d.bit_radius_m,
        POSITIVE,
        "effective friction radius of the bit face",
    );
    r.value(
        "critical_speed_m_per_s",
        &d.critical_speed_m_per_s,
        POSITIVE,
        "critical sliding speed v_cr of Batako's law",
    );
    r.value(
        "friction_law",
        &d.friction_law,
        Bounds::note("Coulomb: kinetic_ratio in (0, 1]"),
        "kinetic friction: Batako (paper eq. 2) or Coulomb(kinetic_ratio: ..)",
    );
    r.value(
        "bit_mass_kg",
        &d.bit_mass_kg,
        POSITIVE,
        "equivalent mass of the bit tip, m1",
    );
    r.value(
        "lever_mass_kg",
        &d.lever_mass_kg,
        POSITIVE,
        "mass of the lever (percussive: striker), m2",
    );
    r.value(
        "main_stiffness_n_per_m",
        &d.main_stiffness_n_per_m,
        POSITIVE,
        "main spring k1, drive to bit",
    );
    r.value(
        "secondary_stiffness_n_per_m",
        &d.secondary_stiffness_n_per_m,
        NON_NEGATIVE,
        "secondary spring k2, bit to lever",
    );
    r.value(
        "lever_damping_n_s_per_m",
        &d.lever_damping_n_s_per_m,
        NON_NEGATIVE,
        "dashpot c2, lever to drive",
    );
    r.value(
        "drive",
        &d.drive,
        Bounds::NONE,
        "ConstantSpeed or Motor((..)) with a torque–speed line",
    );
    let written = r.in_text("drive").is_some();
    if let (Drive::Motor(m), true) = (&d.drive, written) {
        r.within("drive", |r| {
            r.value(
                "stall_torque_nm",
                &m.stall_torque_nm,
                POSITIVE,
                "output torque at zero speed",
            );
            r.value(
                "rated_torque_nm",
                &m.rated_torque_nm,
                POSITIVE.and("below stall_torque_nm"),
                "output torque at the tool's rpm",
            );
            r.value(
                "rotor_inertia_kg_m2",
                &m.rotor_inertia_kg_m2,
                POSITIVE,
                "rotor and gear inertia at the output",
            );
            r.value(
                "gear_ratio",
                &m.gear_ratio,
                Bounds::above(1.0, true),
                "gear ratio between motor and stem",
            );
        });
    }
    r.value(
        "max_substep_s",
        &d.max_substep_s,
        Bounds::above(MIN_SUBSTEP_S, true).and("at most a tenth of the fastest spring period"),
        "longest integration sub-step",
    );
}

fn impact(r: &mut Rows, i: &ImpactParams) {
    r.value(
        "amplitude_n",
        &i.amplitude_n,
        NON_NEGATIVE,
        "impact pulse amplitude a0",
    );
    r.value(
        "frequency_hz",
        &i.frequency_hz,
        POSITIVE.and("pulse shorter than the time between impacts"),
        "pulse frequency (pulse: half a period)",
    );
    r.value(
        "per_revolution",
        &i.per_revolution,
        Bounds::within(1.0, f64::from(MAX_IMPACTS_PER_REVOLUTION)),
        "impacts per stem revolution",
    );
    r.value(
        "substeps_per_impact",
        &i.substeps_per_impact,
        Bounds::within(1.0, f64::from(MAX_SUBSTEPS_PER_IMPACT))
            .and("at most 1e7 impact sub-steps per second"),
        "integration sub-steps across one pulse",
    );
}

fn ultrasonic(r: &mut Rows, p: &UltrasonicParams) {
    r.value(
        "preload_n",
        &p.preload_n,
        Bounds::within(0.0, MAX_PRELOAD_N),
        "spring force on the horn toward the rock at the start",
    );
    r.value(
        "horn_frequency_hz",
        &p.horn_frequency_hz,
        POSITIVE.at_most(MAX_HORN_FREQUENCY_HZ),
        "horn resonance",
    );
    r.value(
        "horn_amplitude_m",
        &p.horn_amplitude_m,
        NON_NEGATIVE.and("below gap_m"),
        "horn-tip vibration amplitude",
    );
    r.value(
        "horn_mass_kg",
        &p.horn_mass_kg,
        POSITIVE,
        "moving mass on the spring",
    );
    r.value(
        "free_mass_kg",
        &p.free_mass_kg,
        POSITIVE,
        "free mass hopping between horn and stem",
    );
    r.value(
        "gap_m",
        &p.gap_m,
        POSITIVE,
        "gap between horn tip and stem top at the start",
    );
    r.value(
        "spring_stiffness_n_per_m",
        &p.spring_stiffness_n_per_m,
        POSITIVE,
        "spring from arm to horn",
    );
    r.value(
        "spring_damping_n_s_per_m",
        &p.spring_damping_n_s_per_m,
        NON_NEGATIVE,
        "damping in parallel with that spring",
    );
    r.value(
        "horn_restitution",
        &p.horn_restitution,
        Bounds::within(0.0, 1.0),
        "restitution, free mass on horn tip",
    );
    r.value(
        "stem_restitution",
        &p.stem_restitution,
        Bounds::within(0.0, 1.0),
        "restitution, free mass on stem",
    );
    r.value(
        "power_w",
        &p.power_w,
        POSITIVE,
        "electrical power; the horn's mechanical power must stay below it",
    );
    r.value(
        "max_substep_s",
        &p.max_substep_s,
        Bounds::above(MIN_SUBSTEP_S, true).and("at most a sixteenth of the horn period"),
        "longest integration sub-step",
    );
    mount(r, p.mount.as_ref());
}

fn mount(r: &mut Rows, m: Option<&MountParams>) {
    r.value(
        "mount",
        &m,
        Bounds::NONE,
        "a compliant mount between tool and arm (None: rigidly held)",
    );
    let Some(m) = m else { return };
    r.within("mount", |r| {
        let stable = "stable at the tool's sub-step";
        r.value("body_mass_kg", &m.body_mass_kg, POSITIVE, "tool body mass");
        r.value(
            "body_inertia_kg_m2",
            &m.body_inertia_kg_m2,
            POSITIVE,
            "tool body inertia about the tool axis",
        );
        r.value(
            "stiffness_n_per_m",
            &m.stiffness_n_per_m,
            POSITIVE.and(stable),
            "translational stiffness",
        );
        r.value(
            "damping_n_s_per_m",
            &m.damping_n_s_per_m,
            NON_NEGATIVE.and(stable),
            "translational damping",
        );
        r.value(
            "torsional_stiffness_nm_per_rad",
            &m.torsional_stiffness_nm_per_rad,
            POSITIVE.and(stable),
            "torsional stiffness about the tool axis",
        );
        r.value(
            "torsional_damping_nm_s_per_rad",
            &m.torsional_damping_nm_s_per_rad,
            NON_NEGATIVE.and(stable),
            "torsional damping about the tool axis",
        );
    });
}
