//! The record's state columns, in record order (see [`super`]).

use super::{Each, Group, field};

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
