//! `--set PATH=VALUE`: a field of a scenario set from the command line, as if the file said so. The
//! scenario's *text* is edited (RON's dynamic values lose enum variant and struct names, so the text
//! is never re-serialised): the field's value is replaced where the file has the field, otherwise the
//! field is inserted into the innermost struct the file has, with the structs it lacks around it
//! created (`arm.mount_m` in a file whose `arm` lacks it becomes `arm: (..., mount_m: VALUE)`). Paths
//! descend through wrappers (`Some((..))`, `Osc((..))`, `RotaryFriction((..))`) and index lists
//! (`arm.links[2].length_m`, `arm.joint_targets_deg[1]`). The edited text is then read exactly as a
//! file is, and an error that the edit caused names the flag.

mod edit;
mod scan;
#[cfg(test)]
mod tests;

use std::ops::Range;
use std::path::Path;

use super::{Scenario, ScenarioError};
use crate::check::FieldError;
use edit::{Segment, show};

/// A `--set` refused, or the scenario it edits.
#[derive(Debug, thiserror::Error)]
pub enum SetError {
    /// The flag cannot be applied, or the scenario refuses what it sets.
    #[error("--set {flag}: {reason}")]
    Flag { flag: String, reason: String },
    /// The scenario itself (not one of the flags) could not be read.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
}

/// One `--set`, as given and as a path.
struct Flag {
    given: String,
    path: Vec<Segment>,
    /// The first segment of `path` that the file did not have.
    created_from: usize,
}

/// The text after every `--set`, and which flag wrote which bytes of it.
struct Edited {
    text: String,
    flags: Vec<Flag>,
    /// Spans of `text` and the flag (its index) that wrote each; a later flag's span may lie inside an
    /// earlier one's.
    owned: Vec<(Range<usize>, usize)>,
}

/// Applies the `--set PATH=VALUE` flags `sets`, in order, to the scenario text `text`; returns the
/// edited text (still to be parsed and validated as any file is).
pub fn apply(text: &str, sets: &[String]) -> Result<String, SetError> {
    Ok(edit(text, sets)?.text)
}

/// Reads the scenario file at `path` as [`super::load`] does, with the `--set` flags `sets` applied
/// to its text first. The file's own errors are reported as they are; errors the flags cause — a
/// value that does not parse, an unknown field (with the nearest field name), a value the model or
/// run script refuses — name the flag.
pub fn load_with(path: &Path, sets: &[String]) -> Result<Scenario, SetError> {
    from_text_with(&super::read_text(path)?, path, sets)
}

/// [`load_with`] for a scenario whose text `text` was already read from `path` (a study reads its base
/// scenario once and edits it per point).
pub fn from_text_with(text: &str, path: &Path, sets: &[String]) -> Result<Scenario, SetError> {
    if sets.is_empty() {
        return Ok(super::load_text(text, path)?);
    }
    let file = path.display().to_string();
    super::parse(text, &file)?;
    let edited = edit(text, sets)?;
    let mut s = super::parse(&edited.text, &file).map_err(|e| edited.blame(e, &file))?;
    s.base_dir = path.parent().map(Path::to_path_buf);
    super::read_rover(&mut s, &file).map_err(|e| edited.blame(e, &file))?;
    // Validate now, so a value the model refuses names its flag; errors no flag caused are left to
    // the command, which reports them as it would without `--set`.
    let validated = crate::model::compile(&s, &file)
        .and_then(|model| crate::runtime::RunScript::compile(&s, &model, &file));
    match validated.map_err(|e| edited.blame(e, &file)) {
        Err(e @ SetError::Flag { .. }) => Err(e),
        _ => Ok(s),
    }
}

/// The text of the value `path` (`tool`, `arm.controller`) has in the scenario text `text`, if the
/// text has the field (a field left to its default is not in the text).
pub fn value_text<'t>(text: &'t str, path: &str) -> Option<&'t str> {
    let path = edit::parse_path(path).ok()?;
    let found = edit::plan(text, &path, "").ok()?;
    (found.created_from == path.len()).then(|| &text[found.range])
}

