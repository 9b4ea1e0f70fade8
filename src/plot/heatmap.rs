//! A heatmap to PNG: one value per cell of a two-factor grid, coloured on a blue-to-yellow scale with
//! a colour bar, each cell labelled with its value (empty cells, where a point has no value, grey).

use std::path::Path;

use plotters::prelude::*;

use super::{PlotError, render, write_png};

/// Cells over `xs` × `ys` (the factors' levels, in order); `values[j][i]` is at (`xs[i]`, `ys[j]`).
#[derive(Clone, Debug)]
pub struct Heatmap {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// What the colour means, with its unit.
    pub value_label: String,
    pub xs: Vec<String>,
    pub ys: Vec<String>,
    pub values: Vec<Vec<Option<f64>>>,
    pub size: (u32, u32),
}

/// The colour scale: dark blue (low) through teal to yellow (high), at `t` in [0, 1].
fn colour(t: f64) -> RGBColor {
    const STOPS: [(f64, [f64; 3]); 3] = [
        (0.0, [38.0, 50.0, 140.0]),
        (0.5, [33.0, 150.0, 140.0]),
        (1.0, [250.0, 225.0, 40.0]),
    ];
    let t = t.clamp(0.0, 1.0);
    let k = if t <= 0.5 { 0 } else { 1 };
    let (t0, c0) = STOPS[k];
    let (t1, c1) = STOPS[k + 1];
    let u = (t - t0) / (t1 - t0);
    let mix = |i: usize| (c0[i] + (c1[i] - c0[i]) * u).round() as u8;
    RGBColor(mix(0), mix(1), mix(2))
}

impl Heatmap {
    /// Renders to an RGB8 buffer of `size.0 * size.1 * 3` bytes.
    pub fn render_rgb(&self) -> Result<Vec<u8>, PlotError> {
        let finite: Vec<f64> = self
            .values
            .iter()
            .flatten()
            .flatten()
            .copied()
            .filter(|v| v.is_finite())
            .collect();
        if finite.is_empty() || self.xs.is_empty() || self.ys.is_empty() {
            return Err(PlotError::Empty {
                title: self.title.clone(),
            });
        }
        let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let scale = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
        let (w, h) = self.size;
        render(&self.title, (w, h), |root| {
            let (main, bar) = root.split_horizontally(w - 150);
            let (nx, ny) = (self.xs.len(), self.ys.len());
            let mut chart = ChartBuilder::on(&main)
                .caption(&self.title, ("sans-serif", 22))
                .margin(12)
                .x_label_area_size(48)
                .y_label_area_size(72)
                .build_cartesian_2d(0.0..nx as f64, 0.0..ny as f64)
                .map_err(|e| e.to_string())?;
            let (xs, ys) = (&self.xs, &self.ys);
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .x_labels(nx * 2 + 1)
                .y_labels(ny * 2 + 1)
                .x_label_formatter(&|x| cell_label(xs, *x))
                .y_label_formatter(&|y| cell_label(ys, *y))
                .label_style(("sans-serif", 14))
                .draw()
                .map_err(|e| e.to_string())?;
            for (j, row) in self.values.iter().enumerate() {
                for (i, v) in row.iter().enumerate() {
                    let (x, y) = (i as f64, j as f64);
                    let fill = match v {
                        Some(v) if v.is_finite() => colour(scale(*v)),
                        _ => RGBColor(200, 200, 200),
                    };
                    chart
                        .draw_series([Rectangle::new([(x, y), (x + 1.0, y + 1.0)], fill.filled())])
                        .map_err(|e| e.to_string())?;
                    let text = v.map_or("—".to_string(), |v| format!("{v:.4}"));
                    let ink = if v.is_some_and(|v| scale(v) > 0.6) {
                        BLACK
                    } else {
                        WHITE
                    };
                    let style = ("sans-serif", 14).into_font().color(&ink).pos(
                        plotters::style::text_anchor::Pos::new(
                            plotters::style::text_anchor::HPos::Center,
                            plotters::style::text_anchor::VPos::Center,
                        ),
                    );
                    chart
                        .draw_series([Text::new(text, (x + 0.5, y + 0.5), style)])
                        .map_err(|e| e.to_string())?;
                }
            }
            let mut legend = ChartBuilder::on(&bar)
                .margin_top(48)
                .margin_bottom(60)
                .margin_left(8)
                .right_y_label_area_size(90)
                .build_cartesian_2d(0.0..1.0, lo..if hi > lo { hi } else { lo + 1.0 })
                .map_err(|e| e.to_string())?;
            legend
                .configure_mesh()
                .disable_mesh()
                .disable_x_axis()
                .y_desc(&self.value_label)
                .y_label_formatter(&|v| crate::number::shown(*v))
                .label_style(("sans-serif", 13))
                .draw()
                .map_err(|e| e.to_string())?;
            let steps = 64;
            let top = if hi > lo { hi } else { lo + 1.0 };
            legend
                .draw_series((0..steps).map(|k| {
                    let a = lo + (top - lo) * k as f64 / steps as f64;
                    let b = lo + (top - lo) * (k + 1) as f64 / steps as f64;
                    Rectangle::new([(0.0, a), (1.0, b)], colour(scale(a)).filled())
                }))
                .map_err(|e| e.to_string())?;
            Ok(())
        })
    }

    /// Renders and writes a PNG file.
    pub fn write_png(&self, path: &Path) -> Result<(), PlotError> {
        write_png(path, self.size, &self.render_rgb()?)
    }
}

/// The level under a cell's centre (an axis position k + 0.5), blank elsewhere.
fn cell_label(levels: &[String], at: f64) -> String {
    let k = at - 0.5;
    if (k - k.round()).abs() < 1e-6 && k >= 0.0 {
        levels.get(k.round() as usize).cloned().unwrap_or_default()
    } else {
        String::new()
    }
}
