//! `--window-script FILE.ron`: timed input events replayed into the window, for deterministic headless
//! runs. Events are keyed to *frames*; in lockstep (the default) the physics takes exactly
//! `ticks_per_frame` ticks between two frames unless paused, so a scripted drag acts over the same ticks
//! on any machine.
//!
//! ```ron
//! WindowScript(
//!     size: (640, 480),            // window image, px
//!     camera: "side",              // as --camera
//!     ticks_per_frame: 40,         // lockstep: 25 frames per simulated second at 1 kHz
//!     events: [
//!         (frame: 5, event: Move(x: 300, y: 250)),
//!         (frame: 6, event: Press(Left)),
//!         (frame: 6, event: Glide(x: 340, y: 250, frames: 25)),  // one Move per frame, linear
//!         (frame: 31, event: Release(Left)),
//!         (frame: 40, event: Key("space")),                      // see controls::parse_key
//!     ],
//! )
//! ```
//! The window closes after the last event's frame (or at `Close`).

use std::path::Path;

use serde::Deserialize;

use super::controls::{Button, InputEvent, Modifiers, parse_key};
use crate::check::{Checker, FieldError};
use crate::number::shown;

/// One event as the file writes it.
#[derive(Clone, Debug, Deserialize)]
pub enum EventSpec {
    /// Pointer to pixel (x, y).
    Move {
        x: f64,
        y: f64,
    },
    /// Pointer from where it is to (x, y) in equal steps over `frames` frames (the last on (x, y)).
    Glide {
        x: f64,
        y: f64,
        frames: u64,
    },
    Press(Button),
    Release(Button),
    /// Scroll by this many lines.
    Wheel(f64),
    /// A key by name (`space`, `right`, `shift+right`, `r`, `f12`, …), pressed with just the modifiers
    /// its name gives (`Key("right")` steps one tick even under `Hold("shift")`); those held are
    /// restored after it.
    Key(String),
    /// Modifiers held from then on, until the next `Hold`: `Hold("shift")`, `Hold("ctrl")`,
    /// `Hold("none")` (a drag's constraint reads them).
    Hold(String),
    /// The window's close button.
    Close,
    /// Ask the window to take this size, px (the image keeps its size: the window shows part of it).
    Resize {
        width: u32,
        height: u32,
    },
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimedSpec {
    pub frame: u64,
    pub event: EventSpec,
}

fn default_ticks_per_frame() -> u64 {
    40
}

fn default_true() -> bool {
    true
}

/// The file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, rename = "WindowScript")]
pub struct ScriptSpec {
    /// Window image size, px (default: `--size`).
    #[serde(default)]
    pub size: Option<(u32, u32)>,
    /// Camera, as `--camera` (default: `--camera`).
    #[serde(default)]
    pub camera: Option<String>,
    /// Physics ticks between frames in lockstep.
    #[serde(default = "default_ticks_per_frame")]
    pub ticks_per_frame: u64,
    /// Step the physics in lockstep with the frames (deterministic); false: paced in real time, events
    /// at frames as they come (for measurements).
    #[serde(default = "default_true")]
    pub lockstep: bool,
    pub events: Vec<TimedSpec>,
}

/// A checked script: events sorted by frame (file order within a frame), glides expanded.
#[derive(Clone, Debug, PartialEq)]
pub struct WindowScript {
    pub size: Option<(u32, u32)>,
    pub camera: Option<String>,
    pub ticks_per_frame: u64,
    pub lockstep: bool,
    pub events: Vec<(u64, InputEvent)>,
    /// The frame after which the window closes.
    pub last_frame: u64,
}

/// A script that cannot be used: one that cannot be read or parsed (the file and why), or a bad value
/// (the file, the field and the value).
#[derive(Debug, thiserror::Error)]
pub enum ScriptError {
    #[error("{file}: {message}")]
    Read { file: String, message: String },
    #[error(transparent)]
    Invalid(#[from] FieldError),
}

impl WindowScript {
    pub fn load(path: &Path) -> Result<Self, ScriptError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ScriptError::Read {
            file: file.clone(),
            message: e.to_string(),
        })?;
        Self::parse(&text, &file)
    }

