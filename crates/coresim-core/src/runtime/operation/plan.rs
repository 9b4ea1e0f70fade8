//! The operation's phases compiled: their order and windows, their parameters ([`super::checks`]),
//! the core site and the sample container within the arm's reach. [`Plan::install`]
//! ([`super::schedule`]) then fixes the arm's motion at the settled start.

use super::checks;
use crate::check::Checker;
use crate::control::ArmController;
use crate::corer::{RotaryPercussiveParams, ToolSpec};
use crate::math::DVec3;
use crate::model::Model;
use crate::model::reach::{self, Deck, Variant, Verdict};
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

impl Plan {
    /// The operation of `s` for `model` (compiled, not yet settled); `None` without one. Errors name
    /// `file`, the field (`operation[2].depth_m`) and its value.
    pub fn compile(s: &Scenario, model: &Model, file: &str) -> Result<Option<Plan>, ScenarioError> {
        if s.operation.is_empty() {
            return Ok(None);
        }
        let c = Checker::new(file);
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
            let kind = checks::kind(&c, &at, spec)?;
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
        let hole_depth_m = checks::check_depths(&c, &phases)?;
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
        let mouth = checks::vec3(&c, &format!("{field}.mouth_m"), spec.mouth_m)?;
        let axis = checks::direction(&c, &format!("{field}.axis"), spec.axis)?;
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
}

fn uses_container(p: &Phase) -> bool {
    matches!(
        p.kind,
        Kind::Transfer { .. } | Kind::CapRemoval { .. } | Kind::Insert { .. }
    )
}
