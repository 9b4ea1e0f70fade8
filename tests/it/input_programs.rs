//! Every bundled force program parses and compiles against Rocky 8's wheel and body names, and the
//! bundled ramp at the tool reproduces the README's demo push (`--push=-130,0,0 --push-start 0.5
//! --ramp 5`).

use crate::common;

use std::path::Path;

use coresim::input::program::{self, LoadPoint, PointNames, Program, body_names};
use coresim::math::DVec3;

fn compiled(path: &Path) -> Program {
    let model = common::prepared("rocky8_flat.ron").model;
    let bodies = body_names(&model);
    let names = PointNames::of(&model, &bodies);
    let file = path.display().to_string();
    let spec = program::load(path).unwrap_or_else(|e| panic!("{e}"));
    Program::compile(&spec, &file, &names, model.dt_s).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn every_bundled_program_parses_and_validates() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/programs");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).expect("assets/programs exists") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "ron") {
            let program = compiled(&path);
            assert!(!program.loads.is_empty(), "{} has no loads", path.display());
            seen += 1;
        }
    }
    assert!(seen >= 2, "found {seen} bundled programs");
}

#[test]
fn the_bundled_ramp_is_the_demo_push() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/programs/ramp_tool.ron");
    let program = compiled(&path);
    let push = Program::ramp_hold(LoadPoint::ToolTip, DVec3::new(-130.0, 0.0, 0.0), 0.5, 5.0);
    assert_eq!(program.loads[0].point, push.loads[0].point);
    for k in 0..8000 {
        let t = k as f64 * 1e-3;
        let (a, b) = (program.loads[0].value_at(t), push.loads[0].value_at(t));
        assert!(
            (a.force - b.force).length() < 1e-9,
            "t = {t}: {a:?} vs {b:?}"
        );
    }
}
