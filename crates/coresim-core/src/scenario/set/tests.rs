//! The scanner and the edit, on text; and what the edited text reads as.

use super::{SetError, apply, distance, load_with, nearest};

fn set(text: &str, sets: &[&str]) -> String {
    apply(text, &owned(sets)).unwrap_or_else(|e| panic!("{e}"))
}

fn refused(text: &str, sets: &[&str]) -> String {
    match apply(text, &owned(sets)) {
        Ok(t) => panic!("accepted: {t}"),
        Err(e) => e.to_string(),
    }
}

fn owned(sets: &[&str]) -> Vec<String> {
    sets.iter().map(|s| s.to_string()).collect()
}

#[test]
fn replaces_a_value_in_place() {
    assert_eq!(
        set(
            "Scenario(friction: (static_mu: 0.5, dynamic_mu: 0.5))",
            &["friction.static_mu=0.3"]
        ),
        "Scenario(friction: (static_mu: 0.3, dynamic_mu: 0.5))"
    );
}

#[test]
fn skips_comments_and_strings_holding_commas_brackets_and_colons() {
    let text = "// a, b: (c)\nScenario(\n  name: \"x, y: (z\\\" ) ]\", /* static_mu: 1, ) */\n  \
                friction: (/* ( */ static_mu: 0.5 // ), dynamic_mu: 9\n  ),\n)";
    let out = set(text, &["friction.static_mu=0.3", "name=\"n\""]);
    assert_eq!(
        out,
        "// a, b: (c)\nScenario(\n  name: \"n\", /* static_mu: 1, ) */\n  \
         friction: (/* ( */ static_mu: 0.3 // ), dynamic_mu: 9\n  ),\n)"
    );
}

#[test]
fn skips_raw_strings_chars_and_nested_block_comments() {
    let text =
        r####"(a: r#"x ", ) b: 1"#, /* /* ) */ , */ c: 'x', d: ')', e: br##"("#)"##, f: 1)"####;
    assert_eq!(
        set(text, &["f=2"]),
        r####"(a: r#"x ", ) b: 1"#, /* /* ) */ , */ c: 'x', d: ')', e: br##"("#)"##, f: 2)"####
    );
}

#[test]
fn descends_through_wrappers() {
    let text = "(arm: (controller: Osc((accommodation: true))), \
                tool: Some(RotaryFriction((preload_n: 155.0))))";
    assert_eq!(
        set(
            text,
            &["arm.controller.position_hz=4.0", "tool.preload_n=100.0"]
        ),
        "(arm: (controller: Osc((accommodation: true, position_hz: 4.0))), \
         tool: Some(RotaryFriction((preload_n: 100.0))))"
    );
}

#[test]
fn inserts_into_an_empty_struct_and_after_a_trailing_comma_or_none() {
    assert_eq!(
        set("Scenario()", &["duration_s=1"]),
        "Scenario(duration_s: 1)"
    );
    assert_eq!(set("( )", &["a.b=1"]), "(a: (b: 1) )");
    assert_eq!(set("(x: 1,\n)", &["y=2"]), "(x: 1, y: 2,\n)");
    assert_eq!(set("(x: 1 // c\n)", &["y=2"]), "(x: 1, y: 2 // c\n)");
    assert_eq!(
        set(
            "(arm: (joint_targets_deg: (0, 0)))",
            &["arm.mount_m=(0.1,0.0,0.35)"]
        ),
        "(arm: (joint_targets_deg: (0, 0), mount_m: (0.1,0.0,0.35)))"
    );
}

#[test]
fn creates_the_missing_structs_of_a_path() {
    assert_eq!(
        set("Scenario(name: \"x\")", &["terrain.rocks.a=1"]),
        "Scenario(name: \"x\", terrain: (rocks: (a: 1)))"
    );
}

#[test]
fn indexes_lists_and_tuples() {
    let text = "(arm: (joint_targets_deg: (0.0, 0.0, 0.0), links: [(length_m: 1), (length_m: 2)]))";
    assert_eq!(
        set(
            text,
            &["arm.joint_targets_deg[1]=-10", "arm.links[1].length_m=3"]
        ),
        "(arm: (joint_targets_deg: (0.0, -10, 0.0), links: [(length_m: 1), (length_m: 3)]))"
    );
    let e = refused(text, &["arm.links[2].length_m=3"]);
    assert!(e.contains("`arm.links` has 2 elements"), "{e}");
    // A list the scenario does not write is written out with its value (the default) first.
    let text = set("(arm: ())", &["arm.mount_m[1]=0.0"]);
    assert_eq!(text, "(arm: (mount_m: (0.26,0.0,0.395)))");
    // Not a scenario: nothing to take the list's value from.
    let e = refused("(a: ())", &["a.b[0]=3"]);
    assert!(e.contains("`a.b` is not in the file"), "{e}");
}

#[test]
fn later_flags_edit_what_earlier_ones_wrote() {
    assert_eq!(
        set("()", &["a.b=1", "a.c=(d: 2)", "a.c.d=3", "a.b=4"]),
        "(a: (b: 4, c: (d: 3)))"
    );
}

