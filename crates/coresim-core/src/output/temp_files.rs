//! Temporary files that no exit leaves behind. Every temporary output (the atomic writer's
//! `.NAME.tmp-PID`, the video being encoded) is listed here while it exists; a normal exit removes it
//! where it is dropped, and a signal removes every listed file before the process ends
//! ([`exit_on_signals`], and the second signal of [`crate::runtime::StopFlag::on_signals`]).
//! SIGKILL cannot be caught: it leaves the temporary file (and `NAME.partial`), never a torn `NAME`.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};

/// The temporary files that exist now.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn live() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Lists `path` as a temporary file; call before creating it, so a signal never misses it.
pub fn register(path: &Path) {
    live().push(path.to_path_buf());
}

/// Takes `path` off the list (renamed to its target, or removed).
pub fn forget(path: &Path) {
    let mut live = live();
    if let Some(i) = live.iter().position(|p| p == path) {
        live.swap_remove(i);
    }
}

/// Removes every listed temporary file; returns how many existed.
pub fn remove_all() -> usize {
    live()
        .drain(..)
        .filter(|p| std::fs::remove_file(p).is_ok())
        .count()
}

/// The signals a terminal, a job controller or `kill` sends to end a process.
pub const ENDING: [i32; 3] = [SIGINT, SIGTERM, SIGHUP];

/// The signal's name.
pub fn signal_name(signal: i32) -> &'static str {
    match signal {
        SIGINT => "SIGINT",
        SIGTERM => "SIGTERM",
        SIGHUP => "SIGHUP",
        _ => "a signal",
    }
}

/// Removes the temporary files and ends the process with status 128 + the signal number when
/// SIGINT, SIGTERM or SIGHUP arrives: for the commands that have no tick boundary to stop at (`tool`,
/// `sweep`, `render`, ...). The outputs already complete stay; the one being written is not left
/// half-made.
pub fn exit_on_signals() -> std::io::Result<()> {
    let mut signals = signal_hook::iterator::Signals::new(ENDING)?;
    std::thread::Builder::new()
        .name("coresim-signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                let removed = remove_all();
                eprintln!(
                    "error: interrupted by {}; {removed} temporary file(s) removed, finished outputs kept",
                    signal_name(signal)
                );
                std::process::exit(128 + signal);
            }
        })?;
    Ok(())
}