    /// Parses and checks `text`; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Self, ScriptError> {
        // Optional fields are written bare (`camera: "side"`), without `Some(...)`.
        let ron = ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
        let spec: ScriptSpec = ron.from_str(text).map_err(|e| ScriptError::Read {
            file: file.into(),
            message: e.to_string(),
        })?;
        let c = Checker::new(file);
        c.at_least("ticks_per_frame", spec.ticks_per_frame as f64, 1.0)?;
        if let Some((w, h)) = spec.size {
            let side = 1..=8192;
            let ok = side.contains(&w) && side.contains(&h);
            c.ensure(ok, "size", (w, h), "each side must be in 1..=8192")?;
        }
        let listed = c.at("events");
        let mut events = Vec::new();
        let mut pointer = (0.0, 0.0);
        // The modifiers `Hold` set, in frame order: a `Key` restores them after itself.
        let mut held = Modifiers::default();
        let mut order: Vec<(usize, &TimedSpec)> = spec.events.iter().enumerate().collect();
        order.sort_by_key(|(_, e)| e.frame);
        for (i, t) in order {
            let index = listed.index(i);
            let c = index.at("event");
            match &t.event {
                EventSpec::Move { x, y } => {
                    point(&c, "Move", *x, *y)?;
                    pointer = (*x, *y);
                    events.push((t.frame, InputEvent::PointerMoved { x: *x, y: *y }));
                }
                EventSpec::Glide { x, y, frames } => {
                    point(&c, "Glide", *x, *y)?;
                    c.at_least("Glide.frames", *frames as f64, 1.0)?;
                    let (x0, y0) = pointer;
                    for k in 1..=*frames {
                        let s = k as f64 / *frames as f64;
                        let p = InputEvent::PointerMoved {
                            x: x0 + (x - x0) * s,
                            y: y0 + (y - y0) * s,
                        };
                        events.push((t.frame + k - 1, p));
                    }
                    pointer = (*x, *y);
                }
                EventSpec::Press(b) => events.push((t.frame, InputEvent::Pressed(*b))),
                EventSpec::Release(b) => events.push((t.frame, InputEvent::Released(*b))),
                EventSpec::Wheel(lines) => {
                    c.finite("Wheel", *lines)?;
                    events.push((t.frame, InputEvent::Wheel(*lines)))
                }
                EventSpec::Key(name) => {
                    let (key, shift) = parse_key(name).ok_or_else(|| {
                        c.custom::<ScriptError>(
                            "Key",
                            format!("{name:?}"),
                            "unknown key (space, right, escape, f1, f12, one character; shift+ \
                             before any)",
                        )
                    })?;
                    // The key with the modifiers its name gives, then back to those held.
                    let with = Modifiers { shift, ctrl: false };
                    events.push((t.frame, InputEvent::Modifiers(with)));
                    events.push((t.frame, InputEvent::Key(key)));
                    events.push((t.frame, InputEvent::Modifiers(held)));
                }
                EventSpec::Hold(name) => {
                    let mods = match name.to_ascii_lowercase().as_str() {
                        "shift" => Modifiers {
                            shift: true,
                            ctrl: false,
                        },
                        "ctrl" => Modifiers {
                            shift: false,
                            ctrl: true,
                        },
                        "none" => Modifiers::default(),
                        _ => {
                            return Err(c.custom(
                                "Hold",
                                format!("{name:?}"),
                                "expected shift, ctrl or none",
                            ));
                        }
                    };
                    held = mods;
                    events.push((t.frame, InputEvent::Modifiers(mods)));
                }
                EventSpec::Close => events.push((t.frame, InputEvent::Close)),
                EventSpec::Resize { width, height } => {
                    c.ensure(
                        *width >= 1 && *height >= 1,
                        "Resize",
                        (width, height),
                        "each side must be >= 1",
                    )?;
                    let (width, height) = (*width, *height);
                    events.push((t.frame, InputEvent::Resize { width, height }));
                }
            }
        }
        events.sort_by_key(|(frame, _)| *frame);
        let last_frame = events.last().map_or(0, |(f, _)| *f);
        Ok(Self {
            size: spec.size,
            camera: spec.camera,
            ticks_per_frame: spec.ticks_per_frame,
            lockstep: spec.lockstep,
            events,
            last_frame,
        })
    }

    /// The events of frame `frame`, in order.
    pub fn events_at(&self, frame: u64) -> impl Iterator<Item = InputEvent> + '_ {
        let start = self.events.partition_point(|(f, _)| *f < frame);
        self.events[start..]
            .iter()
            .take_while(move |(f, _)| *f == frame)
            .map(|(_, e)| *e)
    }
}

