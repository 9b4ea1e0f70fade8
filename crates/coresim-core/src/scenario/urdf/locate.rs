//! Where in a URDF text the problem urdf-rs reports is. Its XML parser names the line and column of
//! a malformed text; its other messages (a mismatched end tag, a missing attribute or element, a
//! number that does not read, an unknown joint type or shape) name no place, so the text is scanned
//! here for the element or attribute the message points at.

/// The line and column (both from 1) of the problem `message` (urdf-rs's) reports in `text`, and
/// the message without the place or the XML reader's prefix; the first element's place when the
/// message points at nothing that is found.
pub fn problem(text: &str, message: &str) -> (usize, usize, String) {
    let reason = match message.split_once("Reason: ") {
        Some((_, reason)) => reason,
        None => message.strip_prefix("custom: ").unwrap_or(message),
    };
    if let Some((line, column)) = stated(message) {
        return (line, column, reason.to_string());
    }
    let scan = Scan::of(text);
    let offset = scan
        .nesting
        .or_else(|| scan.pointed_at(message))
        .or_else(|| scan.elements.first().map(|e| e.offset))
        .unwrap_or(0);
    let (line, column) = line_column(text, offset);
    (line, column, reason.to_string())
}

/// The place the message states (`Line: 3, Column: 7`, from the XML parser), if it states one.
fn stated(message: &str) -> Option<(usize, usize)> {
    let number = |key: &str| -> Option<usize> {
        let rest = &message[message.find(key)? + key.len()..];
        let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
        digits.parse().ok()
    };
    Some((number("Line: ")?, number("Column: ")?))
}

fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}

/// The attributes and children a URDF element must have (what urdf-rs reports as `missing field`).
fn required(element: &str) -> &'static [&'static str] {
    match element {
        "link" | "material" => &["name"],
        "joint" => &["name", "type", "parent", "child"],
        "parent" | "child" => &["link"],
        "inertial" => &["mass", "inertia"],
        "mass" => &["value"],
        "inertia" => &["ixx", "ixy", "ixz", "iyy", "iyz", "izz"],
        "visual" | "collision" => &["geometry"],
        "box" => &["size"],
        "cylinder" | "capsule" => &["radius", "length"],
        "sphere" => &["radius"],
        "mesh" | "texture" => &["filename"],
        "mimic" => &["joint"],
        "axis" => &["xyz"],
        "limit" => &["velocity"],
        "color" => &["rgba"],
        "safety_controller" => &["k_velocity"],
        _ => &[],
    }
}

/// Attributes that hold numbers.
const NUMERIC: &[&str] = &[
    "xyz",
    "rpy",
    "quat_xyzw",
    "value",
    "ixx",
    "ixy",
    "ixz",
    "iyy",
    "iyz",
    "izz",
    "size",
    "radius",
    "length",
    "scale",
    "rgba",
    "multiplier",
    "offset",
    "lower",
    "upper",
    "effort",
    "velocity",
    "acceleration",
    "deceleration",
    "jerk",
    "damping",
    "friction",
    "rising",
    "falling",
    "soft_lower_limit",
    "soft_upper_limit",
    "k_position",
    "k_velocity",
];

/// A start tag: its name, attributes and children's names, by byte offset.
struct Element<'a> {
    name: &'a str,
    offset: usize,
    attributes: Vec<Attribute<'a>>,
    children: Vec<&'a str>,
}

struct Attribute<'a> {
    name: &'a str,
    value: &'a str,
    offset: usize,
}

/// The elements of a text in document order, and where its nesting first breaks (an end tag that
/// closes no open element, or an element never closed).
struct Scan<'a> {
    elements: Vec<Element<'a>>,
    nesting: Option<usize>,
}

