//! The legend, drawn on the read-back image (top-left; images under 320×200 px get none): sim time, the
//! arrow colours, a force-scale reference bar (e.g. "50 N", its length measured at the focus depth) and the
//! frame's extra lines.
//! Text is rasterised with `ab_glyph` from the bundled DejaVu Sans; glyphs are cached on first use.

use std::collections::BTreeMap;
use std::fmt::Write;

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};

use super::camera::ViewCamera;
use super::{ArrowKind, Frame, Image};

use crate::font::DEJAVU_SANS as FONT;
/// Text height, px; line pitch, px; panel margin and padding, px.
const TEXT_PX: f32 = 14.0;
const LINE_PX: i32 = 18;
const MARGIN: i32 = 8;
const PAD: i32 = 6;
/// Width of the colour swatches in front of legend lines, px.
const SWATCH_PX: i32 = 22;
/// Panel opacity over the scene.
const PANEL_ALPHA: f32 = 0.6;
/// Smallest image that gets a legend, px: below this the panel would hide most of the scene.
const MIN_WIDTH: u32 = 320;
const MIN_HEIGHT: u32 = 200;
/// The reference bar is the 1-2-5 force whose drawn length is at least this many pixels.
const MIN_BAR_PX: f32 = 36.0;

/// A rasterised glyph: coverage bitmap and placement relative to the pen (baseline at the line top + ascent).
struct Glyph {
    advance: f32,
    left: i32,
    top: i32,
    width: usize,
    coverage: Vec<u8>,
}

/// What a legend line starts with.
#[derive(Clone, Copy)]
enum Lead {
    None,
    Swatch([u8; 3]),
    /// Two swatches side by side (a force's two components).
    Swatches([u8; 3], [u8; 3]),
    Bar(i32),
}

/// Legend drawer with its glyph cache and a re-used line buffer.
pub struct Overlay {
    font: FontRef<'static>,
    glyphs: BTreeMap<char, Glyph>,
    line: String,
}

