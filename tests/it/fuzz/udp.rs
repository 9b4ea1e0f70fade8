//! Device datagrams with finite extreme values (issue 19): a paced `run --device udp:127.0.0.1:0` is
//! sent a generated stream of well-formed datagrams whose positions, velocities, clocks, sequences and
//! flags are finite but extreme (zero, subnormal, `f64::MAX`, a handle 1 m or 1e300 m away, sequences
//! that wrap). However absurd, a device cannot end the run: it completes, does not diverge, writes a
//! summary with no non-finite number, and accounts for every datagram it read.

use super::*;

use std::io::{BufRead, BufReader};

use coresim::input::wire::DeviceDatagram;
use coresim::math::DVec3;

/// Cases per CI run (each a paced 0.4 s run).
const DEFAULT_CASES: u32 = 6;

/// Finite values that break things, and ordinary ones.
fn extreme() -> impl Strategy<Value = f64> {
    select(vec![
        0.0,
        -0.0,
        5e-324,
        f64::MIN_POSITIVE,
        1e-300,
        0.01,
        -0.02,
        0.999,
        1.0,
        -1.0,
        1.001,
        10.0,
        1e3,
        -1e6,
        1e300,
        -1e300,
        f64::MAX,
        f64::MIN,
    ])
}

fn vector() -> impl Strategy<Value = DVec3> {
    (extreme(), extreme(), extreme()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// A datagram; `sequence: None` counts up from the last one.
fn datagram() -> impl Strategy<Value = (u32, Option<u64>, f64, DVec3, DVec3)> {
    (
        select(vec![0u32, 1, 2, u32::MAX]),
        proptest::option::weighted(0.2, select(vec![0u64, 1, u64::MAX - 1, u64::MAX])),
        extreme(),
        vector(),
        vector(),
    )
}

#[test]
fn finite_extreme_datagrams_never_end_the_run_or_reach_the_outputs() {
    let root = common::scratch("fuzz_udp");
    let scenario = common::asset("rocky8_flat.ron");
    let tally = Tally::default();
    let start = Instant::now();
    let result = runner("udp", cases(DEFAULT_CASES))
        .run(&proptest::collection::vec(datagram(), 1..40), |stream| {
            count(&tally.tried);
            let dir = root.join(format!("case{:05}", tally.tried.load(Ordering::Relaxed)));
            std::fs::create_dir_all(&dir).unwrap();
            let summary = dir.join("summary.json");
            let mut child = Command::new(env!("CARGO_BIN_EXE_coresim"))
                .args(["run", &scenario.display().to_string(), "--realtime"])
                .args([
                    "--duration",
                    "0.4",
                    "--device",
                    "udp:127.0.0.1:0",
                    "--summary",
                ])
                .arg(&summary)
                .env("XDG_RUNTIME_DIR", "/tmp")
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .expect("coresim starts");
            let mut lines = BufReader::new(child.stderr.take().unwrap()).lines();
            let port: std::net::SocketAddr = loop {
                let line = lines.next().expect("a line naming the port").unwrap();
                if let Some(addr) = line.strip_prefix("--device: listening on udp:") {
                    break addr.trim().parse().expect("an address");
                }
            };
            let client = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
            let mut sequence = 1u64;
            let mut sent = 0u64;
            let sending = Instant::now();
            while sending.elapsed() < Duration::from_millis(250) {
                for &(flags, seq, device_time_s, position_m, velocity_mps) in &stream {
                    sequence = seq.unwrap_or(sequence.wrapping_add(1));
                    let d = DeviceDatagram {
                        flags,
                        sequence,
                        device_time_s,
                        position_m,
                        velocity_mps,
                    };
                    if client.send_to(&d.encode(), port).is_ok() {
                        sent += 1;
                    }
                }
                std::thread::sleep(Duration::from_millis(2));
            }
            let rest: Vec<String> = lines.map_while(Result::ok).collect();
            let what = format!("{} datagrams from {stream:?}", stream.len());
            let Some(out) = common::try_wait_limited(child, CASE_LIMIT) else {
                count(&tally.hangs);
                return Err(TestCaseError::fail(format!("hang: {what}")));
            };
            let err = rest.join("\n");
            if err.contains("panicked") || out.status.code() == Some(101) {
                count(&tally.panics);
                return Err(TestCaseError::fail(format!("panic: {what}\n{err}")));
            }
            if !out.status.success() {
                count(&tally.unclear);
                return Err(TestCaseError::fail(format!(
                    "the device ended the run: {what}\n{err}"
                )));
            }
            let json = common::json(&summary);
            if let Some(t) = non_finite_json(&json, "") {
                count(&tally.non_finite);
                return Err(TestCaseError::fail(format!(
                    "non-finite `{t}` in the summary: {what}"
                )));
            }
            prop_assert!(json["diverged"].is_null(), "diverged: {what}");
            let link = &json["device"]["link"];
            let n = |k: &str| link[k].as_u64().unwrap_or(0);
            let judged =
                n("accepted") + n("short") + n("wrong_magic") + n("malformed") + n("stale");
            prop_assert!(
                n("received") > 0 && n("received") <= sent && judged == n("received"),
                "every datagram read is accepted or counted as dropped ({sent} sent): {link}"
            );
            count(&tally.accepted);
            let _ = std::fs::remove_dir_all(&dir);
            Ok(())
        })
        .map_err(|e| e.to_string());
    print_tally("udp", start, &tally);
    if let Err(e) = result {
        panic!("{e}");
    }
}
