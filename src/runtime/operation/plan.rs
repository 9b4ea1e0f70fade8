//! The operation's phases checked and compiled: their order and windows, their parameters, the core
//! site and the sample container within the arm's reach; then, at the settled start, the arm's motion
//! as the operational-space controller's scheduled target.

use super::{LOAD_END, MOVE_END};
use crate::control::path::{Frame, Label, Path, Segment};
use crate::control::{ArmController, ForceTask};
use crate::corer::{RotaryPercussiveParams, ToolSpec};
use crate::dynamics::{Configuration, Kinematics, MAX_NV, forward};
use crate::math::DVec3;
use crate::model::reach::{self, Deck, Variant, Verdict};
use crate::model::{Checker, Model, PRESS_ON_S};
use crate::scenario::{
    ContainerSpec, PhaseSpec, RockPlacementSpec, Rover, Scenario, ScenarioError,
};

/// What a phase does, its parameters checked (SI units; points and directions in the rover frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// To `standoff_m` before `site_m` (m) along `axis` (unit).
    Approach {
        site_m: DVec3,
        axis: DVec3,
        standoff_m: f64,
    },
    /// To `depth_m` (m) at `rate_mps` (m/s).
    PercussionStart {
        depth_m: f64,
        rate_mps: f64,
    },
    /// To `depth_m` (m) at `rate_mps` (m/s).
    Core {
        depth_m: f64,
        rate_mps: f64,
    },
    /// N·m about the axis, N across it.
    BreakOff {
        torque_nm: f64,
        bending_n: f64,
    },
    /// Pull-out friction, N; how far past the hole's depth the tip withdraws, m.
    Retract {
        friction_n: f64,
        clearance_m: f64,
    },
    /// Standoff above the mouth and the lift, m.
    Transfer {
        standoff_m: f64,
        lift_m: f64,
    },
    /// N·m, N.
    CapRemoval {
        torque_nm: f64,
        pull_n: f64,
    },
    /// Seating force, N.
    Insert {
        seating_n: f64,
    },
    Stow,
}

/// One phase.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Phase {
    /// `approach`, `percussion_start`, … ([`PhaseSpec::ORDER`]).
    pub name: &'static str,
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
    pub kind: Kind,
}

impl Phase {
    /// Whether the bit is in its hole (pressed on, coring or breaking the core off).
    pub fn in_hole(&self) -> bool {
        matches!(
            self.kind,
            Kind::PercussionStart { .. } | Kind::Core { .. } | Kind::BreakOff { .. }
        )
    }

    /// The depth this phase drills to and at what rate, m and m/s.
    pub fn drills(&self) -> Option<(f64, f64)> {
        match self.kind {
            Kind::PercussionStart { depth_m, rate_mps } | Kind::Core { depth_m, rate_mps } => {
                Some((depth_m, rate_mps))
            }
            _ => None,
        }
    }
}

/// The compiled operation.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    pub phases: Vec<Phase>,
    /// The rotary-percussive tool the drilling phases use.
    pub tool: Option<RotaryPercussiveParams>,
    /// Its preload, N (0 without a tool).
    pub preload_n: f64,
    /// The hole's depth at the end of the drilling, m.
    pub hole_depth_m: f64,
    /// The container's mouth (m) and axis into it, rover frame.
    pub container: (DVec3, DVec3),
    /// Set by [`Plan::install`]: the core site (m) and axis, world.
    pub site_world: Option<(DVec3, DVec3)>,
    /// Set by [`Plan::install`]: the container's mouth in the chassis body's frame, m.
    pub container_offset: DVec3,
}

/// The rover's container and the field path naming it (its file's for a description).
fn container(s: &Scenario) -> (ContainerSpec, String) {
    match &s.rover {
        Rover::Family(f) => (f.sample_container.clone(), "rover.sample_container".into()),
        Rover::Tree { description, .. } => (
            description.sample_container.clone().unwrap_or_default(),
            "sample_container".into(),
        ),
        _ => (ContainerSpec::default(), "rover.sample_container".into()),
    }
}