impl<'a> Scan<'a> {
    fn of(text: &'a str) -> Self {
        let mut scan = Scan {
            elements: Vec::new(),
            nesting: None,
        };
        let mut open: Vec<usize> = Vec::new();
        let mut at = 0;
        while let Some(lt) = text[at..].find('<').map(|i| at + i) {
            let rest = &text[lt..];
            let skip = [
                ("<!--", "-->"),
                ("<![CDATA[", "]]>"),
                ("<?", "?>"),
                ("<!", ">"),
            ]
            .iter()
            .find(|(start, _)| rest.starts_with(start));
            if let Some((_, end)) = skip {
                match rest.find(end) {
                    Some(i) => at = lt + i + end.len(),
                    None => break,
                }
                continue;
            }
            let Some(gt) = tag_end(rest) else { break };
            let tag = &rest[1..gt];
            at = lt + gt + 1;
            if let Some(name) = tag.strip_prefix('/') {
                let closes = open.pop().map(|e| scan.elements[e].name);
                if closes != Some(name.trim()) && scan.nesting.is_none() {
                    scan.nesting = Some(lt);
                }
                continue;
            }
            let empty = tag.ends_with('/');
            let tag = tag.strip_suffix('/').unwrap_or(tag);
            let name_len = tag.find(|c: char| c.is_whitespace()).unwrap_or(tag.len());
            let element = Element {
                name: &tag[..name_len],
                offset: lt,
                attributes: attributes(&tag[name_len..], lt + 1 + name_len),
                children: Vec::new(),
            };
            if let Some(&parent) = open.last() {
                scan.elements[parent].children.push(element.name);
            }
            scan.elements.push(element);
            if !empty {
                open.push(scan.elements.len() - 1);
            }
        }
        if scan.nesting.is_none() {
            scan.nesting = open.last().map(|&e| scan.elements[e].offset);
        }
        scan
    }

    /// The offset of what `message` points at, if it is found.
    fn pointed_at(&self, message: &str) -> Option<usize> {
        let quoted = between(message, '`', '`');
        let attribute = |found: &dyn Fn(&Attribute<'_>) -> bool| {
            self.elements
                .iter()
                .flat_map(|e| &e.attributes)
                .find(|a| found(a))
                .map(|a| a.offset)
        };
        if let (true, Some(field)) = (message.contains("missing field"), quoted) {
            return self
                .elements
                .iter()
                .find(|e| {
                    required(e.name).contains(&field)
                        && !e.attributes.iter().any(|a| a.name == field)
                        && !e.children.contains(&field)
                })
                .map(|e| e.offset);
        }
        if let (true, Some(variant)) = (message.contains("unknown variant"), quoted) {
            return attribute(&|a| a.value.trim() == variant).or_else(|| {
                let element = self.elements.iter().find(|e| e.name == variant);
                element.map(|e| e.offset)
            });
        }
        if let Some(joint) = message
            .strip_prefix("joint [")
            .and_then(|r| r.split(']').next())
        {
            let named = |e: &&Element<'_>| {
                e.name == "joint"
                    && e.attributes
                        .iter()
                        .any(|a| a.name == "name" && a.value == joint)
            };
            return self.elements.iter().find(named).map(|e| e.offset);
        }
        if let Some(found) =
            between(message, '[', ']').and_then(|value| attribute(&|a| a.value == value))
        {
            return Some(found);
        }
        if message.contains("float") {
            return attribute(&|a| {
                NUMERIC.contains(&a.name)
                    && a.value
                        .split_whitespace()
                        .any(|x| x.parse::<f64>().is_err())
            });
        }
        if message.contains("rpy and quat_xyzw") {
            return attribute(&|a| a.name == "quat_xyzw");
        }
        None
    }
}

/// The text between the first `open` and the next `close` after it.
fn between(message: &str, open: char, close: char) -> Option<&str> {
    let start = message.find(open)? + open.len_utf8();
    let len = message[start..].find(close)?;
    Some(&message[start..start + len])
}

/// Where the tag starting `rest` (at its `<`) ends: its `>`, outside quoted attribute values.
fn tag_end(rest: &str) -> Option<usize> {
    let mut quote = None;
    for (i, c) in rest.char_indices().skip(1) {
        match (quote, c) {
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            (None, '>') => return Some(i),
            _ => {}
        }
    }
    None
}

/// The `name="value"` pairs of a tag's text after its name; `base` is that text's byte offset.
fn attributes(text: &str, base: usize) -> Vec<Attribute<'_>> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(eq) = rest.find('=') {
        let name = rest[..eq].trim();
        let after = rest[eq + 1..].trim_start();
        let Some(q) = after.chars().next().filter(|c| *c == '"' || *c == '\'') else {
            break;
        };
        let Some(len) = after[1..].find(q) else { break };
        let name_offset = base + (text.len() - rest.len()) + rest[..eq].find(name).unwrap_or(0);
        out.push(Attribute {
            name,
            value: &after[1..1 + len],
            offset: name_offset,
        });
        rest = &after[len + 2..];
    }
    out
}
