//! What the dynamics conserves (issue 8, item 8; saving and resuming a run bit for bit is
//! `tests/save_restore.rs`).
//!
//! Free flight: gravity 0 (`gravity_mps2: 0.0`) and the rover lifted 3 m off the ground, so nothing
//! outside it acts; it tumbles about a tilted axis with every joint turning. Linear momentum
//! Σ mᵢ·v_cᵢ and angular momentum about the system's centre of mass Σ (rᵢ − c) × mᵢ·v_cᵢ + Iᵢ·ωᵢ come from
//! the kinematics alone (`dynamics::forward`: each body's com, inertia, ω and the velocity of its com),
//! not from the mass matrix whose equations they check.
//!
//! Measured over 10 s at the model's 1 kHz tick (max over the run of |Δ|/|initial|; Δc: distance of the
//! centre of mass from the straight line at P₀/M, over the 5.35 m that line runs):
//!
//! | what | ΔP | ΔL | Δc | ΔE |
//! |---|---|---|---|---|
//! | equations (M, b of `assemble`), RK4, soft damped servo | 1.3e-11 | 1.1e-11 | 7.6e-12 | dissipative |
//! | equations, RK4, spring servo (kd = 0) | 1.3e-11 | 1.4e-11 | 2.6e-12 | 1.7e-10 |
//! | `sim::step` (linearly-implicit Euler), default servo | 3.16e-4 | 4.94e-4 | 2.23e-4 | dissipative |
//! | `sim::step`, servo off | 3.63e-4 | 1.48e-3 | 1.61e-4 | 1.078e-3 gained |
//!
//! The equations conserve momentum and energy (to the RK4 truncation, O(h⁴)): Jacobians and velocity
//! products are right. The step's drift is its own truncation error: it evaluates the velocity-product
//! forces b(q, v) at the start of the tick, so each tick errs by O(h²) and 10 s by O(h); the drift
//! halves with the tick (measured ratios 2.000–2.004 for 1 → 2 → 4 kHz, for P, L, c and T). What the step
//! does conserve exactly is the momentum *balance* of its floating-base rows: internal forces (the servo
//! at its implicit gain, the differential) put nothing into them, `M(q)·(v⁺ − v) = −h·b(q, v)` to 6e-16.
//! So the 1e-9 over 10 s is asserted of the equations; of the step, which cannot meet it at any
//! practical tick (1e-9 would take ≈ 3 × 10⁵ times finer), its measured drift + 10 % and its order.

use coresim::control::ArmController;
use coresim::dynamics::{
    Coords, Kinematics, MAX_NV, Mat, Vector, assemble, cholesky_solve, forward,
};
use coresim::math::{DQuat, DVec3, Pose};
use coresim::model::{Model, compile};
use coresim::scenario::Scenario;
use coresim::sim::{State, step};

/// Simulated time of the free-flight runs, s.
const FLIGHT_S: f64 = 10.0;
/// The bound on momentum drift of the equations of motion over 10 s, relative.
const EQUATIONS_TOL: f64 = 1e-9;

/// Servo gains: N·m/rad and N·m·s/rad per arm joint.
type Gains = ([f64; 5], [f64; 5]);
const SERVO_OFF: Gains = ([0.0; 5], [0.0; 5]);
/// The Rocky 8 default gains (`ArmSpec::default`): stiff, for the implicit step only.
const SERVO_DEFAULT: Gains = (
    [8000.0, 8000.0, 5000.0, 2000.0, 300.0],
    [160.0, 160.0, 80.0, 20.0, 1.0],
);
/// Gains soft enough for an explicit RK4 at 1 kHz (the stiffest joint at ≈ 16 rad/s); damped, so the
/// servo's internal torques both store and dissipate energy while they move the arm.
const SERVO_SOFT: Gains = ([20.0, 20.0, 10.0, 4.0, 0.4], [0.5, 0.5, 0.2, 0.05, 0.002]);
/// The soft gains without damping: each joint servo is a pure spring, conservative.
const SERVO_SPRING: Gains = (SERVO_SOFT.0, [0.0; 5]);

/// Rocky 8 without gravity at `rate_hz`, with the arm servo's gains.
fn free_model(rate_hz: u32, (kp, kd): Gains) -> Model {
    let mut s = Scenario {
        tick_rate_hz: rate_hz,
        gravity_mps2: 0.0,
        ..Scenario::default()
    };
    s.arm.kp_nm_per_rad = kp.to_vec();
    s.arm.kd_nms_per_rad = kd.to_vec();
    // Free flight with no contact of any kind: the joints turn through their stops and past their rate
    // limits over 10 s, so both are moved out of reach (a stop is a contact).
    s.limits = coresim::scenario::LimitsSpec {
        rocker_deg: 1.0e6,
        bogie_deg: 1.0e6,
        arm_deg: vec![(-1.0e6, 1.0e6); 5],
        arm_rate_radps: vec![1.0e9; 5],
        ..Default::default()
    };
    compile(&s, "free flight (test)").expect("free-flight scenario compiles")
}

