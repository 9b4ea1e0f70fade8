//! exploratory

use coresim::dynamics::{DOF_COUNT, Kinematics, NV, Tree, Vector, assemble, cholesky_solve, forward};
use coresim::math::{DQuat, DVec3, Pose};
use coresim::model::{Model, compile};
use coresim::scenario::Scenario;
use coresim::sim::{State, step};

fn free_model(rate_hz: u32, kp: [f64; 5], kd: [f64; 5]) -> Model {
    let mut s = Scenario {
        tick_rate_hz: rate_hz,
        gravity_mps2: 0.0,
        ..Scenario::default()
    };
    s.arm.kp_nm_per_rad = kp;
    s.arm.kd_nms_per_rad = kd;
    compile(&s, "free_flight (test)").expect("free-flight scenario compiles")
}

fn initial_v() -> Vector {
    [
        0.3, -0.2, 0.4, 0.4, -0.3, 0.9, 0.5, 0.8, -0.6, 0.7, -0.5, 0.9, -1.1, 2.0,
    ]
}

struct Totals {
    p: DVec3,
    l: DVec3,
    t: f64,
    spring: f64,
}

fn totals(model: &Model, base: &Pose, q: &[f64; DOF_COUNT], v: &Vector) -> Totals {
    let mut kin = Kinematics::default();
    forward(&model.tree, base, q, v, &mut kin);
    let tree: &Tree = &model.tree;
    let mass = tree.mass_kg();
    let mut com = DVec3::ZERO;
    for (i, b) in tree.bodies.iter().enumerate() {
        com += kin.com[i] * b.mass_kg;
    }
    com /= mass;
    let (mut p, mut l, mut t) = (DVec3::ZERO, DVec3::ZERO, 0.0);
    for (i, b) in tree.bodies.iter().enumerate() {
        let vc = kin.v_origin[i] + kin.omega[i].cross(kin.com[i] - kin.pose[i].position);
        p += vc * b.mass_kg;
        l += (kin.com[i] - com).cross(vc * b.mass_kg) + kin.inertia[i] * kin.omega[i];
        t += 0.5 * b.mass_kg * vc.length_squared() + 0.5 * kin.omega[i].dot(kin.inertia[i] * kin.omega[i]);
    }
    let mut spring = 0.0;
    for j in 0..5 {
        let e = model.arm.targets_rad[j] - q[3 + j];
        spring += 0.5 * model.arm.kp[j] * e * e;
    }
    Totals { p, l, t, spring }
}

fn launch(model: &Model) -> State {
    let mut state = State::new(model);
    state.base.position += model.terrain.normal * 3.0;
    state.v = initial_v();
    state
}

fn run_step(model: &Model, seconds: f64) -> (Totals, Totals, f64, f64) {
    let mut state = launch(model);
    let t0 = totals(model, &state.base, &state.q, &state.v);
    let ticks = (seconds * f64::from(model.tick_rate_hz)).round() as u64;
    let (mut max_p, mut max_l) = (0.0f64, 0.0f64);
    for _ in 0..ticks {
        step(model, &mut state).expect("step");
        assert!(state.snapshot.wheels.iter().all(|w| !w.in_contact));
        let t = totals(model, &state.base, &state.q, &state.v);
        max_p = max_p.max((t.p - t0.p).length() / t0.p.length());
        max_l = max_l.max((t.l - t0.l).length() / t0.l.length());
    }
    (t0, totals(model, &state.base, &state.q, &state.v), max_p, max_l)
}

#[test]
fn explore() {
    let kp = [8000.0, 8000.0, 5000.0, 2000.0, 300.0];
    let kd = [160.0, 160.0, 80.0, 20.0, 1.0];
    for rate in [1000, 2000, 4000, 8000] {
        let m = free_model(rate, kp, kd);
        let (a, b, mp, ml) = run_step(&m, 10.0);
        println!(
            "servo {rate} Hz: |P0| {:.6} |L0| {:.6} dP {:.3e} dL {:.3e} max {mp:.3e} {ml:.3e} T0 {:.6} T {:.6}",
            a.p.length(),
            a.l.length(),
            (b.p - a.p).length() / a.p.length(),
            (b.l - a.l).length() / a.l.length(),
            a.t,
            b.t
        );
    }
    for rate in [1000, 2000, 4000, 8000] {
        let m = free_model(rate, [0.0; 5], [0.0; 5]);
        let (a, b, mp, ml) = run_step(&m, 10.0);
        println!(
            "free {rate} Hz: dP {:.3e} dL {:.3e} max {mp:.3e} {ml:.3e} T0 {:.6} T {:.6} rel {:.3e}",
            (b.p - a.p).length() / a.p.length(),
            (b.l - a.l).length() / a.l.length(),
            a.t,
            b.t,
            (b.t - a.t) / a.t
        );
    }
    let _ = (DQuat::IDENTITY, NV, assemble as fn(_, _, _, _, _, _), cholesky_solve as fn(_, _) -> _);
}

#[derive(Clone, Copy)]
struct Cfg {
    base: Pose,
    q: [f64; DOF_COUNT],
    v: Vector,
}

