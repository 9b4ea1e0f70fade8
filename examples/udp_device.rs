//! Reference client for coresim's UDP device link (wire format v1, `coresim::input::wire`): it
//! plays the part of a haptic device, sending one 72-byte `CSD1` datagram per millisecond and
//! printing the 96-byte `CSF1` force coresim sends back.
//!
//! ```sh
//! cargo run --release --example udp_device -- [udp:127.0.0.1:47800] [SECONDS]
//! ```
//!
//! To bridge a real device, replace `handle()` below with your driver's calls (position and
//! velocity in the device's workspace, m and m/s; bit 0 of the flags while the user holds the
//! clutch) and send each reply's `force_n` (N, device frame, already within the device's limits) to
//! the driver's set-force call. Keep the sequence increasing; coresim drops older or repeated ones,
//! answers the address the last valid datagram came from, and fades its force to zero if you fall
//! silent.

use std::net::UdpSocket;
use std::time::{Duration, Instant};

use coresim::input::udp::{DEFAULT_BIND, parse_device};
use coresim::input::wire::{DEVICE_ENGAGED, DeviceDatagram, FEEDBACK_SATURATED, FeedbackDatagram};
use coresim::math::DVec3;

/// The scripted hand: engage at 0.5 s, then push 2 cm along −x over 3 s (smoothstep) and hold.
/// Returns position (m), velocity (m/s) and flags.
fn handle(t_s: f64) -> (DVec3, DVec3, u32) {
    let flags = if t_s >= 0.5 { DEVICE_ENGAGED } else { 0 };
    let s = ((t_s - 1.0) / 3.0).clamp(0.0, 1.0);
    let (h, dh) = (s * s * (3.0 - 2.0 * s), 6.0 * s * (1.0 - s) / 3.0);
    let travel = DVec3::new(-0.02, 0.0, 0.0);
    (travel * h, travel * dh, flags)
}

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args().skip(1);
    let target = args.next().unwrap_or_else(|| format!("udp:{DEFAULT_BIND}"));
    let seconds: f64 = args.next().map_or(Ok(10.0), |s| s.parse())?;
    let to = parse_device(&target)?;
    let socket = UdpSocket::bind(if to.is_ipv4() { "0.0.0.0:0" } else { "[::]:0" })?;
    socket.set_nonblocking(true)?;
    println!("device → {to} from {}, {seconds} s", socket.local_addr()?);
    let period = Duration::from_millis(1);
    let start = Instant::now();
    let mut buf = [0u8; 256];
    let mut last: Option<FeedbackDatagram> = None;
    let (mut replies, mut next_print) = (0u64, 0.0);
    for sequence in 1u64.. {
        let t = start.elapsed().as_secs_f64();
        if t >= seconds {
            break;
        }
        let (position_m, velocity_mps, flags) = handle(t);
        let datagram = DeviceDatagram {
            flags,
            sequence,
            device_time_s: t,
            position_m,
            velocity_mps,
        };
        socket.send_to(&datagram.encode(), to)?;
        while let Ok((len, _)) = socket.recv_from(&mut buf) {
            if let Ok(f) = FeedbackDatagram::decode(&buf[..len]) {
                replies += 1;
                last = Some(f);
            }
        }
        if t >= next_print {
            next_print += 0.1;
            match last {
                Some(f) => println!(
                    "t {t:6.2} s  hand x {:+.4} m  force on hand ({:+7.3}, {:+7.3}, {:+7.3}) N{}  \
                     tick {}  applied seq {}  GRF z {:.1} N",
                    position_m.x,
                    f.force_n.x,
                    f.force_n.y,
                    f.force_n.z,
                    if f.flags & FEEDBACK_SATURATED != 0 {
                        " (saturated)"
                    } else {
                        ""
                    },
                    f.tick,
                    f.sequence,
                    f.ground_reaction_n.z,
                ),
                None => println!("t {t:6.2} s  hand x {:+.4} m  no reply yet", position_m.x),
            }
        }
        let due = start + period * u32::try_from(sequence).unwrap_or(u32::MAX);
        if let Some(wait) = due.checked_duration_since(Instant::now()) {
            std::thread::sleep(wait);
        }
    }
    println!("{replies} replies");
    Ok(())
}
