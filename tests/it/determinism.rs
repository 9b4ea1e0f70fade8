//! Headless runs are deterministic: the same scenario gives byte-identical records.

use crate::common;

use std::sync::Arc;

use coresim::math::DVec3;
use coresim::runtime::{self, ForceSource, ProgramSource, RunOptions};

fn record(path: &std::path::Path) -> Vec<u8> {
    let p = common::prepared("rocky8_flat.ron");
    let model = Arc::new(p.model);
    let sources: Vec<Box<dyn ForceSource>> = vec![Box::new(ProgramSource(common::tool_push(
        DVec3::new(-150.0, 20.0, 0.0),
    )))];
    let opts = RunOptions {
        record: Some(path.to_path_buf()),
        ..RunOptions::new(4000)
    };
    let outcome = runtime::run(model, p.start, sources, opts)
        .expect("start")
        .join()
        .expect("run");
    assert!(
        outcome.summary.slipped,
        "the record must cover slip, not only rest"
    );
    std::fs::read(path).expect("record written")
}

#[test]
fn two_runs_of_the_same_scenario_give_bit_identical_records() {
    let dir = common::scratch("determinism");
    let a = record(&dir.join("a.csv"));
    let b = record(&dir.join("b.csv"));
    let rows = a.iter().filter(|&&c| c == b'\n').count();
    assert_eq!(rows, 4001, "header plus one row per tick, nothing dropped");
    assert!(a == b, "records differ");
}
