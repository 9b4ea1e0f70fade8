//! Issue 19 item 6: with `run --realtime --frames` at default priority the renderer and its encoder
//! yield to the physics thread. Before, they ran at the physics thread's priority (p99.9 lateness
//! 5.5× a bare loop's on a quiet 2-core machine); now the render thread and the rasterizer threads it
//! starts are `SCHED_IDLE`, read here from `/proc` while the run goes on. The lateness figures are
//! measured by `scripts/bench_frames_priority.sh` (docs/speed.md), not in a timed test.

use crate::common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Linux's number for `SCHED_IDLE`.
const SCHED_IDLE: u32 = 5;

/// The name and scheduling policy of each thread of process `pid`.
fn threads(pid: u32) -> Vec<(String, u32)> {
    let Ok(tasks) = std::fs::read_dir(format!("/proc/{pid}/task")) else {
        return Vec::new();
    };
    tasks
        .flatten()
        .filter_map(|t| {
            let stat = std::fs::read_to_string(t.path().join("stat")).ok()?;
            let (head, rest) = stat.rsplit_once(')')?;
            let name = head.split_once('(')?.1.to_string();
            // Field 41 of stat is the policy; `rest` starts at field 3.
            let policy = rest.split_whitespace().nth(38)?.parse().ok()?;
            Some((name, policy))
        })
        .collect()
}

#[test]
fn a_paced_run_with_frames_renders_below_the_physics_thread() {
    let dir = common::scratch("realtime_frames_priority");
    let frames = dir.join("frames");
    let scenario = common::asset("rocky8_flat.ron");
    let mut child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "run",
            s(&scenario),
            "--realtime",
            "--duration",
            "20",
            "--frames",
        ])
        .arg(&frames)
        .args(["--size", "64x48"])
        .env("XDG_RUNTIME_DIR", "/tmp")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("coresim starts");
    // Once a frame is written, the renderer and its workers are up.
    let start = Instant::now();
    while !frames.join("frame_00001.png").exists() {
        assert!(child.try_wait().unwrap().is_none(), "the run ended early");
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "no frame written"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let seen = threads(child.id());
    let _ = child.kill();
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !err.contains("warning: --frames"),
        "lowering refused: {err}"
    );
    let policy = |prefix: &str| -> Vec<u32> {
        seen.iter()
            .filter(|(n, _)| n.starts_with(prefix))
            .map(|&(_, p)| p)
            .collect()
    };
    let render = policy("coresim-render");
    assert!(
        !render.is_empty() && render.iter().all(|&p| p == SCHED_IDLE),
        "the render thread is SCHED_IDLE: {seen:?}"
    );
    let workers = policy("llvmpipe");
    assert!(
        workers.iter().all(|&p| p == SCHED_IDLE),
        "the rasterizer's threads inherit SCHED_IDLE: {seen:?}"
    );
    let physics = policy("coresim-physics");
    assert!(
        !physics.is_empty() && physics.iter().all(|&p| p != SCHED_IDLE),
        "the physics thread keeps its priority: {seen:?}"
    );
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}
