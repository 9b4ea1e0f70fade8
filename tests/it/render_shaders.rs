//! Every shader in `shaders/` parses and validates with naga (no GPU needed) — `globals.wgsl` alone, the
//! others with it prepended, as they are embedded — and the embedded sources declare the entry points the
//! pipelines use.

use std::path::Path;

fn validate(name: &str, source: &str) -> naga::Module {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    module
}

#[test]
fn every_shader_validates_with_naga() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "wgsl"))
        .collect();
    paths.sort();
    assert!(
        paths.len() >= 3,
        "expected globals.wgsl, mesh.wgsl and terrain.wgsl in {}, found {paths:?}",
        dir.display()
    );
    let prelude = std::fs::read_to_string(dir.join("globals.wgsl")).unwrap();
    for path in &paths {
        let own = std::fs::read_to_string(path).unwrap();
        let source = if path.ends_with("globals.wgsl") {
            own
        } else {
            prelude.clone() + &own
        };
        validate(&path.display().to_string(), &source);
    }
}

#[test]
fn shaders_declare_the_entry_points_the_pipelines_use() {
    for (file, source, wanted) in [
        (
            "mesh.wgsl",
            coresim::render::MESH_WGSL,
            &["vs_main", "fs_main", "fs_ghost"][..],
        ),
        (
            "terrain.wgsl",
            coresim::render::TERRAIN_WGSL,
            &["vs_main", "fs_main"],
        ),
        (
            "ground.wgsl",
            coresim::render::GROUND_WGSL,
            &["vs_main", "fs_main"],
        ),
    ] {
        let module = validate(file, source);
        let names: Vec<&str> = module
            .entry_points
            .iter()
            .map(|e| e.name.as_str())
            .collect();
        for w in wanted {
            assert!(
                names.contains(w),
                "{file} lacks entry point {w}: has {names:?}"
            );
        }
    }
}
