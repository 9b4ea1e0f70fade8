//! The rover's fields: the parametric family's (`RoverSpec`), or a description's mass and heading.

use super::table::POSITIVE;
use super::{Bounds, Rows};
use crate::model::plausibility::{
    MAX_ROVER_LENGTH_M, MAX_TOTAL_MASS_KG, MAX_WHEEL_RADIUS_M, MIN_WHEEL_RADIUS_M,
};
use crate::scenario::{Rover, RoverSpec};

pub(super) fn rover(r: &mut Rows, rover: &Rover) {
    match rover {
        Rover::Family(f) => r.within("rover", |r| family(r, f)),
        Rover::Tree { description, .. } => {
            r.text(
                "rover",
                "",
                "a tree description (or URDF): its bodies are not listed here",
            );
            // `File("..")` wraps a path, not a struct: --set reaches the fields of an inline tree or a
            // `Urdf(..)` only.
            let named = r.in_text("rover").is_some_and(|t| !t.starts_with("File"));
            if named {
                r.within("rover", |r| {
                    r.value(
                        "total_mass_kg",
                        &description.total_mass_kg,
                        Bounds::note(
                            "Some(x): x > 0 and at most 10000, above the other bodies' mass",
                        ),
                        "total mass (None: the bodies' sum); the chassis takes the difference",
                    );
                    r.value(
                        "heading_deg",
                        &description.heading_deg,
                        Bounds::NONE,
                        "yaw about the terrain normal, from world +x",
                    );
                });
            }
        }
        Rover::File(_) | Rover::Urdf(_) => r.text("rover", "", "the rover's file, not read yet"),
    }
}

fn family(r: &mut Rows, f: &RoverSpec) {
    r.value(
        "wheels",
        &f.wheels,
        Bounds::note("4 or 6"),
        "6: rocker-bogie; 4: rockers only",
    );
    r.value(
        "total_mass_kg",
        &f.total_mass_kg,
        POSITIVE.at_most(MAX_TOTAL_MASS_KG).and(
            "above the wheels', rockers', bogies' and arm's mass (the chassis takes the rest)",
        ),
        "total mass with arm, tool and mast",
    );
    r.value(
        "heading_deg",
        &f.heading_deg,
        Bounds::NONE,
        "yaw about the terrain normal, from world +x",
    );
    r.value(
        "wheel_radius_m",
        &f.wheel_radius_m,
        Bounds::within(MIN_WHEEL_RADIUS_M, MAX_WHEEL_RADIUS_M),
        "wheel radius",
    );
    r.value("wheel_width_m", &f.wheel_width_m, POSITIVE, "wheel width");
    r.value(
        "wheel_mass_kg",
        &f.wheel_mass_kg,
        POSITIVE,
        "one wheel with its drive and steering motors",
    );
    r.value(
        "wheel_spacing_m",
        &f.wheel_spacing_m,
        POSITIVE.at_most(MAX_ROVER_LENGTH_M),
        "from the rover's middle to the front and to the rear wheels",
    );
    r.value(
        "track_half_m",
        &f.track_half_m,
        POSITIVE
            .at_most(MAX_ROVER_LENGTH_M)
            .and("more than wheel_width_m/2 + 0.025 (room for the rocker)"),
        "from the centre line to each wheel's mid-plane",
    );
    r.value("rocker_mass_kg", &f.rocker_mass_kg, POSITIVE, "one rocker");
    r.value(
        "bogie_mass_kg",
        &f.bogie_mass_kg,
        POSITIVE,
        "one bogie (six wheels only)",
    );
    r.value(
        "rocker_pivot_height_m",
        &f.rocker_pivot_height_m,
        POSITIVE.at_most(MAX_ROVER_LENGTH_M),
        "rocker pivots above ground",
    );
    r.value(
        "bogie_pivot_height_m",
        &f.bogie_pivot_height_m,
        POSITIVE.at_most(MAX_ROVER_LENGTH_M),
        "bogie pivots above ground (six wheels only)",
    );
    r.value(
        "chassis_size_m",
        &f.chassis_size_m,
        Bounds::note("each in (0, 5]"),
        "chassis box (length, width, height)",
    );
    r.value(
        "chassis_height_m",
        &f.chassis_height_m,
        POSITIVE.at_most(MAX_ROVER_LENGTH_M),
        "chassis centre above ground",
    );
    let c = &f.sample_container;
    r.within("sample_container", |r| {
        r.value(
            "mouth_m",
            &c.mouth_m,
            Bounds::note("where the arm reaches it along `axis` (checked with an operation)"),
            "the sample container's mouth on the deck, rover frame",
        );
        r.value(
            "axis",
            &c.axis,
            Bounds::note("not zero"),
            "the container's axis into it, rover frame (normalised)",
        );
    });
}
