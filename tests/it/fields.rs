//! `coresim fields`: every path it prints takes its printed value back through `--set` unchanged, every
//! schema field has a row, every stated numeric bound is the validators', and the command's table and
//! JSON say the same.

use crate::common;

use std::path::{Path, PathBuf};

use coresim::scenario::Scenario;
use coresim::scenario::fields::{self, Field, Limit};
use coresim::scenario::set::{SetError, load_with};
use serde::de::{self, Deserializer, Visitor};

use common::{asset, coresim, scratch};

/// Sets that give the bundled horizontal coring scenario (a rotary-percussive tool under OSC on a rock)
/// every optional part `fields` descends into: a motor drive, a mount, a target step, a push, the
/// tool body.
const EVERYTHING: [&str; 4] = [
    "tool=Some(RotaryPercussive((preload_n: 50.0, rpm: 800.0, mount: Some(()), \
     drill: (drive: Motor(())))))",
    "arm.controller=Osc((accommodation: true, step: Some((at_s: 2.0, offset_m: (0.0, 0.0, 0.001)))))",
    "push=Some((point: ToolTip, force_n: (-1.0, 0.0, 0.0)))",
    "arm.tool=(length_m: 0.25, mass_kg: 1.5, radius_m: 0.04)",
];

/// The other two tools, each with a mount.
const ROTARY_FRICTION: &str = "tool=Some(RotaryFriction((mount: Some(()))))";
const ULTRASONIC: &str = "tool=Some(Ultrasonic((mount: Some(()))))";

fn owned(sets: &[&str]) -> Vec<String> {
    sets.iter().map(|s| s.to_string()).collect()
}

/// A scenario file taking every default, in a scratch folder.
fn defaults_file(test: &str) -> PathBuf {
    let path = scratch(&format!("fields_{test}")).join("defaults.ron");
    std::fs::write(&path, fields::DEFAULTS).expect("write");
    path
}

/// The cases: a scenario file and the sets applied to it.
fn cases(test: &str) -> Vec<(PathBuf, Vec<String>)> {
    let horizontal = asset("rocky8_core_horizontal.ron");
    vec![
        (defaults_file(test), vec![]),
        (asset("rocky8_slope25.ron"), vec![]),
        (horizontal.clone(), vec![]),
        (horizontal.clone(), owned(&EVERYTHING)),
        (horizontal.clone(), owned(&[ROTARY_FRICTION])),
        (horizontal, owned(&[ULTRASONIC])),
        (asset("rocky8_tree_flat.ron"), vec![]),
        (asset("rocky8_urdf_flat.ron"), vec![]),
    ]
}

fn listed(path: &Path, sets: &[String]) -> Vec<Field> {
    fields::of(Some(path), sets).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn read(path: &Path, sets: &[String]) -> Result<Scenario, SetError> {
    load_with(path, sets)
}

#[test]
fn every_printed_path_takes_its_printed_value_back_unchanged() {
    for (path, sets) in cases("round_trip") {
        let before = format!("{:?}", read(&path, &sets).expect("the case loads"));
        let list = listed(&path, &sets);
        assert!(list.len() > 40, "{}: {} fields", path.display(), list.len());
        for f in &list {
            let mut again = sets.clone();
            again.push(format!("{}={}", f.path, f.value));
            let after =
                read(&path, &again).unwrap_or_else(|e| panic!("{} {sets:?}: {e}", path.display()));
            assert_eq!(
                format!("{after:?}"),
                before,
                "{}: --set {}={} changed the scenario",
                path.display(),
                f.path,
                f.value
            );
        }
    }
}

#[test]
fn the_defaults_are_rocky_8s_with_or_without_a_file() {
    assert_eq!(
        fields::of(None, &[]).expect("defaults"),
        listed(&defaults_file("defaults"), &[])
    );
    let s = Scenario::default();
    let value = |path: &str| {
        fields::of(None, &[])
            .unwrap()
            .into_iter()
            .find(|f| f.path == path)
            .unwrap_or_else(|| panic!("no {path}"))
    };
    assert_eq!(value("friction.static_mu").value, "0.5");
    assert_eq!(value("friction.static_mu").unit, "1");
    assert_eq!(value("rover.total_mass_kg").unit, "kg");
    assert_eq!(value("contact.damping_ns_per_m").unit, "N·s/m");
    assert_eq!(value("tick_rate_hz").value, s.tick_rate_hz.to_string());
    assert_eq!(value("terrain.slope_deg").bounds.to_string(), "[0, 60]");
}

/// The `fields` argument serde's derive passes to `deserialize_struct` for `T`: the names a file may
/// give (`#[serde(skip)]` fields excluded).
fn serde_fields<T: de::DeserializeOwned>() -> &'static [&'static str] {
    struct Recorder<'a>(&'a mut &'static [&'static str]);
    impl<'de> Deserializer<'de> for Recorder<'_> {
        type Error = de::value::Error;
        fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Self::Error> {
            Err(de::Error::custom("not a struct"))
        }
        fn deserialize_struct<V: Visitor<'de>>(
            self,
            _: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> Result<V::Value, Self::Error> {
            *self.0 = fields;
            Err(de::Error::custom("recorded"))
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
            option unit unit_struct newtype_struct seq tuple tuple_struct map enum identifier
            ignored_any
        }
    }
    let mut fields: &'static [&'static str] = &[];
    let _ = T::deserialize(Recorder(&mut fields));
    assert!(
        !fields.is_empty(),
        "{} is not a struct",
        std::any::type_name::<T>()
    );
    fields
}

