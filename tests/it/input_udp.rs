//! The UDP device link on loopback with a real client socket (127.0.0.1, ephemeral ports): newest
//! datagram wins, every bad one is dropped and counted, replies reach the client, silence fades the
//! gain to zero and the device's return brings it back.

use std::net::{SocketAddr, UdpSocket};
use std::time::Duration;

use coresim::input::udp::{LinkTiming, UdpLink, parse_device};
use coresim::input::wire::{DEVICE_MAGIC, DeviceDatagram, FEEDBACK_LEN, FeedbackDatagram};
use coresim::math::DVec3;

fn link() -> UdpLink {
    UdpLink::bind("127.0.0.1:0".parse().unwrap(), LinkTiming::default()).expect("bind loopback")
}

fn client(link: &UdpLink) -> (UdpSocket, SocketAddr) {
    let socket = UdpSocket::bind("127.0.0.1:0").expect("client socket");
    socket
        .set_read_timeout(Some(Duration::from_secs(2)))
        .unwrap();
    (socket, link.local_addr().unwrap())
}

fn datagram(sequence: u64, x: f64) -> [u8; 72] {
    DeviceDatagram {
        flags: 1,
        sequence,
        device_time_s: sequence as f64 * 1e-3,
        position_m: DVec3::new(x, 0.0, 0.0),
        velocity_mps: DVec3::ZERO,
    }
    .encode()
}

/// Polls until `n` datagrams have been read (loopback delivery is fast but not instant).
fn poll_until_received(link: &mut UdpLink, now_s: f64, n: u64) -> coresim::input::udp::LinkStatus {
    let mut status = link.poll(now_s);
    let mut tries = 0;
    while link.counters().received < n {
        std::thread::sleep(Duration::from_millis(1));
        let next = link.poll(now_s);
        status.fresh |= next.fresh;
        status.device = next.device;
        status.sequence = next.sequence;
        tries += 1;
        assert!(
            tries < 2000,
            "datagrams never arrived: {:?}",
            link.counters()
        );
    }
    status
}

#[test]
fn the_newest_valid_datagram_wins_and_the_reply_reaches_its_sender() {
    let mut link = link();
    let (client, to) = client(&link);
    for seq in 1..=3 {
        client
            .send_to(&datagram(seq, seq as f64 * 0.01), to)
            .unwrap();
    }
    let status = poll_until_received(&mut link, 0.0, 3);
    assert!(status.fresh);
    assert_eq!(status.sequence, Some(3));
    assert_eq!(
        status.device.unwrap().position_m,
        DVec3::new(0.03, 0.0, 0.0)
    );
    assert!(
        status.device.unwrap().buttons & 1 == 1,
        "engaged flag carried"
    );
    let c = link.counters();
    assert_eq!((c.accepted, c.stale), (3, 0));
    assert_eq!(link.peer(), Some(client.local_addr().unwrap()));
    link.reply(&FeedbackDatagram {
        sequence: 3,
        tick: 42,
        force_n: DVec3::new(-1.0, 0.0, 0.0),
        ..FeedbackDatagram::default()
    });
    let mut buf = [0u8; 200];
    let (len, from) = client.recv_from(&mut buf).expect("a reply");
    assert_eq!(len, FEEDBACK_LEN);
    assert_eq!(from, to);
    let reply = FeedbackDatagram::decode(&buf[..len]).unwrap();
    assert_eq!((reply.sequence, reply.tick), (3, 42));
    assert_eq!(link.counters().replies, 1);
}

#[test]
fn stale_sequences_and_a_seeded_burst_of_garbage_are_dropped_and_counted() {
    let mut link = link();
    let (client, to) = client(&link);
    client.send_to(&datagram(10, 0.1), to).unwrap();
    poll_until_received(&mut link, 0.0, 1);
    // Older and equal sequences: stale.
    client.send_to(&datagram(9, 0.9), to).unwrap();
    client.send_to(&datagram(10, 0.9), to).unwrap();
    let status = poll_until_received(&mut link, 0.001, 3);
    assert!(!status.fresh);
    assert_eq!(status.sequence, Some(10));
    assert_eq!(link.counters().stale, 2);
    // A seeded burst: random lengths and bytes, some behind the right magic.
    let mut seed: u64 = 0x5eed_c0de;
    let mut next = || {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (seed >> 33) as u32
    };
    let (mut short, mut magic, mut long) = (0, 0, 0);
    let mut sent = 3;
    for i in 0..300 {
        // Drained every 50 datagrams, as a tick loop would: a kernel receive buffer holds a few
        // hundred small datagrams at most.
        if i % 50 == 49 {
            poll_until_received(&mut link, 0.002, sent);
        }
        let len = (next() % 160) as usize;
        let mut bytes: Vec<u8> = (0..len).map(|_| next() as u8).collect();
        if len >= 4 && next() % 2 == 0 {
            bytes[..4].copy_from_slice(&DEVICE_MAGIC);
        }
        match len {
            0..72 => short += 1,
            _ if bytes[..4] != DEVICE_MAGIC => magic += 1,
            72 => continue, // a random 72-byte body could decode; keep the burst unambiguous
            _ => long += 1,
        }
        client.send_to(&bytes, to).unwrap();
        sent += 1;
    }
    client.send_to(&datagram(11, 0.11), to).unwrap();
    sent += 1;
    let status = poll_until_received(&mut link, 0.002, sent);
    let c = link.counters();
    assert_eq!(
        (c.short, c.wrong_magic, c.malformed),
        (short, magic, long),
        "{c:?}"
    );
    assert!(
        short > 50 && magic > 20 && long > 20,
        "the burst covers every kind"
    );
    assert_eq!(c.accepted, 2, "only sequences 10 and 11");
    assert_eq!(status.sequence, Some(11));
    assert_eq!(status.device.unwrap().position_m.x, 0.11);
    assert_eq!(
        c.received,
        c.accepted + c.stale + c.short + c.wrong_magic + c.malformed,
        "every datagram is accounted for"
    );
}

