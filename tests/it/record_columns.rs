//! The record's columns come from one table (`runtime::columns`): the header, every row and the
//! column table in docs/architecture.md.

use std::sync::Arc;

use coresim::runtime::columns;
use coresim::runtime::{CsvRecorder, csv_header};

use crate::common;

#[test]
fn the_docs_column_table_is_the_tables_markdown() {
    let docs =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/architecture.md"))
            .unwrap();
    let table = columns::markdown();
    assert!(
        docs.contains(&table),
        "docs/architecture.md's record table differs from runtime::columns; it should read:\n{table}"
    );
}

/// Every row has the header's column count, for the six- and the four-wheel rover, with and without
/// loads, and each wheel's force columns hold that wheel's force.
#[test]
fn rows_have_the_headers_columns_and_the_named_values() {
    for file in [
        "rocky8_flat.ron",
        "rocky8_4wheel_flat.ron",
        "rocky8_sample_operation.ron",
    ] {
        let prepared = common::prepared(file);
        let model = Arc::new(prepared.model.clone());
        let header = csv_header(&model);
        let names: Vec<&str> = header.split(',').collect();
        let dir = common::scratch(&format!("record_columns_{file}"));
        let path = dir.join("r.csv");
        let mut rec = CsvRecorder::create(&path, model.clone()).unwrap();
        // A pull on the chassis fills a load slot; the rest stay empty fields.
        let state = common::run(&prepared, Some(common::chassis_pull(20.0)), 0.6, |_| {});
        let snapshot = &state.snapshot;
        assert!(
            !snapshot.inputs.as_slice().is_empty(),
            "{file}: a load is applied"
        );
        rec.write(snapshot).unwrap();
        rec.finish().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some(header.as_str()), "{file}");
        let row: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(row.len(), names.len(), "{file}: row and header widths");
        for (w, name) in model.layout.wheel_names.iter().enumerate() {
            let at = names
                .iter()
                .position(|n| *n == format!("{name}_fz_n"))
                .unwrap();
            let fz: f64 = row[at].parse().unwrap();
            assert_eq!(fz, snapshot.wheels[w].force.z, "{file}: {name}_fz_n");
        }
        let phase = names.last() == Some(&"phase");
        assert_eq!(phase, model.has_operation(), "{file}: the phase column");
    }
}
