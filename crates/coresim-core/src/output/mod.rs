//! Output files that cannot be lost or lie.
//!
//! - [`atomic`]: summaries, tables, plots, frames and stills are written under a temporary name in the
//!   target's folder and renamed on success; a failed write leaves the old file or none, never a torn one.
//! - [`partial`]: the per-tick CSV is streamed to `NAME.partial` and renamed to `NAME` when the run ends
//!   (completed, diverged or interrupted), so `NAME` always holds whole rows.
//! - [`plan`]: a command's outputs are checked together before the run (not an input, not each other,
//!   writable, frames folder empty unless `--overwrite`) and what an earlier run left there is removed.

pub mod atomic;
pub mod partial;
pub mod plan;

pub use atomic::{AtomicFile, write_atomic, write_bytes};
pub use partial::{PartialFile, partial_path};
pub use plan::{OutputError, OutputPlan};
