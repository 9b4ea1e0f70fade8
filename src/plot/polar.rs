//! Polar plots to PNG: a radius (a force, N) against a direction seen from above, with the rover's
//! footprint and heading drawn at the centre (not to scale).

use std::path::Path;

use plotters::prelude::*;

use super::{PALETTE, PlotError, render, write_png};

/// Radius of the footprint drawing, as a share of the plot's outer radius.
const FOOTPRINT_SHARE: f64 = 0.22;

/// One named set of (angle, deg from +x counter-clockwise; radius) points.
#[derive(Clone, Debug)]
struct PolarSeries {
    name: String,
    points: Vec<(f64, f64)>,
    /// Drawn dashed and thin, over the solid curves (a reference that may coincide with them).
    dashed: bool,
}

/// The rover at the centre: wheel contacts and tool tip (x, y), m, and its heading, deg.
#[derive(Clone, Debug)]
struct Rover {
    wheels: Vec<(f64, f64)>,
    tool_tip: (f64, f64),
    heading_deg: f64,
}

/// A polar plot: curves (points joined around the circle where no direction between them is missing),
/// marker sets, and the rover at the centre.
#[derive(Clone, Debug)]
pub struct PolarPlot {
    title: String,
    radius_label: String,
    curves: Vec<PolarSeries>,
    markers: Vec<PolarSeries>,
    rover: Option<Rover>,
    size: (u32, u32),
}

impl PolarPlot {
    pub fn new(title: &str, radius_label: &str) -> Self {
        Self {
            title: title.into(),
            radius_label: radius_label.into(),
            curves: Vec::new(),
            markers: Vec::new(),
            rover: None,
            size: (820, 820),
        }
    }

    /// A curve through (angle deg, radius) points, in angle order.
    pub fn curve(mut self, name: &str, points: Vec<(f64, f64)>) -> Self {
        self.curves.push(PolarSeries {
            name: name.into(),
            points,
            dashed: false,
        });
        self
    }

    /// A curve drawn dashed and thin, on top of the solid ones.
    pub fn dashed_curve(mut self, name: &str, points: Vec<(f64, f64)>) -> Self {
        self.curves.push(PolarSeries {
            name: name.into(),
            points,
            dashed: true,
        });
        self
    }

    /// Points drawn as triangles, not joined (nothing is drawn for an empty set).
    pub fn markers(mut self, name: &str, points: Vec<(f64, f64)>) -> Self {
        self.markers.push(PolarSeries {
            name: name.into(),
            points,
            dashed: false,
        });
        self
    }

    /// The rover at the centre: wheel contact points and tool tip (x, y), m, and heading, deg.
    pub fn footprint(mut self, wheels: &[(f64, f64)], tool_tip: (f64, f64), heading: f64) -> Self {
        self.rover = Some(Rover {
            wheels: wheels.to_vec(),
            tool_tip,
            heading_deg: heading,
        });
        self
    }

    /// Renders to an RGB8 buffer of `size.0 * size.1 * 3` bytes.
    pub fn render_rgb(&self) -> Result<Vec<u8>, PlotError> {
        let outer = self
            .curves
            .iter()
            .chain(&self.markers)
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .filter(|r| r.is_finite())
            .fold(f64::NAN, f64::max);
        if outer.is_nan() || outer <= 0.0 {
            return Err(PlotError::Empty {
                title: self.title.clone(),
            });
        }
        let step = nice_step(outer / 4.0);
        let rings = (outer / step).ceil();
        let r_max = rings * step;
        let lim = 1.12 * r_max;
        let (w, h) = self.size;
        render(&self.title, (w, h), |root| {
            let mut chart = ChartBuilder::on(root)
                .caption(&self.title, ("sans-serif", 20))
                .margin(16)
                .build_cartesian_2d(-lim..lim, -lim..lim)
                .map_err(|e| e.to_string())?;
            let grey = RGBColor(170, 170, 170);
            let at = |deg: f64, r: f64| {
                let a = deg.to_radians();
                (r * a.cos(), r * a.sin())
            };
            for k in 1..=rings as u32 {
                let r = f64::from(k) * step;
                chart
                    .draw_series(LineSeries::new(
                        (0..=180).map(|i| at(2.0 * f64::from(i), r)),
                        grey.stroke_width(1),
                    ))
                    .map_err(|e| e.to_string())?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{r:.0}"),
                        at(75.0, r),
                        ("sans-serif", 13).into_font().color(&RGBColor(90, 90, 90)),
                    )))
                    .map_err(|e| e.to_string())?;
            }
            for k in 0..12 {
                let deg = 30.0 * f64::from(k);
                chart
                    .draw_series(LineSeries::new(
                        [(0.0, 0.0), at(deg, r_max)],
                        grey.stroke_width(1),
                    ))
                    .map_err(|e| e.to_string())?;
                let (x, y) = at(deg, 1.06 * r_max);
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{deg:.0}°"),
                        (x - 0.03 * r_max, y + 0.015 * r_max),
                        ("sans-serif", 14),
                    )))
                    .map_err(|e| e.to_string())?;
            }
            chart
                .draw_series(std::iter::once(Text::new(
                    self.radius_label.clone(),
                    (-1.1 * r_max, 1.08 * r_max),
                    ("sans-serif", 14),
                )))
                .map_err(|e| e.to_string())?;
            if let Some(rover) = &self.rover {
                draw_rover(&mut chart, rover, FOOTPRINT_SHARE * r_max)
                    .map_err(|e| e.to_string())?;
            }
            // Solid curves first, so the dashed references stay visible where they coincide.
            let mut order: Vec<usize> = (0..self.curves.len()).collect();
            order.sort_by_key(|&i| self.curves[i].dashed);
            for i in order {
                let s = &self.curves[i];
                let color = PALETTE[i % PALETTE.len()];
                let width = if s.dashed { 1 } else { 3 };
                let xy: Vec<(f64, f64)> = s.points.iter().map(|&(a, r)| at(a, r)).collect();
                for run in joined_runs(&s.points) {
                    let line = run.iter().map(|&j| xy[j]);
                    if s.dashed {
                        chart.draw_series(DashedLineSeries::new(
                            line,
                            7,
                            5,
                            color.stroke_width(width),
                        ))
                    } else {
                        chart.draw_series(LineSeries::new(line, color.stroke_width(width)))
                    }
                    .map_err(|e| e.to_string())?;
                }
                let dot = if s.dashed { 2 } else { 4 };
                chart
                    .draw_series(xy.iter().map(|&p| Circle::new(p, dot, color.filled())))
                    .map_err(|e| e.to_string())?
                    .label(s.name.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(width))
                    });
            }
            for (i, s) in self.markers.iter().enumerate() {
                if s.points.is_empty() {
                    continue;
                }
                let color = PALETTE[(self.curves.len() + i) % PALETTE.len()];
                chart
                    .draw_series(
                        s.points
                            .iter()
                            .map(|&(a, r)| TriangleMarker::new(at(a, r), 8, color.filled())),
                    )
                    .map_err(|e| e.to_string())?
                    .label(s.name.as_str())
                    .legend(move |(x, y)| TriangleMarker::new((x + 9, y), 7, color.filled()));
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::LowerRight)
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
        write_png(path, self.size, &self.render_rgb()?)
    }
}

