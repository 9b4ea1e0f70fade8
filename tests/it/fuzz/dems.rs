//! CSV DEMs (a scenario on the heightfield `in.csv`; base: a gently sloped 12×12 grid), mutated.

use super::*;

/// A 12×12 CSV DEM, gently sloped, for the DEM cases.
fn dem_text() -> String {
    (0..12)
        .map(|r| {
            (0..12)
                .map(|c| format!("{:.3}", 0.01 * f64::from(r + c)))
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

/// The scenario a DEM case runs: Rocky 8 on `in.csv`.
const DEM_SCENARIO: &str = "Scenario(terrain: (surface: HeightField((source: Csv(path: \"in.csv\", height_scale: 1.0), \
     cell_m: 0.2))))";

#[test]
fn mutated_dems_never_panic_hang_lie_or_lose_files() {
    fuzz_input(
        InputFuzz {
            name: "dems",
            file: "in.csv",
            bases: vec![("a sloped 12×12 DEM".into(), dem_text())],
            scenario: DEM_SCENARIO.into(),
            args: |_, s, _, d| strings(&["run", s, "--duration", d]),
        },
        24,
    );
}
