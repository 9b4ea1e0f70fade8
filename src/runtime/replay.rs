//! Replay: the inputs of a recorded run (`--record`), re-applied tick by tick, reproduce its record bit
//! for bit — whatever applied them: a script, the coring tool, a live device.

use std::io::BufRead;
use std::path::Path;

use super::force_source::ForceSource;
use super::load_columns;
use super::recorder::csv_header;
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
        Ok(Self { first_tick, ticks })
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
