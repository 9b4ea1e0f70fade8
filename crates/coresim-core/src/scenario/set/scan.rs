//! A span scanner for RON text: just enough of the grammar to find where each value starts and ends —
//! strings (with escapes), raw strings, chars, `//` and `/* */` comments (nested), the brackets `()`,
//! `[]`, `{}` and the commas between items. It never interprets a value; `ron` does that afterwards.

use std::ops::Range;

/// Deepest bracket nesting scanned (RON's own default recursion limit is 128).
const MAX_DEPTH: usize = 128;

/// Where and why the scanner stopped.
#[derive(Debug, PartialEq)]
pub struct ScanError {
    /// Byte offset in the text.
    pub at: usize,
    pub reason: &'static str,
}

/// One bracketed group, `( ... )`, `[ ... ]` or `{ ... }`, and its comma-separated items.
#[derive(Debug)]
pub struct Group {
    /// Byte offset of the opening bracket.
    pub open: usize,
    /// Byte offset of the closing bracket.
    pub close: usize,
    pub items: Vec<Item>,
    /// Byte offset of a comma after the last item, if there is one.
    pub trailing_comma: Option<usize>,
}

impl Group {
    /// The opening bracket.
    pub fn bracket(&self, text: &str) -> u8 {
        text.as_bytes()[self.open]
    }
}

/// An item of a group: `name: value` (a struct field) or a bare value (a list or tuple element).
#[derive(Debug)]
pub struct Item {
    /// The field name, without a raw identifier's `r#`.
    pub key: Option<String>,
    /// The value, without the whitespace and comments around it.
    pub value: Range<usize>,
}

fn err<T>(at: usize, reason: &'static str) -> Result<T, ScanError> {
    Err(ScanError { at, reason })
}

