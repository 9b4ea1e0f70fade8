//! The record's columns as one table: each field's name, unit and meaning beside the function that
//! writes it. The CSV header ([`header`]), every row ([`write_row`], used by `CsvRecorder`) and the
//! column table in `docs/architecture.md` ([`markdown`], checked by a test) all come from it, so they
//! cannot drift apart.
//!
//! A field's name may hold one item placeholder — `{w}` a wheel's name, `{j}` a joint's, `{i}` a load
//! or spring slot, `{k}` a coordinate of the generalised velocity — and one set of alternatives,
//! `{x,y,z}`, which is that many columns. Every vector is in the world frame. Numbers are Rust's
//! shortest round-trip form, so two identical runs give byte-identical files and parsing gives back
//! the same bits.

use std::fmt::Write as _;

use super::load_columns::write_point;
use crate::math::DVec3;
use crate::model::Model;
use crate::sim::snapshot::Snapshot;
use crate::sim::{MAX_APPLIED, MAX_SPRINGS};

/// What a group repeats over.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Each {
    /// Once per row.
    Once,
    /// Per wheel, in the model's order (`{w}`).
    Wheel,
    /// Per arm joint (`{j}`).
    ArmJoint,
    /// Per suspension joint, the joints before the arm (`{j}`).
    SuspensionJoint,
    /// Per joint, suspension then arm (`{j}`).
    Joint,
    /// Per applied-load slot, `0..MAX_APPLIED` (`{i}`).
    LoadSlot,
    /// Per coupling-spring slot, `0..MAX_SPRINGS` (`{i}`).
    SpringSlot,
    /// Per coordinate of the generalised velocity (`{k}`).
    Coordinate,
    /// Once, and only when the scenario has an `operation`.
    Operation,
}

/// One named field (one column, or one per alternative in its name).
#[derive(Debug)]
pub struct Field {
    pub name: &'static str,
    pub unit: &'static str,
    pub meaning: &'static str,
}

/// Fields written together by one function, repeated per item.
pub struct Group {
    pub each: Each,
    pub fields: &'static [Field],
    /// Writes item `i`'s fields, in `fields` order.
    write: fn(&Model, &Snapshot, usize, &mut Row),
}

/// A row being written: every field is preceded by a comma (the recorder drops the first).
pub struct Row<'a>(&'a mut String);

impl Row<'_> {
    fn num(&mut self, x: f64) {
        let _ = write!(self.0, ",{x}");
    }
    fn int(&mut self, x: u64) {
        let _ = write!(self.0, ",{x}");
    }
    fn flag(&mut self, b: bool) {
        self.0.push_str(if b { ",1" } else { ",0" });
    }
    fn vec(&mut self, v: DVec3) {
        let _ = write!(self.0, ",{},{},{}", v.x, v.y, v.z);
    }
    fn text(&mut self, s: &str) {
        self.0.push(',');
        self.0.push_str(s);
    }
    fn empty(&mut self, n: usize) {
        for _ in 0..n {
            self.0.push(',');
        }
    }
}

const fn field(name: &'static str, unit: &'static str, meaning: &'static str) -> Field {
    Field {
        name,
        unit,
        meaning,
    }
}