/// The model's start lifted 3 m, moving away from the ground, tumbling about a tilted axis, with every
/// joint turning: chassis velocity (m/s), chassis angular velocity (rad/s), joint rates (rad/s).
fn launched(model: &Model) -> State {
    let mut state = State::new(model);
    state.base.position += model.terrain.normal * 3.0;
    let launch = [
        0.3, -0.2, 0.4, 0.4, -0.3, 0.9, 0.5, 0.8, -0.6, 0.7, -0.5, 0.9, -1.1, 2.0,
    ];
    state.v[..launch.len()].copy_from_slice(&launch);
    state
}

/// A configuration and velocity of the tree.
#[derive(Clone, Copy)]
struct Config {
    base: Pose,
    q: Coords,
    v: Vector,
}

impl Config {
    fn of(state: &State) -> Self {
        Self {
            base: state.base,
            q: state.q,
            v: state.v,
        }
    }
}

/// Centre of mass of the system (m, world), linear momentum (kg·m/s), angular momentum about the centre
/// of mass (kg·m²/s), and mechanical energy: kinetic plus the servo springs' ½·kp·e² (J), from the
/// kinematics only.
struct Totals {
    centre: DVec3,
    p: DVec3,
    l: DVec3,
    e: f64,
}

fn totals(model: &Model, c: &Config) -> Totals {
    let mut kin = Kinematics::default();
    forward(&model.tree, &c.base, &c.q, &c.v, &mut kin);
    let bodies = &model.tree.bodies;
    let centre = bodies
        .iter()
        .zip(&kin.com)
        .map(|(b, &x)| x * b.mass_kg)
        .sum::<DVec3>()
        / model.tree.mass_kg();
    let (mut p, mut l, mut e) = (DVec3::ZERO, DVec3::ZERO, 0.0);
    for (i, b) in bodies.iter().enumerate() {
        let (w, inertia) = (kin.omega[i], kin.inertia[i]);
        let v_com = kin.v_origin[i] + w.cross(kin.com[i] - kin.pose[i].position);
        p += v_com * b.mass_kg;
        l += (kin.com[i] - centre).cross(v_com * b.mass_kg) + inertia * w;
        e += 0.5 * (b.mass_kg * v_com.length_squared() + w.dot(inertia * w));
    }
    let ArmController::JointPd(arm) = &model.controller else {
        panic!("these scenarios use the joint PD servo")
    };
    for j in arm.arm.joints() {
        e += 0.5 * arm.kp[j] * (arm.targets_rad[j] - c.q[arm.arm.dof(j)]).powi(2);
    }
    Totals { centre, p, l, e }
}

/// Largest relative drift over a run: of momentum, of energy, and of the centre of mass from the straight
/// line at P₀/M it should follow (relative to the distance that line covers in the run).
#[derive(Debug, Default)]
struct Drift {
    p: f64,
    l: f64,
    e: f64,
    centre: f64,
}

impl Drift {
    fn record(&mut self, model: &Model, start: &Totals, now: &Totals, t_s: f64) {
        self.p = self.p.max((now.p - start.p).length() / start.p.length());
        self.l = self.l.max((now.l - start.l).length() / start.l.length());
        self.e = self.e.max((now.e - start.e).abs() / start.e);
        let velocity = start.p / model.tree.mass_kg();
        let off_line = now.centre - start.centre - velocity * t_s;
        self.centre = self
            .centre
            .max(off_line.length() / (velocity.length() * FLIGHT_S));
    }
}

/// Mass matrix and bias of the free tree at `c` (no gravity in these models).
fn mass_and_bias(model: &Model, c: &Config) -> (Mat, Vector) {
    let mut kin = Kinematics::default();
    forward(&model.tree, &c.base, &c.q, &c.v, &mut kin);
    let (mut m, mut bias, mut gravity_force) =
        ([[0.0; MAX_NV]; MAX_NV], [0.0; MAX_NV], [0.0; MAX_NV]);
    assemble(
        &model.tree,
        &kin,
        model.gravity,
        &mut m,
        &mut bias,
        &mut gravity_force,
    );
    (m, bias)
}