fn edit(text: &str, sets: &[String]) -> Result<Edited, SetError> {
    let mut edited = Edited {
        text: text.to_string(),
        flags: Vec::with_capacity(sets.len()),
        owned: Vec::new(),
    };
    for (n, given) in sets.iter().enumerate() {
        let refuse = |reason: String| SetError::Flag {
            flag: given.clone(),
            reason,
        };
        let (path, value) = given.split_once('=').ok_or_else(|| {
            refuse("expected PATH=VALUE, e.g. --set friction.static_mu=0.3".into())
        })?;
        let path = edit::parse_path(path.trim()).map_err(&refuse)?;
        let value = value.trim();
        scan::single_value(value)
            .map_err(|e| refuse(format!("the value is not one RON value: {}", e.reason)))?;
        let change = match edit::plan(&edited.text, &path, value) {
            Ok(change) => change,
            // An element of a list the file does not have: the list is written out with the
            // scenario's value first (`arm.mount_m[0]` in a file without `arm.mount_m`).
            Err(reason) => match whole_list(&edited.text, &path) {
                Some((list, whole)) => {
                    let change = edit::plan(&edited.text, &list, &whole).map_err(&refuse)?;
                    edited.commit(change, n);
                    edit::plan(&edited.text, &path, value).map_err(&refuse)?
                }
                None => return Err(refuse(reason)),
            },
        };
        let created_from = change.created_from;
        edited.commit(change, n);
        edited.flags.push(Flag {
            given: given.clone(),
            path,
            created_from,
        });
    }
    Ok(edited)
}

/// For a path through an element of a list the scenario text `text` does not have, the list's path
/// and its value (the default, as `coresim fields` prints it); `None` otherwise.
fn whole_list(text: &str, path: &[Segment]) -> Option<(Vec<Segment>, String)> {
    let j = path.iter().position(|s| matches!(s, Segment::Index(_)))?;
    let list = &path[..j];
    if edit::plan(text, list, "").is_ok_and(|found| found.created_from == list.len()) {
        return None; // the file has the list: the element is out of range, an error of its own
    }
    let scenario = super::parse(text, "").ok()?;
    let name = show(list);
    let field = super::fields::list(&scenario, text)
        .into_iter()
        .find(|f| f.path == name)?;
    Some((list.to_vec(), field.value))
}

impl Edited {
    /// Applies `change`, written by flag `n`, keeping the other flags' spans on their bytes.
    fn commit(&mut self, change: edit::Edit, n: usize) {
        let Range { start, end } = change.range.clone();
        let delta = change.text.len() as isize - (end - start) as isize;
        let shift = |at: usize| (at as isize + delta) as usize;
        self.owned.retain_mut(|(span, _)| {
            if start < end && start <= span.start && span.end <= end {
                return false; // overwritten by this flag
            }
            // A span before the change stays; one after it moves; one around it grows or shrinks.
            if span.end > start {
                if span.start >= end {
                    span.start = shift(span.start);
                }
                span.end = shift(span.end);
            }
            true
        });
        self.text.replace_range(start..end, &change.text);
        self.owned
            .push((start + change.owned.start..start + change.owned.end, n));
    }
}

impl Edited {
    /// `e` naming the flag that caused it: in the scenario `file` (not a rover file it names), a syntax
    /// error inside a flag's bytes or an invalid field on (or inside, or around) a flag's path; any
    /// other error as it is.
    fn blame(&self, e: ScenarioError, file: &str) -> SetError {
        let flagged = match &e {
            ScenarioError::Syntax {
                file: from,
                line,
                column,
                message,
            } if from == file => self
                .owner(offset(&self.text, *line, *column))
                .map(|flag| (flag, self.syntax_reason(flag, message))),
            ScenarioError::Invalid(FieldError {
                file: from,
                field,
                value,
                reason,
            }) if from == file => self
                .flags
                .iter()
                .rev()
                .find(|f| related(field, &show(&f.path)))
                .map(|flag| (flag, format!("field `{field}` = {value}: {reason}"))),
            _ => None,
        };
        match flagged {
            Some((flag, reason)) => SetError::Flag {
                flag: flag.given.clone(),
                reason,
            },
            None => SetError::Scenario(e),
        }
    }

    /// The flag that wrote the byte at `at`, or the token after it (RON may point at the whitespace
    /// before a value): the innermost span holding it, ends included (RON reports a missing field
    /// at the closing bracket).
    fn owner(&self, at: usize) -> Option<&Flag> {
        let next = scan::skip_trivia(&self.text, at).unwrap_or(at);
        let holds = |span: &Range<usize>, at: usize| span.start <= at && at <= span.end;
        self.owned
            .iter()
            .filter(|(span, _)| holds(span, at) || holds(span, next))
            .min_by_key(|(span, _)| span.len())
            .map(|(_, n)| &self.flags[*n])
    }