/// The rover scaled so its farthest point sits at `radius`: wheels as squares, the tool tip as a cross,
/// the heading as an arrow.
fn draw_rover<DB: DrawingBackend>(
    chart: &mut ChartContext<
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    rover: &Rover,
    radius: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let ink = RGBColor(60, 60, 60);
    let reach = rover
        .wheels
        .iter()
        .chain(std::iter::once(&rover.tool_tip))
        .map(|&(x, y)| x.hypot(y))
        .fold(1e-9, f64::max);
    let k = radius / reach;
    let half = 0.06 * radius;
    chart.draw_series(rover.wheels.iter().map(|&(x, y)| {
        Rectangle::new(
            [(k * x - half, k * y - half), (k * x + half, k * y + half)],
            ink.filled(),
        )
    }))?;
    let tip = (k * rover.tool_tip.0, k * rover.tool_tip.1);
    chart.draw_series(std::iter::once(Cross::new(tip, 6, RED.stroke_width(2))))?;
    chart.draw_series(std::iter::once(Text::new(
        "tool tip",
        (tip.0 - 3.0 * half, tip.1 + 3.5 * half),
        ("sans-serif", 12),
    )))?;
    let a = rover.heading_deg.to_radians();
    let (ux, uy) = (a.cos(), a.sin());
    let end = (1.5 * radius * ux, 1.5 * radius * uy);
    let barb = |s: f64| {
        let b = a + s * 2.6;
        (
            end.0 + 0.25 * radius * b.cos(),
            end.1 + 0.25 * radius * b.sin(),
        )
    };
    chart.draw_series(std::iter::once(PathElement::new(
        vec![(0.0, 0.0), end],
        ink.stroke_width(2),
    )))?;
    chart.draw_series(std::iter::once(PathElement::new(
        vec![barb(1.0), end, barb(-1.0)],
        ink.stroke_width(2),
    )))?;
    chart.draw_series(std::iter::once(Text::new(
        "heading",
        (end.0 + 0.1 * radius, end.1 + 0.1 * radius),
        ("sans-serif", 12),
    )))?;
    chart.draw_series(std::iter::once(Text::new(
        "rover from above, not to scale",
        (-radius, -1.3 * radius),
        ("sans-serif", 12),
    )))?;
    Ok(())
}

/// Index runs of `points` (angle order) to join: neighbours at most 1.5 × the smallest angular gap
/// apart, around the circle, so a missing direction breaks the curve.
fn joined_runs(points: &[(f64, f64)]) -> Vec<Vec<usize>> {
    let n = points.len();
    if n < 2 {
        return Vec::new();
    }
    let gap = |i: usize| (points[(i + 1) % n].0 - points[i].0).rem_euclid(360.0);
    let smallest = (0..n).map(gap).fold(f64::INFINITY, f64::min);
    let joined = |i: usize| gap(i) <= 1.5 * smallest;
    // Start each run after a break; with no break, one closed run.
    let start = (0..n).find(|&i| !joined(i)).map_or(0, |i| (i + 1) % n);
    let mut runs = vec![vec![start]];
    for step in 0..n {
        let i = (start + step) % n;
        let next = (i + 1) % n;
        if joined(i) {
            runs.last_mut().expect("one run").push(next);
        } else if step + 1 < n {
            runs.push(vec![next]);
        }
    }
    runs.retain(|r| r.len() > 1);
    runs
}

/// 1, 2 or 5 times a power of ten, at least `x`.
fn nice_step(x: f64) -> f64 {
    let p = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&s| s >= x)
        .unwrap_or(10.0 * p)
}
