//! Haptic devices, after CHAI3D's `cGenericHapticDevice`: a device reports a position, a velocity
//! and its buttons in its own workspace frame, and receives a force to render, within its limits
//! (its "specifications": max force, max stiffness, max damping). [`ScriptedDevice`] plays a
//! trajectory from a RON file, standing in for a person's hand in tests and scripted experiments.

use crate::check::Checker;
use crate::math::DVec3;
use crate::number::shown;
use crate::scenario::ScenarioError;
use serde::Deserialize;
use std::path::Path;

/// Button bit 0: the user holds the device engaged (the coupling's clutch). Other bits are free.
pub const BUTTON_ENGAGED: u32 = 1;

/// What a device reports, in its own workspace frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DeviceState {
    /// Handle position, m, device workspace frame.
    pub position_m: DVec3,
    /// Handle velocity, m/s, device workspace frame.
    pub velocity_mps: DVec3,
    /// Button bits; [`BUTTON_ENGAGED`] is the clutch.
    pub buttons: u32,
}

impl DeviceState {
    /// Whether the engaged button is held.
    pub fn engaged(&self) -> bool {
        self.buttons & BUTTON_ENGAGED != 0
    }
}

/// What a device can render (CHAI3D's `m_maxLinearForce`, `m_maxLinearStiffness`,
/// `m_maxLinearDamping`): a coupling asking for more is refused when it is built.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DeviceLimits {
    /// Largest force it renders, N; larger requests are clipped to it (and flagged saturated).
    pub max_force_n: f64,
    /// Stiffest spring it renders stably at its servo rate, N/m (device side).
    pub max_stiffness_n_per_m: f64,
    /// Largest damping it renders stably, N·s/m (device side).
    pub max_damping_ns_per_m: f64,
}

impl Default for DeviceLimits {
    /// The order of a desktop 3-DOF device of the Force Dimension omega.3 class (12 N continuous,
    /// 14.5 kN/m closed-loop stiffness); the damping is an illustrative stable bound, not a
    /// datasheet figure. A real device's driver should report its own.
    fn default() -> Self {
        Self {
            max_force_n: 12.0,
            max_stiffness_n_per_m: 14_500.0,
            max_damping_ns_per_m: 20.0,
        }
    }
}

/// A haptic device as the physics thread sees it: read once per tick, then given the force to
/// render. Both calls run on the physics thread and must neither block nor allocate.
pub trait HapticDevice: Send {
    /// Its limits.
    fn limits(&self) -> DeviceLimits;
    /// Its state at simulated time `t_s` (s).
    fn state(&mut self, t_s: f64) -> DeviceState;
    /// The force to render now, N, device frame (already within [`DeviceLimits::max_force_n`]).
    fn render(&mut self, force_n: DVec3);
}

/// How a trajectory moves between waypoints.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
pub enum Interpolation {
    /// Straight lines at constant velocity (velocity jumps at each waypoint).
    Linear,
    /// Smoothstep `3s² − 2s³` along each leg: at rest at every waypoint, velocity continuous.
    #[default]
    Smooth,
}

/// One waypoint of a trajectory.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Waypoint {
    /// When the handle is here, s.
    pub t_s: f64,
    /// Handle position, m, device workspace frame.
    pub position_m: [f64; 3],
    /// Button bits from this waypoint until the next (bit 0: engaged).
    #[serde(default)]
    pub buttons: u32,
}

/// A scripted device motion (RON): `Trajectory(waypoints: [(t_s: 0, position_m: (0, 0, 0))])`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(rename = "Trajectory", deny_unknown_fields)]
pub struct TrajectorySpec {
    #[serde(default)]
    pub interpolation: Interpolation,
    /// The device it stands in for. Default: [`DeviceLimits::default`].
    #[serde(default)]
    pub limits: DeviceLimits,
    /// At least one; times strictly increasing. Before the first the handle rests there, after the
    /// last it rests at the last.
    pub waypoints: Vec<Waypoint>,
}

/// Largest handle excursion a trajectory may state, m: desktop devices reach about ±0.1 m.
pub const MAX_WORKSPACE_M: f64 = 1.0;

