//! `coresim traction` end to end: the binary, its table, its JSON and its plot.

use std::path::PathBuf;
use std::process::{Command, Output};

fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("soil_cli")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn traction(args: &[&str], out: &PathBuf) -> Output {
    Command::new(env!("CARGO_BIN_EXE_coresim"))
        .arg("traction")
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .expect("coresim runs")
}

fn line<'a>(text: &'a str, start: &str) -> &'a str {
    text.lines()
        .find(|l| l.starts_with(start))
        .unwrap_or_else(|| panic!("no `{start}` line in\n{text}"))
}

#[test]
fn table_flags_mer_and_reproduces_the_other_rows_and_earth() {
    let out = out_dir("table");
    let o = traction(&[], &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("fixed θ = 30.0°"), "{text}");
    for name in ["VK1 ", "VK2 ", "PF "] {
        assert!(
            line(&text, name).ends_with("| consistent"),
            "{}",
            line(&text, name)
        );
    }
    assert!(line(&text, "VK1 ").contains("slips"));
    assert!(
        line(&text, "VK2 ").contains("131.7"),
        "{}",
        line(&text, "VK2 ")
    );
    assert!(line(&text, "MER ").ends_with("| INCONSISTENT"));
    assert!(
        line(&text, "INCONSISTENT: MER").contains("fixed θ = 30.0°"),
        "{text}"
    );
    // The paper's MER row is what c ≈ 2.5 kPa gives, not the stated 5 kPa.
    assert!(
        line(&text, "  One cohesion reproduces both").contains("c = 2.50 kPa (stated 5.00)"),
        "{text}"
    );
    assert!(
        line(&text, "Earth sandy loam").contains("model 262.0 N, paper 262 N"),
        "{text}"
    );
    let png = std::fs::read(out.join("traction_vs_slope.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let saved = std::fs::read_to_string(out.join("table2.txt")).unwrap();
    assert!(
        text.starts_with(&saved),
        "table2.txt holds the printed table"
    );
}

#[test]
fn json_lists_rows_and_the_inconsistent_one() {
    let out = out_dir("json");
    let o = traction(&["--json"], &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["inconsistent_rows"], serde_json::json!(["MER"]));
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    let vk2 = &rows[1];
    assert_eq!(vk2["name"], "VK2");
    assert!((vk2["model_flat_n"].as_f64().unwrap() - 132.0).abs() <= 1.0);
    assert_eq!(vk2["paper_slope"]["Traction"], 25.0);
    assert!((v["earth"]["model_n"].as_f64().unwrap() - 262.0).abs() <= 1.0);
    assert!(out.join("table2.json").exists() && out.join("traction_vs_slope.png").exists());
}

#[test]
fn one_soil_at_another_slope_has_no_paper_slope_value() {
    let out = out_dir("vk2_20");
    let o = traction(&["--soil", "VK2", "--slope", "20", "--json"], &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 1);
    assert!(rows[0]["paper_slope"].is_null());
    assert!(v["earth"].is_null());
}

#[test]
fn unknown_soil_and_bad_values_fail_with_a_clear_message() {
    let out = out_dir("bad");
    let o = traction(&["--soil", "VK3"], &out);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("unknown soil preset `VK3`: valid presets are VK1, VK2, PF, MER, SandyLoam"),
        "{err}"
    );
    let o = traction(&["--mass", "-3"], &out);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("mass_kg = -3: must be finite and > 0"));
    let o = traction(&["--slope", "95"], &out);
    assert!(String::from_utf8_lossy(&o.stderr).contains("--slope = 95: must be in [0, 90)"));
}

#[test]
fn bekker_contact_runs_and_reports_its_model() {
    let out = out_dir("bekker");
    let o = traction(&["--contact", "bekker"], &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("θ from Bekker sinkage"), "{text}");
    // Not the paper's model: a mismatch is the model's, so it is not called an inconsistency.
    assert!(line(&text, "MER ").ends_with("| DIFFERS"), "{text}");
    assert!(!text.contains("INCONSISTENT"), "{text}");
}
