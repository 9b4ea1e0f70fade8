//! The virtual coupling between a haptic device and a point on the rover (after SAI2's
//! `HapticDeviceController` and CHAI3D's generic device): the device handle, scaled, rotated and
//! offset from its workspace into the world, moves a **proxy**; a spring–damper between the proxy
//! and the coupled point pulls the rover; the device renders the opposite force, scaled down and
//! limited.
//!
//! ## How the step uses it (implicit, like the contact springs)
//! Once per tick, before the step, [`VirtualCoupling::update`] takes the device state and the
//! coupled point's world position and returns [`CouplingTerms`]: the anchor (proxy position `x_a`
//! and velocity `v_a`, world), the stiffness `k` (N/m) and the damping `c` (N·s/m), isotropic. The
//! force on the rover at the point is `F = k·(x_a − x) + c·(v_a − v)` ([`CouplingTerms::force`],
//! the explicit form). The step treats it implicitly ([`CouplingTerms::spring`] → `sim::Spring`),
//! exactly as it treats a contact spring (`sim::step`: `(M + h·Σ(c + h·k)·JᵀJ)·v⁺ = M·v + h·f₀`):
//! with the point's translational Jacobian `J` it adds `h·(c + h·k)·JᵀJ` (the three axes, isotropic)
//! to the left-hand side and `Jᵀ·f₀` to `f₀`, where `f₀ = k·(x_a − x) + (c + h·k)·v_a`
//! (`Spring::force0`, the anchor advancing over the tick; the `−(c + h·k)·v⁺` part is on the left). A stiff coupling is then stable at 1 kHz for any `k` (a test
//! integrates a 0.5 kg point at 5·10⁶ N/m both ways: explicit diverges, this form settles; explicit
//! Euler would need `k < 4·m_eff/h²`, m_eff the effective mass Λ the point presents). The force the
//! rover received over the tick is `F(x + h·v⁺, v⁺) = f₀ − (c + h·k)·J·v⁺`; give it to
//! [`VirtualCoupling::feedback`] for the device's force.
//!
//! ## Homing
//! When the device is engaged (button bit 0), the proxy eases from where the handle maps onto the
//! coupled point over `homing_s` (a smoothstep blend, tracking both as they move), with no force on
//! either side; at the end of homing the workspace offset is fixed so the proxy sits on the point,
//! and force is rendered from then on, starting at zero spring extension (no jump; the damping term
//! starts with it). Releasing the button disengages at once.
//!
//! ## Guidance fixtures
//! A [`Guidance`] plane or line (world) holds the proxy: the proxy is the handle's mapped point
//! projected onto it, so the rover feels no force across the fixture from handle motion across it
//! (the coupling still pulls the point back onto the fixture if the point leaves it); the device
//! feels the fixture as a spring of `guidance_stiffness_n_per_m` (device side) toward it. Place the
//! fixture through the coupled point (e.g. the tool axis through the tool tip when engaging).

use super::device::{DeviceLimits, DeviceState};
use crate::check::{Checker, FieldError};
use crate::math::{DQuat, DVec3};
use crate::model::LoadPoint;
use crate::number::shown;
use crate::sim::Spring;

mod spec;
#[cfg(test)]
mod tests;

pub use spec::{CouplingSpec, GuidanceSpec};

/// Device workspace → world: `x_world = offset_m + rotation·(scale·x_device)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mapping {
    /// World metres per device metre (> 0): 5 turns a 2 cm hand motion into 10 cm.
    pub scale: f64,
    /// World position of the workspace origin, m (homing adds its own correction).
    pub offset_m: DVec3,
    /// Orientation of the device frame in the world (unit quaternion).
    pub rotation: DQuat,
}

impl Mapping {
    /// A device point, m, in the world, m.
    pub fn point(&self, device_m: DVec3) -> DVec3 {
        self.offset_m + self.rotation * (device_m * self.scale)
    }

    /// A device velocity, m/s, in the world, m/s.
    pub fn velocity(&self, device_mps: DVec3) -> DVec3 {
        self.rotation * (device_mps * self.scale)
    }
}

/// A virtual fixture the proxy is held to (world frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Guidance {
    /// The plane through `point_m` (m) with normal `normal` (any length > 0).
    Plane { point_m: DVec3, normal: DVec3 },
    /// The line through `point_m` (m) along `direction` (any length > 0): "push only along the tool
    /// axis".
    Line { point_m: DVec3, direction: DVec3 },
}

