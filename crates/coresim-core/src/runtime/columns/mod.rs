//! The record's columns as one table: each field's name, unit and meaning beside the function that
//! writes it. The CSV header ([`header`]), every row ([`write_row`], used by `CsvRecorder`) and the
//! column table in `docs/architecture.md` ([`markdown`], checked by a test) all come from it, so they
//! cannot drift apart.
//!
//! A field's name may hold one item placeholder — `{w}` a wheel's name, `{j}` a joint's, `{i}` a load
//! or spring slot, `{k}` a coordinate of the generalised velocity — and one set of alternatives,
//! `{x,y,z}`, which is that many columns. Every vector is in the world frame. Numbers are Rust's
//! shortest round-trip form, so two identical runs give byte-identical files and parsing gives back
//! the same bits.

use std::fmt::Write as _;

use crate::math::DVec3;
use crate::model::Model;
use crate::sim::snapshot::Snapshot;
use crate::sim::{MAX_APPLIED, MAX_SPRINGS};

mod inputs;
mod state;
pub use inputs::{INPUTS, LOAD_FIELDS, OPERATION, SPRING_FIELDS};
pub use state::STATE;

/// What a group repeats over.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Each {
    /// Once per row.
    Once,
    /// Per wheel, in the model's order (`{w}`).
    Wheel,
    /// Per arm joint (`{j}`).
    ArmJoint,
    /// Per suspension joint, the joints before the arm (`{j}`).
    SuspensionJoint,
    /// Per joint, suspension then arm (`{j}`).
    Joint,
    /// Per applied-load slot, `0..MAX_APPLIED` (`{i}`).
    LoadSlot,
    /// Per coupling-spring slot, `0..MAX_SPRINGS` (`{i}`).
    SpringSlot,
    /// Per coordinate of the generalised velocity (`{k}`).
    Coordinate,
    /// Once, and only when the scenario has an `operation`.
    Operation,
}

/// One named field (one column, or one per alternative in its name).
#[derive(Debug)]
pub struct Field {
    pub name: &'static str,
    pub unit: &'static str,
    pub meaning: &'static str,
}

/// Fields written together by one function, repeated per item.
pub struct Group {
    pub each: Each,
    pub fields: &'static [Field],
    /// Writes item `i`'s fields, in `fields` order.
    pub(super) write: fn(&Model, &Snapshot, usize, &mut Row),
}

/// A row being written: every field is preceded by a comma (the recorder drops the first).
pub struct Row<'a>(pub(super) &'a mut String);

impl Row<'_> {
    pub(super) fn num(&mut self, x: f64) {
        let _ = write!(self.0, ",{x}");
    }
    pub(super) fn int(&mut self, x: u64) {
        let _ = write!(self.0, ",{x}");
    }
    pub(super) fn flag(&mut self, b: bool) {
        self.0.push_str(if b { ",1" } else { ",0" });
    }
    pub(super) fn vec(&mut self, v: DVec3) {
        let _ = write!(self.0, ",{},{},{}", v.x, v.y, v.z);
    }
    pub(super) fn text(&mut self, s: &str) {
        self.0.push(',');
        self.0.push_str(s);
    }
    pub(super) fn empty(&mut self, n: usize) {
        for _ in 0..n {
            self.0.push(',');
        }
    }
}

pub(super) const fn field(name: &'static str, unit: &'static str, meaning: &'static str) -> Field {
    Field {
        name,
        unit,
        meaning,
    }
}

/// The columns `fields` make for one item (a name with `{x,y,z}` makes three).
pub const fn width(fields: &[Field]) -> usize {
    let mut n = 0;
    let mut f = 0;
    while f < fields.len() {
        let name = fields[f].name.as_bytes();
        let (mut in_braces, mut commas, mut c) = (false, 0, 0);
        while c < name.len() {
            match name[c] {
                b'{' => in_braces = true,
                b'}' => in_braces = false,
                b',' if in_braces => commas += 1,
                _ => {}
            }
            c += 1;
        }
        n += commas + 1;
        f += 1;
    }
    n
}

