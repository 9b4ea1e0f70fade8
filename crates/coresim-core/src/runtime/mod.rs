//! Running a model: the fixed-rate physics thread, its pacing, what it publishes, and the recorder.
//! Only this module sleeps; the simulation itself never knows about wall-clock time.

mod batch;
pub mod columns;
pub mod control;
mod coring;
mod coring_text;
mod decimate;
mod device_source;
mod diagnosis;
mod force_source;
mod interrupt;
mod latest;
pub mod load_columns;
mod mcap_recorder;
pub mod operation;
pub mod pacing;
mod physics_thread;
mod prepare;
mod program_source;
mod recorder;
mod replay;
mod run_watch;
mod script;
mod settled_cache;
mod summary;
mod tool_source;

pub use batch::{TickError, simulate, tick_once};
pub use control::RunControl;
pub use coring::{
    CoreQuality, CoringMonitor, CoringSummary, HOLE_CLEARANCE_M, MIN_PRELOAD_SHARE, Reason, Verdict,
};
pub use device_source::{Device, DeviceReport, DeviceSource};
pub use diagnosis::{fell_behind, likely_cause};
pub use force_source::ForceSource;
pub use interrupt::{Interrupted, StopFlag};
pub use latest::LatestSnapshot;
pub use mcap_recorder::{ARROW_M_PER_N, McapRecorder, TOPICS as MCAP_TOPICS};
pub use pacing::{Pacing, REALTIME_LAG_LIMIT_S};
pub use physics_thread::{RunError, RunOptions, RunOutcome, Running, run};
pub use prepare::{Prepared, prepare, prepare_file, prepare_reusing};
pub use program_source::{ProgramSource, point_at, resolve as resolve_load_point};
pub use recorder::{CsvRecorder, csv_header};
pub use replay::{Replay, ReplayError};
pub use run_watch::RunWatch;
pub use script::RunScript;
pub use summary::{EventSummary, Events as SummaryEvents, Summary};
pub use tool_source::ToolSource;
