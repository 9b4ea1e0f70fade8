//! What a scenario file says: RON, every struct `deny_unknown_fields`, every field with a Rocky 8 default
//! so a file need only state what it changes. `compile` (in `crate::model`) turns it into a `Model`.
//!
//! Units are in the field names (`_kg`, `_m`, `_deg`, `_n_per_m`, ...); angles in files are degrees and
//! become radians in the model.

mod arm_control;
mod error;
mod spec;
mod tool_file;

pub use arm_control::*;
pub use error::ScenarioError;
pub use spec::*;
pub use tool_file::{load_tool, parse_tool};

use std::path::Path;

/// Reads and parses a scenario file. Syntax errors and unknown fields carry the file, line and column.
pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
    let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Io {
        file: path.display().to_string(),
        source,
    })?;
    parse(&text, &path.display().to_string())
}

/// Parses scenario text; `file` names it in errors.
pub fn parse(text: &str, file: &str) -> Result<Scenario, ScenarioError> {
    from_ron(text, file)
}

/// Parses any of coresim's RON files (scenarios, tools, programs, couplings, trajectories): syntax errors
/// and unknown fields carry `file`, the line and the column.
pub fn from_ron<T: serde::de::DeserializeOwned>(
    text: &str,
    file: &str,
) -> Result<T, ScenarioError> {
    ron::Options::default()
        .from_str::<T>(text)
        .map_err(|e| ScenarioError::Syntax {
            file: file.to_string(),
            line: e.span.start.line,
            column: e.span.start.col,
            message: e.code.to_string(),
        })
}