/// The names of the fields directly inside `prefix` (`""`: the top level) that rows name.
fn names_in<'a>(list: &'a [Field], prefix: &str) -> Vec<&'a str> {
    let mut names: Vec<&str> = list
        .iter()
        .filter_map(|f| match prefix {
            "" => Some(f.path.as_str()),
            _ => f.path.strip_prefix(prefix)?.strip_prefix('.'),
        })
        .filter_map(|rest| rest.split('.').next())
        .collect();
    names.sort_unstable();
    names.dedup();
    names
}

/// Every field serde reads for `T` has a row at `prefix`, and no row there names anything else.
fn complete<T: de::DeserializeOwned>(list: &[Field], prefix: &str) {
    let mut schema: Vec<&str> = serde_fields::<T>().to_vec();
    let rows = names_in(list, prefix);
    schema.sort_unstable();
    assert_eq!(
        rows,
        schema,
        "the rows at `{prefix}` against {}'s fields",
        std::any::type_name::<T>()
    );
}

#[test]
fn every_schema_field_has_a_row() {
    use coresim::corer::{
        DrillParams, ImpactParams, MotorParams, MountParams, RotaryFrictionParams,
        RotaryPercussiveParams, UltrasonicParams,
    };
    use coresim::scenario::{
        ArmSpec, ContactSpec, ContainerSpec, FrictionSpec, LimitsSpec, LinkSpec, OscSpec, RockSpec,
        RoverSpec, TerrainSpec,
    };
    let horizontal = asset("rocky8_core_horizontal.ron");
    let all = listed(&horizontal, &owned(&EVERYTHING));
    complete::<Scenario>(&all, "");
    complete::<TerrainSpec>(&all, "terrain");
    complete::<RoverSpec>(&all, "rover");
    complete::<ContainerSpec>(&all, "rover.sample_container");
    complete::<ArmSpec>(&all, "arm");
    complete::<LinkSpec>(&all, "arm.tool");
    complete::<OscSpec>(&all, "arm.controller");
    complete::<FrictionSpec>(&all, "friction");
    complete::<ContactSpec>(&all, "contact");
    complete::<RockSpec>(&all, "rock");
    // `push` is read as a load; its rows are the fields it is written with.
    let mut written = coresim::scenario::push::FIELDS.to_vec();
    written.sort_unstable();
    assert_eq!(names_in(&all, "push"), written, "the rows at `push`");
    complete::<LimitsSpec>(&all, "limits");
    complete::<RotaryPercussiveParams>(&all, "tool");
    complete::<DrillParams>(&all, "tool.drill");
    complete::<MotorParams>(&all, "tool.drill.drive");
    complete::<ImpactParams>(&all, "tool.impact");
    complete::<MountParams>(&all, "tool.mount");
    complete::<RotaryFrictionParams>(&listed(&horizontal, &owned(&[ROTARY_FRICTION])), "tool");
    complete::<UltrasonicParams>(&listed(&horizontal, &owned(&[ULTRASONIC])), "tool");
}

/// A number as RON: a whole number for an integer field (whose value is written without a point).
fn number(v: f64, integer: bool) -> String {
    if integer {
        format!("{}", v.round() as i64)
    } else {
        ron::to_string(&v).expect("a number")
    }
}

/// The value just past `limit` (`outward`: -1 below a minimum, +1 above a maximum).
fn outside(limit: Limit, outward: f64, integer: bool) -> f64 {
    let step = if integer {
        1.0
    } else if limit.value == 0.0 {
        1e-6
    } else {
        1e-3 * limit.value.abs()
    };
    if limit.inclusive {
        limit.value + outward * step
    } else {
        limit.value
    }
}

