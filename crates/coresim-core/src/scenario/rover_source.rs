//! Where a scenario's rover comes from: the parametric rocker-bogie family (`rover: (wheels: 6, ...)`,
//! every old file), a tree description given inline (`rover: (name: "...", bodies: [...], ...)`) or in
//! a file (`rover: File("../rovers/rocky8.ron")`), or a URDF (`rover: Urdf(path: .., wheels: [..],
//! arm_base: .., tool_link: ..)`). Files are read when the scenario is loaded
//! ([`super::load`]), relative to the scenario's folder, so what runs is always an in-memory
//! description that experiments can edit (`min-mass` sets its total mass).

use std::path::PathBuf;

use serde::Deserialize;
use serde::de::{self, Deserializer, IntoDeserializer, MapAccess, SeqAccess, Visitor};

use super::RoverSpec;
use super::rover_description::RoverDescription;
use super::urdf_source::UrdfSource;

/// The scenario's rover.
#[derive(Clone, Debug, PartialEq)]
pub enum Rover {
    /// A member of the parametric rocker-bogie family (Rocky 8 by default).
    Family(RoverSpec),
    /// A tree description, with the file it was read from (for messages), if any.
    Tree {
        description: Box<RoverDescription>,
        file: Option<String>,
    },
    /// A description file not read yet (`scenario::load` reads it).
    File(PathBuf),
    /// A URDF not read yet (`scenario::load` reads it).
    Urdf(UrdfSource),
}

impl Default for Rover {
    fn default() -> Self {
        Rover::Family(RoverSpec::default())
    }
}

impl Rover {
    /// The family's parameters, when the rover is a member of it.
    pub fn family(&self) -> Option<&RoverSpec> {
        match self {
            Rover::Family(f) => Some(f),
            _ => None,
        }
    }

    /// Sets the rover's total mass, kg (the chassis takes the difference).
    pub fn set_total_mass_kg(&mut self, mass_kg: f64) {
        match self {
            Rover::Family(f) => f.total_mass_kg = mass_kg,
            Rover::Tree { description, .. } => description.total_mass_kg = Some(mass_kg),
            Rover::File(_) | Rover::Urdf(_) => {}
        }
    }
}

/// Field names that begin an inline tree description (a family member never has them).
const DESCRIPTION_FIELDS: [&str; 2] = ["name", "chassis_origin_m"];
/// Field names that begin a URDF source.
const URDF_FIELDS: [&str; 1] = ["path"];

impl<'de> Deserialize<'de> for Rover {
    /// RON drops a variant's name when the type is not known in advance, so the form decides: a
    /// struct whose first field is `name` is a tree, one whose first is `path` a URDF, any other the
    /// family; `File("x.ron")` is a one-string tuple and `RockerBogie((...))` / `Tree((...))` wrap a
    /// struct. Each form is then read by its own type, so its errors name its fields.
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(RoverVisitor)
    }
}

struct RoverVisitor;

impl<'de> Visitor<'de> for RoverVisitor {
    type Value = Rover;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(
            "a rover: the family's fields `(wheels: 6, ...)`, a description `(name: .., bodies: ..)`, \
             `File(\"path.ron\")` or `Urdf(path: .., wheels: [..], arm_base: .., tool_link: ..)`",
        )
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Rover, A::Error> {
        let first: Option<String> = map.next_key()?;
        let rest = FirstKey { first, map };
        let kind = rest.first.as_deref().unwrap_or("");
        if DESCRIPTION_FIELDS.contains(&kind) {
            let d = RoverDescription::deserialize(de::value::MapAccessDeserializer::new(rest))?;
            Ok(Rover::Tree {
                description: Box::new(d),
                file: None,
            })
        } else if URDF_FIELDS.contains(&kind) {
            UrdfSource::deserialize(de::value::MapAccessDeserializer::new(rest)).map(Rover::Urdf)
        } else {
            RoverSpec::deserialize(de::value::MapAccessDeserializer::new(rest)).map(Rover::Family)
        }
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Rover, A::Error> {
        let inner: Inner = seq.next_element()?.ok_or_else(|| {
            de::Error::custom("an empty rover: give a file or the rover's fields")
        })?;
        if seq.next_element::<de::IgnoredAny>()?.is_some() {
            return Err(de::Error::custom(
                "a rover takes one value: a file or the rover's fields",
            ));
        }
        Ok(inner.0)
    }
}

/// What `File(..)` or `RockerBogie(..)` wraps: a path or a rover's fields.
struct Inner(Rover);

impl<'de> Deserialize<'de> for Inner {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Inner;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a file path or the rover's fields")
            }
            fn visit_str<E: de::Error>(self, path: &str) -> Result<Inner, E> {
                Ok(Inner(Rover::File(PathBuf::from(path))))
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Inner, A::Error> {
                RoverVisitor.visit_map(map).map(Inner)
            }
        }
        d.deserialize_any(V)
    }
}

/// A map whose first key was read ahead: it gives that key back first.
struct FirstKey<A> {
    first: Option<String>,
    map: A,
}

impl<'de, A: MapAccess<'de>> MapAccess<'de> for FirstKey<A> {
    type Error = A::Error;

    fn next_key_seed<K: de::DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, A::Error> {
        match self.first.take() {
            Some(key) => seed.deserialize(key.into_deserializer()).map(Some),
            None => self.map.next_key_seed(seed),
        }
    }

    fn next_value_seed<V: de::DeserializeSeed<'de>>(
        &mut self,
        seed: V,
    ) -> Result<V::Value, A::Error> {
        self.map.next_value_seed(seed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rover(text: &str) -> Result<Rover, crate::scenario::ScenarioError> {
        crate::scenario::parse(&format!("Scenario(rover: {text})"), "s.ron").map(|s| s.rover)
    }

    #[test]
    fn each_form_is_read_by_its_shape() {
        let Rover::Family(f) = rover("(wheels: 4, total_mass_kg: 70.0)").unwrap() else {
            panic!("the family")
        };
        assert_eq!((f.wheels, f.total_mass_kg), (4, 70.0));
        let Rover::Family(f) = rover("RockerBogie((wheels: 4))").unwrap() else {
            panic!("the family, named")
        };
        assert_eq!(f.wheels, 4);
        assert_eq!(
            rover(r#"File("../rovers/rocky8.ron")"#).unwrap(),
            Rover::File("../rovers/rocky8.ron".into())
        );
        let Rover::Urdf(u) =
            rover(r#"Urdf(path: "r.urdf", wheels: ["w"], arm_base: "b", tool_link: "t")"#).unwrap()
        else {
            panic!("a URDF")
        };
        assert_eq!((u.arm_base.as_str(), u.wheels.len()), ("b", 1));
    }

    #[test]
    fn a_misspelt_family_field_keeps_its_line_and_name() {
        let e = rover("(\n  wheel_radus_m: 0.1)").unwrap_err().to_string();
        assert!(
            e.starts_with("s.ron:2:") && e.contains("wheel_radus_m"),
            "{e}"
        );
    }
}
