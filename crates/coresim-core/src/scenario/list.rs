//! Per-joint lists in scenario files: written `[a, b, c]` or, as files written when the arm had a fixed
//! five joints did, as a tuple `(a, b, c)`; both read as a list of any length (the arm's joint count,
//! checked when the model is compiled).

use serde::de::{Deserialize, Deserializer, SeqAccess, Visitor};

/// Reads a list written as a sequence or a tuple.
pub fn list<'de, D, T>(d: D) -> Result<Vec<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    struct List<T>(std::marker::PhantomData<T>);
    impl<'de, T: Deserialize<'de>> Visitor<'de> for List<T> {
        type Value = Vec<T>;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a list, one value per arm joint: `[a, b, ...]` or `(a, b, ...)`")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
            let mut out = Vec::new();
            while let Some(x) = seq.next_element()? {
                out.push(x);
            }
            Ok(out)
        }
    }
    d.deserialize_any(List(std::marker::PhantomData))
}
