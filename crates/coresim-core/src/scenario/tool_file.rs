//! A tool spec on its own in a file (`coresim tool --spec FILE.ron`): exactly what a scenario's `tool:`
//! field holds, e.g. `RotaryFriction((preload_n: 155.0, drill: (bit_mass_kg: 0.5)))`. Parsed with the
//! same types (unknown fields refused) and checked by the same validator, [`ToolSpec::check`], as a
//! scenario's tool.

use std::path::Path;

use super::ScenarioError;
use crate::check::Checker;
use crate::corer::ToolSpec;

/// Reads, parses and validates a tool spec file. Syntax errors and unknown fields carry the file, line
/// and column; bad values the file, the field path and the value.
pub fn load_tool(path: &Path) -> Result<ToolSpec, ScenarioError> {
    let file = path.display().to_string();
    parse_tool(&super::read_text(path)?, &file)
}

/// Parses and validates tool spec text; `file` names it in errors.
pub fn parse_tool(text: &str, file: &str) -> Result<ToolSpec, ScenarioError> {
    let spec: ToolSpec = super::from_ron(text, file)?;
    spec.check(&Checker::new(file))?;
    Ok(spec)
}