/// Time derivative of a configuration under `M·v̇ = τ − b`, τ the arm's PD servo (no torque limit).
fn derivative(model: &Model, c: &Config) -> Config {
    let (mut m, bias) = mass_and_bias(model, c);
    let mut accel = bias.map(|b| -b);
    let ArmController::JointPd(arm) = &model.controller else {
        panic!("these scenarios use the joint PD servo")
    };
    for j in arm.arm.joints() {
        let (k, col) = (arm.arm.dof(j), arm.arm.col(j));
        accel[col] += arm.kp[j] * (arm.targets_rad[j] - c.q[k]) - arm.kd[j] * c.v[col];
    }
    assert!(
        cholesky_solve(&mut m, &mut accel, model.tree.nv()),
        "mass matrix is SPD"
    );
    let w = DVec3::new(c.v[3], c.v[4], c.v[5]);
    // World angular velocity: q̇uat = ½·(ω, 0)·quat. Pose::rotation holds the derivative unnormalised.
    let spin = DQuat::from_xyzw(w.x, w.y, w.z, 0.0) * c.base.rotation * 0.5;
    Config {
        base: Pose::new(DVec3::new(c.v[0], c.v[1], c.v[2]), spin),
        q: std::array::from_fn(|k| c.v[6 + k]),
        v: accel,
    }
}

/// `c + h·d`, the rotation renormalised.
fn moved(c: &Config, d: &Config, h: f64) -> Config {
    Config {
        base: Pose::new(
            c.base.position + d.base.position * h,
            (c.base.rotation + d.base.rotation * h).normalize(),
        ),
        q: std::array::from_fn(|k| c.q[k] + h * d.q[k]),
        v: std::array::from_fn(|k| c.v[k] + h * d.v[k]),
    }
}

/// One classical Runge–Kutta step of length `h` (s): an integrator accurate enough (O(h⁴)) that what it
/// does not conserve is the equations' fault, not its own.
fn rk4(model: &Model, c: &Config, h: f64) -> Config {
    let k1 = derivative(model, c);
    let k2 = derivative(model, &moved(c, &k1, h / 2.0));
    let k3 = derivative(model, &moved(c, &k2, h / 2.0));
    let k4 = derivative(model, &moved(c, &k3, h));
    let mean = |a: DVec3, b: DVec3, c: DVec3, d: DVec3| (a + 2.0 * (b + c) + d) / 6.0;
    let mean_f = |a: f64, b: f64, c: f64, d: f64| (a + 2.0 * (b + c) + d) / 6.0;
    let slope = Config {
        base: Pose::new(
            mean(
                k1.base.position,
                k2.base.position,
                k3.base.position,
                k4.base.position,
            ),
            (k1.base.rotation + (k2.base.rotation + k3.base.rotation) * 2.0 + k4.base.rotation)
                * (1.0 / 6.0),
        ),
        q: std::array::from_fn(|k| mean_f(k1.q[k], k2.q[k], k3.q[k], k4.q[k])),
        v: std::array::from_fn(|k| mean_f(k1.v[k], k2.v[k], k3.v[k], k4.v[k])),
    };
    moved(c, &slope, h)
}

/// Drift of the equations of motion, integrated by RK4 at the model's tick for `FLIGHT_S`.
fn equations_drift(model: &Model) -> Drift {
    let mut c = Config::of(&launched(model));
    let start = totals(model, &c);
    let mut drift = Drift::default();
    for tick in 1..=ticks(model, FLIGHT_S) {
        c = rk4(model, &c, model.dt_s);
        drift.record(model, &start, &totals(model, &c), tick as f64 * model.dt_s);
    }
    drift
}

/// Drift of `sim::step` over `FLIGHT_S`, checking that nothing touches the ground.
fn step_drift(model: &Model) -> Drift {
    let mut state = launched(model);
    let start = totals(model, &Config::of(&state));
    let mut drift = Drift::default();
    for _ in 0..ticks(model, FLIGHT_S) {
        step(model, &mut state).expect("free flight steps");
        assert!(
            state.snapshot.wheels.iter().all(|w| !w.in_contact),
            "a wheel touched the ground at tick {}",
            state.tick
        );
        let now = totals(model, &Config::of(&state));
        drift.record(model, &start, &now, state.time_s(model));
    }
    drift
}

fn ticks(model: &Model, seconds: f64) -> u64 {
    (seconds * f64::from(model.tick_rate_hz)).round() as u64
}

/// Drift at 1, 2 and 4 kHz.
fn step_drift_by_rate(gains: Gains) -> [Drift; 3] {
    [1000, 2000, 4000].map(|rate| step_drift(&free_model(rate, gains)))
}

