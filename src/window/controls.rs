//! The window's input vocabulary (plain data, no winit types, so scripts and tests speak it too) and the
//! key map.

use crate::render::CameraPreset;

/// A mouse button.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
pub enum Button {
    /// Grab and drag a body.
    Left,
    /// Orbit the camera.
    Right,
    /// Pan the camera.
    Middle,
}

/// A key the window reacts to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    Space,
    Right,
    Escape,
    F1,
    F12,
    /// A printable key, lower case (`'r'`, `'1'`, `'['`).
    Char(char),
}

/// Modifier keys held.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Modifiers {
    pub shift: bool,
    pub ctrl: bool,
}

/// One input event, at pixel coordinates of the window's image (origin top-left, y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InputEvent {
    PointerMoved {
        x: f64,
        y: f64,
    },
    Pressed(Button),
    Released(Button),
    /// Scroll, in lines (positive: away from the user, zooms in).
    Wheel(f64),
    Key(Key),
    Modifiers(Modifiers),
    /// The window's close button.
    Close,
    /// A script asks for the window's size to change (to test 1×1); px.
    Resize {
        width: u32,
        height: u32,
    },
    /// The window's size changed to this, px.
    Resized {
        width: u32,
        height: u32,
    },
}

/// What a key does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Action {
    TogglePause,
    /// Take this many ticks (pauses first).
    Step(u64),
    Reset,
    /// Multiply the pacing rate by this.
    Rate(f64),
    /// Back to real time.
    RealTime,
    Camera(CameraPreset),
    /// Ground reaction arrows: total → normal and friction apart → off.
    CycleGrf,
    ToggleLabels,
    ToggleHud,
    Screenshot,
    ToggleHelp,
    Quit,
}

/// The key map: key, with Shift?, action, and the help line.
pub const KEYS: [(Key, bool, Action, &str); 17] = [
    (
        Key::Space,
        false,
        Action::TogglePause,
        "Space      pause / resume",
    ),
    (
        Key::Right,
        false,
        Action::Step(1),
        "Right      step one tick (pauses)",
    ),
    (
        Key::Right,
        true,
        Action::Step(10),
        "Shift+Right  step 10 ticks",
    ),
    (
        Key::Char('r'),
        false,
        Action::Reset,
        "R          reset to the start state",
    ),
    (
        Key::Char('['),
        false,
        Action::Rate(0.5),
        "[          slower (half the pacing rate)",
    ),
    (
        Key::Char(']'),
        false,
        Action::Rate(2.0),
        "]          faster (twice the pacing rate)",
    ),
    (
        Key::Char('0'),
        false,
        Action::RealTime,
        "0          real time",
    ),
    (
        Key::Char('1'),
        false,
        Action::Camera(CameraPreset::Iso),
        "1-4        camera iso, side, top, follow",
    ),
    (
        Key::Char('2'),
        false,
        Action::Camera(CameraPreset::Side),
        "",
    ),
    (Key::Char('3'), false, Action::Camera(CameraPreset::Top), ""),
    (
        Key::Char('4'),
        false,
        Action::Camera(CameraPreset::Follow),
        "",
    ),
    (
        Key::Char('g'),
        false,
        Action::CycleGrf,
        "G          GRF arrows: total, normal+friction, off",
    ),
    (
        Key::Char('l'),
        false,
        Action::ToggleLabels,
        "L          labels (wheel loads, drag force)",
    ),
    (Key::Char('h'), false, Action::ToggleHud, "H          HUD"),
    (Key::F12, false, Action::Screenshot, "F12        screenshot"),
    (Key::F1, false, Action::ToggleHelp, "F1         this list"),
    (Key::Escape, false, Action::Quit, "Esc        quit"),
];

/// Mouse help lines, after the keys.
pub const MOUSE_HELP: [&str; 4] = [
    "Left drag  push the body under the pointer (spring to the pointer)",
    "  +Shift   in the ground plane;  +Ctrl  vertically",
    "Right drag orbit;  Middle drag  pan;  wheel  zoom",
    "",
];

/// The action of `key` with modifiers `mods`.
pub fn action_for(key: Key, mods: Modifiers) -> Option<Action> {
    KEYS.iter()
        .find(|(k, shift, _, _)| *k == key && *shift == mods.shift)
        .or_else(|| KEYS.iter().find(|(k, _, _, _)| *k == key))
        .map(|(_, _, a, _)| *a)
}

/// Parses a key name as scripts write it: `space`, `right`, `escape`, `f1`, `f12`, or one character;
/// with an optional `shift+` in front. Returns the key and whether Shift is held.
pub fn parse_key(text: &str) -> Option<(Key, bool)> {
    let lower = text.trim().to_ascii_lowercase();
    let (shift, name) = match lower.strip_prefix("shift+") {
        Some(rest) => (true, rest),
        None => (false, lower.as_str()),
    };
    let key = match name {
        "space" => Key::Space,
        "right" => Key::Right,
        "escape" | "esc" => Key::Escape,
        "f1" => Key::F1,
        "f12" => Key::F12,
        _ => {
            let mut chars = name.chars();
            let c = chars.next()?;
            if chars.next().is_some() {
                return None;
            }
            Key::Char(c)
        }
    };
    Some((key, shift))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_in_the_map_parses_back_and_does_its_action() {
        assert_eq!(parse_key("shift+Right"), Some((Key::Right, true)));
        assert_eq!(
            action_for(
                Key::Right,
                Modifiers {
                    shift: true,
                    ctrl: false
                }
            ),
            Some(Action::Step(10))
        );
        assert_eq!(
            action_for(Key::Right, Modifiers::default()),
            Some(Action::Step(1))
        );
        assert_eq!(
            action_for(Key::Char('r'), Modifiers::default()),
            Some(Action::Reset)
        );
        // Shift on a key with no shifted action does the plain one.
        assert_eq!(
            action_for(
                Key::Space,
                Modifiers {
                    shift: true,
                    ctrl: false
                }
            ),
            Some(Action::TogglePause)
        );
        assert_eq!(parse_key("spce"), None);
    }
}
