//! What a scenario file says: RON, every struct `deny_unknown_fields`, every field with a Rocky 8 default
//! so a file need only state what it changes. `compile` (in `crate::model`) turns it into a `Model`.
//!
//! Units are in the field names (`_kg`, `_m`, `_deg`, `_n_per_m`, ...); angles in files are degrees and
//! become radians in the model.

mod error;
mod spec;
mod terrain_spec;
mod tool_file;

pub use error::ScenarioError;
pub use spec::*;
pub use terrain_spec::{
    CraterSpec, DemSource, GeneratedSpec, HeightFieldSpec, RockShape, RockSpec, SoilRegionSpec,
    SurfaceSpec,
};
pub use tool_file::{load_tool, parse_tool};

use std::path::Path;

/// Reads and parses a scenario file. Syntax errors and unknown fields carry the file, line and column.
pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
    let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Io {
        file: path.display().to_string(),
        source,
    })?;
    let mut s = parse(&text, &path.display().to_string())?;
    s.base_dir = path.parent().map(Path::to_path_buf);
    Ok(s)
}

/// Parses scenario text; `file` names it in errors.
pub fn parse(text: &str, file: &str) -> Result<Scenario, ScenarioError> {
    ron::Options::default()
        .from_str::<Scenario>(text)
        .map_err(|e| ScenarioError::Syntax {
            file: file.to_string(),
            line: e.span.start.line,
            column: e.span.start.col,
            message: e.code.to_string(),
        })
}
