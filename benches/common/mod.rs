//! Helpers shared by the benchmarks.

use std::path::Path;

use coresim::runtime::{Prepared, prepare_file};

/// A bundled scenario (`assets/scenarios/<name>`), prepared (compiled and settled).
pub fn bundled(name: &str) -> Prepared {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios")
        .join(name);
    prepare_file(&path).expect("bundled scenario compiles")
}