/// Every group, in record order.
pub fn groups() -> impl Iterator<Item = &'static Group> {
    STATE.iter().chain(INPUTS).chain(OPERATION)
}

/// How many items `each` has in `model`.
fn count(model: &Model, each: Each) -> usize {
    let arm = model.layout.arm.first_dof;
    let joints = model.layout.joint_names.len();
    match each {
        Each::Once => 1,
        Each::Wheel => model.layout.wheel_names.len(),
        Each::ArmJoint => joints - arm,
        Each::SuspensionJoint => arm,
        Each::Joint => joints,
        Each::LoadSlot => MAX_APPLIED,
        Each::SpringSlot => MAX_SPRINGS,
        Each::Coordinate => model.tree.nv(),
        Each::Operation => usize::from(model.has_operation()),
    }
}

/// Item `i`'s name for `each`'s placeholder.
fn item(model: &Model, each: Each, i: usize) -> (&'static str, String) {
    let l = &model.layout;
    match each {
        Each::Once | Each::Operation => ("", String::new()),
        Each::Wheel => ("{w}", l.wheel_names[i].clone()),
        Each::ArmJoint => ("{j}", l.joint_names[l.arm.first_dof + i].clone()),
        Each::SuspensionJoint | Each::Joint => ("{j}", l.joint_names[i].clone()),
        Each::LoadSlot | Each::SpringSlot => ("{i}", i.to_string()),
        Each::Coordinate => ("{k}", i.to_string()),
    }
}

/// A field's column names: the placeholder replaced, then its alternatives expanded.
fn expand(name: &str, placeholder: &str, value: &str, out: &mut Vec<String>) {
    let name = if placeholder.is_empty() {
        name.to_string()
    } else {
        name.replace(placeholder, value)
    };
    match (name.find('{'), name.find('}')) {
        (Some(a), Some(b)) if a < b => {
            for alt in name[a + 1..b].split(',') {
                out.push(format!("{}{alt}{}", &name[..a], &name[b + 1..]));
            }
        }
        _ => out.push(name),
    }
}

/// The column names of `groups` for `model`.
pub fn names<'a>(model: &Model, groups: impl Iterator<Item = &'a Group>) -> Vec<String> {
    let mut out = Vec::new();
    for g in groups {
        for i in 0..count(model, g.each) {
            let (placeholder, value) = item(model, g.each, i);
            for f in g.fields {
                expand(f.name, placeholder, &value, &mut out);
            }
        }
    }
    out
}

/// The CSV header of `model`'s records: column names with units; wheel and joint columns are named
/// by the model's wheel and joint names.
pub fn header(model: &Model) -> String {
    names(model, groups()).join(",")
}

/// Appends one row's fields for `s`, each preceded by a comma (allocates nothing beyond `row`'s
/// growth).
pub fn write_row(model: &Model, s: &Snapshot, row: &mut String) {
    let mut r = Row(row);
    for g in groups() {
        for i in 0..count(model, g.each) {
            (g.write)(model, s, i, &mut r);
        }
    }
}

/// The table of the record's columns as Markdown, one row per field, for `docs/architecture.md`.
pub fn markdown() -> String {
    let mut out = String::from("| column | unit | meaning and sign |\n|---|---|---|\n");
    for g in groups() {
        for f in g.fields {
            let _ = writeln!(out, "| `{}` | {} | {} |", f.name, f.unit, f.meaning);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alternatives_expand_after_the_placeholder() {
        let mut out = Vec::new();
        expand("{w}_f{x,y,z}_n", "{w}", "lf", &mut out);
        expand("tick", "", "", &mut out);
        assert_eq!(out, ["lf_fx_n", "lf_fy_n", "lf_fz_n", "tick"]);
        assert_eq!((width(LOAD_FIELDS), width(SPRING_FIELDS)), (7, 9));
    }
}