impl Guidance {
    /// The point `x` (m) moved onto the fixture.
    pub fn project(&self, x: DVec3) -> DVec3 {
        match *self {
            Guidance::Plane { point_m, .. } | Guidance::Line { point_m, .. } => {
                point_m + self.project_direction(x - point_m)
            }
        }
    }

    /// The part of a vector along the fixture.
    pub fn project_direction(&self, v: DVec3) -> DVec3 {
        match *self {
            Guidance::Plane { normal, .. } => {
                let n = normal.normalize();
                v - n * v.dot(n)
            }
            Guidance::Line { direction, .. } => {
                let d = direction.normalize();
                d * v.dot(d)
            }
        }
    }
}

/// What a coupling is asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CouplingParams {
    pub mapping: Mapping,
    /// Spring between proxy and point, N/m (rover side).
    pub stiffness_n_per_m: f64,
    /// Damper between proxy and point, N·s/m (rover side).
    pub damping_ns_per_m: f64,
    /// Device force per rover force (≥ 0, usually < 1: a 100 N push felt as 5 N is 0.05).
    pub force_scale: f64,
    /// Time the proxy takes to ease onto the point after engaging, s (0: at once).
    pub homing_s: f64,
    /// A fixture holding the proxy, if any.
    pub guidance: Option<Guidance>,
    /// Stiffness of the fixture as the device renders it, N/m (device side).
    pub guidance_stiffness_n_per_m: f64,
}

/// What errors of a coupling built from [`CouplingParams`] (not from a file) name as its origin.
pub const ORIGIN: &str = "coupling";

/// This tick's coupling as the step needs it: anchor (world), stiffness and damping (isotropic).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CouplingTerms {
    /// Proxy position, m, world.
    pub anchor_m: DVec3,
    /// Proxy velocity, m/s, world.
    pub anchor_velocity_mps: DVec3,
    /// N/m; 0 while inactive (not engaged, homing, or the link silent).
    pub stiffness_n_per_m: f64,
    /// N·s/m; 0 while inactive.
    pub damping_ns_per_m: f64,
}

impl CouplingTerms {
    /// No coupling: zero force whatever the point does.
    pub const INACTIVE: Self = Self {
        anchor_m: DVec3::ZERO,
        anchor_velocity_mps: DVec3::ZERO,
        stiffness_n_per_m: 0.0,
        damping_ns_per_m: 0.0,
    };

    /// These terms as the step's implicit coupling spring at `point` (`Inputs::add_spring`).
    pub fn spring(&self, point: LoadPoint) -> Spring {
        Spring {
            point,
            anchor_m: self.anchor_m,
            anchor_velocity_mps: self.anchor_velocity_mps,
            stiffness_n_per_m: self.stiffness_n_per_m,
            damping_ns_per_m: self.damping_ns_per_m,
        }
    }

    /// These terms with the force they push the rover with, `k·(x_a − x) + c·v_a` for the point at
    /// `point_m` (m, world), at most `max_n` (N): the stretch and the proxy velocity scaled down
    /// together where it is more. The remaining `−c·v` only damps the point's own motion. The flag
    /// says whether they were clipped.
    pub fn clipped_to(self, max_n: f64, point_m: DVec3) -> (Self, bool) {
        let stretch = self.anchor_m - point_m;
        let push =
            stretch * self.stiffness_n_per_m + self.anchor_velocity_mps * self.damping_ns_per_m;
        let size = push.length();
        if size <= max_n {
            return (self, false);
        }
        let scale = max_n / size;
        let clipped = Self {
            anchor_m: point_m + stretch * scale,
            anchor_velocity_mps: self.anchor_velocity_mps * scale,
            ..self
        };
        (clipped, true)
    }

    /// The explicit force on the rover, N, world, for the point at `point_m` (m) moving at
    /// `point_velocity_mps` (m/s): `k·(x_a − x) + c·(v_a − v)`.
    pub fn force(&self, point_m: DVec3, point_velocity_mps: DVec3) -> DVec3 {
        (self.anchor_m - point_m) * self.stiffness_n_per_m
            + (self.anchor_velocity_mps - point_velocity_mps) * self.damping_ns_per_m
    }
}

/// The force for the device to render.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeviceFeedback {
    /// N, device frame, within the device's max force.
    pub force_n: DVec3,
    /// Whether the request exceeded the max force and was clipped to it.
    pub saturated: bool,
}