fn srgb_bytes(c: [f32; 3]) -> [u8; 3] {
    c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// Smallest of 1, 2, 5 × 10^k newtons at or above `min_n`.
fn nice_force(min_n: f32) -> f32 {
    let decade = 10f32.powf(min_n.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|f| *f >= min_n * 0.999)
        .unwrap_or(10.0 * decade)
}

impl Overlay {
    pub fn new() -> Self {
        // The font is compiled in; a unit test proves it parses.
        let font = FontRef::try_from_slice(FONT).expect("bundled DejaVuSans.ttf is a valid font");
        Self {
            font,
            glyphs: BTreeMap::new(),
            line: String::new(),
        }
    }

    fn glyph(&mut self, c: char) -> &Glyph {
        let font = &self.font;
        self.glyphs.entry(c).or_insert_with(|| {
            let scaled = font.as_scaled(PxScale::from(TEXT_PX));
            let id = font.glyph_id(c);
            let g = id.with_scale_and_position(TEXT_PX, point(0.0, scaled.ascent()));
            let mut glyph = Glyph {
                advance: scaled.h_advance(id),
                left: 0,
                top: 0,
                width: 0,
                coverage: Vec::new(),
            };
            if let Some(outline) = font.outline_glyph(g) {
                let b = outline.px_bounds();
                let (w, h) = (b.width() as usize, b.height() as usize);
                glyph.left = b.min.x as i32;
                glyph.top = b.min.y as i32;
                glyph.width = w;
                glyph.coverage = vec![0; w * h];
                outline.draw(|x, y, c| {
                    if let Some(px) = glyph.coverage.get_mut(y as usize * w + x as usize) {
                        *px = (c.clamp(0.0, 1.0) * 255.0).round() as u8;
                    }
                });
            }
            glyph
        })
    }

    /// Width of `text` in pixels.
    pub(crate) fn text_width(&mut self, text: &str) -> i32 {
        text.chars()
            .map(|c| self.glyph(c).advance)
            .sum::<f32>()
            .ceil() as i32
    }

    /// Draws `text` in white with its top-left at (`x`, `y`).
    pub(crate) fn draw_text(&mut self, image: &mut Image, text: &str, x: i32, y: i32) {
        let mut pen = x as f32;
        for c in text.chars() {
            let (gx, gy) = (pen.round() as i32, y);
            let g = self.glyph(c);
            for (i, &cov) in g.coverage.iter().enumerate() {
                let (px, py) = (
                    gx + g.left + (i % g.width) as i32,
                    gy + g.top + (i / g.width) as i32,
                );
                blend(image, px, py, [255, 255, 255], cov as f32 / 255.0);
            }
            pen += g.advance;
        }
    }

    /// Draws one legend line: its lead (swatch or bar) then the text.
    fn draw_line(&mut self, image: &mut Image, lead: Lead, text: &str, row: i32) {
        let (x, y) = (MARGIN + PAD, MARGIN + PAD + row * LINE_PX);
        let text_x = match lead {
            Lead::None => x,
            Lead::Swatch(rgb) => {
                fill(image, x, y + 5, SWATCH_PX, 7, rgb, 1.0);
                x + SWATCH_PX + 6
            }
            Lead::Swatches(a, b) => {
                let half = SWATCH_PX / 2;
                fill(image, x, y + 5, half - 1, 7, a, 1.0);
                fill(image, x + half + 1, y + 5, half - 1, 7, b, 1.0);
                x + SWATCH_PX + 6
            }
            Lead::Bar(len) => {
                fill(image, x, y + 7, len, 3, [255, 255, 255], 1.0);
                fill(image, x, y + 3, 2, 11, [255, 255, 255], 1.0);
                fill(image, x + len - 2, y + 3, 2, 11, [255, 255, 255], 1.0);
                x + len + 6
            }
        };
        self.draw_text(image, text, text_x, y);
    }

    /// Width a legend line needs, px.
    fn line_width(&mut self, lead: Lead, text: &str) -> i32 {
        let lead_px = match lead {
            Lead::None => 0,
            Lead::Swatch(_) | Lead::Swatches(..) => SWATCH_PX + 6,
            Lead::Bar(len) => len + 6,
        };
        lead_px + self.text_width(text)
    }

    /// Draws the legend panel onto `image`.
    pub fn draw(&mut self, image: &mut Image, frame: &Frame, camera: &ViewCamera) {
        if image.width < MIN_WIDTH || image.height < MIN_HEIGHT {
            return;
        }
        let px_per_n =
            camera.pixels_per_metre_at(frame.focus).unwrap_or(0.0) * frame.force_scale_m_per_n;
        let bar = (px_per_n.is_finite() && px_per_n > 0.0).then(|| {
            let force = nice_force(MIN_BAR_PX / px_per_n);
            (
                force,
                (force * px_per_n).round().min(image.width as f32 / 2.0) as i32,
            )
        });
        // The rock's line only when the rock pushes on the tool in this frame.
        let on_rock = frame
            .arrows
            .iter()
            .any(|a| a.kind == ArrowKind::RockReaction);
        let legend = [
            (
                Lead::Swatches(
                    srgb_bytes(ArrowKind::GroundReaction.color()),
                    srgb_bytes(ArrowKind::GroundFriction.color()),
                ),
                "ground reaction: normal, friction",
                true,
            ),
            (
                Lead::Swatch(srgb_bytes(ArrowKind::Applied.color())),
                "applied force",
                true,
            ),
            (
                Lead::Swatch(srgb_bytes(ArrowKind::RockReaction.color())),
                "rock on tool",
                on_rock,
            ),
        ];
        let fixed = || {
            legend
                .iter()
                .filter(|l| l.2)
                .map(|&(lead, text, _)| (lead, text))
        };
        // Measure: the time line and the bar line are formatted into the re-used `line` buffer.
        let mut line = std::mem::take(&mut self.line);
        line.clear();
        let _ = write!(line, "t = {:.3} s", frame.time_s);
        let mut width = self.text_width(&line);
        for (lead, text) in fixed() {
            width = width.max(self.line_width(lead, text));
        }
        let bar_start = line.len();
        if let Some((force, len)) = bar {
            let _ = write!(line, "{force} N");
            width = width.max(self.line_width(Lead::Bar(len), &line[bar_start..]));
        }
        for text in &frame.overlay_lines {
            width = width.max(self.text_width(text));
        }
        let first_free = 1 + fixed().count() as i32;
        let rows = first_free + bar.is_some() as i32 + frame.overlay_lines.len() as i32;
        fill(
            image,
            MARGIN,
            MARGIN,
            width + 2 * PAD,
            rows * LINE_PX + 2 * PAD - 2,
            [0, 0, 0],
            PANEL_ALPHA,
        );
        self.draw_line(image, Lead::None, &line[..bar_start], 0);
        for (row, (lead, text)) in fixed().enumerate() {
            self.draw_line(image, lead, text, 1 + row as i32);
        }
        let mut row = first_free;
        if let Some((_, len)) = bar {
            self.draw_line(image, Lead::Bar(len), &line[bar_start..], row);
            row += 1;
        }
        for text in &frame.overlay_lines {
            self.draw_line(image, Lead::None, text, row);
            row += 1;
        }
        self.line = line;
    }
}

/// Blends `rgb` over the pixel at (`x`, `y`) with opacity `alpha`; ignores pixels outside the image.
fn blend(image: &mut Image, x: i32, y: i32, rgb: [u8; 3], alpha: f32) {
    if x < 0 || y < 0 || x >= image.width as i32 || y >= image.height as i32 || alpha <= 0.0 {
        return;
    }
    let i = (y as usize * image.width as usize + x as usize) * 4;
    for (k, c) in rgb.into_iter().enumerate() {
        let old = image.rgba[i + k] as f32;
        image.rgba[i + k] = (old + (c as f32 - old) * alpha).round() as u8;
    }
}

/// Blends a `w` × `h` rectangle with its top-left at (`x`, `y`).
pub(crate) fn fill(image: &mut Image, x: i32, y: i32, w: i32, h: i32, rgb: [u8; 3], alpha: f32) {
    for py in y..y + h {
        for px in x..x + w {
            blend(image, px, py, rgb, alpha);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bundled_font_parses_and_has_latin_glyphs() {
        let mut o = Overlay::new();
        assert!(o.text_width("ground reaction force") > 100);
        assert!(!o.glyph('N').coverage.is_empty());
    }

    #[test]
    fn reference_force_is_the_next_one_two_five_step() {
        assert_eq!(nice_force(37.0), 50.0);
        assert_eq!(nice_force(0.3), 0.5);
        assert_eq!(nice_force(100.0), 100.0);
        assert_eq!(nice_force(101.0), 200.0);
    }
}
