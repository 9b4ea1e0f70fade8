//! What a field's validator accepts: an interval, and the checks an interval cannot state (another
//! field's value, a computed quantity) in words.

use serde::Serialize;

/// One end of an interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Limit {
    pub value: f64,
    /// Whether `value` itself is accepted.
    pub inclusive: bool,
}

/// The values a field's validator accepts (every number must also be finite).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Bounds {
    pub min: Option<Limit>,
    pub max: Option<Limit>,
    /// Further checks, in words (empty: none).
    pub note: &'static str,
}

impl Bounds {
    /// No check beyond the value's type (and, for a number, being finite).
    pub const NONE: Bounds = Bounds {
        min: None,
        max: None,
        note: "",
    };

    /// `> 0`.
    pub const fn positive() -> Bounds {
        Bounds::above(0.0, false)
    }

    /// `>= 0`.
    pub const fn non_negative() -> Bounds {
        Bounds::above(0.0, true)
    }

    /// `[lo, hi]`.
    pub const fn within(lo: f64, hi: f64) -> Bounds {
        Bounds {
            min: Some(Limit {
                value: lo,
                inclusive: true,
            }),
            max: Some(Limit {
                value: hi,
                inclusive: true,
            }),
            note: "",
        }
    }

    /// `> lo` or `>= lo`.
    pub const fn above(lo: f64, inclusive: bool) -> Bounds {
        Bounds {
            min: Some(Limit {
                value: lo,
                inclusive,
            }),
            max: None,
            note: "",
        }
    }

    /// Only the checks in words.
    pub const fn note(note: &'static str) -> Bounds {
        Bounds {
            note,
            ..Bounds::NONE
        }
    }

    /// These bounds with an upper end `hi` (inclusive).
    pub const fn at_most(self, hi: f64) -> Bounds {
        Bounds {
            max: Some(Limit {
                value: hi,
                inclusive: true,
            }),
            ..self
        }
    }

    /// These bounds with the further checks `note`.
    pub const fn and(self, note: &'static str) -> Bounds {
        Bounds { note, ..self }
    }
}

impl std::fmt::Display for Bounds {
    /// `[0, 60]`, `(0, 10000]`, `> 0`, `>= 0`, `<= 30`, then the note after `; `.
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let n = crate::number::shown;
        let interval = match (self.min, self.max) {
            (Some(lo), Some(hi)) => format!(
                "{}{}, {}{}",
                if lo.inclusive { '[' } else { '(' },
                n(lo.value),
                n(hi.value),
                if hi.inclusive { ']' } else { ')' }
            ),
            (Some(lo), None) => {
                format!("{} {}", if lo.inclusive { ">=" } else { ">" }, n(lo.value))
            }
            (None, Some(hi)) => {
                format!("{} {}", if hi.inclusive { "<=" } else { "<" }, n(hi.value))
            }
            (None, None) => String::new(),
        };
        match (interval.is_empty(), self.note.is_empty()) {
            (false, false) => write!(f, "{interval}; {}", self.note),
            (true, _) => f.write_str(self.note),
            (false, true) => f.write_str(&interval),
        }
    }
}
