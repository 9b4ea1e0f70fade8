//! A study's plots, from its description and records alone (so a merge of shards draws what the whole
//! run draws): a line plot of each numeric response against each numeric factor (one line per
//! combination of the other factors, or their mean where there are many), and for a two-factor grid a
//! heatmap of each numeric response. The tables beside them are written by the core
//! (`experiments::study::report`).

use std::path::{Path, PathBuf};

use serde_json::Value;

use super::{Heatmap, LinePlot, PlotError};
use crate::experiments::study::record::{Meta, Record, cell_text};

/// Line plots hold one line per combination of the other factors up to this many; past it, their
/// mean.
const MAX_LINES: usize = 6;

/// A name as part of a file name.
fn slug(s: &str) -> String {
    let raw: String = s
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    raw.split('_')
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("_")
}

fn number(v: Option<&Value>) -> Option<f64> {
    v.and_then(Value::as_f64).filter(|x| x.is_finite())
}

/// Draws the plots of a complete study into `out`; returns the files written.
pub fn write(out: &Path, meta: &Meta, records: &[Record]) -> Result<Vec<PathBuf>, PlotError> {
    let columns: Vec<&String> = meta
        .columns
        .iter()
        .filter(|c| !c.ends_with("_resolution_n"))
        .filter(|c| records.iter().any(|r| number(r.responses.get(c)).is_some()))
        .collect();
    let mut written = Vec::new();
    for (k, f) in meta.factors.iter().enumerate().filter(|(_, f)| f.numeric) {
        for &c in &columns {
            let Some(plot) = line_plot(meta, records, k, c) else {
                continue;
            };
            let path = out.join(format!("{}_vs_{}.png", slug(c), slug(&f.name)));
            plot.write_png(&path)?;
            written.push(path);
        }
    }
    if let [a, b] = meta.factors.as_slice()
        && a.numeric
        && b.numeric
        && !a.grid_levels.is_empty()
        && !b.grid_levels.is_empty()
    {
        for &c in &columns {
            let ny = b.grid_levels.len();
            let values = (0..ny)
                .map(|j| {
                    (0..a.grid_levels.len())
                        .map(|i| {
                            records
                                .get(i * ny + j)
                                .and_then(|r| number(r.responses.get(c)))
                        })
                        .collect()
                })
                .collect();
            let map = Heatmap {
                title: format!("{}: {c}", meta.study),
                x_label: a.name.clone(),
                y_label: b.name.clone(),
                value_label: c.clone(),
                xs: a.grid_levels.clone(),
                ys: b.grid_levels.clone(),
                values,
                size: (900, 620),
            };
            let path = out.join(format!("{}_map.png", slug(c)));
            map.write_png(&path)?;
            written.push(path);
        }
    }
    Ok(written)
}

/// The reference a response is read against, drawn across its line plots: the kerf clearance
/// (`runtime::HOLE_CLEARANCE_M`) for the slip left under the bit and for coring's drift.
fn reference_lines(column: &str) -> Vec<(f64, String)> {
    match column {
        "slip_distance_m" | "slip_peak_m" | "drift_peak_m" | "drift_rms_m" => vec![(
            crate::runtime::HOLE_CLEARANCE_M,
            format!(
                "kerf clearance {} mm: below it the bit keeps its hole",
                1e3 * crate::runtime::HOLE_CLEARANCE_M
            ),
        )],
        _ => Vec::new(),
    }
}

/// Response `column` against factor `k`: a line per combination of the other factors (their mean
/// past [`MAX_LINES`]); `None` when fewer than two values of the factor have a response.
fn line_plot(meta: &Meta, records: &[Record], k: usize, column: &str) -> Option<LinePlot> {
    let name = &meta.factors[k].name;
    let mut groups: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for r in records {
        let (Some(x), Some(y)) = (
            number(r.factors.0.get(k).map(|(_, v)| v)),
            number(r.responses.get(column)),
        ) else {
            continue;
        };
        let key: Vec<String> = r
            .factors
            .0
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != k)
            .map(|(_, (n, v))| format!("{n} = {}", cell_text(v)))
            .collect();
        let key = key.join(", ");
        match groups.iter_mut().find(|(g, _)| *g == key) {
            Some((_, pts)) => pts.push((x, y)),
            None => groups.push((key, vec![(x, y)])),
        }
    }
    let mut xs: Vec<f64> = groups
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.0))
        .collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    if xs.len() < 2 {
        return None;
    }
    let title = format!("{}: {column} against {name}", meta.study);
    let mut plot = LinePlot::new(&title, name, column);
    plot.h_lines = reference_lines(column);
    if groups.len() > MAX_LINES {
        let mean = xs
            .iter()
            .map(|&x| {
                let ys: Vec<f64> = groups
                    .iter()
                    .flat_map(|(_, p)| p.iter().filter(|q| q.0 == x).map(|q| q.1))
                    .collect();
                (x, ys.iter().sum::<f64>() / ys.len() as f64)
            })
            .collect();
        plot = plot.series(
            &format!(
                "mean over the other factors ({} combinations)",
                groups.len()
            ),
            mean,
        );
    } else {
        for (key, mut pts) in groups {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let label = if key.is_empty() {
                column.to_string()
            } else {
                key
            };
            plot = plot.series(&label, pts);
        }
    }
    Some(plot)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slip_and_drift_plots_mark_the_kerf_clearance_and_others_nothing() {
        for column in [
            "slip_distance_m",
            "slip_peak_m",
            "drift_peak_m",
            "drift_rms_m",
        ] {
            let lines = reference_lines(column);
            assert_eq!(lines.len(), 1, "{column}");
            assert_eq!(lines[0].0, 2.0e-3, "{column}");
            assert!(lines[0].1.contains("kerf clearance 2 mm"), "{}", lines[0].1);
        }
        assert!(reference_lines("slip_force_n").is_empty());
    }
}