fn deriv(model: &Model, c: &Cfg) -> (DVec3, DQuat, [f64; DOF_COUNT], Vector) {
    let mut kin = Kinematics::default();
    forward(&model.tree, &c.base, &c.q, &c.v, &mut kin);
    let (mut m, mut b, mut g) = ([[0.0; NV]; NV], [0.0; NV], [0.0; NV]);
    assemble(&model.tree, &kin, model.gravity, &mut m, &mut b, &mut g);
    let mut f = b.map(|x| -x);
    for j in 0..5 {
        let col = 6 + 3 + j;
        f[col] += model.arm.kp[j] * (model.arm.targets_rad[j] - c.q[3 + j]) - model.arm.kd[j] * c.v[col];
    }
    assert!(cholesky_solve(&mut m, &mut f));
    let w = DVec3::new(c.v[3], c.v[4], c.v[5]);
    let qd = DQuat::from_xyzw(w.x, w.y, w.z, 0.0) * c.base.rotation * 0.5;
    let mut jd = [0.0; DOF_COUNT];
    for k in 0..DOF_COUNT {
        jd[k] = c.v[6 + k];
    }
    (DVec3::new(c.v[0], c.v[1], c.v[2]), qd, jd, f)
}

fn advance(c: &Cfg, d: &(DVec3, DQuat, [f64; DOF_COUNT], Vector), h: f64) -> Cfg {
    let mut out = *c;
    out.base.position += d.0 * h;
    out.base.rotation = (c.base.rotation + d.1 * h).normalize();
    for k in 0..DOF_COUNT {
        out.q[k] += d.2[k] * h;
    }
    for k in 0..NV {
        out.v[k] += d.3[k] * h;
    }
    out
}

fn rk4(model: &Model, c: &Cfg, h: f64) -> Cfg {
    let k1 = deriv(model, c);
    let k2 = deriv(model, &advance(c, &k1, h / 2.0));
    let k3 = deriv(model, &advance(c, &k2, h / 2.0));
    let k4 = deriv(model, &advance(c, &k3, h));
    let comb = (
        (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) / 6.0,
        (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (1.0 / 6.0),
        std::array::from_fn(|k| (k1.2[k] + 2.0 * k2.2[k] + 2.0 * k3.2[k] + k4.2[k]) / 6.0),
        std::array::from_fn(|k| (k1.3[k] + 2.0 * k2.3[k] + 2.0 * k3.3[k] + k4.3[k]) / 6.0),
    );
    advance(c, &comb, h)
}

#[test]
fn explore_rk4() {
    for (name, kp, kd) in [
        ("off", [0.0; 5], [0.0; 5]),
        ("soft", [20.0, 20.0, 10.0, 4.0, 0.4], [0.5, 0.5, 0.2, 0.05, 0.002]),
        ("default", [8000.0, 8000.0, 5000.0, 2000.0, 300.0], [160.0, 160.0, 80.0, 20.0, 1.0]),
    ] {
        for rate in [1000u32, 2000] {
            let m = free_model(rate, kp, kd);
            let s = launch(&m);
            let mut c = Cfg { base: s.base, q: s.q, v: s.v };
            let t0 = totals(&m, &c.base, &c.q, &c.v);
            let (mut mp, mut ml, mut me) = (0.0f64, 0.0f64, 0.0f64);
            for _ in 0..(10 * rate) {
                c = rk4(&m, &c, m.dt_s);
                let t = totals(&m, &c.base, &c.q, &c.v);
                mp = mp.max((t.p - t0.p).length() / t0.p.length());
                ml = ml.max((t.l - t0.l).length() / t0.l.length());
                me = me.max(((t.t + t.spring) - (t0.t + t0.spring)).abs() / (t0.t + t0.spring));
            }
            println!("rk4 {name} {rate}: max dP {mp:.3e} dL {ml:.3e} dE {me:.3e}");
        }
    }
}

#[test]
fn explore_spring() {
    for rate in [1000u32, 2000, 4000, 8000, 16000] {
        let m = free_model(rate, [20.0, 20.0, 10.0, 4.0, 0.4], [0.0; 5]);
        let mut state = launch(&m);
        let t0 = totals(&m, &state.base, &state.q, &state.v);
        let e0 = t0.t + t0.spring;
        let mut me = 0.0f64;
        let mut fin = 0.0;
        let mut bal = 0.0f64;
        for _ in 0..(10 * rate) {
            let mut kin = Kinematics::default();
            forward(&m.tree, &state.base, &state.q, &state.v, &mut kin);
            let (mut mm, mut b, mut g) = ([[0.0; NV]; NV], [0.0; NV], [0.0; NV]);
            assemble(&m.tree, &kin, m.gravity, &mut mm, &mut b, &mut g);
            let v0 = state.v;
            step(&m, &mut state).unwrap();
            let mut num = 0.0f64;
            let mut den = 0.0f64;
            for r in 0..6 {
                let lhs: f64 = (0..NV).map(|c| mm[r][c] * (state.v[c] - v0[c])).sum::<f64>() + m.dt_s * b[r];
                let p: f64 = (0..NV).map(|c| mm[r][c] * v0[c]).sum();
                num += lhs * lhs;
                den += p * p;
            }
            bal = bal.max((num / den).sqrt());
            let t = totals(&m, &state.base, &state.q, &state.v);
            fin = (t.t + t.spring - e0) / e0;
            me = me.max(fin.abs());
        }
        println!("spring {rate}: E0 {e0:.6} spring0 {:.6} max dE {me:.3e} final {fin:.3e} balance {bal:.3e}", t0.spring);
    }
}
