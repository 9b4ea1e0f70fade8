//! Cost of one 1 ms tick at rest on rough generated ground with rocks (`rocky8_rough.ron`) against the
//! same on the plane (`rocky8_flat.ron`), measured together (target: rough ≤ 1.5 × plane); and the
//! 640×480 render + readback of the rough scene (heightfield and rock meshes; target ≥ 30 frames/s on
//! lavapipe).

mod common;

use std::hint::black_box;

use coresim::render::extract::Extractor;
use coresim::render::{Camera, CameraPreset, Image, Renderer};
use coresim::runtime::{ForceSource, Prepared, tick_once};
use criterion::{Criterion, criterion_group, criterion_main};

use common::bundled;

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

fn render_rough(c: &mut Criterion) {
    let mut renderer = match Renderer::new(640, 480) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("render bench skipped: {e}");
            return;
        }
    };
    eprintln!("adapter: {}", renderer.adapter_info().name);
    let p = bundled("rocky8_rough.ron");
    let frame = Extractor::new(&p.model, &p.start.snapshot).frame(
        &p.model,
        &p.start.snapshot,
        Camera::Preset(CameraPreset::Iso),
    );
    let mut image = Image::filled(640, 480, [0; 4]);
    c.bench_function("render_640x480_rough", |b| {
        b.iter(|| renderer.render_into(black_box(&frame), &mut image).unwrap())
    });
    black_box(&image);
}

criterion_group!(benches, bench, render_rough);
criterion_main!(benches);
