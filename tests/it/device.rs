//! A haptic device on the rover through `--device`: the force sent back to the device is the opposite of
//! the coupling's force on the rover, scaled, and never above the device's limit; over UDP (wire format
//! v1) bad datagrams are dropped and counted while the simulation runs on.

use crate::common;

use std::net::UdpSocket;
use std::process::Command;
use std::time::{Duration, Instant};

use coresim::input::wire::{DeviceDatagram, FEEDBACK_LEN, FeedbackDatagram};
use coresim::math::DVec3;

use common::{json, vec3};

#[test]
fn a_scripted_hand_feels_minus_a_tenth_of_its_push_within_the_devices_limit() {
    let dir = common::scratch("device_script");
    let summary = dir.join("s.json");
    let device = format!(
        "script:{}/assets/devices/push_tool.ron",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "run",
            common::asset("rocky8_flat.ron").to_str().unwrap(),
            "--duration",
            "7",
        ])
        .args(["--device", &device, "--summary", summary.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let d = json(&summary)["device"].clone();
    let (rover, device_force) = (
        vec3(&d["rover_force_at_peak_n"]),
        vec3(&d["device_force_at_peak_n"]),
    );
    let peak = d["peak_device_force_n"].as_f64().unwrap();
    assert!(
        rover.length() > 105.6,
        "the hand pushed past the slip force: {rover:?}"
    );
    assert!(peak <= 12.0 + 1e-9, "the device's 12 N limit: {peak}");
    // Opposite to the rover's force; a tenth of it, clipped to 12 N.
    let wanted = -rover * 0.1;
    assert!(
        device_force.normalize().dot(wanted.normalize()) > 1.0 - 1e-9,
        "{device_force:?} vs {wanted:?}"
    );
    assert!((device_force.length() - wanted.length().min(12.0)).abs() < 1e-9);
    assert!(d["saturated_ticks"].as_u64().unwrap() > 0);
}

#[test]
fn over_udp_bad_datagrams_are_dropped_and_counted_and_replies_carry_the_reaction() {
    let dir = common::scratch("device_udp");
    let summary = dir.join("s.json");
    let port = UdpSocket::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let server = format!("127.0.0.1:{port}");
    let mut child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "run",
            common::asset("rocky8_flat.ron").to_str().unwrap(),
            "--duration",
            "3",
            "--realtime",
        ])
        .args([
            "--device",
            &format!("udp:{server}"),
            "--summary",
            summary.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let client = UdpSocket::bind("127.0.0.1:0").unwrap();
    client.set_nonblocking(true).unwrap();
    let (mut sequence, mut replies, mut bad_sent, mut stale_sent) = (1u64, Vec::new(), 0u64, 0u64);
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let start = Instant::now();
    while start.elapsed() < Duration::from_millis(2400) {
        let t = start.elapsed().as_secs_f64();
        // Engage at 0.2 s and push the handle 2 cm along −x over a second.
        let x = -0.02 * ((t - 0.3) / 1.0).clamp(0.0, 1.0);
        let d = DeviceDatagram {
            flags: u32::from(t > 0.2),
            sequence,
            device_time_s: t,
            position_m: DVec3::new(x, 0.0, 0.0),
            velocity_mps: DVec3::ZERO,
        };
        let _ = client.send_to(&d.encode(), &server);
        sequence += 1;
        if sequence % 50 == 0 {
            // Hostile traffic: random bytes of random length, a short one, a wrong magic, a stale one.
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let len = (seed % 120) as usize;
            let noise: Vec<u8> = (0..len).map(|i| (seed >> (i % 56)) as u8).collect();
            let mut wrong = d.encode();
            wrong[0] = b'X';
            let stale = DeviceDatagram {
                sequence: sequence - 10,
                ..d
            };
            for bytes in [&noise[..], &d.encode()[..40], &wrong[..]] {
                let _ = client.send_to(bytes, &server);
                bad_sent += 1;
            }
            let _ = client.send_to(&stale.encode(), &server);
            stale_sent += 1;
        }
        let mut buf = [0u8; 256];
        while let Ok((n, _)) = client.recv_from(&mut buf) {
            replies.push((n, buf));
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    assert!(child.wait().unwrap().success());
    assert!(!replies.is_empty(), "coresim answers the device");
    let mut felt = 0.0_f64;
    for (n, buf) in &replies {
        assert_eq!(*n, FEEDBACK_LEN);
        let f = FeedbackDatagram::decode(&buf[..*n]).expect("a valid CSF1 datagram");
        assert!(
            f.force_n.is_finite() && f.force_n.length() <= 12.0 + 1e-9,
            "{f:?}"
        );
        felt = felt.max(f.force_n.length());
        assert!(
            (f.ground_reaction_n.z - 228.97).abs() < 30.0,
            "the ground carries the rover: {f:?}"
        );
    }
    assert!(felt > 1.0, "the device felt the rover: {felt} N");
    let j = json(&summary);
    let link = &j["device"]["link"];
    let dropped = ["short", "wrong_magic", "malformed"]
        .iter()
        .map(|k| link[k].as_u64().unwrap())
        .sum::<u64>();
    assert!(
        dropped >= bad_sent * 9 / 10,
        "dropped {dropped} of {bad_sent} bad datagrams: {link}"
    );
    assert!(
        link["stale"].as_u64().unwrap() >= stale_sent * 9 / 10,
        "{link}"
    );
    assert!(link["accepted"].as_u64().unwrap() > 100, "{link}");
    assert_eq!(j["ticks"], 3000, "the simulation ran on");
}
