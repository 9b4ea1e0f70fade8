//! `coresim run --replay RUN.csv` re-applies a recorded run's inputs and reproduces its record bit for
//! bit, whatever applied them (here the coring tool, pressing until the slipping rover pulls it off).

use crate::common;

use common::coresim;

#[test]
fn a_replayed_record_is_bit_identical_to_the_original() {
    let dir = common::scratch("replay");
    let (a, b) = (dir.join("a.csv"), dir.join("b.csv"));
    let scenario = dir.join("honeybee.ron");
    std::fs::write(&scenario, common::HONEYBEE_IDEAL_FORCE_RON).unwrap();
    let s = scenario.to_str().unwrap();
    let first = coresim(&[
        "run",
        s,
        "--record",
        a.to_str().unwrap(),
        "--push=0,20,0",
        "--push-at",
        "chassis",
    ]);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let second = coresim(&[
        "run",
        s,
        "--replay",
        a.to_str().unwrap(),
        "--record",
        b.to_str().unwrap(),
    ]);
    assert!(
        second.status.success(),
        "{}",
        String::from_utf8_lossy(&second.stderr)
    );
    let (ra, rb) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert_eq!(ra.len(), rb.len());
    assert!(ra == rb, "replay differs from the record");
    // The record does hold two loads at once (the push and the tool) and the tool's leaving the rock.
    let text = String::from_utf8(ra).unwrap();
    assert!(
        text.lines()
            .any(|l| l.contains(",chassis,") && l.contains(",tool,"))
    );
}

#[test]
fn a_record_that_is_not_one_is_refused_naming_the_file_and_line() {
    let dir = common::scratch("replay_bad");
    let good = dir.join("good.csv");
    let s = common::asset("rocky8_flat.ron");
    let s = s.to_str().unwrap();
    assert!(
        coresim(&[
            "run",
            s,
            "--duration",
            "0.01",
            "--record",
            good.to_str().unwrap(),
            "--push=1,0,0",
            "--push-start",
            "0"
        ])
        .status
        .success()
    );
    let not_csv = dir.join("not.csv");
    std::fs::write(&not_csv, "a,b,c\n1,2,3\n").unwrap();
    let out = coresim(&["run", s, "--replay", not_csv.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("not.csv") && err.contains("header"),
        "{err}"
    );
    // A load point that no rover has, on line 3.
    let text = std::fs::read_to_string(&good)
        .unwrap()
        .replacen(",tool,", ",wheel:zz,", 2);
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, text).unwrap();
    let out = coresim(&["run", s, "--replay", bad.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success()
            && err.contains("bad.csv:")
            && err.contains("load0_at")
            && err.contains("wheel:zz"),
        "{err}"
    );
}
