//! Line plots to PNG, with a bundled font so no system fonts are needed.
//!
//! Every experiment that writes a plot goes through [`LinePlot`] (one x axis, one y axis, any number of
//! named series) or [`polar::PolarPlot`] (a force by direction). The image is rendered by `plotters` into
//! an RGB buffer and encoded with `png`.

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;

use crate::font::DEJAVU_SANS as FONT;

mod category_map;
mod heatmap;
pub use category_map::CategoryMap;
pub use heatmap::Heatmap;
pub mod polar;
pub mod study;

static REGISTER_FONT: Once = Once::new();

/// Makes the bundled font plotters' "sans-serif" (once).
fn register_font() {
    REGISTER_FONT.call_once(|| {
        // The font is bundled and known-good; a failure here is a build defect.
        plotters::style::register_font("sans-serif", FontStyle::Normal, FONT)
            .map_err(|_| ())
            .expect("bundled font parses");
    });
}

/// A plot's drawing area: a white RGB8 canvas.
type Canvas<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;

/// An RGB8 image of `size` pixels for the plot titled `title`: the bundled font registered, a white
/// canvas that `draw` paints (its errors, plotters' in words, become [`PlotError::Draw`]).
fn render(
    title: &str,
    size: (u32, u32),
    draw: impl FnOnce(&Canvas) -> Result<(), String>,
) -> Result<Vec<u8>, PlotError> {
    register_font();
    let (w, h) = size;
    let mut buf = vec![255u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE)
            .map_err(|e| e.to_string())
            .and_then(|()| draw(&root))
            .and_then(|()| root.present().map_err(|e| e.to_string()))
            .map_err(|message| PlotError::Draw {
                title: title.to_string(),
                message,
            })?;
    }
    Ok(buf)
}

/// Writes the RGB8 image `rgb` of `size` pixels as a PNG at `path`.
fn write_png(path: &Path, size: (u32, u32), rgb: &[u8]) -> Result<(), PlotError> {
    crate::image_io::write_rgb_png(path, size.0, size.1, rgb).map_err(|source| PlotError::Write {
        path: path.display().to_string(),
        source,
    })
}

/// Colours used for series, in order.
const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(23, 190, 207),
];

/// Series with more points than this are drawn with one-pixel lines.
const DENSE_POINTS: usize = 2000;

/// One named curve.
#[derive(Clone, Debug)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
}

/// A line plot: title, axis labels and series.
#[derive(Clone, Debug)]
pub struct LinePlot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Horizontal reference lines (value, label), drawn dashed-grey.
    pub h_lines: Vec<(f64, String)>,
    pub size: (u32, u32),
}

#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    #[error("plot `{title}` has no finite data points")]
    Empty { title: String },
    #[error("drawing plot `{title}`: {message}")]
    Draw { title: String, message: String },
    #[error("writing plot {path}: {source}")]
    Write {
        path: String,
        #[source]
        source: std::io::Error,
    },
}

impl LinePlot {
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            h_lines: Vec::new(),
            size: (900, 560),
        }
    }

    pub fn series(mut self, name: &str, points: Vec<(f64, f64)>) -> Self {
        self.series.push(Series {
            name: name.into(),
            points,
        });
        self
    }

    pub fn h_line(mut self, value: f64, label: &str) -> Self {
        self.h_lines.push((value, label.into()));
        self
    }

    /// Renders to an RGB8 buffer of `size.0 * size.1 * 3` bytes.
    pub fn render_rgb(&self) -> Result<Vec<u8>, PlotError> {
        let (x0, x1, y0, y1) = self.bounds()?;
        let (w, h) = self.size;
        render(&self.title, (w, h), |root| {
            let mut chart = ChartBuilder::on(root)
                .caption(&self.title, ("sans-serif", 22))
                .margin(12)
                .x_label_area_size(44)
                .y_label_area_size(64)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .label_style(("sans-serif", 14))
                .draw()
                .map_err(|e| e.to_string())?;
            for (value, label) in &self.h_lines {
                let grey = RGBColor(120, 120, 120);
                chart
                    .draw_series(DashedLineSeries::new(
                        vec![(x0, *value), (x1, *value)],
                        6,
                        4,
                        grey.stroke_width(1),
                    ))
                    .map_err(|e| e.to_string())?
                    .label(label.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], grey));
            }
            for (i, s) in self.series.iter().enumerate() {
                let color = PALETTE[i % PALETTE.len()];
                // plotters draws wide strokes as polygons, which throw stray slivers at the sharp spikes
                // of dense series (impacts): draw those one pixel wide.
                let width = if s.points.len() > DENSE_POINTS { 1 } else { 2 };
                chart
                    .draw_series(LineSeries::new(
                        s.points
                            .iter()
                            .copied()
                            .filter(|(x, y)| x.is_finite() && y.is_finite()),
                        color.stroke_width(width),
                    ))
                    .map_err(|e| e.to_string())?
                    .label(s.name.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                    });
            }
            if self.series.len() + self.h_lines.len() > 1 {
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .label_font(("sans-serif", 14))
                    .draw()
                    .map_err(|e| e.to_string())?;
            }
            Ok(())
        })
    }

    /// Renders and writes a PNG file.
    pub fn write_png(&self, path: &Path) -> Result<(), PlotError> {
        write_png(path, self.size, &self.render_rgb()?)
    }

    fn bounds(&self) -> Result<(f64, f64, f64, f64), PlotError> {
        let finite = self
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        let mut any = false;
        for &(x, y) in finite {
            any = true;
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if !any {
            return Err(PlotError::Empty {
                title: self.title.clone(),
            });
        }
        for (v, _) in &self.h_lines {
            y0 = y0.min(*v);
            y1 = y1.max(*v);
        }
        let pad = |lo: f64, hi: f64| {
            let span = (hi - lo).abs().max(1e-9);
            (lo - 0.05 * span, hi + 0.05 * span)
        };
        let (x0, x1) = if x1 > x0 { (x0, x1) } else { pad(x0, x1) };
        let (y0, y1) = pad(y0, y1);
        Ok((x0, x1, y0, y1))
    }
}