/// The state columns, in record order.
pub const STATE: &[Group] = &[
    Group {
        each: Each::Once,
        fields: &[
            field("tick", "–", "tick index"),
            field("time_s", "s", "`tick / tick_rate_hz`"),
            field("chassis_{x,y,z}_m", "m", "chassis centre of mass"),
            field(
                "chassis_q{w,x,y,z}",
                "–",
                "chassis orientation (unit quaternion, chassis → world)",
            ),
        ],
        write: |_, s, _, r| {
            let p = s.body_poses[0];
            r.int(s.tick);
            r.num(s.time_s);
            r.vec(p.position);
            for q in [p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z] {
                r.num(q);
            }
        },
    },
    Group {
        each: Each::ArmJoint,
        fields: &[field(
            "{j}_rad",
            "rad",
            "arm joint angle (Rocky 8: joint1 yaw, + turns left about +z; shoulder, elbow, wrist \
             pitch, + tips the arm down; joint5 tool roll)",
        )],
        write: |_, s, i, r| r.num(s.joint_angles[i]),
    },
    Group {
        each: Each::ArmJoint,
        fields: &[field(
            "{j}_torque_nm",
            "N·m",
            "arm actuator torque on the outboard link, about the joint axis, same sign as the angle",
        )],
        write: |_, s, i, r| r.num(s.joint_torques[i]),
    },
    Group {
        each: Each::Wheel,
        fields: &[
            field(
                "{w}_f{x,y,z}_n",
                "N",
                "ground reaction force: force **of the ground on wheel `{w}`**",
            ),
            field(
                "{w}_p{x,y,z}_m",
                "m",
                "contact point on the tread's mid-plane",
            ),
            field(
                "{w}_normal_n",
                "N",
                "component of that force along the ground normal (≥ 0)",
            ),
            field(
                "{w}_slip_v{x,y,z}_mps",
                "m/s",
                "velocity of the wheel's material point at the contact, tangential part",
            ),
            field("{w}_slipping", "0/1", "1 while the contact slides"),
        ],
        write: |_, s, i, r| {
            let w = &s.wheels[i];
            r.vec(w.force);
            r.vec(w.point);
            r.num(w.normal_n);
            r.vec(w.slip_velocity);
            r.flag(w.slipping);
        },
    },
    Group {
        each: Each::Once,
        fields: &[
            field(
                "tool_f{x,y,z}_n",
                "N",
                "force **the tool exerts on the arm** at its mount (the force–torque sensor)",
            ),
            field(
                "tool_t{x,y,z}_nm",
                "N·m",
                "torque the tool exerts on the arm, about the mount",
            ),
            field(
                "applied_f{x,y,z}_n",
                "N",
                "sum of the external forces applied this tick (pushes, the tool model's load at the tip)",
            ),
            field(
                "chassis_v{x,y,z}_mps",
                "m/s",
                "chassis centre-of-mass velocity over the tick (`v⁺`)",
            ),
            field(
                "chassis_w{x,y,z}_radps",
                "rad/s",
                "chassis angular velocity over the tick",
            ),
        ],
        write: |_, s, _, r| {
            r.vec(s.tool_mount_wrench.force);
            r.vec(s.tool_mount_wrench.torque);
            r.vec(s.applied_force_sum());
            r.vec(s.chassis_velocity);
            r.vec(s.chassis_angular_velocity);
        },
    },
    Group {
        each: Each::SuspensionJoint,
        fields: &[field(
            "{j}_rad",
            "rad",
            "suspension joint angle (Rocky 8: `differential`, the left rocker turns by +q about the \
             rover's +y axis, front down, the right by −q; `bogie_l`, `bogie_r` about +y relative to \
             their rocker)",
        )],
        write: |_, s, i, r| r.num(s.suspension_angles[i]),
    },
    Group {
        each: Each::Joint,
        fields: &[field("{j}_radps", "rad/s", "joint rate over the tick")],
        write: |m, s, i, r| {
            let n = m.layout.arm.first_dof;
            r.num(if i < n {
                s.suspension_rates[i]
            } else {
                s.joint_rates[i - n]
            });
        },
    },
    Group {
        each: Each::Once,
        fields: &[
            field("tool_tip_{x,y,z}_m", "m", "tool tip position"),
            field("tool_tip_v{x,y,z}_mps", "m/s", "tool tip velocity"),
        ],
        write: |_, s, _, r| {
            r.vec(s.tool_tip);
            r.vec(s.tool_tip_velocity);
        },
    },
    Group {
        each: Each::Wheel,
        fields: &[field(
            "{w}_v{x,y,z}_mps",
            "m/s",
            "full velocity of the wheel's material point at the contact (0 when off the ground)",
        )],
        write: |_, s, i, r| r.vec(s.wheels[i].velocity),
    },
    Group {
        each: Each::Once,
        fields: &[
            field(
                "rock_in_contact",
                "0/1",
                "1 while the tool tip is in the rock body",
            ),
            field("rock_f{x,y,z}_n", "N", "force **of the rock on the tool**"),
            field(
                "rock_normal_n",
                "N",
                "its component along the face normal (≥ 0)",
            ),
            field(
                "rock_slipping",
                "0/1",
                "1 while the bit slides across its hole",
            ),
            field(
                "arm_in_ground_m",
                "m",
                "deepest arm point in the ground or a rock this tick (0: clear)",
            ),
        ],
        write: |_, s, _, r| {
            let k = &s.rock;
            r.flag(k.in_contact);
            r.vec(k.force);
            r.num(k.normal_n);
            r.flag(k.slipping);
            r.num(s.arm_in_ground_m);
        },
    },
    Group {
        each: Each::Joint,
        fields: &[field(
            "{j}_at_stop",
            "0/1",
            "1 while the joint is on a stop",
        )],
        write: |_, s, i, r| r.flag(s.at_stop[i]),
    },
    Group {
        each: Each::Joint,
        fields: &[field(
            "{j}_rate_limited",
            "0/1",
            "1 while the joint is braked above its rate limit",
        )],
        write: |_, s, i, r| r.flag(s.rate_limited[i]),
    },
    Group {
        each: Each::ArmJoint,
        fields: &[field(
            "{j}_saturated",
            "0/1",
            "1 while the arm joint's actuator is at its torque limit",
        )],
        write: |_, s, i, r| r.flag(s.joint_saturated[i]),
    },
];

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

