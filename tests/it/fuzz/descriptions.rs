//! Rover description files, mutated: the tree description (`rover: File("in.ron")`; base:
//! `assets/rovers/rocky8.ron`) and the URDF (`rover: Urdf(path: "in.urdf", ...)`; base:
//! `assets/rovers/rocky8.urdf`).

use super::*;

#[test]
fn mutated_rover_descriptions_never_panic_hang_lie_or_lose_files() {
    fuzz_input(
        InputFuzz {
            name: "descriptions",
            file: "in.ron",
            bases: bundled("rovers"),
            scenario: "Scenario(rover: File(\"in.ron\"))".into(),
            args: |_, s, _, d| strings(&["run", s, "--duration", d]),
        },
        24,
    );
}

#[test]
fn mutated_urdf_descriptions_never_panic_hang_lie_or_lose_files() {
    let urdf = std::fs::read_to_string(asset_file("rovers/rocky8.urdf")).unwrap();
    let scenario = std::fs::read_to_string(common::asset("rocky8_urdf_flat.ron"))
        .unwrap()
        .replace("../rovers/rocky8.urdf", "in.urdf");
    assert!(
        scenario.contains("\"in.urdf\""),
        "the scenario names the URDF"
    );
    fuzz_input(
        InputFuzz {
            name: "urdf_descriptions",
            file: "in.urdf",
            bases: vec![("rocky8.urdf".into(), urdf)],
            scenario,
            args: |_, s, _, d| strings(&["run", s, "--duration", d]),
        },
        16,
    );
}
