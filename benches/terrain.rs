//! Cost of one 1 ms tick at rest on rough generated ground with rocks (`rocky8_rough.ron`) against the
//! same on the plane (`rocky8_flat.ron`), measured together (target: rough ≤ 1.5 × plane).

use std::hint::black_box;
use std::path::Path;

use coresim::runtime::{ForceSource, Prepared, prepare_file, tick_once};
use criterion::{Criterion, criterion_group, criterion_main};

fn bundled(name: &str) -> Prepared {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios")
        .join(name);
    prepare_file(&path).expect("bundled scenario compiles")
}

fn bench(c: &mut Criterion) {
    let mut none: Vec<Box<dyn ForceSource>> = Vec::new();
    for (label, name) in [
        ("terrain/plane_rest", "rocky8_flat.ron"),
        (
            "terrain/heightfield_flat_rest",
            "rocky8_heightfield_flat.ron",
        ),
        ("terrain/rough_rest", "rocky8_rough.ron"),
    ] {
        let Prepared { model, start, .. } = bundled(name);
        let mut state = start;
        c.bench_function(label, |b| {
            b.iter(|| tick_once(black_box(&model), &mut state, &mut none).expect("tick"))
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
