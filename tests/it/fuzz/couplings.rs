//! Virtual couplings (`run s.ron --device script:push_tool.ron --coupling in.ron`), mutated.

use super::*;

#[test]
fn mutated_couplings_never_panic_hang_lie_or_lose_files() {
    let bases = vec![
        ("default coupling".into(), "Coupling()".into()),
        (
            "chassis coupling".into(),
            "Coupling(point: Chassis, workspace_scale: 5.0, stiffness_n_per_m: 2000.0, \
             damping_ns_per_m: 10.0, force_scale: 0.1)"
                .into(),
        ),
    ];
    fuzz_input(
        InputFuzz {
            name: "couplings",
            file: "in.ron",
            bases,
            scenario: std::fs::read_to_string(common::asset("rocky8_flat.ron")).unwrap(),
            args: |_, s, input, d| {
                let script = format!("script:{}", asset_file("devices/push_tool.ron"));
                strings(&[
                    "run",
                    s,
                    "--duration",
                    d,
                    "--device",
                    &script,
                    "--coupling",
                    input,
                ])
            },
        },
        24,
    );
}
