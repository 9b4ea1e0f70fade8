//! A `--set` path (`friction.static_mu`, `arm.links[2].length_m`) and the one text edit that gives its
//! field the value: the field's value replaced where the text has the field, otherwise `name: value`
//! inserted into the innermost struct the text has, with the missing structs around it created.

use std::fmt::Write;
use std::ops::Range;

use super::scan::{self, Group, ScanError};

/// One step of a path: a struct field or a list element.
#[derive(Clone, Debug, PartialEq)]
pub enum Segment {
    Field(String),
    Index(usize),
}

/// Parses `a.b[2].c`: fields are RON identifiers, indices whole numbers in brackets.
pub fn parse_path(path: &str) -> Result<Vec<Segment>, String> {
    let mut segments = Vec::new();
    let mut rest = path;
    while !rest.is_empty() {
        if let Some(after) = rest.strip_prefix('[') {
            let (index, tail) = after
                .split_once(']')
                .ok_or_else(|| format!("`[` without `]` in the path `{path}`"))?;
            let index = index.trim().parse().map_err(|_| {
                format!("`[{index}]` in the path `{path}`: an index is a whole number, e.g. [0]")
            })?;
            segments.push(Segment::Index(index));
            rest = tail;
        } else {
            if !segments.is_empty() {
                rest = rest.strip_prefix('.').ok_or_else(|| {
                    format!(
                        "the path `{path}`: expected `.` or `[` after `{}`",
                        show(&segments)
                    )
                })?;
            }
            let len = rest.find(['.', '[']).unwrap_or(rest.len());
            let name = &rest[..len];
            let ident = name.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
                && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
            if !ident {
                return Err(format!(
                    "the path `{path}`: `{name}` is not a field name (fields are separated by `.`)"
                ));
            }
            segments.push(Segment::Field(name.to_string()));
            rest = &rest[len..];
        }
    }
    match segments.first() {
        None => Err("empty path: expected PATH=VALUE, e.g. friction.static_mu=0.3".into()),
        Some(Segment::Index(_)) => Err(format!(
            "the path `{path}` starts with an index: the scenario is a struct, start with a field"
        )),
        Some(Segment::Field(_)) => Ok(segments),
    }
}

/// A path as written: `arm.links[2].length_m`.
pub fn show(path: &[Segment]) -> String {
    let mut out = String::new();
    for (i, segment) in path.iter().enumerate() {
        match segment {
            Segment::Field(name) if i == 0 => out.push_str(name),
            Segment::Field(name) => {
                let _ = write!(out, ".{name}");
            }
            Segment::Index(index) => {
                let _ = write!(out, "[{index}]");
            }
        }
    }
    out
}

/// A change of the text: `range` becomes `text`, of which `owned` (relative to `range.start`) is the
/// flag's: the value, or the inserted `name: value` with any structs created around it.
#[derive(Debug)]
pub struct Edit {
    pub range: Range<usize>,
    pub text: String,
    pub owned: Range<usize>,
    /// The first segment of the path the text did not have (the path's length when it had them all).
    pub created_from: usize,
}

fn scan_failed(text: &str, e: ScanError) -> String {
    let line = 1 + text[..e.at.min(text.len())].matches('\n').count();
    format!(
        "cannot edit the scenario's text: {} (line {line})",
        e.reason
    )
}

/// Plans the edit that gives `path` the value `value` in the scenario text `text`.
pub fn plan(text: &str, path: &[Segment], value: &str) -> Result<Edit, String> {
    let scanned = |e| scan_failed(text, e);
    let top = scan::top_value(text).map_err(scanned)?;
    let mut group = match scan::container(text, &top).map_err(scanned)? {
        Some(g) if is_struct(text, &g) => g,
        _ => return Err("the scenario is not a struct `Scenario(...)` or `(...)`".into()),
    };
    let mut k = 0;
    loop {
        let here = show(&path[..k]);
        let item = match &path[k] {
            Segment::Field(name) => {
                if !is_struct(text, &group) {
                    return Err(format!(
                        "`{here}` is a list, not a struct: name an element, e.g. `{here}[0]`"
                    ));
                }
                match group.items.iter().find(|i| i.key.as_deref() == Some(name)) {
                    Some(item) => item,
                    None => return insert(&group, path, k, value),
                }
            }
            Segment::Index(index) => {
                if is_struct(text, &group) {
                    return Err(format!(
                        "`{here}` is a struct, not a list: name a field, e.g. `{here}.name`"
                    ));
                }
                group.items.get(*index).ok_or_else(|| {
                    format!(
                        "`{here}` has {} elements in the file: [{index}] is past its end",
                        group.items.len()
                    )
                })?
            }
        };
        if k + 1 == path.len() {
            return Ok(Edit {
                range: item.value.clone(),
                text: value.to_string(),
                owned: 0..value.len(),
                created_from: path.len(),
            });
        }
        group = match scan::container(text, &item.value).map_err(scanned)? {
            Some(g) => g,
            None => {
                let here = show(&path[..=k]);
                return Err(format!(
                    "`{here}` is `{}` in the file, not a struct or a list: set it whole, \
                     e.g. `--set {here}=...`",
                    &text[item.value.clone()]
                ));
            }
        };
        k += 1;
    }
}

/// A struct: `()` or named fields (a list or tuple has bare values).
fn is_struct(text: &str, g: &Group) -> bool {
    g.bracket(text) == b'(' && g.items.iter().all(|i| i.key.is_some())
}

/// Inserts `path[k]: value` into `group`, with the fields after `path[k]` created as structs.
fn insert(group: &Group, path: &[Segment], k: usize, value: &str) -> Result<Edit, String> {
    let mut nested = value.to_string();
    for (j, segment) in path.iter().enumerate().skip(k).rev() {
        match segment {
            Segment::Field(name) if j == k => nested = format!("{name}: {nested}"),
            Segment::Field(name) => nested = format!("({name}: {nested})"),
            Segment::Index(index) => {
                let list = show(&path[..j]);
                return Err(format!(
                    "`{list}` is not in the file, so it has no element [{index}]: set the whole list, \
                     e.g. `--set {list}=[...]`"
                ));
            }
        }
    }
    let len = nested.len();
    let (at, text, owned) = match (group.items.last(), group.trailing_comma) {
        (None, _) => (group.open + 1, nested, 0..len),
        (Some(_), Some(comma)) => (comma + 1, format!(" {nested},"), 1..1 + len),
        (Some(last), None) => (last.value.end, format!(", {nested}"), 2..2 + len),
    };
    Ok(Edit {
        range: at..at,
        text,
        owned,
        created_from: k,
    })
}
