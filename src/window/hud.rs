//! The HUD, drawn on the window's image after the scene: per-wheel normal load and traction use
//! (|F_t| / limit, as bars), the applied loads, the drag, first break-away / slip / tip, simulated time
//! and pacing; the key list; and labels in the scene (wheel loads at the wheels, the drag force at the
//! grabbed point).

use std::fmt::Write;

use glam::Vec3;

use crate::render::Image;
use crate::render::camera::ViewCamera;
use crate::render::overlay::{Overlay, fill};
use crate::sim::snapshot::Snapshot;
use crate::sim::{Event, Events};

use super::controls::{KEYS, MOUSE_HELP};

/// Panel width, px; line pitch, px; margin, px; traction bar length, px.
const PANEL_W: i32 = 300;
const LINE: i32 = 18;
const MARGIN: i32 = 8;
const BAR_W: i32 = 110;

/// What the HUD shows besides the snapshot.
pub struct HudInfo<'a> {
    /// "running ×1.00", "PAUSED", "lockstep, 40 ticks/frame".
    pub mode: &'a str,
    /// Frame rate and pacing figures, if measured.
    pub pacing: Option<&'a str>,
    /// The drag line, e.g. "drag chassis 62.3 N (view plane)".
    pub drag: &'a str,
    pub events: &'a Events,
    /// The rover's wheel names, in wheel order.
    pub wheels: &'a [String],
}

/// Traction use of a wheel: |tangential force| / traction limit (0 when unloaded).
pub fn traction_use(w: &crate::sim::snapshot::WheelContact) -> f64 {
    if !w.in_contact || w.traction_limit_n <= 0.0 {
        return 0.0;
    }
    let tangential = w.force - w.normal * w.force.dot(w.normal);
    tangential.length() / w.traction_limit_n
}

/// Draws the HUD and the key list.
pub struct Hud {
    text: Overlay,
    line: String,
}

impl Default for Hud {
    fn default() -> Self {
        Self {
            text: Overlay::new(),
            line: String::new(),
        }
    }
}

fn event_text(out: &mut String, name: &str, e: &Option<Event>, dt_s: f64, wheels: &[String]) {
    match e {
        Some(e) => {
            let _ = write!(
                out,
                "{name}: t = {:.3} s, {}, |F| = {:.1} N",
                e.tick as f64 * dt_s,
                wheels[e.wheel],
                e.applied_force_n.length()
            );
        }
        None => {
            let _ = write!(out, "{name}: none");
        }
    }
}

impl Hud {
    fn text_line(&mut self, image: &mut Image, x: i32, row: i32, top: i32) {
        let line = std::mem::take(&mut self.line);
        self.text.draw_text(image, &line, x, top + row * LINE);
        self.line = line;
    }