/// The columns `fields` make for one item (a name with `{x,y,z}` makes three).
pub const fn width(fields: &[Field]) -> usize {
    let mut n = 0;
    let mut f = 0;
    while f < fields.len() {
        let name = fields[f].name.as_bytes();
        let (mut in_braces, mut commas, mut c) = (false, 0, 0);
        while c < name.len() {
            match name[c] {
                b'{' => in_braces = true,
                b'}' => in_braces = false,
                b',' if in_braces => commas += 1,
                _ => {}
            }
            c += 1;
        }
        n += commas + 1;
        f += 1;
    }
    n
}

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

/// Every group, in record order.
pub fn groups() -> impl Iterator<Item = &'static Group> {
    STATE.iter().chain(INPUTS).chain(OPERATION)
}

/// How many items `each` has in `model`.
fn count(model: &Model, each: Each) -> usize {
    let arm = model.layout.arm.first_dof;
    let joints = model.layout.joint_names.len();
    match each {
        Each::Once => 1,
        Each::Wheel => model.layout.wheel_names.len(),
        Each::ArmJoint => joints - arm,
        Each::SuspensionJoint => arm,
        Each::Joint => joints,
        Each::LoadSlot => MAX_APPLIED,
        Each::SpringSlot => MAX_SPRINGS,
        Each::Coordinate => model.tree.nv(),
        Each::Operation => usize::from(model.has_operation()),
    }
}

/// Item `i`'s name for `each`'s placeholder.
fn item(model: &Model, each: Each, i: usize) -> (&'static str, String) {
    let l = &model.layout;
    match each {
        Each::Once | Each::Operation => ("", String::new()),
        Each::Wheel => ("{w}", l.wheel_names[i].clone()),
        Each::ArmJoint => ("{j}", l.joint_names[l.arm.first_dof + i].clone()),
        Each::SuspensionJoint | Each::Joint => ("{j}", l.joint_names[i].clone()),
        Each::LoadSlot | Each::SpringSlot => ("{i}", i.to_string()),
        Each::Coordinate => ("{k}", i.to_string()),
    }
}

/// A field's column names: the placeholder replaced, then its alternatives expanded.
fn expand(name: &str, placeholder: &str, value: &str, out: &mut Vec<String>) {
    let name = if placeholder.is_empty() {
        name.to_string()
    } else {
        name.replace(placeholder, value)
    };
    match (name.find('{'), name.find('}')) {
        (Some(a), Some(b)) if a < b => {
            for alt in name[a + 1..b].split(',') {
                out.push(format!("{}{alt}{}", &name[..a], &name[b + 1..]));
            }
        }
        _ => out.push(name),
    }
}

/// The column names of `groups` for `model`.
pub fn names<'a>(model: &Model, groups: impl Iterator<Item = &'a Group>) -> Vec<String> {
    let mut out = Vec::new();
    for g in groups {
        for i in 0..count(model, g.each) {
            let (placeholder, value) = item(model, g.each, i);
            for f in g.fields {
                expand(f.name, placeholder, &value, &mut out);
            }
        }
    }
    out
}

/// The CSV header of `model`'s records: column names with units; wheel and joint columns are named
/// by the model's wheel and joint names.
pub fn header(model: &Model) -> String {
    names(model, groups()).join(",")
}

/// Appends one row's fields for `s`, each preceded by a comma (allocates nothing beyond `row`'s
/// growth).
pub fn write_row(model: &Model, s: &Snapshot, row: &mut String) {
    let mut r = Row(row);
    for g in groups() {
        for i in 0..count(model, g.each) {
            (g.write)(model, s, i, &mut r);
        }
    }
}

/// The table of the record's columns as Markdown, one row per field, for `docs/architecture.md`.
pub fn markdown() -> String {
    let mut out = String::from("| column | unit | meaning and sign |\n|---|---|---|\n");
    for g in groups() {
        for f in g.fields {
            let _ = writeln!(out, "| `{}` | {} | {} |", f.name, f.unit, f.meaning);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alternatives_expand_after_the_placeholder() {
        let mut out = Vec::new();
        expand("{w}_f{x,y,z}_n", "{w}", "lf", &mut out);
        expand("tick", "", "", &mut out);
        assert_eq!(out, ["lf_fx_n", "lf_fy_n", "lf_fz_n", "tick"]);
        assert_eq!((width(LOAD_FIELDS), width(SPRING_FIELDS)), (7, 9));
    }
}
