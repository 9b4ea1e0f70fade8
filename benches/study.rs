//! Design studies (issue 20's benchmark): points per second of a 100-point plan on 1 and 2 threads, and
//! the plan machinery's overhead against the same 100 points run by hand (each scenario edited with
//! the point's `--set` flags, prepared and run for its duration; target: the plan ≤ 5 % slower).

use std::path::{Path, PathBuf};
use std::time::Duration;

use coresim::experiments::run_for;
use coresim::experiments::study::{Plan, execute};
use coresim::runtime::prepare;
use criterion::{Criterion, criterion_group, criterion_main};

/// A 10 × 10 grid of 0.2 s runs of the default rover under a 40 N push: friction × arm mount.
fn plan_file(dir: &Path) -> PathBuf {
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/rocky8_flat.ron");
    let text = format!(
        "Study(name: \"bench\", scenario: {:?}, set: [\"duration_s=0.2\", \"friction.dynamic_mu=0.3\", \
         \"arm.mount_m=(0.26, 0.14, 0.395)\", \
         \"push=Some((point: ToolTip, force_n: (-40.0, 0.0, 0.0), start_s: 0.05, ramp_s: 0.1))\"], \
         factors: [(path: \"friction.static_mu\", levels: Range(from: 0.3, to: 0.8, count: 10)), \
         (path: \"arm.mount_m[1]\", levels: Range(from: -0.14, to: 0.14, count: 10))], \
         responses: [Verdict])",
        scenario.display().to_string()
    );
    let path = dir.join("bench_plan.ron");
    std::fs::write(&path, text).unwrap();
    path
}

fn study(c: &mut Criterion) {
    let dir = std::env::temp_dir().join(format!("coresim-bench-study-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = plan_file(&dir);
    let plan = Plan::load(&path, &[]).unwrap();
    assert_eq!(plan.points.len(), 100);
    let mut group = c.benchmark_group("study_100_points");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(30));
    for threads in [1, 2] {
        group.bench_function(format!("plan_threads_{threads}"), |b| {
            b.iter(|| {
                let out = dir.join("out");
                let _ = std::fs::remove_dir_all(&out);
                let done = execute::run(&plan, &out, None, threads, &|_, _| {}, &|| false).unwrap();
                assert!(done.complete());
            })
        });
    }
    group.bench_function("by_hand_threads_1", |b| {
        b.iter(|| {
            for i in 0..plan.points.len() {
                let (scenario, file) = plan.scenario(i);
                let p = prepare(&scenario.unwrap(), &file.display().to_string()).unwrap();
                let ticks = p.script.ticks(&p.model);
                std::hint::black_box(run_for(&p, Vec::new(), ticks).unwrap());
            }
        })
    });
    group.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, study);
criterion_main!(benches);