/// Where the coupling is in its engage cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    Released,
    /// Engaged at `since_s` (s), the proxy still easing onto the point.
    Homing {
        since_s: f64,
    },
    /// Rendering force; `correction_m` (m, world) is added to the mapped handle point.
    Active {
        correction_m: DVec3,
    },
}

/// A device coupled to one rover point. Allocation-free per tick.
#[derive(Clone, Debug)]
pub struct VirtualCoupling {
    params: CouplingParams,
    limits: DeviceLimits,
    phase: Phase,
    /// Link gain in [0, 1] (the UDP link's silence fade), multiplying every force.
    gain: f64,
    /// Fixture spring force on the device, N, device frame (before the gain).
    guidance_force_n: DVec3,
}

/// `smoothstep(s) = 3s² − 2s³`, s clamped to [0, 1].
fn smoothstep(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * (3.0 - 2.0 * s)
}

impl VirtualCoupling {
    /// Checks `params` against what the device can render: the stiffness and damping the device
    /// feels are the rover-side values times `scale · force_scale` (a handle motion `δ` moves the
    /// proxy `scale·δ`, the rover force `k·scale·δ`, the device force `force_scale·k·scale·δ`).
    pub fn new(params: CouplingParams, limits: DeviceLimits) -> Result<Self, FieldError> {
        Self::checked(params, limits, &Checker::new(ORIGIN))
    }

    /// [`VirtualCoupling::new`], errors naming the fields below `c` (a coupling spec's place in its
    /// file; the spec checks its own workspace mapping first, so `mapping.*` never fails there).
    pub(crate) fn checked(
        params: CouplingParams,
        limits: DeviceLimits,
        c: &Checker,
    ) -> Result<Self, FieldError> {
        let p = &params;
        c.non_negative("stiffness_n_per_m", p.stiffness_n_per_m)?;
        c.non_negative("damping_ns_per_m", p.damping_ns_per_m)?;
        c.non_negative("force_scale", p.force_scale)?;
        c.non_negative("homing_s", p.homing_s)?;
        c.non_negative("guidance_stiffness_n_per_m", p.guidance_stiffness_n_per_m)?;
        let m = &p.mapping;
        c.positive("mapping.scale", m.scale)?;
        c.ensure(
            m.offset_m.is_finite(),
            "mapping.offset_m",
            m.offset_m,
            "must be finite",
        )?;
        c.ensure(
            m.rotation.is_finite() && m.rotation.is_normalized(),
            "mapping.rotation",
            m.rotation,
            "must be a unit quaternion",
        )?;
        if let Some(g) = &p.guidance {
            check_guidance(c, g)?;
        }
        let to_device = m.scale * p.force_scale;
        let device_k = p.stiffness_n_per_m * to_device;
        if device_k > limits.max_stiffness_n_per_m {
            return Err(c.custom(
                "stiffness_n_per_m",
                shown(p.stiffness_n_per_m),
                &format!(
                    "× workspace scale {} × force scale {} = {device_k} N/m at the device, above its max \
                     stiffness {} N/m; lower the stiffness, the scale or the force scale",
                    m.scale, p.force_scale, limits.max_stiffness_n_per_m
                ),
            ));
        }
        let device_c = p.damping_ns_per_m * to_device;
        if device_c > limits.max_damping_ns_per_m {
            return Err(c.custom(
                "damping_ns_per_m",
                shown(p.damping_ns_per_m),
                &format!(
                    "× workspace scale {} × force scale {} = {device_c} N·s/m at the device, above its \
                     max damping {} N·s/m",
                    m.scale, p.force_scale, limits.max_damping_ns_per_m
                ),
            ));
        }
        if p.guidance_stiffness_n_per_m > limits.max_stiffness_n_per_m {
            return Err(c.custom(
                "guidance_stiffness_n_per_m",
                shown(p.guidance_stiffness_n_per_m),
                &format!(
                    "above the device's max stiffness {} N/m",
                    limits.max_stiffness_n_per_m
                ),
            ));
        }
        Ok(Self {
            params,
            limits,
            phase: Phase::Released,
            gain: 1.0,
            guidance_force_n: DVec3::ZERO,
        })
    }

    /// Replaces the fixture (e.g. the tool axis through the tool tip, at engage); `None` frees it.
    pub fn set_guidance(&mut self, guidance: Option<Guidance>) -> Result<(), FieldError> {
        if let Some(g) = &guidance {
            check_guidance(&Checker::new(ORIGIN), g)?;
        }
        self.params.guidance = guidance;
        Ok(())
    }

