//! Tool specs (`tool --spec in.ron`; bases: `assets/tools/`), mutated.

use super::*;

#[test]
fn mutated_tool_specs_never_panic_hang_lie_or_lose_files() {
    fuzz_input(
        InputFuzz {
            name: "tool_specs",
            file: "in.ron",
            bases: bundled("tools"),
            scenario: String::new(),
            args: |dir, _, input, _| {
                let out = dir.join("tool").display().to_string();
                strings(&["tool", "--spec", input, "--duration=0.01", "--out", &out])
            },
        },
        24,
    );
}
