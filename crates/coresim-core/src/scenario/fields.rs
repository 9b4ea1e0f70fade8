//! Every scenario field a `--set` path (or a design study's factor) can name, with its unit, the
//! scenario's value, the bounds the validators enforce and one line of meaning (`coresim fields`).
//!
//! Units come from the field names' suffixes (`_kg`, `_n_per_m`, ...; see [`unit`]). Values are RON
//! that `--set PATH=VALUE` takes back unchanged. Lists are listed whole (`arm.links`,
//! `arm.joint_targets_deg`); `--set` takes an element path such as `arm.joint_targets_deg[1]` too,
//! writing out a list the file lacks with its value from here first. The fields inside an option or an enum variant (`tool.preload_n`,
//! `arm.controller.position_hz`) are listed when the scenario's text has that option or variant, since
//! `--set` descends into a wrapper only where the text has one.

mod arm;
mod bounds;
mod rover;
mod table;
mod tool;

pub use bounds::{Bounds, Limit};

use std::path::Path;

use serde::Serialize;

use super::Scenario;
use super::set::SetError;

/// One field a `--set` path names.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Field {
    /// The path, as `--set` takes it: `friction.static_mu`.
    pub path: String,
    /// The unit, from the name's suffix: `N/m`, `1` for a dimensionless number, empty for none (a
    /// count, a flag, a name, a structure).
    pub unit: &'static str,
    /// The scenario's value, as RON `--set` accepts.
    pub value: String,
    /// What the validators accept.
    pub bounds: Bounds,
    /// One line of meaning.
    pub meaning: &'static str,
}

/// The fields of the scenario file at `path` (the defaults, Rocky 8, without one), with the `--set`
/// flags `sets` applied as `scenario::set::load_with` applies them.
pub fn of(path: Option<&Path>, sets: &[String]) -> Result<Vec<Field>, SetError> {
    let (s, text) = match path {
        Some(path) => (
            super::set::load_with(path, sets)?,
            super::set::apply(&super::read_text(path)?, sets)?,
        ),
        None => {
            let text = super::set::apply(DEFAULTS, sets)?;
            (super::parse(&text, "the defaults")?, text)
        }
    };
    Ok(list(&s, &text))
}

/// The text of a scenario that takes every default.
pub const DEFAULTS: &str = "Scenario()";

/// The fields of scenario `s`, whose text (after any `--set`) is `text`; [`DEFAULTS`] for the defaults.
pub fn list(s: &Scenario, text: &str) -> Vec<Field> {
    let mut rows = Rows {
        text,
        prefix: String::new(),
        out: Vec::new(),
    };
    table::scenario(&mut rows, s);
    rows.out
}

/// The unit a field's name states by its suffix; `1` for a name without one whose meaning says it is
/// dimensionless; empty otherwise.
pub fn unit(name: &str, meaning: &str) -> &'static str {
    const SUFFIXES: &[(&str, &str)] = &[
        ("_nm_s_per_rad", "N·m·s/rad"),
        ("_nms_per_rad", "N·m·s/rad"),
        ("_nm_per_rad", "N·m/rad"),
        ("_n_s_per_m", "N·s/m"),
        ("_ns_per_m", "N·s/m"),
        ("_n_per_m", "N/m"),
        ("_m_per_s", "m/s"),
        ("_kg_m2", "kg·m²"),
        ("_radps", "rad/s"),
        ("_rad", "rad"),
        ("_mps2", "m/s²"),
        ("_deg", "°"),
        ("_hz", "Hz"),
        ("_kg", "kg"),
        ("_nm", "N·m"),
        ("_n", "N"),
        ("_m", "m"),
        ("_s", "s"),
        ("_w", "W"),
        ("rpm", "rev/min"),
        ("_mu", "1"),
        ("_ratio", "1"),
        ("_coefficient", "1"),
        ("_restitution", "1"),
    ];
    match SUFFIXES.iter().find(|(suffix, _)| name.ends_with(suffix)) {
        Some((_, unit)) => unit,
        None if meaning.contains("dimensionless") => "1",
        None => "",
    }
}

/// The rows being listed, and the path of the struct being walked.
struct Rows<'a> {
    text: &'a str,
    prefix: String,
    out: Vec<Field>,
}

impl Rows<'_> {
    fn path(&self, name: &str) -> String {
        if self.prefix.is_empty() {
            name.to_string()
        } else {
            format!("{}.{name}", self.prefix)
        }
    }

    /// A field whose value is rendered as RON from the scenario.
    fn value<T: Serialize + ?Sized>(
        &mut self,
        name: &str,
        value: &T,
        bounds: Bounds,
        meaning: &'static str,
    ) {
        self.row(name, ron(value), bounds, meaning);
    }

    /// A field whose value is the scenario text's (for values that have no RON writer), or `default`
    /// when the text leaves it out.
    fn text(&mut self, name: &str, default: &str, meaning: &'static str) {
        let value = self.in_text(name).unwrap_or(default).to_string();
        self.row(name, one_line(&value), Bounds::NONE, meaning);
    }

    fn row(&mut self, name: &str, value: String, bounds: Bounds, meaning: &'static str) {
        self.out.push(Field {
            path: self.path(name),
            unit: unit(name, meaning),
            value,
            bounds,
            meaning,
        });
    }

    /// The text of field `name` of the struct being walked, if the scenario's text has it.
    fn in_text(&self, name: &str) -> Option<&str> {
        super::set::value_text(self.text, &self.path(name))
    }

    /// Walks the struct in field `name` with `walk`.
    fn within(&mut self, name: &str, walk: impl FnOnce(&mut Self)) {
        let outer = std::mem::take(&mut self.prefix);
        self.prefix = if outer.is_empty() {
            name.to_string()
        } else {
            format!("{outer}.{name}")
        };
        walk(self);
        self.prefix = outer;
    }
}

/// `value` as compact RON.
fn ron<T: Serialize + ?Sized>(value: &T) -> String {
    ron::to_string(value).expect("scenario values are plain data")
}

/// A value's text on one line (runs of white space made one space), unless a `//` comment in it needs
/// its line end.
fn one_line(text: &str) -> String {
    if text.contains("//") {
        return text.to_string();
    }
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}
