//! A study's tables, from its description and records alone (so a merge of shards writes what the
//! whole run writes): `study.csv` (one row per point) and `study.json`. Its plots are drawn above the
//! core, by `coresim::plot::study`.

use std::io::Write;
use std::path::Path;

use super::StudyError;
use super::record::{Meta, Record, cell_text};

/// The table, one row per point.
pub const CSV_FILE: &str = "study.csv";
/// The records, with the study's name and fingerprint.
pub const JSON_FILE: &str = "study.json";

/// Writes the tables of a complete study into `out`.
pub fn write(out: &Path, meta: &Meta, records: &[Record]) -> Result<(), StudyError> {
    let csv = out.join(CSV_FILE);
    crate::output::write_atomic(&csv, |f| write_csv(f, meta, records)).map_err(|source| {
        StudyError::Io {
            path: csv.display().to_string(),
            source,
        }
    })?;
    #[derive(serde::Serialize)]
    struct Study<'a> {
        study: &'a str,
        fingerprint: &'a str,
        points: &'a [Record],
    }
    let json = Study {
        study: &meta.study,
        fingerprint: &meta.fingerprint,
        points: records,
    };
    let text = serde_json::to_string_pretty(&json).expect("serialises") + "\n";
    let json_path = out.join(JSON_FILE);
    crate::output::write_bytes(&json_path, text.as_bytes()).map_err(|source| StudyError::Io {
        path: json_path.display().to_string(),
        source,
    })
}

fn write_csv(f: &mut impl Write, meta: &Meta, records: &[Record]) -> std::io::Result<()> {
    let header: Vec<String> = std::iter::once("index".to_string())
        .chain(meta.factors.iter().map(|f| f.name.clone()))
        .chain(meta.columns.iter().cloned())
        .chain(std::iter::once("errors".to_string()))
        .collect();
    writeln!(
        f,
        "{}",
        header
            .iter()
            .map(|h| quoted(h))
            .collect::<Vec<_>>()
            .join(",")
    )?;
    for r in records {
        let cells: Vec<String> = std::iter::once(r.index.to_string())
            .chain(r.factors.0.iter().map(|(_, v)| cell_text(v)))
            .chain(
                meta.columns
                    .iter()
                    .map(|c| r.responses.get(c).map_or(String::new(), cell_text)),
            )
            .chain(std::iter::once(r.errors.join("; ")))
            .collect();
        writeln!(
            f,
            "{}",
            cells
                .iter()
                .map(|c| quoted(c))
                .collect::<Vec<_>>()
                .join(",")
        )?;
    }
    Ok(())
}

/// A CSV cell, quoted where it holds a comma, a quote or a line break.
fn quoted(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}