/// Reads and parses a trajectory file (syntax errors carry file, line and column).
pub fn load_trajectory(path: &Path) -> Result<TrajectorySpec, ScenarioError> {
    let file = path.display().to_string();
    parse_trajectory(&crate::scenario::read_text(path)?, &file)
}

/// Parses trajectory text; `file` names it in errors.
pub fn parse_trajectory(text: &str, file: &str) -> Result<TrajectorySpec, ScenarioError> {
    crate::scenario::from_ron(text, file)
}

/// A device that plays a trajectory and remembers the last force it was asked to render.
#[derive(Clone, Debug)]
pub struct ScriptedDevice {
    interpolation: Interpolation,
    limits: DeviceLimits,
    waypoints: Vec<Waypoint>,
    last_force_n: DVec3,
}

impl ScriptedDevice {
    /// Validates `spec` (from `file`): every error names the field path and value.
    pub fn new(spec: &TrajectorySpec, file: &str) -> Result<Self, ScenarioError> {
        let c = Checker::new(file);
        let l = spec.limits;
        let limits = c.at("limits");
        limits.positive("max_force_n", l.max_force_n)?;
        limits.positive("max_stiffness_n_per_m", l.max_stiffness_n_per_m)?;
        limits.positive("max_damping_ns_per_m", l.max_damping_ns_per_m)?;
        let waypoints = c.at("waypoints");
        if spec.waypoints.is_empty() {
            return Err(waypoints.custom("", "[]", "needs at least one waypoint"));
        }
        for (i, w) in spec.waypoints.iter().enumerate() {
            let at = waypoints.index(i);
            let p = DVec3::from_array(w.position_m);
            at.ensure(
                p.is_finite() && p.abs().max_element() <= MAX_WORKSPACE_M,
                "position_m",
                p,
                &format!("must be finite and within ±{MAX_WORKSPACE_M} m of the workspace origin"),
            )?;
            let before = if i == 0 {
                -f64::INFINITY
            } else {
                spec.waypoints[i - 1].t_s
            };
            if !w.t_s.is_finite() || w.t_s <= before || w.t_s < 0.0 {
                return Err(at.custom(
                    "t_s",
                    shown(w.t_s),
                    "must be finite, ≥ 0 and after the previous waypoint's",
                ));
            }
        }
        Ok(Self {
            interpolation: spec.interpolation,
            limits: spec.limits,
            waypoints: spec.waypoints.clone(),
            last_force_n: DVec3::ZERO,
        })
    }

    /// The last force rendered, N, device frame.
    pub fn last_force_n(&self) -> DVec3 {
        self.last_force_n
    }
}

impl HapticDevice for ScriptedDevice {
    fn limits(&self) -> DeviceLimits {
        self.limits
    }

    fn state(&mut self, t_s: f64) -> DeviceState {
        let w = &self.waypoints;
        let rest = |w: &Waypoint, buttons: u32| DeviceState {
            position_m: DVec3::from_array(w.position_m),
            velocity_mps: DVec3::ZERO,
            buttons,
        };
        // The leg [w[i], w[i + 1]) that holds t (an allocation-free scan; trajectories are short).
        let Some(i) = w.iter().rposition(|p| p.t_s <= t_s) else {
            return rest(&w[0], 0);
        };
        if i + 1 == w.len() {
            return rest(&w[i], w[i].buttons);
        }
        let (a, b) = (w[i], w[i + 1]);
        let (pa, pb) = (
            DVec3::from_array(a.position_m),
            DVec3::from_array(b.position_m),
        );
        let duration = b.t_s - a.t_s;
        let s = (t_s - a.t_s) / duration;
        let (h, dh) = match self.interpolation {
            Interpolation::Linear => (s, 1.0),
            Interpolation::Smooth => (s * s * (3.0 - 2.0 * s), 6.0 * s * (1.0 - s)),
        };
        DeviceState {
            position_m: pa + (pb - pa) * h,
            velocity_mps: (pb - pa) * (dh / duration),
            buttons: a.buttons,
        }
    }