/// A pointer position `(x, y)` of event `what` at `c`: both finite.
fn point(c: &Checker, what: &str, x: f64, y: f64) -> Result<(), FieldError> {
    if x.is_finite() && y.is_finite() {
        Ok(())
    } else {
        Err(c.custom(
            what,
            format!("(x: {}, y: {})", shown(x), shown(y)),
            "must be finite",
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::window::controls::Key;

    #[test]
    fn a_glide_moves_the_pointer_once_per_frame_to_its_end() {
        let s = WindowScript::parse(
            "(events: [(frame: 2, event: Move(x: 100, y: 50)), \
             (frame: 3, event: Glide(x: 140, y: 50, frames: 4)), (frame: 7, event: Key(\"space\"))])",
            "t.ron",
        )
        .unwrap();
        let moves: Vec<_> = (3..7).flat_map(|f| s.events_at(f)).collect();
        assert_eq!(moves.len(), 4);
        assert_eq!(moves[3], InputEvent::PointerMoved { x: 140.0, y: 50.0 });
        assert_eq!(moves[0], InputEvent::PointerMoved { x: 110.0, y: 50.0 });
        assert!(s.events_at(7).any(|e| e == InputEvent::Key(Key::Space)));
        assert_eq!((s.last_frame, s.ticks_per_frame, s.lockstep), (7, 40, true));
    }

    #[test]
    fn a_key_restores_the_held_modifiers_after_itself() {
        let s = WindowScript::parse(
            "(events: [(frame: 1, event: Hold(\"ctrl\")), (frame: 2, event: Key(\"shift+right\")), \
             (frame: 3, event: Hold(\"shift\")), (frame: 4, event: Key(\"right\")), \
             (frame: 5, event: Hold(\"none\")), (frame: 6, event: Key(\"r\"))])",
            "t.ron",
        )
        .unwrap();
        let (ctrl, shift, none) = (
            Modifiers {
                shift: false,
                ctrl: true,
            },
            Modifiers {
                shift: true,
                ctrl: false,
            },
            Modifiers::default(),
        );
        let at = |f: u64| s.events_at(f).collect::<Vec<_>>();
        // The key with its own modifiers, then those held again.
        assert_eq!(
            at(2),
            [
                InputEvent::Modifiers(shift),
                InputEvent::Key(Key::Right),
                InputEvent::Modifiers(ctrl)
            ]
        );
        assert_eq!(
            at(4),
            [
                InputEvent::Modifiers(none),
                InputEvent::Key(Key::Right),
                InputEvent::Modifiers(shift)
            ]
        );
        assert_eq!(at(6).last(), Some(&InputEvent::Modifiers(none)));
    }

    #[test]
    fn bad_scripts_name_the_file_the_field_and_the_value() {
        let e = WindowScript::parse("(events: [(frame: 1, event: Key(\"spce\"))])", "d.ron")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("d.ron") && e.contains("events[0].event") && e.contains("\"spce\""),
            "{e}"
        );
        let e = WindowScript::parse("(ticks_per_frame: 0, events: [])", "d.ron")
            .unwrap_err()
            .to_string();
        assert_eq!(e, "d.ron: field `ticks_per_frame` = 0: must be at least 1");
        let e = WindowScript::parse(
            "(events: [(frame: 1, event: Move(x: 1, y: 2)), (frame: 2, event: Glide(x: 1, y: inf, \
             frames: 2))])",
            "d.ron",
        )
        .unwrap_err()
        .to_string();
        assert_eq!(
            e,
            "d.ron: field `events[1].event.Glide` = (x: 1, y: inf): must be finite"
        );
        let e = WindowScript::parse("(evnts: [])", "d.ron")
            .unwrap_err()
            .to_string();
        assert!(e.contains("d.ron") && e.contains("evnts"), "{e}");
    }
}
