//! Replayed records (`run s.ron --replay in.csv`; base: a 0.02 s record of `rocky8_flat.ron`), mutated.

use super::*;

#[test]
fn mutated_replays_never_panic_hang_lie_or_lose_files() {
    let dir = common::scratch("fuzz_replay_base");
    let record = dir.join("flat.csv");
    let flat = common::asset("rocky8_flat.ron");
    let made = common::coresim(&[
        "run",
        &flat.display().to_string(),
        "--duration",
        "0.02",
        "--record",
        &record.display().to_string(),
    ]);
    assert!(made.status.success(), "the record to replay is written");
    fuzz_input(
        InputFuzz {
            name: "replays",
            file: "in.csv",
            bases: vec![(
                "a record of rocky8_flat".into(),
                std::fs::read_to_string(&record).unwrap(),
            )],
            scenario: std::fs::read_to_string(&flat).unwrap(),
            args: |_, s, input, _| strings(&["run", s, "--replay", input]),
        },
        24,
    );
}
