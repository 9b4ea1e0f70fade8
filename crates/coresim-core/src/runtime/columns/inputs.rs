//! The record's input columns, and the operation's phase after them (see [`super`]).

use super::{Each, Field, Group, field, width};
use crate::runtime::load_columns::write_point;

/// A load slot's fields.
pub const LOAD_FIELDS: &[Field] = &[
    field(
        "load{i}_at",
        "–",
        "where load `{i}` acts: `tool`, `chassis`, `wheel:NAME`, or `body:NAME:X:Y:Z` (offset \
                 in the body's frame, m)",
    ),
    field("load{i}_f{x,y,z}_n", "N", "its force"),
    field("load{i}_t{x,y,z}_nm", "N·m", "its torque"),
];

/// A coupling-spring slot's fields.
pub const SPRING_FIELDS: &[Field] = &[
    field(
        "spring{i}_at",
        "–",
        "where coupling spring `{i}` acts (as `load{i}_at`)",
    ),
    field("spring{i}_a{x,y,z}_m", "m", "its anchor"),
    field("spring{i}_av{x,y,z}_mps", "m/s", "its anchor's velocity"),
    field("spring{i}_k_n_per_m", "N/m", "its stiffness"),
    field("spring{i}_c_ns_per_m", "N·s/m", "its damping"),
];

/// The input columns: every load applied in the tick, exactly, so a run replays bit for bit
/// (`coresim run --replay`, read back by `load_columns::parse_fields`). Empty slots are empty fields.
pub const INPUTS: &[Group] = &[
    Group {
        each: Each::LoadSlot,
        fields: LOAD_FIELDS,
        write: |m, s, i, r| match s.inputs.as_slice().get(i) {
            Some(l) => {
                r.0.push(',');
                write_point(m, l.point, r.0);
                r.vec(l.force);
                r.vec(l.torque);
            }
            None => r.empty(width(LOAD_FIELDS)),
        },
    },
    Group {
        each: Each::SpringSlot,
        fields: SPRING_FIELDS,
        write: |m, s, i, r| match s.inputs.springs().nth(i) {
            Some(k) => {
                r.0.push(',');
                write_point(m, k.point, r.0);
                r.vec(k.anchor_m);
                r.vec(k.anchor_velocity_mps);
                r.num(k.stiffness_n_per_m);
                r.num(k.damping_ns_per_m);
            }
            None => r.empty(width(SPRING_FIELDS)),
        },
    },
    Group {
        each: Each::Coordinate,
        fields: &[field(
            "gen{k}",
            "N or N·m",
            "generalised force on coordinate `{k}` of the generalised velocity",
        )],
        write: |_, s, k, r| r.num(s.inputs.generalized()[k]),
    },
];

/// Last, so a record without an operation is unchanged.
pub const OPERATION: &[Group] = &[Group {
    each: Each::Operation,
    fields: &[field(
        "phase",
        "–",
        "the sampling operation's phase at the tick (`approach` … `stow`; `-` between phases); only \
         with an `operation`",
    )],
    write: |m, s, _, r| r.text(m.phase_at(s.time_s).unwrap_or("-")),
}];