    /// The HUD panel at the top right of `image`.
    pub fn draw(&mut self, image: &mut Image, snap: &Snapshot, dt_s: f64, info: &HudInfo) {
        let x0 = image.width as i32 - PANEL_W - MARGIN;
        if x0 < 0 || (image.height as i32) < 16 * LINE {
            return;
        }
        let rows = 9 + info.wheels.len() as i32 + info.pacing.is_some() as i32;
        fill(image, x0, MARGIN, PANEL_W, rows * LINE + 8, [0, 0, 0], 0.6);
        let (x, top) = (x0 + 6, MARGIN + 4);
        let mut row = 0;
        let next = |hud: &mut Self, image: &mut Image, row: &mut i32| {
            hud.text_line(image, x, *row, top);
            *row += 1;
        };
        self.line.clear();
        let _ = write!(self.line, "t = {:.3} s   tick {}", snap.time_s, snap.tick);
        next(self, image, &mut row);
        self.line.clear();
        self.line.push_str(info.mode);
        next(self, image, &mut row);
        if let Some(p) = info.pacing {
            self.line.clear();
            self.line.push_str(p);
            next(self, image, &mut row);
        }
        self.line.clear();
        self.line
            .push_str("wheel  load N   traction use |Ft|/limit");
        next(self, image, &mut row);
        for (name, w) in info.wheels.iter().zip(&snap.wheels) {
            let used = traction_use(w);
            self.line.clear();
            let _ = write!(self.line, "{name:<4} {:>6.1}", w.normal_n);
            let y = top + row * LINE;
            next(self, image, &mut row);
            let bx = x + 100;
            fill(image, bx, y + 3, BAR_W, LINE - 6, [90, 90, 90], 0.9);
            let len = (used.clamp(0.0, 1.0) * f64::from(BAR_W)).round() as i32;
            let color = if w.slipping {
                [230, 30, 30]
            } else if used > 0.8 {
                [240, 170, 20]
            } else {
                [60, 200, 90]
            };
            fill(image, bx, y + 3, len, LINE - 6, color, 1.0);
            self.line.clear();
            let _ = write!(self.line, "{:>4.0} %", 100.0 * used);
            self.text_line(image, bx + BAR_W + 8, row - 1, top);
        }
        let f = snap.applied_force_sum();
        self.line.clear();
        let _ = write!(
            self.line,
            "applied ΣF ({:.1}, {:.1}, {:.1}) N",
            f.x, f.y, f.z
        );
        next(self, image, &mut row);
        self.line.clear();
        self.line.push_str(info.drag);
        next(self, image, &mut row);
        for (name, e) in [
            ("first break-away", &info.events.breakaway),
            ("slip", &info.events.slip),
            ("tip", &info.events.tip),
        ] {
            self.line.clear();
            event_text(&mut self.line, name, e, dt_s, info.wheels);
            next(self, image, &mut row);
        }
        self.line.clear();
        self.line.push_str("F1: keys");
        next(self, image, &mut row);
    }

    /// The key list, centred.
    pub fn draw_help(&mut self, image: &mut Image) {
        let lines: Vec<&str> = KEYS
            .iter()
            .map(|k| k.3)
            .filter(|l| !l.is_empty())
            .chain(MOUSE_HELP)
            .collect();
        let h = lines.len() as i32 * LINE + 12;
        let w = 440.min(image.width as i32);
        let (x, y) = (
            (image.width as i32 - w) / 2,
            (image.height as i32 - h).max(0) / 2,
        );
        fill(image, x, y, w, h, [0, 0, 0], 0.75);
        for (i, l) in lines.iter().enumerate() {
            self.text
                .draw_text(image, l, x + 10, y + 6 + i as i32 * LINE);
        }
    }

    /// Labels in the scene: each loaded wheel's normal load at its contact, and `drag` (text, world
    /// point) at the grabbed point.
    pub fn draw_labels(
        &mut self,
        image: &mut Image,
        camera: &ViewCamera,
        snap: &Snapshot,
        wheels: &[String],
        drag: Option<(&str, Vec3)>,
    ) {
        for (name, w) in wheels.iter().zip(&snap.wheels) {
            if !w.in_contact {
                continue;
            }
            if let Some(p) = camera.project(w.point.as_vec3()) {
                self.line.clear();
                let _ = write!(self.line, "{name} {:.0} N", w.normal_n);
                self.label(image, p.x as i32 + 6, p.y as i32 + 4);
            }
        }
        if let Some((text, at)) = drag
            && let Some(p) = camera.project(at)
        {
            self.line.clear();
            self.line.push_str(text);
            self.label(image, p.x as i32 + 10, p.y as i32 - 22);
        }
    }

    fn label(&mut self, image: &mut Image, x: i32, y: i32) {
        let line = std::mem::take(&mut self.line);
        let w = self.text.text_width(&line);
        fill(image, x - 3, y - 1, w + 6, LINE, [0, 0, 0], 0.55);
        self.text.draw_text(image, &line, x, y);
        self.line = line;
    }
}