    fn syntax_reason(&self, flag: &Flag, message: &str) -> String {
        let Some((found, expected)) = unknown_field(message) else {
            let mut reason = format!("field `{}`: {message}", show(&flag.path));
            if flag.created_from + 1 < flag.path.len() {
                let created = show(&flag.path[..=flag.created_from]);
                reason.push_str(&format!(
                    " (`{created}` is not in the file, so it was written as a struct: if it is an \
                     option or an enum, set it whole, e.g. `--set {created}=Some(..)`)"
                ));
            }
            return reason;
        };
        let created = flag.path.iter().enumerate().skip(flag.created_from);
        let at = created
            .filter_map(|(j, s)| matches!(s, Segment::Field(f) if *f == found).then_some(j))
            .next();
        let (unknown, parent) = match at {
            Some(j) => (show(&flag.path[..=j]), show(&flag.path[..j])),
            None => (
                format!("{found}` in the value `{}", show(&flag.path)),
                String::new(),
            ),
        };
        let within = |name: &str| match (at, parent.is_empty()) {
            (Some(_), false) => format!("`{parent}.{name}`"),
            _ => format!("`{name}`"),
        };
        match nearest(&found, &expected) {
            Some(near) => format!("no field `{unknown}`; did you mean {}?", within(near)),
            None if expected.is_empty() => format!("no field `{unknown}`"),
            None => format!(
                "no field `{unknown}`; the fields there are {}",
                expected
                    .iter()
                    .map(|n| within(n))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    }
}

/// Whether an invalid field and a flag's path are the same field or one lies inside the other
/// (`friction.static_mu` refused after `--set friction=(..)`; `tool` refused after
/// `--set tool.preload_n=..`).
fn related(field: &str, path: &str) -> bool {
    // An error's path names the variants it passes (`tool.RotaryFriction.rpm`); a flag's does not.
    let field = &without_variants(field);
    let inside = |inner: &str, outer: &str| {
        inner
            .strip_prefix(outer)
            .is_some_and(|rest| rest.starts_with(['.', '[']))
    };
    field == path || inside(field, path) || inside(path, field)
}

/// `field` without its variant segments (those that start with a capital letter).
fn without_variants(field: &str) -> String {
    let kept: Vec<&str> = field
        .split('.')
        .filter(|s| !s.starts_with(|c: char| c.is_ascii_uppercase()))
        .collect();
    kept.join(".")
}

/// The byte offset of RON's `line` and `column` (both from 1, the column in characters) in `text`.
fn offset(text: &str, line: usize, column: usize) -> usize {
    let start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    let rest = &text[start..];
    start
        + rest
            .char_indices()
            .nth(column.saturating_sub(1))
            .map_or(rest.len(), |(i, _)| i)
}

/// From RON's "Unexpected field named `x` in `S`, expected one of `a`, `b`, or `c` instead": the
/// unknown name and the struct's fields.
fn unknown_field(message: &str) -> Option<(String, Vec<String>)> {
    let rest = message.strip_prefix("Unexpected field named `")?;
    let (found, rest) = rest.split_once('`')?;
    let expected = rest
        .split_once("expected")
        .map_or("", |(_, names)| names)
        .split('`')
        .skip(1)
        .step_by(2)
        .map(|n| n.strip_prefix("r#").unwrap_or(n).to_string())
        .collect();
    Some((found.to_string(), expected))
}

/// The name in `names` nearest `found` by edit distance, if near enough to be a slip of the keyboard.
fn nearest<'a>(found: &str, names: &'a [String]) -> Option<&'a str> {
    names
        .iter()
        .map(|n| (distance(found, n), n.as_str()))
        .filter(|(d, _)| *d <= (found.chars().count() / 2).max(1))
        .min_by_key(|(d, _)| *d)
        .map(|(_, n)| n)
}

/// Optimal string alignment distance: insertions, deletions, substitutions and swaps of neighbours.
fn distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut d = vec![vec![0; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for j in 0..=b.len() {
        d[0][j] = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            d[i][j] = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d[i][j] = d[i][j].min(d[i - 2][j - 2] + 1);
            }
        }
    }
    d[a.len()][b.len()]
}