/// Asserts that `of(drift)` halves with the tick, as a first-order integrator's global error does.
fn assert_first_order(what: &str, drifts: &[Drift; 3], of: impl Fn(&Drift) -> f64) {
    for pair in drifts.windows(2) {
        let ratio = of(&pair[0]) / of(&pair[1]);
        assert!(
            (1.9..=2.1).contains(&ratio),
            "{what}: drift ratio for a halved tick = {ratio:.4}, expected 2 (first order); {drifts:?}"
        );
    }
}

#[test]
fn the_equations_of_motion_conserve_momentum_in_free_flight() {
    // The servo's torques are internal: they move the arm but not the system's momentum.
    let drift = equations_drift(&free_model(1000, SERVO_SOFT));
    assert!(
        drift.p <= EQUATIONS_TOL && drift.l <= EQUATIONS_TOL,
        "momentum drift over {FLIGHT_S} s (RK4 at 1 kHz): {drift:?}, bound {EQUATIONS_TOL:e}"
    );
    // Positions agree with the momentum: the centre of mass coasts along a straight line at P₀/M.
    assert!(
        drift.centre <= EQUATIONS_TOL,
        "centre of mass off its straight line: {:e} of the 10 s path",
        drift.centre
    );
}

#[test]
fn the_equations_of_motion_conserve_energy_in_free_flight_with_spring_servos() {
    // Kinetic energy plus the springs' ½·kp·e². An error confined to the joint rows acts like an
    // internal torque: momentum would stay, energy would not.
    let drift = equations_drift(&free_model(1000, SERVO_SPRING));
    assert!(
        drift.e <= EQUATIONS_TOL,
        "energy drift over {FLIGHT_S} s (RK4 at 1 kHz): {:e}",
        drift.e
    );
}

#[test]
fn the_step_changes_floating_base_momentum_only_by_the_velocity_product_impulse() {
    // Rows 0..3 of M·v are the total linear momentum, rows 3..6 the angular momentum about the chassis
    // origin. The step solves (M + h·D)·v⁺ = M·v + h·(τ − b), D and τ the servo's, on joint rows only:
    // so on the floating rows M·(v⁺ − v) = −h·b exactly, whatever the servo does.
    let model = free_model(1000, SERVO_DEFAULT);
    let mut state = launched(&model);
    let mut worst = 0.0f64;
    for _ in 0..ticks(&model, FLIGHT_S) {
        let before = Config::of(&state);
        let (m, bias) = mass_and_bias(&model, &before);
        step(&model, &mut state).expect("free flight steps");
        let (mut residual, mut momentum) = (0.0, 0.0);
        for r in 0..6 {
            let change: f64 = (0..model.tree.nv())
                .map(|c| m[r][c] * (state.v[c] - before.v[c]))
                .sum();
            let p: f64 = (0..model.tree.nv()).map(|c| m[r][c] * before.v[c]).sum();
            residual += (change + model.dt_s * bias[r]).powi(2);
            momentum += p * p;
        }
        worst = worst.max((residual / momentum).sqrt());
    }
    assert!(
        worst <= 1e-12,
        "floating-base momentum balance residual, relative: {worst:e}"
    );
}

#[test]
fn step_momentum_drift_in_free_flight_is_bounded_and_first_order_in_the_tick() {
    // With the Rocky 8 servo holding the arm (saturating at first), at 1 kHz: P 3.16e-4, L 4.94e-4, and
    // the centre of mass 2.23e-4 of its path (1.2 mm) off its line. Bounds: measured + 10 %.
    let drifts = step_drift_by_rate(SERVO_DEFAULT);
    let d = &drifts[0];
    assert!(
        d.p <= 3.5e-4 && d.l <= 5.5e-4 && d.centre <= 2.5e-4,
        "momentum drift over {FLIGHT_S} s at 1 kHz: {d:?}"
    );
    assert_first_order("linear momentum", &drifts, |d| d.p);
    assert_first_order("angular momentum", &drifts, |d| d.l);
    assert_first_order("centre of mass", &drifts, |d| d.centre);
}

#[test]
fn step_energy_drift_in_conservative_free_flight_is_bounded_and_first_order_in_the_tick() {
    // Servo off, no gravity, no contact: T is conserved in continuous time. The step gains 1.078e-3 of
    // it over 10 s at 1 kHz (explicit velocity products put energy in). Bound: measured + 10 %.
    let drifts = step_drift_by_rate(SERVO_OFF);
    assert!(
        drifts[0].e <= 1.2e-3,
        "kinetic energy drift over {FLIGHT_S} s at 1 kHz: {:e}",
        drifts[0].e
    );
    assert_first_order("kinetic energy", &drifts, |d| d.e);
}
