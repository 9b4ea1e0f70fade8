//! The crate split (issue 22.1): the physics core builds with no graphics crate in its dependency tree.

use std::process::Command;

/// Crates of the renderer (any `wgpu*`), the shader compiler, the window, the plots and the font.
const GRAPHICS: [&str; 6] = [
    "wgpu",
    "naga",
    "winit",
    "plotters",
    "ab_glyph",
    "ttf-parser",
];

fn graphics(name: &str) -> bool {
    GRAPHICS.contains(&name) || name.starts_with("wgpu") || name.starts_with("plotters")
}

/// The names of the crates `cargo tree` lists for `package`'s normal dependencies.
fn tree(package: &str) -> Vec<String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["tree", "--frozen", "-e", "normal", "--prefix", "none"])
        .args(["-p", package])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo tree -p {package}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .expect("utf-8")
        .lines()
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect()
}

#[test]
fn the_core_has_no_graphics_crate_in_its_tree_and_the_whole_has_them() {
    let core = tree("coresim-core");
    assert!(
        core.iter().any(|c| c == "parry3d-f64"),
        "the core's tree lists its geometry crate: {core:?}"
    );
    let found: Vec<&String> = core.iter().filter(|c| graphics(c)).collect();
    assert!(
        found.is_empty(),
        "graphics crates in coresim-core: {found:?}"
    );
    let whole = tree("coresim");
    assert!(
        whole.iter().any(|c| c == "wgpu") && whole.iter().any(|c| c == "coresim-core"),
        "the whole tree holds the renderer and the core: {whole:?}"
    );
}
