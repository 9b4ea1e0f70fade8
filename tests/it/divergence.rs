//! A run that goes wrong stops with a diagnosis, and what was recorded before stays on disk.

use crate::common;

use std::sync::Arc;

use coresim::input::program::{LoadPoint, Program};
use coresim::math::DVec3;
use coresim::runtime::{self, ForceSource, ProgramSource, RunError, RunOptions, TickError};
use coresim::sim::{ExternalLoad, Inputs, LoadError};

#[test]
fn an_absurd_force_stops_the_run_with_a_diagnosis_and_keeps_the_record() {
    let dir = common::scratch("divergence");
    let path = dir.join("run.csv");
    let p = common::prepared("rocky8_flat.ron");
    let push = Program::ramp_hold(LoadPoint::ToolTip, DVec3::new(0.0, 0.0, 1.0e9), 0.1, 0.0);
    let sources: Vec<Box<dyn ForceSource>> = vec![Box::new(ProgramSource(push))];
    let opts = RunOptions {
        record: Some(path.clone()),
        ..RunOptions::new(2000)
    };
    let outcome = runtime::run(Arc::new(p.model), p.start, sources, opts)
        .expect("start")
        .join()
        .expect("run ends");
    let d = outcome.divergence.expect("a 1 GN pull must diverge");
    assert!(d.tick >= 100 && d.tick < 2000, "{d}");
    let text = d.to_string();
    assert!(
        text.contains("diverged at tick") && text.contains(d.what.as_ref()),
        "{text}"
    );
    // Every tick before the divergence is in the record.
    let rows = std::fs::read_to_string(&path)
        .expect("record")
        .lines()
        .count();
    assert_eq!(rows as u64, 1 + d.tick, "header + ticks before divergence");
    assert_eq!(outcome.summary.diverged.as_deref(), Some(text.as_str()));
}

struct NanSource;
impl ForceSource for NanSource {
    fn apply(
        &mut self,
        _: &coresim::model::Model,
        _: f64,
        _: &coresim::sim::snapshot::Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError> {
        inputs.push(ExternalLoad {
            point: LoadPoint::Chassis,
            force: DVec3::new(f64::NAN, 0.0, 0.0),
            torque: DVec3::ZERO,
        })
    }
}

#[test]
fn a_nan_force_is_refused_before_it_reaches_the_dynamics() {
    let p = common::prepared("rocky8_flat.ron");
    let opts = RunOptions::new(10);
    let err = runtime::run(Arc::new(p.model), p.start, vec![Box::new(NanSource)], opts)
        .expect("start")
        .join()
        .err()
        .expect("refused");
    assert!(
        matches!(err, RunError::Input(TickError::Input { tick: 0, .. })),
        "{err}"
    );
    assert!(err.to_string().contains("not finite"), "{err}");
}