/// A value inside `limit` near it: the limit itself when it is included, else half way to `current`.
fn inside(limit: Limit, current: f64, integer: bool) -> f64 {
    match (limit.inclusive, integer) {
        (true, _) => limit.value,
        (false, false) => 0.5 * (limit.value + current),
        (false, true) => (0.5 * (limit.value + current)).round(),
    }
}

/// Whether the scenario compiles (the plant and the run script): every validator has passed.
fn compiles(s: &Scenario) -> Result<(), String> {
    let model = coresim::model::compile(s, "case").map_err(|e| e.to_string())?;
    coresim::runtime::RunScript::compile(s, &model, "case")
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
fn each_stated_bound_is_the_validators() {
    let mut checked = 0;
    for (path, sets) in cases("bounds") {
        for f in listed(&path, &sets) {
            let Ok(current) = f.value.parse::<f64>() else {
                continue;
            };
            let integer = f.value.parse::<i64>().is_ok();
            let name = f.path.rsplit('.').next().expect("a name");
            let ends = [(f.bounds.min, -1.0), (f.bounds.max, 1.0)];
            for (limit, outward) in ends.into_iter().filter_map(|(l, o)| Some((l?, o))) {
                let with = |v: f64| {
                    let mut all = sets.clone();
                    all.push(format!("{}={}", f.path, number(v, integer)));
                    all
                };
                let out = with(outside(limit, outward, integer));
                match read(&path, &out) {
                    Err(SetError::Flag { reason, .. }) => assert!(
                        reason.contains(name),
                        "{out:?}: the refusal does not name `{name}`: {reason}"
                    ),
                    Err(e) => panic!("{out:?}: refused, but not naming the flag: {e}"),
                    Ok(_) => panic!("{}: {out:?} is accepted", path.display()),
                }
                // Another field's check (the bounds' note) may refuse the value, never its own.
                let ins = with(inside(limit, current, integer));
                let refusal = match read(&path, &ins) {
                    Ok(s) => compiles(&s).err(),
                    Err(e) => Some(e.to_string()),
                };
                if let Some(e) = refusal {
                    let reason = e.split_once(": ").map_or(e.as_str(), |(_, r)| r);
                    assert!(
                        !reason.contains(name),
                        "{ins:?} is refused by its own check: {e}"
                    );
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 50, "only {checked} bounds checked");
}

fn stdout(args: &[&str]) -> String {
    let out = coresim(args);
    assert!(
        out.status.success(),
        "coresim {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8")
}

/// The line of `table` for `path`, split into words.
fn line<'a>(table: &'a str, path: &str) -> Vec<&'a str> {
    table
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .find(|words| words.first() == Some(&path))
        .unwrap_or_else(|| panic!("no line for {path} in\n{table}"))
}

#[test]
fn the_command_prints_the_defaults_a_scenarios_values_and_refuses_a_missing_file() {
    let table = stdout(&["fields"]);
    assert_eq!(
        line(&table, "friction.static_mu")[..3],
        ["friction.static_mu", "1", "0.5"]
    );
    let slope = asset("rocky8_slope25.ron");
    let table = stdout(&["fields", slope.to_str().unwrap()]);
    assert_eq!(
        line(&table, "terrain.slope_deg")[..3],
        ["terrain.slope_deg", "°", "25.0"]
    );
    let table = stdout(&[
        "fields",
        "--set",
        "terrain.slope_deg=10.0",
        "--grep",
        "terrain.",
    ]);
    assert_eq!(line(&table, "terrain.slope_deg")[2], "10.0");
    assert!(
        table.lines().skip(1).all(|l| l.starts_with("terrain.")),
        "{table}"
    );

    let missing = scratch("fields_missing").join("no_such_scenario.ron");
    let out = coresim(&["fields", missing.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(err.contains("no_such_scenario.ron"), "{err}");
}

#[test]
fn json_lists_the_same_fields() {
    let horizontal = asset("rocky8_core_horizontal.ron");
    let text = stdout(&["fields", horizontal.to_str().unwrap(), "--json"]);
    let json: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    let rows = json.as_array().expect("a list");
    let list = listed(&horizontal, &[]);
    assert_eq!(rows.len(), list.len());
    for (row, f) in rows.iter().zip(&list) {
        assert_eq!(row["path"], f.path.as_str());
        assert_eq!(row["unit"], f.unit);
        assert_eq!(row["value"], f.value.as_str());
        assert_eq!(row["meaning"], f.meaning);
        assert_eq!(row["bounds"]["note"], f.bounds.note);
    }
    let preload = rows
        .iter()
        .find(|r| r["path"] == "tool.preload_n")
        .expect("the tool's preload");
    assert_eq!(preload["value"], "50.0");
    assert_eq!(preload["bounds"]["min"]["value"], 0.0);
}