    /// Sets the link gain in [0, 1] (clamped; the UDP link's silence fade): every force scales by
    /// it.
    pub fn set_gain(&mut self, gain: f64) {
        self.gain = if gain.is_nan() {
            0.0
        } else {
            gain.clamp(0.0, 1.0)
        };
    }

    /// Whether force is being rendered (engaged, homed, link gain > 0).
    pub fn active(&self) -> bool {
        matches!(self.phase, Phase::Active { .. }) && self.gain > 0.0
    }

    /// Whether the proxy is still easing onto the point.
    pub fn homing(&self) -> bool {
        matches!(self.phase, Phase::Homing { .. })
    }

    /// Once per tick before the step: reads the device (`device`, its workspace frame) at `t_s` (s)
    /// with the coupled point at `point_m` (m, world), and returns the terms for the step.
    pub fn update(&mut self, t_s: f64, device: &DeviceState, point_m: DVec3) -> CouplingTerms {
        let map = self.params.mapping;
        let handle_m = map.point(device.position_m);
        let handle_mps = map.velocity(device.velocity_mps);
        if !device.engaged() {
            self.phase = Phase::Released;
        } else if self.phase == Phase::Released {
            self.phase = Phase::Homing { since_s: t_s };
        }
        self.guidance_force_n = DVec3::ZERO;
        match self.phase {
            Phase::Released => CouplingTerms {
                anchor_m: handle_m,
                anchor_velocity_mps: handle_mps,
                ..CouplingTerms::INACTIVE
            },
            Phase::Homing { since_s } => {
                let s = if self.params.homing_s > 0.0 {
                    (t_s - since_s) / self.params.homing_s
                } else {
                    1.0
                };
                let blend = smoothstep(s);
                if s >= 1.0 {
                    // Homed: fix the offset so the proxy sits on the point, and start rendering.
                    self.phase = Phase::Active {
                        correction_m: point_m - handle_m,
                    };
                    self.active_terms(handle_m, handle_mps)
                } else {
                    CouplingTerms {
                        anchor_m: handle_m + (point_m - handle_m) * blend,
                        anchor_velocity_mps: handle_mps,
                        ..CouplingTerms::INACTIVE
                    }
                }
            }
            Phase::Active { .. } => self.active_terms(handle_m, handle_mps),
        }
    }

    fn active_terms(&mut self, handle_m: DVec3, handle_mps: DVec3) -> CouplingTerms {
        let Phase::Active { correction_m } = self.phase else {
            return CouplingTerms::INACTIVE;
        };
        let free_m = handle_m + correction_m;
        let (anchor_m, anchor_velocity_mps) = match &self.params.guidance {
            Some(g) => {
                let held = g.project(free_m);
                // The fixture spring, device side: toward the fixture, per device metre off it.
                let off_device_m = self.params.mapping.rotation.inverse() * (free_m - held)
                    / self.params.mapping.scale;
                self.guidance_force_n = -off_device_m * self.params.guidance_stiffness_n_per_m;
                (held, g.project_direction(handle_mps))
            }
            None => (free_m, handle_mps),
        };
        CouplingTerms {
            anchor_m,
            anchor_velocity_mps,
            stiffness_n_per_m: self.params.stiffness_n_per_m * self.gain,
            damping_ns_per_m: self.params.damping_ns_per_m * self.gain,
        }
    }

    /// The device's force for a rover force `rover_force_n` (N, world; what the step applied):
    /// `−force_scale · R⁻¹ · F` plus the fixture spring, clipped to the device's max force.
    pub fn feedback(&self, rover_force_n: DVec3) -> DeviceFeedback {
        let reaction =
            self.params.mapping.rotation.inverse() * rover_force_n * -self.params.force_scale;
        let wanted = reaction + self.guidance_force_n * self.gain;
        let max = self.limits.max_force_n;
        let size = wanted.length();
        if size > max {
            DeviceFeedback {
                force_n: wanted * (max / size),
                saturated: true,
            }
        } else {
            DeviceFeedback {
                force_n: wanted,
                saturated: false,
            }
        }
    }
}

fn check_guidance(c: &Checker, g: &Guidance) -> Result<(), FieldError> {
    let (point, axis) = match *g {
        Guidance::Plane { point_m, normal } => (point_m, normal),
        Guidance::Line { point_m, direction } => (point_m, direction),
    };
    c.ensure(
        point.is_finite() && axis.is_finite() && axis.length() > 1e-12,
        "guidance",
        g,
        "needs a finite point and a finite, non-zero normal or direction",
    )?;
    Ok(())
}
