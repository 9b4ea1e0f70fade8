//! A map of categories to PNG: each cell of an evenly spaced x–y grid filled with its category's
//! colour, a legend of the categories, and marked points; the axes are to scale (square cells).

use std::path::Path;

use plotters::prelude::*;

use super::{PlotError, render, write_png};

/// Cells centred on `xs` × `ys` (evenly spaced, in the axes' unit); `cells[j][i]`, at (`xs[i]`,
/// `ys[j]`), indexes `categories`.
#[derive(Clone, Debug)]
pub struct CategoryMap {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
    pub cells: Vec<Vec<usize>>,
    /// Name and RGB colour of each category, in legend order.
    pub categories: Vec<(String, [u8; 3])>,
    /// Points drawn as rings with a label: (x, y, label).
    pub marks: Vec<(f64, f64, String)>,
    /// Width, px; the height follows from the axes' spans.
    pub width: u32,
}

/// Pixels around the plot area (caption, labels, legend).
const FRAME_PX: (u32, u32) = (110, 120);

impl CategoryMap {
    /// The cell size along x and y (one level: the other axis's, or 1).
    fn steps(&self) -> (f64, f64) {
        let step =
            |v: &[f64]| (v.len() > 1).then(|| (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64);
        let (sx, sy) = (step(&self.xs), step(&self.ys));
        let either = sx.or(sy).unwrap_or(1.0);
        (sx.unwrap_or(either), sy.unwrap_or(either))
    }

    fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        let (sx, sy) = self.steps();
        let span = |v: &[f64], s: f64| (v[0] - 0.5 * s, v[v.len() - 1] + 0.5 * s);
        (span(&self.xs, sx), span(&self.ys, sy))
    }

    /// Image size, px: the plot area to the axes' aspect.
    pub fn size(&self) -> (u32, u32) {
        if self.xs.is_empty() || self.ys.is_empty() {
            return (self.width, self.width);
        }
        let ((x0, x1), (y0, y1)) = self.bounds();
        let inner = self.width.saturating_sub(FRAME_PX.0).max(100) as f64;
        let h = (inner * (y1 - y0) / (x1 - x0)).clamp(100.0, 2000.0);
        (self.width, h as u32 + FRAME_PX.1)
    }

    /// Renders to an RGB8 buffer of the [`size`](CategoryMap::size)'s `w * h * 3` bytes.
    pub fn render_rgb(&self) -> Result<Vec<u8>, PlotError> {
        if self.xs.is_empty() || self.ys.is_empty() {
            return Err(PlotError::Empty {
                title: self.title.clone(),
            });
        }
        let ((x0, x1), (y0, y1)) = self.bounds();
        let (sx, sy) = self.steps();
        let (w, h) = self.size();
        render(&self.title, (w, h), |root| {
            let mut chart = ChartBuilder::on(root)
                .caption(&self.title, ("sans-serif", 20))
                .margin(12)
                .x_label_area_size(44)
                .y_label_area_size(54)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .label_style(("sans-serif", 14))
                .draw()
                .map_err(|e| e.to_string())?;
            for (k, (name, [r, g, b])) in self.categories.iter().enumerate() {
                let fill = RGBColor(*r, *g, *b);
                let cells = self.cells.iter().enumerate().flat_map(|(j, row)| {
                    row.iter()
                        .enumerate()
                        .filter(move |(_, c)| **c == k)
                        .map(move |(i, _)| (self.xs[i], self.ys[j]))
                });
                chart
                    .draw_series(cells.map(|(x, y)| {
                        Rectangle::new(
                            [(x - 0.5 * sx, y - 0.5 * sy), (x + 0.5 * sx, y + 0.5 * sy)],
                            fill.filled(),
                        )
                    }))
                    .map_err(|e| e.to_string())?
                    .label(name.as_str())
                    .legend(move |(x, y)| {
                        Rectangle::new([(x, y - 6), (x + 14, y + 6)], fill.filled())
                    });
            }
            for (x, y, label) in &self.marks {
                chart
                    .draw_series([
                        Circle::new((*x, *y), 6, BLACK.stroke_width(2)),
                        Circle::new((*x, *y), 3, WHITE.filled()),
                    ])
                    .map_err(|e| e.to_string())?;
                chart
                    .draw_series([Text::new(
                        label.clone(),
                        (*x + 0.6 * sx, *y + 0.6 * sy),
                        ("sans-serif", 14).into_font().color(&BLACK),
                    )])
                    .map_err(|e| e.to_string())?;
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::LowerLeft)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .label_font(("sans-serif", 14))
                .draw()
                .map_err(|e| e.to_string())?;
            Ok(())
        })
    }

    /// Renders and writes a PNG file.
    pub fn write_png(&self, path: &Path) -> Result<(), PlotError> {
        write_png(path, self.size(), &self.render_rgb()?)
    }
}