#[test]
fn silence_fades_the_gain_to_zero_and_the_device_coming_back_restores_it() {
    let timing = LinkTiming::default();
    let mut link = UdpLink::bind("127.0.0.1:0".parse().unwrap(), timing).unwrap();
    let (client, to) = client(&link);
    assert_eq!(link.poll(0.0).gain, 0.0, "no device yet: no force");
    client.send_to(&datagram(1, 0.0), to).unwrap();
    poll_until_received(&mut link, 0.0, 1);
    // Fresh: the gain rises to 1 over fade_s.
    let mut t = 0.0;
    let mut seq = 2;
    let mut last = 0.0;
    while t < timing.fade_s + 0.01 {
        t += 0.001;
        client.send_to(&datagram(seq, 0.0), to).unwrap();
        seq += 1;
        let status = poll_until_received(&mut link, t, seq - 1);
        assert!(status.gain >= last, "rises monotonically");
        last = status.gain;
    }
    assert_eq!(last, 1.0);
    // Silent: full gain until the timeout, then a linear fade to zero over fade_s.
    let heard = t;
    let mut gains = Vec::new();
    while t < heard + timing.timeout_s + timing.fade_s + 0.05 {
        t += 0.001;
        let status = link.poll(t);
        gains.push((t - heard, status.gain, status.silent));
    }
    for &(since, gain, silent) in &gains {
        if since <= timing.timeout_s - 1e-9 {
            assert_eq!(gain, 1.0, "{since} s after the last datagram");
            assert!(!silent);
        } else if since > timing.timeout_s + timing.fade_s + 0.002 {
            assert_eq!(gain, 0.0, "faded out {since} s after the last datagram");
            assert!(silent);
        }
    }
    let drop_per_tick = gains
        .windows(2)
        .map(|w| w[0].1 - w[1].1)
        .fold(0.0, f64::max);
    assert!(
        (drop_per_tick - 0.001 / timing.fade_s).abs() < 1e-9,
        "fades over fade_s, not at once: {drop_per_tick} per tick"
    );
    assert_eq!(link.counters().timeouts, 1);
    // Back (a restarted device counting from 1 again is accepted after the timeout).
    client.send_to(&datagram(1, 0.02), to).unwrap();
    let n = link.counters().received + 1;
    let status = poll_until_received(&mut link, t + 0.001, n);
    assert!(status.fresh && !status.silent);
    assert_eq!(status.sequence, Some(1));
    assert!(
        status.gain > 0.0 && status.gain < 0.01,
        "eases back in: {}",
        status.gain
    );
}

#[test]
fn device_addresses_parse_as_the_issue_writes_them() {
    assert_eq!(
        parse_device("udp:127.0.0.1:47800").unwrap(),
        "127.0.0.1:47800".parse::<SocketAddr>().unwrap()
    );
    assert_eq!(parse_device("udp:[::1]:5").unwrap().port(), 5);
    let e = parse_device("tcp:127.0.0.1:47800").unwrap_err().to_string();
    assert_eq!(
        e,
        "--device `tcp:127.0.0.1:47800`: expected udp:HOST:PORT, e.g. udp:127.0.0.1:47800"
    );
    assert!(parse_device("udp:127.0.0.1").is_err(), "a port is required");
    let bad = LinkTiming {
        timeout_s: f64::NAN,
        ..LinkTiming::default()
    };
    let e = UdpLink::bind("127.0.0.1:0".parse().unwrap(), bad)
        .unwrap_err()
        .to_string();
    assert_eq!(e, "device link `timeout_s` = NaN s: must be finite and > 0");
    assert_eq!(coresim::input::udp::DEFAULT_BIND, "127.0.0.1:47800");
}
