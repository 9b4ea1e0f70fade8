//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test binary uses its own subset

pub mod counting_alloc;
pub mod render;

use std::path::{Path, PathBuf};
use std::process::{Child, Output};
use std::time::{Duration, Instant};

use coresim::input::program::{LoadPoint, Program};
use coresim::math::DVec3;
use coresim::runtime::{ForceSource, Prepared, ProgramSource, prepare, simulate};
use coresim::scenario::{self, Scenario};
use coresim::sim::State;

/// The folder of the bundled scenarios, `assets/scenarios`.
pub fn scenario_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios")
}

/// A bundled scenario's path.
pub fn asset(name: &str) -> PathBuf {
    scenario_dir().join(name)
}

/// A bundled scenario, parsed.
pub fn scenario(name: &str) -> Scenario {
    scenario::load(&asset(name)).expect("bundled scenario parses")
}

/// A bundled scenario, prepared (compiled and settled).
pub fn prepared(name: &str) -> Prepared {
    prepared_from(&scenario(name), name)
}

/// The Honeybee (rotary-friction, 155 N) on the fully extended arm under the joint PD, with no rock
/// body: the tool's preload is an ideal force at the tip, and it stops when the slipping rover has pulled
/// the tip 2 cm from its hole — the tool leaving the rock. (The bundled coring scenarios run under the
/// operational-space controller on a rock body, where accommodation keeps the hole.)
pub const HONEYBEE_IDEAL_FORCE_RON: &str = r#"Scenario(
    name: "Honeybee 155 N, extended arm, joint PD, ideal tool force",
    duration_s: 4.0,
    tool: Some(RotaryFriction((preload_n: 155.0, rpm: 200.0))),
    tool_start_s: 0.5,
)"#;

/// [`HONEYBEE_IDEAL_FORCE_RON`], parsed.
pub fn honeybee_ideal_force() -> Scenario {
    scenario::parse(HONEYBEE_IDEAL_FORCE_RON, "honeybee_ideal_force").expect("parses")
}

/// A scenario edited by a test, prepared; `name` names it in errors.
pub fn prepared_from(s: &Scenario, name: &str) -> Prepared {
    prepare(s, name).expect("scenario compiles")
}

/// Runs `p` from its start (with its own push and tool, if any) for `seconds` with an optional extra
/// program (a push), calling `observe` after each tick.
pub fn run(
    p: &Prepared,
    push: Option<Program>,
    seconds: f64,
    observe: impl FnMut(&State),
) -> State {
    let mut state = p.start.clone();
    let mut sources = p.script.sources().expect("valid tool");
    sources.extend(push.map(|p| Box::new(ProgramSource(p)) as Box<dyn ForceSource>));
    let ticks = (seconds * f64::from(p.model.tick_rate_hz)).round() as u64;
    simulate(&p.model, &mut state, &mut sources, ticks, observe).expect("run completes");
    state
}

/// A force at the tool tip, ramped in over 2 s from t = 0.5 s so the contacts load quasi-statically.
pub fn tool_push(force: DVec3) -> Program {
    Program::ramp_hold(LoadPoint::ToolTip, force, 0.5, 2.0)
}

/// A backward pull on the chassis of `force_n` (N), ramped in over 2 s from t = 0.5 s.
pub fn chassis_pull(force_n: f64) -> Program {
    Program::ramp_hold(LoadPoint::Chassis, DVec3::new(-force_n, 0.0, 0.0), 0.5, 2.0)
}

/// Runs the `coresim` binary as a user would.
pub fn coresim(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args(args)
        .env("XDG_RUNTIME_DIR", "/tmp")
        .output()
        .expect("coresim runs")
}

/// Waits for `child` (polling every 5 ms) at most `limit`; past that kills it and returns `None`.
pub fn try_wait_limited(mut child: Child, limit: Duration) -> Option<Output> {
    let start = Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    Some(child.wait_with_output().expect("output"))
}

/// Waits for `child` at most `limit`, killing it and failing the test (naming `what`) past that.
pub fn wait_limited(child: Child, limit: Duration, what: &str) -> Output {
    try_wait_limited(child, limit)
        .unwrap_or_else(|| panic!("`{what}` hung: still running after {limit:?}"))
}

/// A JSON file a run wrote.
pub fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("JSON written")).expect("valid JSON")
}

/// A JSON array of three numbers (a vector in a summary), as a vector.
pub fn vec3(v: &serde_json::Value) -> DVec3 {
    DVec3::new(
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    )
}

/// Writable scratch folder under target/ for a test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

/// The library's sources — the core crate's and the root package's `.rs` files — as (path relative to
/// the repository, text), for tests that check what the tree holds.
pub fn library_sources() -> Vec<(String, String)> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let path = entry.expect("entry").path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.push(path);
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    walk(&root.join("crates/coresim-core/src"), &mut files);
    walk(&root.join("src"), &mut files);
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).expect("source text");
            let rel = p.strip_prefix(root).expect("under the root").display();
            (rel.to_string(), text)
        })
        .collect()
}
