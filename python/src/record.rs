//! A run's record, the CSV `coresim run --record` writes, read back as columns.

use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};

use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A fresh path for a run's CSV in the temporary folder.
pub fn scratch_csv() -> PathBuf {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    std::env::temp_dir().join(format!("coresim-py-{}-{n}.csv", std::process::id()))
}

/// A CSV record's columns: numbers as float64 arrays (an empty cell, an unused load slot, NaN;
/// `tick` as uint64), any other column (`load0_at`, `phase`) as a list of strings.
pub fn columns<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyDict>> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let mut cells: Vec<Vec<&str>> = vec![Vec::new(); header.len()];
    for line in lines {
        for (col, cell) in cells.iter_mut().zip(line.split(',')) {
            col.push(cell);
        }
    }
    let d = PyDict::new(py);
    for (name, col) in header.iter().zip(&cells) {
        if *name == "tick" {
            let ticks: Result<Vec<u64>, _> = col.iter().map(|c| c.parse()).collect();
            if let Ok(t) = ticks {
                d.set_item(name, numpy::PyArray1::from_vec(py, t))?;
                continue;
            }
        }
        let number = |c: &&str| {
            if c.is_empty() {
                Ok(f64::NAN)
            } else {
                c.parse()
            }
        };
        let numbers: Result<Vec<f64>, _> = col.iter().map(number).collect();
        match numbers {
            Ok(x) => d.set_item(name, numpy::PyArray1::from_vec(py, x))?,
            Err(_) => d.set_item(name, col)?,
        }
    }
    Ok(d)
}
