//! Force programs (`inject s.ron --script in.ron`; bases: `assets/programs/`), mutated.

use super::*;

#[test]
fn mutated_programs_never_panic_hang_lie_or_lose_files() {
    fuzz_input(
        InputFuzz {
            name: "programs",
            file: "in.ron",
            bases: bundled("programs"),
            scenario: std::fs::read_to_string(common::asset("rocky8_core_vertical.ron")).unwrap(),
            args: |_, s, input, d| strings(&["inject", s, "--script", input, "--duration", d]),
        },
        24,
    );
}
