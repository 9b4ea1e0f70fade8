//! External loads written into the state before each tick: the seam scripted pushes, haptic stand-ins
//! and the coring tool all act through. A load is a force and torque at a point of a body; a
//! generalised force acts on one coordinate directly (a joint torque, a force on the floating base).

use crate::dynamics::{MAX_NV, Vector};
use crate::math::DVec3;
use crate::model::LoadPoint;

/// Most external loads applied in one tick.
pub const MAX_APPLIED: usize = 8;
/// Most virtual-coupling springs in one tick.
pub const MAX_SPRINGS: usize = 2;

/// A spring–damper from a moving world anchor (a haptic device's proxy) to a point on the rover: the
/// virtual coupling. The step treats it implicitly, like the contact springs, so a stiff coupling is
/// stable at 1 kHz: over a tick of length h the force is
/// `F = k·((a + h·ȧ) − (x + h·v⁺)) + c·(ȧ − v⁺)`, with `x`, `v⁺` the point's position and velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spring {
    pub point: LoadPoint,
    /// Anchor position at the start of the tick, m, world.
    pub anchor_m: DVec3,
    /// Anchor velocity over the tick, m/s, world.
    pub anchor_velocity_mps: DVec3,
    /// N/m (≥ 0).
    pub stiffness_n_per_m: f64,
    /// N·s/m (≥ 0).
    pub damping_ns_per_m: f64,
}

impl Spring {
    /// The gain on the point's velocity `v⁺` in a tick of `h_s` (s), N·s/m: `c + h·k`.
    #[inline]
    pub fn gain(&self, h_s: f64) -> f64 {
        self.damping_ns_per_m + h_s * self.stiffness_n_per_m
    }

    /// The part of the tick's force known at its start, N, world, for the point at `point_m` (m):
    /// `f₀ = k·(a − x) + (c + h·k)·ȧ`; the force over the tick is `f₀ − (c + h·k)·v⁺`, the second term
    /// on the left of the step's solve.
    #[inline]
    pub fn force0(&self, point_m: DVec3, h_s: f64) -> DVec3 {
        (self.anchor_m - point_m) * self.stiffness_n_per_m
            + self.anchor_velocity_mps * self.gain(h_s)
    }
}

/// A force and torque applied at a named point for one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExternalLoad {
    pub point: LoadPoint,
    /// N, world.
    pub force: DVec3,
    /// N·m, world.
    pub torque: DVec3,
}

/// This tick's external loads (fixed capacity: no allocation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    loads: [ExternalLoad; MAX_APPLIED],
    count: usize,
    springs: [Option<Spring>; MAX_SPRINGS],
    /// Generalised forces, per coordinate of the generalised velocity (N for the chassis' linear
    /// coordinates, N·m for its angular ones and the joints).
    generalized: Vector,
}

impl Inputs {
    /// No loads.
    pub const EMPTY: Inputs = Inputs {
        loads: [ExternalLoad {
            point: LoadPoint::Chassis,
            force: DVec3::ZERO,
            torque: DVec3::ZERO,
        }; MAX_APPLIED],
        count: 0,
        springs: [None; MAX_SPRINGS],
        generalized: [0.0; MAX_NV],
    };
}

impl Default for Inputs {
    fn default() -> Self {
        Self::EMPTY
    }
}

/// Returned when more than `MAX_APPLIED` loads are pushed in one tick.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("more than {MAX_APPLIED} external loads in one tick")]
pub struct TooManyLoads;

/// Returned for a load with a non-finite component.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("external load at {point:?} is not finite: force {force:?} N, torque {torque:?} N·m")]
pub struct NonFiniteLoad {
    pub point: LoadPoint,
    pub force: DVec3,
    pub torque: DVec3,
}

/// Returned for a spring that is not finite, has a negative gain, or finds no free slot.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("coupling spring at {point:?} refused: {reason}")]
pub struct BadSpring {
    pub point: LoadPoint,
    pub reason: &'static str,
}

/// Returned for a load or spring at a wheel's contact patch its source did not resolve to the site on
/// the wheel (`runtime::resolve_load_point`): the step takes sites fixed to bodies.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error(
    "a load at wheel {wheel}'s contact patch reached the step unresolved: resolve it against the last \
     snapshot first (runtime::resolve_load_point)"
)]
pub struct UnresolvedPatch {
    /// Wheel index.
    pub wheel: usize,
}