    fn render(&mut self, force_n: DVec3) {
        self.last_force_n = force_n;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn device(text: &str) -> Result<ScriptedDevice, ScenarioError> {
        ScriptedDevice::new(&parse_trajectory(text, "t.ron")?, "t.ron")
    }

    #[test]
    fn a_smooth_trajectory_passes_its_waypoints_at_rest() {
        let mut d = device(
            "Trajectory(waypoints: [
                (t_s: 1.0, position_m: (0, 0, 0)),
                (t_s: 3.0, position_m: (0.02, 0, -0.01), buttons: 1),
                (t_s: 4.0, position_m: (0.02, 0, 0)),
            ])",
        )
        .unwrap();
        let before = d.state(0.5);
        assert_eq!(before.position_m, DVec3::ZERO);
        assert!(!before.engaged(), "not engaged before the script starts");
        assert_eq!(d.state(3.0).position_m, DVec3::new(0.02, 0.0, -0.01));
        assert_eq!(
            d.state(3.0).velocity_mps,
            DVec3::ZERO,
            "at rest at a waypoint"
        );
        assert!(d.state(3.0).engaged());
        // Mid-leg: half way, at 1.5× the mean speed (smoothstep's peak).
        let mid = d.state(2.0);
        assert!((mid.position_m - DVec3::new(0.01, 0.0, -0.005)).length() < 1e-15);
        assert!((mid.velocity_mps - DVec3::new(0.015, 0.0, -0.0075)).length() < 1e-15);
        // The reported velocity is the derivative of the reported position.
        let (t, dt) = (1.7, 1e-6);
        let numeric = (d.state(t + dt).position_m - d.state(t - dt).position_m) / (2.0 * dt);
        assert!((numeric - d.state(t).velocity_mps).length() < 1e-8);
        assert_eq!(d.state(9.0).position_m, DVec3::new(0.02, 0.0, 0.0));
    }

    #[test]
    fn the_bundled_trajectory_engages_pushes_and_lets_go() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets/devices/push_tool.ron"
        );
        let spec = load_trajectory(Path::new(path)).unwrap();
        let mut d = ScriptedDevice::new(&spec, path).unwrap();
        assert_eq!(d.limits(), DeviceLimits::default());
        assert!(!d.state(0.2).engaged());
        assert!(d.state(0.6).engaged());
        assert!(d.state(2.5).velocity_mps.x < 0.0, "pushing along −x");
        assert_eq!(d.state(6.0).position_m, DVec3::new(-0.02, 0.0, 0.0));
        assert!(!d.state(8.0).engaged(), "let go");
    }

    #[test]
    fn a_linear_trajectory_moves_at_constant_speed() {
        let mut d = device(
            "Trajectory(interpolation: Linear, waypoints: [
                (t_s: 0.0, position_m: (0, 0, 0)), (t_s: 2.0, position_m: (0, 0.04, 0))])",
        )
        .unwrap();
        assert_eq!(d.state(0.5).velocity_mps, DVec3::new(0.0, 0.02, 0.0));
        assert!((d.state(0.5).position_m.y - 0.01).abs() < 1e-15);
        d.render(DVec3::X);
        assert_eq!(d.last_force_n(), DVec3::X);
    }

    #[test]
    fn bad_trajectories_are_refused_with_field_and_value() {
        let m = device(
            "Trajectory(waypoints: [(t_s: 1, position_m: (0,0,0)), (t_s: 1, position_m: (0,0,0))])",
        )
        .unwrap_err()
        .to_string();
        assert!(
            m.contains("`waypoints[1].t_s` = 1: must be finite, ≥ 0 and after"),
            "{m}"
        );
        let m = device("Trajectory(waypoints: [(t_s: 0, position_m: (3,0,0))])")
            .unwrap_err()
            .to_string();
        assert!(
            m.contains("`waypoints[0].position_m` = DVec3(3.0, 0.0, 0.0)"),
            "{m}"
        );
        let m = device("Trajectory(waypoints: [])").unwrap_err().to_string();
        assert!(m.contains("needs at least one waypoint"), "{m}");
        let m = device(
            "Trajectory(limits: (max_force_n: 0, max_stiffness_n_per_m: 1, max_damping_ns_per_m: 1),
                waypoints: [(t_s: 0, position_m: (0,0,0))])",
        )
        .unwrap_err()
        .to_string();
        assert!(m.contains("`limits.max_force_n` = 0: must be > 0"), "{m}");
    }
}
