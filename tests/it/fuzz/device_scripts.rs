//! Device scripts (`run s.ron --device script:in.ron`; bases: `assets/devices/`), mutated.

use super::*;

#[test]
fn mutated_device_scripts_never_panic_hang_lie_or_lose_files() {
    fuzz_input(
        InputFuzz {
            name: "device_scripts",
            file: "in.ron",
            bases: bundled("devices"),
            scenario: std::fs::read_to_string(common::asset("rocky8_flat.ron")).unwrap(),
            args: |_, s, input, d| {
                strings(&[
                    "run",
                    s,
                    "--duration",
                    d,
                    "--device",
                    &format!("script:{input}"),
                ])
            },
        },
        24,
    );
}
