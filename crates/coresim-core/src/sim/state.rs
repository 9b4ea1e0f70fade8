//! Everything that changes during a run, plus the scratch the step works in.

use super::events::Events;
use super::input::{Inputs, MAX_SPRINGS};
use super::snapshot::Snapshot;
use super::stage::{ContactWork, WheelSpin};
use crate::bounded::Bounded;
use crate::contact::FrictionState;
use crate::control::Actuation;
use crate::dynamics::{BodyJacobian, Configuration, Coords, Kinematics, MAX_NV, Mat, Vector};
use crate::math::{DVec3, Pose, Wrench};
use crate::model::Model;
use crate::model::layout::MAX_WHEELS;

/// A value per wheel (the model's wheel count of them).
pub type PerWheel<T> = Bounded<T, MAX_WHEELS>;

/// A coupling spring as the step works on it: its point's Jacobian, the point, the force at `v⁺ = 0` and
/// the implicit gain `c + h·k` (N·s/m).
#[derive(Clone, Copy, Debug)]
pub(super) struct SpringWork {
    pub jac: BodyJacobian,
    pub point: DVec3,
    pub force0: DVec3,
    pub gain: f64,
    pub on_tool: bool,
}

/// Preallocated working memory of `step`, passed from stage to stage; not part of the simulated state.
#[derive(Clone, Debug)]
pub(super) struct Scratch {
    pub kin: Kinematics,
    pub mass: Mat,
    /// The left-hand side `M + h·D + h²·K`; only its lower triangle is whole (the wheel contacts add to
    /// it alone, and the Cholesky reads nothing else: `sim::probe::tick_matrix` mirrors it).
    pub system: Mat,
    pub bias: Vector,
    pub gravity_force: Vector,
    /// Explicit generalised force `f₀` (N, N·m per coordinate).
    pub force: Vector,
    /// The right-hand side, then (after the solve) `v⁺`.
    pub rhs: Vector,
    pub actuation: Actuation,
    pub wheels: PerWheel<Option<ContactWork>>,
    /// The tool tip in the rock.
    pub rock: Option<ContactWork>,
    pub springs: [Option<SpringWork>; MAX_SPRINGS],
    /// Tool mount (force–torque sensor) point, m, world.
    pub mount: DVec3,
    /// External loads on the tool, about the mount, world.
    pub tool_external: Wrench,
}

/// The simulated state at one tick.
#[derive(Clone, Debug)]
pub struct State {
    /// Ticks taken so far.
    pub tick: u64,
    /// Chassis frame pose (origin at the chassis centre of mass).
    pub base: Pose,
    /// Joint coordinates, rad, in `Model::layout.joint_names` order (Rocky 8: differential, bogie
    /// left, bogie right, arm 1..5); the first `Model::tree.dofs` are valid.
    pub q: Coords,
    /// Generalised velocity: chassis linear (m/s) and angular (rad/s) velocity, world, then joint rates
    /// (rad/s).
    pub v: Vector,
    /// Friction state of each wheel contact.
    pub friction: PerWheel<FrictionState>,
    /// Friction state of the tool tip in the rock.
    pub rock_friction: FrictionState,
    /// Each driven wheel's spin (untouched for braked wheels).
    pub spin: PerWheel<WheelSpin>,
    /// The chassis pose the run started at: wheel push-back measures the slip from it.
    pub start_base: Pose,
    /// External loads for the next tick.
    pub inputs: Inputs,
    /// First break-away, slip and tip.
    pub events: Events,
    /// What the last tick published.
    pub snapshot: Snapshot,
    pub(super) scratch: Scratch,
}

impl State {
    /// The model's placement (before settling), at rest: see `runtime::prepare` for the settled start.
    pub fn new(model: &Model) -> Self {
        Self::at(
            model,
            &Configuration {
                base: model.placement,
                q: model.placement_q,
            },
        )
    }

    /// At rest in configuration `c`, wheels unloaded tangentially.
    pub fn at(model: &Model, c: &Configuration) -> Self {
        let wheels = model.wheels.len();
        let mut state = Self {
            tick: 0,
            base: c.base,
            q: c.q,
            v: [0.0; MAX_NV],
            friction: PerWheel::filled(FrictionState::default(), wheels),
            rock_friction: FrictionState::default(),
            spin: PerWheel::filled(WheelSpin::default(), wheels),
            start_base: c.base,
            inputs: Inputs::default(),
            events: Events::default(),
            snapshot: Snapshot::sized(model),
            scratch: Scratch {
                kin: Kinematics::default(),
                mass: [[0.0; MAX_NV]; MAX_NV],
                system: [[0.0; MAX_NV]; MAX_NV],
                bias: [0.0; MAX_NV],
                gravity_force: [0.0; MAX_NV],
                force: [0.0; MAX_NV],
                rhs: [0.0; MAX_NV],
                actuation: Actuation::default(),
                wheels: PerWheel::filled(None, wheels),
                rock: None,
                springs: [None; MAX_SPRINGS],
                mount: DVec3::ZERO,
                tool_external: Wrench::default(),
            },
        };
        super::stage::publish_pose(model, &mut state);
        state
    }

    /// The configuration now.
    pub fn configuration(&self) -> Configuration {
        Configuration {
            base: self.base,
            q: self.q,
        }
    }

    /// Simulated time, s.
    pub fn time_s(&self, model: &Model) -> f64 {
        self.tick as f64 * model.dt_s
    }
}
