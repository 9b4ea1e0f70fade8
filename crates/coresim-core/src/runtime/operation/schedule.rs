//! The operation's arm motion, fixed at the settled start: the operational-space controller's
//! scheduled target ([`crate::control::path`]), phase by phase.

use super::plan::{Kind, Phase, Plan};
use super::{LOAD_END, MOVE_END};
use crate::control::path::{Frame, Label, Path, Segment};
use crate::control::{ArmController, ForceTask};
use crate::dynamics::{Configuration, Kinematics};
use crate::math::DVec3;
use crate::model::{Model, PRESS_ON_S};

impl Plan {
    /// Fixes the plan to the settled start `rest` of `model` and gives the model's operational-space
    /// controller the operation's scheduled target.
    pub fn install(&mut self, model: &mut Model, rest: &Configuration) {
        let base = rest.base;
        let inv = base.rotation.inverse();
        let com = model.chassis_com;
        let to_world = |p: DVec3| base.transform_point(p - com);
        let to_chassis = |w: DVec3| inv * (w - base.position);
        let kin = Kinematics::at_rest(&model.tree, &base, &rest.q);
        let tool = kin.pose[model.tool_dyn_body];
        let stow = (
            to_chassis(tool.transform_point(model.tool.tip)),
            inv * (tool.rotation * model.tool.axis),
        );
        let chassis_body = &model.bodies[crate::model::layout::CHASSIS];
        let (mouth, c_axis) = (self.container.0 - com, self.container.1);
        self.container_offset =
            chassis_body.offset.rotation.inverse() * (mouth - chassis_body.offset.position);
        let ArmController::Osc(osc) = &mut model.controller else {
            return;
        };
        let damping = osc.force.map_or(2500.0, |f| f.damping_ns_per_m);
        let press_start = self
            .phases
            .iter()
            .find(|p| p.in_hole())
            .map_or(0.0, |p| p.start_s);
        let force = ForceTask {
            preload_n: self.preload_n,
            start_s: press_start,
            ramp_s: PRESS_ON_S,
            damping_ns_per_m: damping,
        };
        let mut segs: Vec<Segment> = Vec::new();
        let mut cur = stow;
        let mut site = (DVec3::ZERO, DVec3::Z);
        let chassis = |start_s, end_s, from, to| Segment {
            start_s,
            end_s,
            from,
            to,
            frame: Frame::Chassis,
            force: None,
        };
        for p in &self.phases {
            let (t0, t1) = (p.start_s, p.start_s + MOVE_END * (p.end_s - p.start_s));
            match p.kind {
                Kind::Approach {
                    site_m,
                    axis,
                    standoff_m,
                } => {
                    let s = (site_m - com, axis);
                    site = s;
                    self.site_world = Some((to_world(site_m), base.rotation * axis));
                    let to = (s.0 - axis * standoff_m, axis);
                    segs.push(chassis(t0, t1, cur, to));
                    cur = to;
                }
                Kind::PercussionStart { .. } | Kind::Core { .. } | Kind::BreakOff { .. } => {
                    let w = (base.transform_point(site.0), base.rotation * site.1);
                    segs.push(Segment {
                        start_s: t0,
                        end_s: t0,
                        from: w,
                        to: w,
                        frame: Frame::World,
                        force: Some(force),
                    });
                    cur = site;
                }
                Kind::Retract { clearance_m, .. } => {
                    let out = site.0 - site.1 * (self.hole_depth_m + clearance_m);
                    let w = |p: DVec3| (base.transform_point(p), base.rotation * site.1);
                    segs.push(Segment {
                        frame: Frame::World,
                        ..chassis(t0, t1, w(site.0), w(out))
                    });
                    cur = (out, site.1);
                }
                Kind::Transfer { standoff_m, lift_m } => {
                    let to = (mouth - c_axis * standoff_m, c_axis);
                    over(&mut segs, (t0, t1), cur, to, lift_m);
                    cur = to;
                }
                Kind::CapRemoval { pull_n, .. } => {
                    let to = (mouth, c_axis);
                    segs.push(chassis(t0, t1, cur, to));
                    segs.push(pressing(p, to, -pull_n, damping));
                    cur = to;
                }
                Kind::Insert { seating_n } => {
                    let to = (mouth + c_axis * INSERT_DEPTH_M, c_axis);
                    segs.push(chassis(t0, t1, cur, to));
                    segs.push(pressing(p, to, seating_n, damping));
                    cur = to;
                }
                Kind::Stow => {
                    over(&mut segs, (t0, t1), cur, stow, STOW_LIFT_M);
                    cur = stow;
                }
            }
        }
        let labels = self
            .phases
            .iter()
            .map(|p| Label {
                name: p.name,
                start_s: p.start_s,
                end_s: p.end_s,
            })
            .collect();
        osc.path = Some(Path {
            segments: segs,
            labels,
        });
    }
}

/// How deep the sleeve goes into the tube before it seats, m (an assumption).
pub const INSERT_DEPTH_M: f64 = 0.01;
/// How high the tip rises before it crosses, and above the stowed pose before it descends, when
/// stowing, m.
const STOW_LIFT_M: f64 = 0.05;

/// Once `p`'s move is done, hold `at` (chassis frame) across the axis and press `force_n` (N; negative:
/// pull) along it, ramped in with the phase's loads (which it balances: the cap's or the groove's
/// reaction).
fn pressing(p: &Phase, at: (DVec3, DVec3), force_n: f64, damping: f64) -> Segment {
    let len = p.end_s - p.start_s;
    let t1 = p.start_s + MOVE_END * len;
    Segment {
        start_s: t1,
        end_s: t1,
        from: at,
        to: at,
        frame: Frame::Chassis,
        force: Some(ForceTask {
            preload_n: force_n,
            start_s: t1,
            ramp_s: (LOAD_END - MOVE_END) * len,
            damping_ns_per_m: damping,
        }),
    }
}

/// Up by `lift_m` (m), then across (turning the axis) to `lift_m` above `to`, then down to it, over
/// `window`, in the chassis frame; each leg's time in proportion to its length.
fn over(
    segs: &mut Vec<Segment>,
    window: (f64, f64),
    from: (DVec3, DVec3),
    to: (DVec3, DVec3),
    lift_m: f64,
) {
    let lift = DVec3::Z * lift_m;
    let (up, across) = ((from.0 + lift, from.1), (to.0 + lift, to.1));
    let legs = [up, across, to];
    let length = |a: (DVec3, DVec3), b: (DVec3, DVec3)| (b.0 - a.0).length();
    let total = length(from, up) + length(up, across) + length(across, to);
    let mut t = window.0;
    let mut at = from;
    for next in legs {
        // Each leg gets its share of the time by its length (all at once where nothing moves).
        let share = if total > 0.0 {
            length(at, next) / total
        } else {
            1.0 / 3.0
        };
        let end = t + share * (window.1 - window.0);
        segs.push(Segment {
            start_s: t,
            end_s: end,
            from: at,
            to: next,
            frame: Frame::Chassis,
            force: None,
        });
        (t, at) = (end, next);
    }
}
