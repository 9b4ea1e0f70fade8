//! Study plans (`study in.ron`), mutated: two small plans on `rocky8_flat.ron` (a verdict over μ, a
//! peak traction over a grid of two factors), run for `--set duration_s=D`, one thread.

use super::*;

#[test]
fn mutated_study_plans_never_panic_hang_lie_or_lose_files() {
    let flat = common::asset("rocky8_flat.ron").display().to_string();
    let bases = vec![
        (
            "verdict over mu".into(),
            format!(
                "Study(name: \"fuzz\", scenario: \"{flat}\", factors: [(path: \"friction.static_mu\", \
                 levels: Numbers([0.5, 0.8]))], design: Grid, responses: [Verdict, TipMargin])"
            ),
        ),
        (
            "grid of two factors".into(),
            format!(
                "Study(name: \"fuzz grid\", scenario: \"{flat}\", factors: [(path: \
                 \"friction.static_mu\", levels: Range(0.5, 0.9, 2)), (path: \"gravity_mps2\", levels: \
                 Numbers([3.693]))], design: Grid, responses: [PeakTraction])"
            ),
        ),
    ];
    fuzz_input(
        InputFuzz {
            name: "study_plans",
            file: "in.ron",
            bases,
            scenario: String::new(),
            args: |dir, _, input, d| {
                let out = dir.join("study").display().to_string();
                let set = format!("duration_s={d}");
                strings(&[
                    "study",
                    input,
                    "--out",
                    &out,
                    "--threads",
                    "1",
                    "--set",
                    &set,
                ])
            },
        },
        24,
    );
}