fn vec3(c: &Checker, field: &str, v: [f64; 3]) -> Result<DVec3, ScenarioError> {
    for (i, x) in v.iter().enumerate() {
        c.finite(&format!("{field}[{i}]"), *x)?;
    }
    Ok(DVec3::from_array(v))
}

fn direction(c: &Checker, field: &str, v: [f64; 3]) -> Result<DVec3, ScenarioError> {
    vec3(c, field, v)?
        .try_normalize()
        .ok_or_else(|| c.custom(field, format!("{v:?}"), "must not be zero"))
}

impl Plan {
    /// The operation of `s` for `model` (compiled, not yet settled); `None` without one. Errors name
    /// `file`, the field (`operation[2].depth_m`) and its value.
    pub fn compile(s: &Scenario, model: &Model, file: &str) -> Result<Option<Plan>, ScenarioError> {
        if s.operation.is_empty() {
            return Ok(None);
        }
        let c = Checker { file };
        if !matches!(model.controller, ArmController::Osc(_)) {
            return Err(c.custom(
                "arm.controller",
                "JointPd",
                "an operation moves the tool by operational-space control: use Osc((..))",
            ));
        }
        let mut phases = Vec::with_capacity(s.operation.len());
        let mut prev: Option<(usize, f64)> = None;
        let mut site = None;
        for (i, spec) in s.operation.iter().enumerate() {
            let at = format!("operation[{i}]");
            let (start_s, end_s) = spec.window();
            c.non_negative(&format!("{at}.start_s"), start_s)?;
            c.finite(&format!("{at}.end_s"), end_s)?;
            if end_s <= start_s {
                return Err(c.custom(
                    &format!("{at}.end_s"),
                    crate::number::shown(end_s),
                    &format!("must be after the phase's start_s ({start_s} s)"),
                ));
            }
            if let Some((rank, prev_end)) = prev {
                let before = &s.operation[i - 1];
                if spec.rank() <= rank {
                    return Err(c.custom(
                        &at,
                        spec.name(),
                        &format!(
                            "is out of order after operation[{}] ({}): phases go in the order {}, \
                             each at most once",
                            i - 1,
                            before.name(),
                            PhaseSpec::ORDER.join(", ")
                        ),
                    ));
                }
                if start_s < prev_end {
                    return Err(c.custom(
                        &format!("{at}.start_s"),
                        crate::number::shown(start_s),
                        &format!(
                            "overlaps operation[{}] ({}), which ends at {prev_end} s",
                            i - 1,
                            before.name()
                        ),
                    ));
                }
            }
            prev = Some((spec.rank(), end_s));
            let kind = kind(&c, &at, spec)?;
            if let Kind::Approach { site_m, axis, .. } = kind {
                site = Some((site_m, axis));
            }
            if spec.rank() >= 1 && spec.rank() <= 4 && site.is_none() {
                return Err(c.custom(
                    &at,
                    spec.name(),
                    "needs an Approach before it: the approach names the core site",
                ));
            }
            phases.push(Phase {
                name: spec.name(),
                start_s,
                end_s,
                kind,
            });
        }
        let drilling = phases.iter().any(|p| p.drills().is_some());
        let tool = match &s.tool {
            Some(ToolSpec::RotaryPercussive(p)) => Some(p.clone()),
            other if drilling => {
                return Err(c.custom(
                    "tool",
                    other.as_ref().map_or("None", |t| t.kind().scenario_name()),
                    "the operation's percussion-only start and coring need \
                     tool: Some(RotaryPercussive((..)))",
                ));
            }
            _ => None,
        };
        if phases.iter().any(Phase::in_hole) {
            match &s.rock {
                None => {
                    return Err(c.custom(
                        "rock",
                        "None",
                        "the operation's drilling phases need a rock to press on",
                    ));
                }
                Some(r)
                    if r.shape.terrain_index().is_none()
                        && r.placement == RockPlacementSpec::AtToolTip =>
                {
                    return Err(c.custom(
                        "rock.placement",
                        "AtToolTip",
                        "an operation starts with the arm stowed: place the rock with \
                         At(point_m: .., normal: ..) at the core site, or use a TerrainRock",
                    ));
                }
                Some(_) => {}
            }
        }
        let hole_depth_m = check_depths(&c, &phases)?;
        let deck = Deck::of(model).unwrap_or(Deck {
            x_m: (0.0, 0.0),
            y_m: (0.0, 0.0),
            top_m: f64::NEG_INFINITY,
        });
        if let Some((
            i,
            Kind::Approach {
                site_m,
                axis,
                standoff_m,
            },
        )) = phases
            .iter()
            .map(|p| p.kind)
            .enumerate()
            .find(|(_, k)| matches!(k, Kind::Approach { .. }))
        {
            for (what, p) in [
                ("the core site", site_m),
                ("the standoff", site_m - axis * standoff_m),
            ] {
                let a = reach::attempt(model, &deck, Variant::Full, p, axis);
                if a.verdict == Verdict::OutOfReach {
                    return Err(c.custom(
                        &format!("operation[{i}].site_m"),
                        format!("{:?}", site_m.to_array()),
                        &format!(
                            "{what} is out of the arm's reach along the direction {:?} (nearest: \
                             the tip {:.0} mm off, the axis {:.2} rad off)",
                            axis.to_array(),
                            1e3 * a.tip_error_m,
                            a.axis_error_rad
                        ),
                    ));
                }
            }
        }
        let (spec, field) = container(s);
        let mouth = vec3(&c, &format!("{field}.mouth_m"), spec.mouth_m)?;
        let axis = direction(&c, &format!("{field}.axis"), spec.axis)?;
        if phases.iter().any(uses_container) {
            let a = reach::attempt(model, &deck, Variant::Full, mouth, axis);
            if !a.reached() {
                let why = match a.verdict {
                    Verdict::ThroughDeck => format!(
                        "is reached only with the arm through the deck ({})",
                        a.deck_hit.unwrap_or_default()
                    ),
                    _ => format!(
                        "is out of the arm's reach with the tool along {:?} (nearest: the tip \
                         {:.0} mm off, the axis {:.2} rad off)",
                        axis.to_array(),
                        1e3 * a.tip_error_m,
                        a.axis_error_rad
                    ),
                };
                return Err(c.custom(
                    &format!("{field}.mouth_m"),
                    format!("{:?}", spec.mouth_m),
                    &format!("the sample container {why}; see `coresim reach`"),
                ));
            }
        }
        Ok(Some(Plan {
            phases,
            preload_n: tool.as_ref().map_or(0.0, |t| t.preload_n),
            tool,
            hole_depth_m,
            container: (mouth, axis),
            site_world: None,
            container_offset: DVec3::ZERO,
        }))
    }

