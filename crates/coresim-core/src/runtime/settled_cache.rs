//! The settled configurations this process has found, by settling scenario: points of a study (or runs
//! of a bisection) that differ only in what settling ignores — friction, soil, the tool and its preload,
//! pushes, the arm's controller (see `prepare::settling_variant`) — settle once. Settling is
//! deterministic, so a configuration taken from here is the one settling again would give, bit for bit.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use crate::dynamics::Configuration;
use crate::scenario::Scenario;

/// Most configurations kept; past it the cache starts again (a long session's memory stays bounded).
const CAPACITY: usize = 256;

fn cache() -> &'static Mutex<HashMap<String, Configuration>> {
    static CACHE: OnceLock<Mutex<HashMap<String, Configuration>>> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// The key of a settling scenario read from `file`: every field, floats in their exact round-trip form.
pub fn key(settling: &Scenario, file: &str) -> String {
    format!("{file}\n{settling:?}")
}

/// The configuration settled for `key` before, if any.
pub fn get(key: &str) -> Option<Configuration> {
    cache()
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .get(key)
        .copied()
}

/// Keeps the configuration settled for `key`.
pub fn put(key: String, at: Configuration) {
    let mut c = cache().lock().unwrap_or_else(|e| e.into_inner());
    if c.len() >= CAPACITY {
        c.clear();
    }
    c.insert(key, at);
}