/// Returned for a generalised force on a coordinate that does not exist or that is not finite.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error(
    "generalised force {value} on coordinate {index} refused: coordinates are 0..{nv}, values finite"
)]
pub struct BadGeneralized {
    pub index: usize,
    pub value: f64,
    /// The rover's generalised velocity length.
    pub nv: usize,
}

/// Why a load was refused.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum LoadError {
    #[error(transparent)]
    TooMany(#[from] TooManyLoads),
    #[error(transparent)]
    NonFinite(#[from] NonFiniteLoad),
    /// The coring tool's own model produced a non-finite load (names the scenario's `tool` fields).
    #[error(
        "field `tool` ({tool}): the tool model's load became non-finite at t = {time_s} s (axial \
         {axial_n} N, torque {torque_nm} N·m): its sub-stepped springs went unstable; lower \
         `max_substep_s` or the stiffness and damping under `tool` (`mount`, `drill`)"
    )]
    Tool {
        tool: &'static str,
        /// s.
        time_s: f64,
        /// N.
        axial_n: f64,
        /// N·m.
        torque_nm: f64,
    },
    #[error(transparent)]
    Generalized(#[from] BadGeneralized),
    #[error(transparent)]
    Spring(#[from] BadSpring),
    #[error(transparent)]
    Unresolved(#[from] UnresolvedPatch),
}

/// Refuses a contact patch (see [`UnresolvedPatch`]).
fn site(point: LoadPoint) -> Result<(), UnresolvedPatch> {
    match point {
        LoadPoint::ContactPatch(wheel) => Err(UnresolvedPatch { wheel }),
        _ => Ok(()),
    }
}

impl Inputs {
    pub fn clear(&mut self) {
        self.count = 0;
        self.generalized = [0.0; MAX_NV];
        self.springs = [None; MAX_SPRINGS];
    }

    /// Adds a coupling spring for this tick. Its force counts against the `MAX_APPLIED` loads.
    pub fn add_spring(&mut self, spring: Spring) -> Result<(), LoadError> {
        site(spring.point)?;
        let refuse = |reason| BadSpring {
            point: spring.point,
            reason,
        };
        let finite = spring.anchor_m.is_finite()
            && spring.anchor_velocity_mps.is_finite()
            && spring.stiffness_n_per_m.is_finite()
            && spring.damping_ns_per_m.is_finite();
        if !finite {
            return Err(refuse("a value is not finite").into());
        }
        if spring.stiffness_n_per_m < 0.0 || spring.damping_ns_per_m < 0.0 {
            return Err(refuse("stiffness and damping must be >= 0").into());
        }
        if self.count + self.spring_count() >= MAX_APPLIED {
            return Err(TooManyLoads.into());
        }
        let slot = self.springs.iter_mut().find(|s| s.is_none());
        *slot.ok_or(refuse("too many springs in one tick"))? = Some(spring);
        Ok(())
    }

    /// This tick's springs.
    pub fn springs(&self) -> impl Iterator<Item = &Spring> {
        self.springs.iter().flatten()
    }

    fn spring_count(&self) -> usize {
        self.springs.iter().flatten().count()
    }

    /// Adds `value` to the generalised force on coordinate `index` (of the `nv` of the rover, its
    /// `Tree::nv()`) for this tick.
    pub fn add_generalized(
        &mut self,
        index: usize,
        value: f64,
        nv: usize,
    ) -> Result<(), LoadError> {
        if index >= nv.min(MAX_NV) || !value.is_finite() {
            return Err(BadGeneralized { index, value, nv }.into());
        }
        self.generalized[index] += value;
        Ok(())
    }

    /// This tick's generalised forces.
    pub fn generalized(&self) -> &Vector {
        &self.generalized
    }

    /// Adds a load for this tick. Non-finite loads and unresolved contact patches are refused, so a NaN never reaches the dynamics.
    pub fn push(&mut self, load: ExternalLoad) -> Result<(), LoadError> {
        site(load.point)?;
        if !(load.force.is_finite() && load.torque.is_finite()) {
            return Err(NonFiniteLoad {
                point: load.point,
                force: load.force,
                torque: load.torque,
            }
            .into());
        }
        if self.count + self.spring_count() >= MAX_APPLIED {
            return Err(TooManyLoads.into());
        }
        self.loads[self.count] = load;
        self.count += 1;
        Ok(())
    }

    pub fn as_slice(&self) -> &[ExternalLoad] {
        &self.loads[..self.count]
    }
}