    /// The phase going on at `t_s`, with its index; `None` before, between and after the phases.
    pub fn phase_at(&self, t_s: f64) -> Option<(usize, &Phase)> {
        self.phases
            .iter()
            .enumerate()
            .find(|(_, p)| p.start_s <= t_s && t_s < p.end_s)
    }

    /// Fixes the plan to the settled start `rest` of `model` and gives the model's operational-space
    /// controller the operation's scheduled target.
    pub fn install(&mut self, model: &mut Model, rest: &Configuration) {
        let base = rest.base;
        let inv = base.rotation.inverse();
        let com = model.chassis_com;
        let to_world = |p: DVec3| base.transform_point(p - com);
        let to_chassis = |w: DVec3| inv * (w - base.position);
        let mut kin = Kinematics::default();
        forward(&model.tree, &base, &rest.q, &[0.0; MAX_NV], &mut kin);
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
/// How high the tip rises above the higher end when stowing, m.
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

fn uses_container(p: &Phase) -> bool {
    matches!(
        p.kind,
        Kind::Transfer { .. } | Kind::CapRemoval { .. } | Kind::Insert { .. }
    )
}

/// A phase's parameters, checked.
fn kind(c: &Checker, at: &str, spec: &PhaseSpec) -> Result<Kind, ScenarioError> {
    let f = |name: &str| format!("{at}.{name}");
    Ok(match spec {
        PhaseSpec::Approach(p) => Kind::Approach {
            site_m: vec3(c, &f("site_m"), p.site_m)?,
            axis: direction(c, &f("direction"), p.direction)?,
            standoff_m: c.non_negative(&f("standoff_m"), p.standoff_m)?,
        },
        PhaseSpec::PercussionStart(p) => Kind::PercussionStart {
            depth_m: c.positive(&f("depth_m"), p.depth_m)?,
            rate_mps: c.positive(&f("rate_mps"), p.rate_mps)?,
        },
        PhaseSpec::Core(p) => {
            c.positive(&f("bit_length_m"), p.bit_length_m)?;
            if p.depth_m > p.bit_length_m {
                return Err(c.custom(
                    &f("depth_m"),
                    crate::number::shown(p.depth_m),
                    &format!(
                        "is beyond the bit's length ({at}.bit_length_m = {} m): the bit cannot cut \
                         a hole deeper than itself",
                        p.bit_length_m
                    ),
                ));
            }
            Kind::Core {
                depth_m: c.positive(&f("depth_m"), p.depth_m)?,
                rate_mps: c.positive(&f("rate_mps"), p.rate_mps)?,
            }
        }
        PhaseSpec::BreakOff(p) => Kind::BreakOff {
            torque_nm: c.non_negative(&f("torque_nm"), p.torque_nm)?,
            bending_n: c.non_negative(&f("bending_n"), p.bending_n)?,
        },
        PhaseSpec::Retract(p) => Kind::Retract {
            friction_n: c.non_negative(&f("friction_n"), p.friction_n)?,
            clearance_m: c.non_negative(&f("clearance_m"), p.clearance_m)?,
        },
        PhaseSpec::Transfer(p) => Kind::Transfer {
            standoff_m: c.non_negative(&f("standoff_m"), p.standoff_m)?,
            lift_m: c.non_negative(&f("lift_m"), p.lift_m)?,
        },
        PhaseSpec::CapRemoval(p) => Kind::CapRemoval {
            torque_nm: c.non_negative(&f("torque_nm"), p.torque_nm)?,
            pull_n: c.non_negative(&f("pull_n"), p.pull_n)?,
        },
        PhaseSpec::Insert(p) => Kind::Insert {
            seating_n: c.non_negative(&f("seating_n"), p.seating_n)?,
        },
        PhaseSpec::Stow(_) => Kind::Stow,
    })
}

/// The drilling phases' depths increase and fit their windows at their rates; returns the final depth.
fn check_depths(c: &Checker, phases: &[Phase]) -> Result<f64, ScenarioError> {
    let mut depth = 0.0;
    for (i, p) in phases.iter().enumerate() {
        let Some((to, rate)) = p.drills() else {
            continue;
        };
        let at = format!("operation[{i}]");
        if to <= depth {
            return Err(c.custom(
                &format!("{at}.depth_m"),
                crate::number::shown(to),
                &format!("must be deeper than the hole before it ({depth} m)"),
            ));
        }
        // The first drilling phase presses on before it cuts.
        let press = if depth == 0.0 { PRESS_ON_S } else { 0.0 };
        let (needs, has) = ((to - depth) / rate, p.end_s - p.start_s - press);
        if needs > has {
            return Err(c.custom(
                &format!("{at}.rate_mps"),
                crate::number::shown(rate),
                &format!(
                    "drills {:.1} mm in {needs:.2} s, longer than the {has:.2} s the phase leaves \
                     (end_s − start_s{}); raise it or lengthen the phase",
                    1e3 * (to - depth),
                    if press > 0.0 { " − the press-on" } else { "" }
                ),
            ));
        }
        depth = to;
    }
    Ok(depth)
}
