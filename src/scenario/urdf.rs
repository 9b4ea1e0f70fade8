//! URDF → [`RoverDescription`]: links with inertials, revolute, continuous and fixed joints, `<mimic>`
//! for coupled joints; the scenario's [`UrdfSource`] names the wheels, the arm's base and the tool.

use super::rover_description::RoverDescription;
use super::{ScenarioError, UrdfSource};

/// Reads the URDF `text` (from `file`, for messages) as the rover `source` describes it.
pub fn read(
    text: &str,
    file: &str,
    source: &UrdfSource,
) -> Result<RoverDescription, ScenarioError> {
    let _ = (text, source);
    Err(ScenarioError::Invalid {
        file: file.to_string(),
        field: "rover".into(),
        value: "Urdf(..)".into(),
        reason: "URDF import is being written (see src/scenario/urdf.rs)".into(),
    })
}
