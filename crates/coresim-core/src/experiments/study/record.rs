//! What a study writes: one record per point (its factors, its responses, why a response is missing)
//! and the study's description (`study_meta.json`), from which the tables and plots are made, so a
//! merge of shards needs no plan.

use serde::de::{MapAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use serde_json::Value;

/// Named values in a fixed order (the plan's), written as a JSON object in that order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Fields(pub Vec<(String, Value)>);

impl Fields {
    /// The value named `name`, if there is one.
    pub fn get(&self, name: &str) -> Option<&Value> {
        self.0.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }
}

impl Serialize for Fields {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

impl<'de> Deserialize<'de> for Fields {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct InOrder;
        impl<'de> Visitor<'de> for InOrder {
            type Value = Fields;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("an object")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Fields, A::Error> {
                let mut fields = Vec::new();
                while let Some(entry) = m.next_entry()? {
                    fields.push(entry);
                }
                Ok(Fields(fields))
            }
        }
        d.deserialize_map(InOrder)
    }
}

/// One point's result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Record {
    /// The point's place in the design, from 0.
    pub index: usize,
    /// Each factor's value there (a number where the label is one, else the label).
    pub factors: Fields,
    /// Each response column's value (`null` where it could not be computed).
    pub responses: Fields,
    /// Why a response could not be computed, one line each ("min_mass: even 400 kg slips").
    pub errors: Vec<String>,
}

/// A factor as the tables and plots need it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FactorInfo {
    pub name: String,
    /// Every level a number: it can be a plot axis.
    pub numeric: bool,
    /// The grid's levels (labels), in order; empty for other designs.
    pub grid_levels: Vec<String>,
}

/// `study_meta.json`: which study a folder holds and which share of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Meta {
    /// The plan's title.
    pub study: String,
    /// The plan file, as given.
    pub plan: String,
    /// Hash of the plan's text, its base scenario's text and coresim's version: shards and reruns
    /// of one study agree on it.
    pub fingerprint: String,
    /// Number of points in the whole design.
    pub points: usize,
    pub factors: Vec<FactorInfo>,
    /// The response columns, in order.
    pub columns: Vec<String>,
    /// `[I, N]`: this folder holds the I-th of N interleaved shares (points with index % N = I − 1);
    /// `null`: the whole study.
    pub shard: Option<[usize; 2]>,
}

/// A factor label as a JSON value: an integer or a number where it reads as one.
pub fn label_value(label: &str) -> Value {
    if let Ok(i) = label.parse::<i64>() {
        return Value::from(i);
    }
    label
        .parse::<f64>()
        .ok()
        .and_then(serde_json::Number::from_f64)
        .map_or_else(|| Value::String(label.to_string()), Value::Number)
}

/// A value as a table cell: a number as JSON writes it, a text as it is, nothing for `null`.
pub fn cell_text(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// FNV-1a, 64-bit, of `parts` (each followed by a separator), as 16 hex digits.
pub fn fingerprint(parts: &[&str]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for part in parts {
        for b in part.bytes().chain([0xff]) {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_reads_back_as_written_in_its_order_and_to_the_last_bit() {
        let r = Record {
            index: 3,
            factors: Fields(vec![
                ("z".into(), label_value("0.1")),
                ("a".into(), label_value("Some(X)")),
            ]),
            responses: Fields(vec![
                (
                    "slip_force_n".into(),
                    serde_json::json!(105.566_965_576_171_87),
                ),
                ("verdict".into(), Value::Null),
            ]),
            errors: vec!["verdict: no tool".into()],
        };
        let text = serde_json::to_string(&r).unwrap();
        assert!(text.find("\"z\"").unwrap() < text.find("\"a\"").unwrap());
        let back: Record = serde_json::from_str(&text).unwrap();
        assert_eq!(back, r);
        assert_eq!(serde_json::to_string(&back).unwrap(), text);
    }

    #[test]
    fn the_fingerprint_tells_parts_apart() {
        assert_ne!(fingerprint(&["ab", "c"]), fingerprint(&["a", "bc"]));
        assert_eq!(fingerprint(&["x"]), fingerprint(&["x"]));
    }
}
