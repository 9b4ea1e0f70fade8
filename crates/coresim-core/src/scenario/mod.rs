//! What a scenario file says: RON, every struct `deny_unknown_fields`, every field with a Rocky 8 default
//! so a file need only state what it changes. `compile` (in `crate::model`) turns it into a `Model`.
//!
//! Units are in the field names (`_kg`, `_m`, `_deg`, `_n_per_m`, ...); angles in files are degrees and
//! become radians in the model.

mod arm_control;
mod error;
pub mod fields;
mod list;
pub mod operation;
pub mod push;
mod rover_description;
mod rover_source;
pub mod set;
mod spec;
mod stabilization;
mod terrain_spec;
mod tool_file;
mod urdf;
mod urdf_source;

pub use arm_control::*;
pub use error::ScenarioError;
pub use operation::{ContainerSpec, PhaseSpec};
pub use rover_description::*;
pub use rover_source::Rover;
pub use spec::*;
pub use stabilization::{StabilizationSpec, Strategy, WheelDriveSpec};
pub use terrain_spec::{
    CraterSpec, DemSource, GeneratedSpec, HeightFieldSpec, SoilRegionSpec, SurfaceSpec,
    TerrainRockShape, TerrainRockSpec,
};
pub use tool_file::{load_tool, parse_tool};
pub use urdf_source::UrdfSource;

use std::path::Path;

use crate::check::Checker;

/// Largest scenario file read, bytes. The bundled ones are under 2 KB; reading stops here, so a device
/// such as `/dev/zero` or a wrong file is refused instead of filling memory.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// Is `path` a folder, FIFO or socket? Opening a FIFO with no writer blocks forever, so a file the
/// simulator reads is checked with this first (a device such as `/dev/zero` is read up to a size limit).
pub fn would_block(path: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    std::fs::metadata(path)
        .map(|m| m.is_dir() || m.file_type().is_fifo() || m.file_type().is_socket())
        .unwrap_or(false)
}

/// Reads a RON file of any kind (scenario, tool, program, trajectory) as text, at most
/// [`MAX_FILE_BYTES`]: a device such as `/dev/zero` or a wrong file is refused, not read into memory.
pub fn read_text(path: &Path) -> Result<String, ScenarioError> {
    use std::io::Read;
    let file = path.display().to_string();
    let io = |source| ScenarioError::Io {
        file: file.clone(),
        source,
    };
    if would_block(path) {
        return Err(ScenarioError::NotAFile { file });
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .map_err(io)?
        .take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(ScenarioError::TooLarge {
            file,
            limit: MAX_FILE_BYTES,
        });
    }
    String::from_utf8(bytes).map_err(|e| ScenarioError::Syntax {
        file: file.clone(),
        line: 0,
        column: 0,
        message: format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ),
    })
}

/// Reads and parses a scenario file, and the rover file it names (`rover: File(..)` or `Urdf(..)`,
/// relative to the scenario's folder). Syntax errors and unknown fields carry the file, line and
/// column.
pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
    load_text(&read_text(path)?, path)
}

/// [`load`] for text already read from `path`.
pub fn load_text(text: &str, path: &Path) -> Result<Scenario, ScenarioError> {
    let file = path.display().to_string();
    let mut s = parse(text, &file)?;
    s.base_dir = path.parent().map(Path::to_path_buf);
    read_rover(&mut s, &file)?;
    Ok(s)
}

/// Reads the rover file `s` names, if it names one, into an in-memory description (relative to
/// `s.base_dir`); `file` is the scenario's name for messages.
pub fn read_rover(s: &mut Scenario, file: &str) -> Result<(), ScenarioError> {
    let at = |p: &Path| match &s.base_dir {
        Some(dir) if p.is_relative() => dir.join(p),
        _ => p.to_path_buf(),
    };
    let c = Checker::new(file);
    let unread = |field: &str, e: ScenarioError| -> ScenarioError {
        c.custom(field, format!("{:?}", s.rover), &e.to_string())
    };
    let (description, from) = match &s.rover {
        Rover::File(p) => {
            let path = at(p);
            let from = path.display().to_string();
            let text = read_text(&path).map_err(|e| unread("rover", e))?;
            (from_ron::<RoverDescription>(&text, &from)?, from)
        }
        Rover::Urdf(source) => {
            let path = at(&source.path);
            let from = path.display().to_string();
            let text = read_text(&path).map_err(|e| unread("rover.path", e))?;
            (urdf::read(&text, &from, source)?, from)
        }
        Rover::Family(_) | Rover::Tree { .. } => return Ok(()),
    };
    s.rover = Rover::Tree {
        description: Box::new(description),
        file: Some(from),
    };
    Ok(())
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
    from_ron_with(ron::Options::default(), text, file)
}

/// [`from_ron`] with RON options of its own (a study plan's `Option` fields need no `Some(..)`).
pub fn from_ron_with<T: serde::de::DeserializeOwned>(
    options: ron::Options,
    text: &str,
    file: &str,
) -> Result<T, ScenarioError> {
    options
        .from_str::<T>(text)
        .map_err(|e| ScenarioError::Syntax {
            file: file.to_string(),
            line: e.span.start.line,
            column: e.span.start.col,
            message: e.code.to_string(),
        })
}