fn is_ident_start(b: u8) -> bool {
    b.is_ascii_alphabetic() || b == b'_'
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// Skips whitespace and comments from `i`; returns the offset of the next token (or the text's end).
pub fn skip_trivia(text: &str, mut i: usize) -> Result<usize, ScanError> {
    let t = text.as_bytes();
    loop {
        if t[i..].starts_with(b"//") {
            i = text[i..].find('\n').map_or(t.len(), |n| i + n + 1);
        } else if t[i..].starts_with(b"/*") {
            let start = i;
            let mut depth = 0;
            loop {
                if t[i..].starts_with(b"/*") {
                    depth += 1;
                    i += 2;
                } else if t[i..].starts_with(b"*/") {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else if i >= t.len() {
                    return err(start, "a `/*` comment is not closed");
                } else {
                    i += 1;
                }
            }
        } else {
            match text[i..].chars().next() {
                Some(c) if c.is_whitespace() => i += c.len_utf8(),
                _ => return Ok(i),
            }
        }
    }
}

/// The end of a quoted string or char starting at `i` (its `"` or `'`), escapes skipped.
fn quoted_end(t: &[u8], i: usize) -> Result<usize, ScanError> {
    let quote = t[i];
    let mut j = i + 1;
    while j < t.len() {
        match t[j] {
            b'\\' => j += 2,
            b if b == quote => return Ok(j + 1),
            _ => j += 1,
        }
    }
    err(i, "a string or char is not closed")
}

/// If an identifier `r` or `br` ends at `j` and a raw string follows (`#`s, then `"`), its end.
fn raw_string_end(t: &[u8], start: usize, j: usize) -> Result<Option<usize>, ScanError> {
    if !matches!(&t[start..j], b"r" | b"br") {
        return Ok(None);
    }
    let hashes = t[j..].iter().take_while(|&&b| b == b'#').count();
    if t.get(j + hashes) != Some(&b'"') {
        return Ok(None);
    }
    let mut close = vec![b'"'];
    close.extend(std::iter::repeat_n(b'#', hashes));
    let body = j + hashes + 1;
    match t[body..].windows(close.len()).position(|w| w == close) {
        Some(n) => Ok(Some(body + n + close.len())),
        None => err(start, "a raw string is not closed"),
    }
}

/// The end of the token at `i`, which is not trivia, a comma or a bracket: a string, a raw string, a
/// char, an identifier (raw ones too), or one byte of anything else (a number's digits, signs, dots).
fn token_end(t: &[u8], i: usize) -> Result<usize, ScanError> {
    match t[i] {
        b'"' | b'\'' => quoted_end(t, i),
        b if is_ident_start(b) => {
            let mut j = i + t[i..].iter().take_while(|&&b| is_ident(b)).count();
            if let Some(end) = raw_string_end(t, i, j)? {
                return Ok(end);
            }
            if &t[i..j] == b"r" && t.get(j) == Some(&b'#') {
                j += 1 + t[j + 1..].iter().take_while(|&&b| is_ident(b)).count();
            }
            Ok(j)
        }
        _ => Ok(i + 1),
    }
}

/// The end of the value that starts at `i` (a token, not trivia): its tokens and groups up to a comma
/// or closing bracket outside them, trailing whitespace and comments excluded.
pub fn value_end(text: &str, i: usize) -> Result<usize, ScanError> {
    value_end_at(text, i, 0)
}

fn value_end_at(text: &str, mut i: usize, depth: usize) -> Result<usize, ScanError> {
    let t = text.as_bytes();
    let mut end = i;
    loop {
        i = skip_trivia(text, i)?;
        match t.get(i) {
            None | Some(b',' | b')' | b']' | b'}') => return Ok(end),
            Some(b'(' | b'[' | b'{') => end = group_at(text, i, depth + 1)?.close + 1,
            Some(_) => end = token_end(t, i)?,
        }
        i = end;
    }
}

/// The group whose opening bracket is at `open`.
pub fn group(text: &str, open: usize) -> Result<Group, ScanError> {
    group_at(text, open, 0)
}

fn group_at(text: &str, open: usize, depth: usize) -> Result<Group, ScanError> {
    if depth > MAX_DEPTH {
        return err(open, "brackets nested too deeply");
    }
    let t = text.as_bytes();
    let closer = match t[open] {
        b'(' => b')',
        b'[' => b']',
        _ => b'}',
    };
    let mut items = Vec::new();
    let mut trailing_comma = None;
    let mut i = open + 1;
    loop {
        i = skip_trivia(text, i)?;
        match t.get(i) {
            None => return err(open, "a bracket is not closed"),
            Some(&b) if b == closer => {
                return Ok(Group {
                    open,
                    close: i,
                    items,
                    trailing_comma,
                });
            }
            Some(b')' | b']' | b'}' | b',') => return err(i, "a bracket does not match"),
            Some(_) => {}
        }
        let (key, start) = field_key(text, i)?.map_or((None, i), |(k, v)| (Some(k), v));
        let end = value_end_at(text, start, depth)?;
        if end == start {
            return err(start, "a field without a value");
        }
        items.push(Item {
            key,
            value: start..end,
        });
        i = skip_trivia(text, end)?;
        trailing_comma = None;
        if t.get(i) == Some(&b',') {
            trailing_comma = Some(i);
            i += 1;
        }
    }
}

/// If a field name and its colon start at `i`, the name and where its value starts.
fn field_key(text: &str, i: usize) -> Result<Option<(String, usize)>, ScanError> {
    let t = text.as_bytes();
    if !is_ident_start(t[i]) {
        return Ok(None);
    }
    let end = token_end(t, i)?;
    let name = text[i..end].strip_prefix("r#").unwrap_or(&text[i..end]);
    if !name.bytes().all(is_ident) {
        return Ok(None);
    }
    let colon = skip_trivia(text, end)?;
    if t.get(colon) != Some(&b':') {
        return Ok(None);
    }
    Ok(Some((name.to_string(), skip_trivia(text, colon + 1)?)))
}

/// The struct, list or tuple a value is, looking through a name and one-value wrappers: `(...)`,
/// `Name(...)`, `Some((...))`, `Osc((...))`, `Some(RotaryFriction((...)))`; `None` for a number, a
/// string, a unit variant, a map, or a wrapper of one of these (`File("..")`, `Some(1.0)`).
pub fn container(text: &str, value: &Range<usize>) -> Result<Option<Group>, ScanError> {
    let t = text.as_bytes();
    let mut i = value.start;
    if value.is_empty() {
        return Ok(None);
    }
    let named = is_ident_start(t[i]);
    if named {
        i = skip_trivia(text, token_end(t, i)?)?;
    }
    if i >= value.end || !matches!(t[i], b'(' | b'[') {
        return Ok(None);
    }
    let g = group(text, i)?;
    if g.close + 1 != value.end {
        return Ok(None);
    }
    if let [only] = &g.items[..]
        && only.key.is_none()
        && g.bracket(text) == b'('
    {
        // A wrapper: what it wraps, if that is a container. `File("..")` or `Some(1.0)` is none;
        // an unnamed `(1.0)` is a one-element tuple.
        let inner = container(text, &only.value)?;
        if inner.is_some() || named {
            return Ok(inner);
        }
    }
    Ok(Some(g))
}

/// The outermost value of a file (after `#![enable(..)]` attributes and comments).
pub fn top_value(text: &str) -> Result<Range<usize>, ScanError> {
    let t = text.as_bytes();
    let mut i = skip_trivia(text, 0)?;
    while t[i..].starts_with(b"#!") {
        let open = skip_trivia(text, i + 2)?;
        if t.get(open) != Some(&b'[') {
            return err(i, "expected `[` after `#!`");
        }
        i = skip_trivia(text, group(text, open)?.close + 1)?;
    }
    Ok(i..value_end(text, i)?)
}

/// Checks that `value` is exactly one RON value: not empty, brackets balanced, no comma outside them.
pub fn single_value(value: &str) -> Result<(), ScanError> {
    let start = skip_trivia(value, 0)?;
    if start == value.len() {
        return err(0, "it is empty");
    }
    let end = value_end(value, start)?;
    if skip_trivia(value, end)? != value.len() {
        return err(end, "a comma or closing bracket is outside brackets");
    }
    Ok(())
}
