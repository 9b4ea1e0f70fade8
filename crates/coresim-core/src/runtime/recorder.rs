//! Writes every snapshot to CSV: one row per tick, nothing dropped. Numbers are printed in Rust's
//! shortest round-trip form, so two identical runs give byte-identical files.

use std::io::Write;
use std::path::Path;
use std::sync::Arc;

use crate::output::PartialFile;

use super::columns;
use crate::model::Model;
use crate::sim::snapshot::Snapshot;

/// The CSV header of `model`'s records (see [`super::columns`]).
pub fn csv_header(model: &Model) -> String {
    columns::header(model)
}

/// Appends snapshots to a CSV file, streamed to `PATH.partial` and renamed to `PATH` by
/// [`CsvRecorder::finish`] (see [`crate::output::partial`]).
pub struct CsvRecorder {
    out: PartialFile,
    model: Arc<Model>,
    /// The row being written, reused from row to row.
    row: String,
}

impl CsvRecorder {
    /// Creates (or truncates) `PATH.partial` and writes the header; `model` names the bodies loads act on.
    pub fn create(path: &Path, model: Arc<Model>) -> std::io::Result<Self> {
        let mut out = PartialFile::create(path)?;
        writeln!(out, "{}", csv_header(&model))?;
        Ok(Self {
            out,
            model,
            row: String::new(),
        })
    }

    /// The final path (the rows are in `PATH.partial` until [`CsvRecorder::finish`]).
    pub fn path(&self) -> &Path {
        self.out.target()
    }

    /// Writes one row.
    pub fn write(&mut self, s: &Snapshot) -> std::io::Result<()> {
        self.row.clear();
        columns::write_row(&self.model, s, &mut self.row);
        // Every field is written after a comma; the row starts without one.
        self.row.push('\n');
        self.out.write_all(&self.row.as_bytes()[1..])
    }

    /// Flushes buffered rows to disk and gives the file its final name.
    pub fn finish(self) -> std::io::Result<()> {
        self.out.finish()
    }
}
