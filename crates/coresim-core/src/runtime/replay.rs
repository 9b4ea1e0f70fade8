//! Replay: the inputs of a recorded run (`--record`), re-applied tick by tick, reproduce its record bit
//! for bit — whatever applied them: a script, the coring tool, a live device.

use std::io::BufRead;
use std::path::Path;

use super::force_source::ForceSource;
use super::load_columns;
use super::recorder::csv_header;
use crate::math::{DQuat, DVec3};
use crate::model::Model;
use crate::sim::snapshot::Snapshot;
use crate::sim::{Inputs, LoadError};

/// Why a record cannot be replayed.
#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    #[error("{file}: cannot read: {source}")]
    Io {
        file: String,
        #[source]
        source: std::io::Error,
    },
    #[error(
        "{file}: not a coresim record of this version (its header differs from `coresim run --record`'s)"
    )]
    Header { file: String },
    #[error("{file}: {reason}; --replay takes a record written by `coresim run --record`")]
    NotARecord { file: String, reason: String },
    #[error("{file}: holds the header and no rows: there is nothing to replay")]
    Empty { file: String },
    #[error("{file}:{line}: {reason}")]
    Row {
        file: String,
        line: usize,
        reason: String,
    },
}

/// Largest record replayed, bytes (checked before reading): 256 MiB holds about 85 000 ticks of Rocky
/// 8's record (≈ 3.1 kB a row: 85 s at 1 kHz), and their inputs fit in memory.
pub const MAX_REPLAY_BYTES: u64 = 256 << 20;

/// The inputs of every tick of a record.
#[derive(Clone, Debug)]
pub struct Replay {
    first_tick: u64,
    /// The chassis pose of the first row: x, y, z (m), qw, qx, qy, qz.
    first_pose: [f64; 7],
    ticks: Vec<Inputs>,
}

impl Replay {
    /// Reads the record at `path` for `model` (whose bodies its load points name).
    pub fn load(path: &Path, model: &Model) -> Result<Self, ReplayError> {
        let file = path.display().to_string();
        let io = |source| ReplayError::Io {
            file: file.clone(),
            source,
        };
        let meta = std::fs::metadata(path).map_err(io)?;
        if !meta.is_file() {
            return Err(ReplayError::NotARecord {
                file: file.clone(),
                reason: "not a regular file (a folder, FIFO or device)".into(),
            });
        }
        if meta.len() > MAX_REPLAY_BYTES {
            return Err(ReplayError::NotARecord {
                file: file.clone(),
                reason: format!(
                    "{} bytes, more than the {MAX_REPLAY_BYTES} a replay reads",
                    meta.len()
                ),
            });
        }
        let reader = std::io::BufReader::new(std::fs::File::open(path).map_err(io)?);
        let mut lines = reader.lines();
        let header = lines.next().transpose().map_err(io)?;
        if header.as_deref() != Some(csv_header(model).as_str()) {
            return Err(ReplayError::Header { file: file.clone() });
        }
        // An operation's record ends with its `phase` column, after the inputs.
        let after = usize::from(model.has_operation());
        let mut ticks = Vec::new();
        let mut first_tick = 0;
        let mut first_pose = [0.0; 7];
        for (n, line) in lines.enumerate() {
            let line = line.map_err(io)?;
            let row = |reason: String| ReplayError::Row {
                file: file.clone(),
                line: n + 2,
                reason,
            };
            let fields: Vec<&str> = line.split(',').collect();
            let Some(inputs_at) = fields
                .len()
                .checked_sub(load_columns::input_columns(model) + after)
            else {
                return Err(row("too few columns".into()));
            };
            let tick: u64 = fields[0]
                .parse()
                .map_err(|_| row(format!("tick {:?} is not a whole number", fields[0])))?;
            if n == 0 {
                first_tick = tick;
                for (i, p) in first_pose.iter_mut().enumerate() {
                    *p = fields[2 + i].parse().map_err(|_| {
                        row(format!("chassis pose {:?} is not a number", fields[2 + i]))
                    })?;
                }
            } else if tick != first_tick + n as u64 {
                return Err(row(format!(
                    "tick {tick} does not follow tick {} (a record written with --record-every \
                     leaves ticks out and cannot be replayed)",
                    first_tick + n as u64 - 1
                )));
            }
            let mut inputs = Inputs::default();
            load_columns::parse_fields(
                model,
                &fields[inputs_at..fields.len() - after],
                &mut inputs,
            )
            .map_err(|e| row(e.to_string()))?;
            ticks.push(inputs);
        }
        if ticks.is_empty() {
            return Err(ReplayError::Empty { file: file.clone() });
        }
        Ok(Self {
            first_tick,
            first_pose,
            ticks,
        })
    }

    /// How the record's start differs from `start` (the state the replay will run from), when it
    /// does: a record replays bit for bit only from the start it was made from, so loads replayed
    /// onto another scenario (a flat-ground record onto a slope) give another run. `None` when the
    /// chassis starts at the same pose (to 1 µm and 1 µrad), or the record does not start at
    /// `start`'s tick.
    pub fn start_difference(&self, start: &Snapshot) -> Option<String> {
        if self.first_tick != start.tick {
            return None;
        }
        let [x, y, z, qw, qx, qy, qz] = self.first_pose;
        let (position, rotation) = (DVec3::new(x, y, z), DQuat::from_xyzw(qx, qy, qz, qw));
        let here = start.body_poses[0];
        let moved = (position - here.position).length();
        let turned = rotation.normalize().angle_between(here.rotation);
        (moved > 1e-6 || turned > 1e-6).then(|| {
            let tilt = |q: DQuat| (q * DVec3::Z).angle_between(DVec3::Z).to_degrees();
            format!(
                "it starts with the chassis at ({x:.4}, {y:.4}, {z:.4}) m, tilted {:.2}°; this \
                 scenario's start is ({:.4}, {:.4}, {:.4}) m, tilted {:.2}° ({:.1} mm and {:.3}° apart)",
                tilt(rotation.normalize()),
                here.position.x,
                here.position.y,
                here.position.z,
                tilt(here.rotation),
                1e3 * moved,
                turned.to_degrees()
            )
        })
    }

    /// Ticks recorded.
    pub fn len(&self) -> u64 {
        self.ticks.len() as u64
    }

    pub fn is_empty(&self) -> bool {
        self.ticks.is_empty()
    }
}

impl ForceSource for Replay {
    /// The recorded inputs of this tick; none before or after the record.
    fn apply(
        &mut self,
        model: &Model,
        time_s: f64,
        _last: &Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError> {
        let tick = (time_s / model.dt_s).round() as u64;
        if let Some(recorded) = tick
            .checked_sub(self.first_tick)
            .and_then(|i| self.ticks.get(i as usize))
        {
            *inputs = *recorded;
        }
        Ok(())
    }
}