#[test]
fn refuses_malformed_flags_naming_them() {
    let e = refused("(x: 1)", &["nothing"]);
    assert!(e.starts_with("--set nothing: expected PATH=VALUE"), "{e}");
    let e = refused("(x: 1)", &["=1"]);
    assert!(e.starts_with("--set =1: empty path"), "{e}");
    let e = refused("(x: 1)", &["x="]);
    assert!(
        e.starts_with("--set x=: the value is not one RON value: it is empty"),
        "{e}"
    );
    let e = refused("(x: 1)", &["x=1), y: (2"]);
    assert!(
        e.contains("not one RON value: a comma or closing bracket"),
        "{e}"
    );
    let e = refused("(x: 1)", &["x..y=1"]);
    assert!(e.contains("is not a field name"), "{e}");
    let e = refused("(x: 1)", &["x[a]=1"]);
    assert!(e.contains("an index is a whole number"), "{e}");
}

#[test]
fn refuses_a_path_into_a_plain_value() {
    let e = refused("(gravity_mps2: 3.693)", &["gravity_mps2.x=1"]);
    assert_eq!(
        e,
        "--set gravity_mps2.x=1: `gravity_mps2` is `3.693` in the file, not a struct or a list: \
         set it whole, e.g. `--set gravity_mps2=...`"
    );
    let e = refused("(rover: File(\"r.ron\"))", &["rover.wheels=4"]);
    assert!(
        e.contains("`rover` is `File(\"r.ron\")` in the file"),
        "{e}"
    );
    let e = refused("(arm: (mount_m: (1, 2, 3)))", &["arm.mount_m.x=1"]);
    assert!(e.contains("`arm.mount_m` is a list, not a struct"), "{e}");
}

#[test]
fn nearest_name_by_edit_distance() {
    assert_eq!(distance("frictoin", "friction"), 1);
    assert_eq!(distance("statc_mu", "static_mu"), 1);
    let names = owned(&["friction", "contact", "soil"]);
    assert_eq!(nearest("frictoin", &names), Some("friction"));
    assert_eq!(nearest("zzzzzzzz", &names), None);
}

/// A scenario file in a fresh folder.
fn scenario_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("coresim-set-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("s.ron");
    std::fs::write(&path, text).expect("write");
    path
}

fn load_refused(name: &str, text: &str, sets: &[&str]) -> String {
    match load_with(&scenario_file(name, text), &owned(sets)) {
        Ok(_) => panic!("accepted"),
        Err(e @ SetError::Flag { .. }) => e.to_string(),
        Err(e) => panic!("not blamed on a flag: {e}"),
    }
}

#[test]
fn an_unknown_field_names_the_path_and_the_nearest_field() {
    let text = "Scenario(\n  friction: (static_mu: 0.5),\n)";
    let e = load_refused("unknown", text, &["frictoin.static_mu=0.3"]);
    assert_eq!(
        e,
        "--set frictoin.static_mu=0.3: no field `frictoin`; did you mean `friction`?"
    );
    let e = load_refused("unknown2", text, &["friction.statc_mu=0.3"]);
    assert_eq!(
        e,
        "--set friction.statc_mu=0.3: no field `friction.statc_mu`; did you mean `friction.static_mu`?"
    );
    let e = load_refused("unknown3", text, &["rover.wheel_radus_m=0.1"]);
    assert!(e.contains("did you mean `rover.wheel_radius_m`?"), "{e}");
}

#[test]
fn a_bad_value_names_the_flag() {
    let text = "Scenario(friction: (static_mu: 0.5), arm: ())";
    let e = load_refused("bad", text, &["friction.static_mu=abc"]);
    assert!(
        e.starts_with("--set friction.static_mu=abc: field `friction.static_mu`: "),
        "{e}"
    );
    let e = load_refused("short", text, &["arm.mount_m=(0.1,0.0)"]);
    assert!(
        e.starts_with("--set arm.mount_m=(0.1,0.0): field `arm.mount_m`: "),
        "{e}"
    );
    let e = load_refused("neg", text, &["friction.static_mu=-1"]);
    assert!(
        e.starts_with("--set friction.static_mu=-1: field `friction.static_mu` = -1: must be"),
        "{e}"
    );
}

#[test]
fn the_files_own_errors_are_its_own() {
    let path = scenario_file("own", "Scenario(fricton: ())");
    let e = load_with(&path, &owned(&["duration_s=1"])).expect_err("refused");
    assert!(matches!(e, SetError::Scenario(_)), "{e}");
    assert!(
        e.to_string().starts_with(&format!("{}:1:", path.display())),
        "{e}"
    );
}

#[test]
fn a_struct_created_where_an_option_belongs_says_so() {
    let e = load_refused(
        "created",
        "Scenario(duration_s: 1.0)",
        &["tool.preload_n=5"],
    );
    assert!(
        e.contains("`tool` is not in the file, so it was written as a struct")
            && e.contains("--set tool=Some(..)"),
        "{e}"
    );
}

#[test]
fn a_rover_files_errors_are_its_own() {
    let path = scenario_file("rover", "Scenario(rover: File(\"r.ron\"))");
    let rover = path.with_file_name("r.ron");
    // Its error is on line 1, at a column where the scenario's edited text has the flag's bytes.
    std::fs::write(&rover, format!("({}zz: 1)", " ".repeat(33))).expect("write");
    let e = load_with(&path, &owned(&["duration_s=1.0"])).expect_err("refused");
    assert!(matches!(e, SetError::Scenario(_)), "{e}");
    assert!(
        e.to_string().starts_with(&format!("{}:", rover.display())),
        "{e}"
    );
}
