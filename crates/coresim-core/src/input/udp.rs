//! The UDP device link (wire format v1, [`super::wire`]): a non-blocking socket the physics thread
//! polls once per tick. Each poll drains the pending datagrams (up to [`MAX_PER_POLL`]) into one
//! fixed buffer (no allocation), keeps the newest valid one, and drops and counts the rest;
//! [`UdpLink::reply`] answers the address of the last valid datagram. When the device falls silent
//! for longer than `timeout_s` the link's gain fades linearly to zero over `fade_s` (the coupling
//! multiplies its force by it: safe), and when datagrams come back it rises to one over `fade_s`
//! again, so a device that moved while silent is not yanked.
//!
//! Times are seconds on whatever monotonic clock the caller polls with (the paced physics thread's;
//! tests pass their own), so the link itself is deterministic.

use super::device::DeviceState;
use super::wire::{DEVICE_LEN, DeviceDatagram, FeedbackDatagram, WireError};
use serde::Serialize;
use std::io::ErrorKind;
use std::net::{SocketAddr, ToSocketAddrs, UdpSocket};

// The wire's engaged flag is the device's clutch button: the link passes the flags through as
// buttons.
const _: () = assert!(super::wire::DEVICE_ENGAGED == super::device::BUTTON_ENGAGED);

/// Where the link listens unless told otherwise: loopback only.
pub const DEFAULT_BIND: &str = "127.0.0.1:47800";

/// Receive buffer, bytes: larger than a datagram, so an oversized one reads as too long (the kernel
/// truncates what does not fit) rather than as a valid one.
const BUFFER_LEN: usize = 2 * DEVICE_LEN;

/// Most datagrams one poll reads, so a flood cannot hold the physics thread; the rest wait a tick.
pub const MAX_PER_POLL: usize = 256;

/// How the link treats silence.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkTiming {
    /// Silence after which the device counts as gone, s. Default 0.1 s: a 1 kHz device that missed
    /// 100 datagrams is gone, not jittery (loopback jitter on a loaded 2-core machine is a few ms).
    pub timeout_s: f64,
    /// Time the gain takes to fall from one to zero (and to rise back), s. Default 0.25 s.
    pub fade_s: f64,
}

impl Default for LinkTiming {
    fn default() -> Self {
        Self {
            timeout_s: 0.1,
            fade_s: 0.25,
        }
    }
}

/// Datagram counts, for the run summary (`device_link` object).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct LinkCounters {
    /// Datagrams read, good or bad.
    pub received: u64,
    /// Valid datagrams newer than every one before: each became the newest state.
    pub accepted: u64,
    /// Of the accepted, those overtaken by a newer one in the same poll (never applied).
    pub superseded: u64,
    /// Shorter than the format.
    pub short: u64,
    /// Not starting with `CSD1`.
    pub wrong_magic: u64,
    /// Longer than the format, carrying a non-finite number, or a position or velocity beyond
    /// `wire::MAX_DEVICE_POSITION_M` / `MAX_DEVICE_SPEED_MPS`.
    pub malformed: u64,
    /// Sequence older than or equal to the newest accepted.
    pub stale: u64,
    /// Times the device fell silent past the timeout.
    pub timeouts: u64,
    /// Receive calls that failed with an error other than "nothing pending".
    pub receive_errors: u64,
    /// Replies sent.
    pub replies: u64,
    /// Replies the socket refused (full buffer, unreachable peer).
    pub send_errors: u64,
}

/// What a poll found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkStatus {
    /// The newest valid device state (held through silence), `None` before the first.
    pub device: Option<DeviceState>,
    /// Its sequence.
    pub sequence: Option<u64>,
    /// Whether a new valid datagram arrived in this poll.
    pub fresh: bool,
    /// Whether the device is past the silence timeout.
    pub silent: bool,
    /// Gain in [0, 1] for the coupling's force.
    pub gain: f64,
}

/// A bad `--device` value.
#[derive(Debug, thiserror::Error)]
pub enum LinkError {
    #[error("--device `{value}`: {reason}")]
    Address { value: String, reason: String },
    #[error("device link `{field}` = {value} s: must be finite and {bound}")]
    Timing {
        field: &'static str,
        value: f64,
        bound: &'static str,
    },
    #[error("cannot open the UDP device link on {addr}: {source}")]
    Bind {
        addr: SocketAddr,
        #[source]
        source: std::io::Error,
    },
}

/// Parses `udp:HOST:PORT` (`udp:127.0.0.1:47800`, `udp:[::1]:47800`, `udp:localhost:47800`).
pub fn parse_device(value: &str) -> Result<SocketAddr, LinkError> {
    let bad = |reason: &str| LinkError::Address {
        value: value.to_string(),
        reason: reason.to_string(),
    };
    let rest = value
        .strip_prefix("udp:")
        .ok_or_else(|| bad("expected udp:HOST:PORT, e.g. udp:127.0.0.1:47800"))?;
    if let Ok(addr) = rest.parse::<SocketAddr>() {
        return Ok(addr);
    }
    let mut found = rest
        .to_socket_addrs()
        .map_err(|e| bad(&format!("not a HOST:PORT ({e})")))?;
    found
        .next()
        .ok_or_else(|| bad("the host resolves to no address"))
}

/// The link: one non-blocking socket and what it has heard.
#[derive(Debug)]
pub struct UdpLink {
    socket: UdpSocket,
    timing: LinkTiming,
    buffer: [u8; BUFFER_LEN],
    newest: Option<DeviceDatagram>,
    peer: Option<SocketAddr>,
    heard_s: Option<f64>,
    polled_s: Option<f64>,
    silent: bool,
    gain: f64,
    counters: LinkCounters,
}

impl UdpLink {
    /// Binds a non-blocking socket on `addr` (port 0: an ephemeral port, see [`Self::local_addr`]).
    pub fn bind(addr: SocketAddr, timing: LinkTiming) -> Result<Self, LinkError> {
        let t = &timing;
        if !(t.timeout_s.is_finite() && t.timeout_s > 0.0) {
            return Err(LinkError::Timing {
                field: "timeout_s",
                value: t.timeout_s,
                bound: "> 0",
            });
        }
        if !(t.fade_s.is_finite() && t.fade_s >= 0.0) {
            return Err(LinkError::Timing {
                field: "fade_s",
                value: t.fade_s,
                bound: "≥ 0",
            });
        }
        let bind = |source| LinkError::Bind { addr, source };
        let socket = UdpSocket::bind(addr).map_err(bind)?;
        socket.set_nonblocking(true).map_err(bind)?;
        Ok(Self {
            socket,
            timing,
            buffer: [0; BUFFER_LEN],
            newest: None,
            peer: None,
            heard_s: None,
            polled_s: None,
            silent: true,
            gain: 0.0,
            counters: LinkCounters::default(),
        })
    }

    /// The address the link listens on.
    pub fn local_addr(&self) -> std::io::Result<SocketAddr> {
        self.socket.local_addr()
    }

    /// Where replies go: the source of the last valid datagram.
    pub fn peer(&self) -> Option<SocketAddr> {
        self.peer
    }

    pub fn counters(&self) -> LinkCounters {
        self.counters
    }

    /// Drains every pending datagram at `now_s` (s, monotonic) and updates the silence gain.
    /// Allocation-free; never blocks.
    pub fn poll(&mut self, now_s: f64) -> LinkStatus {
        let mut fresh = false;
        for _ in 0..MAX_PER_POLL {
            let (len, from) = match self.socket.recv_from(&mut self.buffer) {
                Ok(got) => got,
                Err(e) if e.kind() == ErrorKind::WouldBlock => break,
                // An error queued on the socket (e.g. ICMP port unreachable): counted, read again
                // next tick.
                Err(_) => {
                    self.counters.receive_errors += 1;
                    break;
                }
            };
            self.counters.received += 1;
            match DeviceDatagram::decode(&self.buffer[..len]) {
                Err(WireError::Short(_)) => self.counters.short += 1,
                Err(WireError::WrongMagic) => self.counters.wrong_magic += 1,
                Err(WireError::Long(_) | WireError::NonFinite | WireError::OutOfRange) => {
                    self.counters.malformed += 1
                }
                Ok(d) => {
                    // After a timeout any sequence is welcome (a restarted device counts from 0).
                    let floor = self.newest.filter(|_| !self.silent || fresh);
                    if floor.is_some_and(|n| d.sequence <= n.sequence) {
                        self.counters.stale += 1;
                    } else {
                        if fresh {
                            self.counters.superseded += 1;
                        }
                        self.counters.accepted += 1;
                        self.newest = Some(d);
                        self.peer = Some(from);
                        fresh = true;
                    }
                }
            }
        }
        if fresh {
            self.heard_s = Some(now_s);
        }
        let silent = self
            .heard_s
            .is_none_or(|heard| now_s - heard > self.timing.timeout_s);
        if silent && !self.silent && self.heard_s.is_some() {
            self.counters.timeouts += 1;
        }
        self.silent = silent;
        let dt = self.polled_s.map_or(0.0, |last| (now_s - last).max(0.0));
        self.polled_s = Some(now_s);
        let step = if self.timing.fade_s > 0.0 {
            dt / self.timing.fade_s
        } else {
            1.0
        };
        let target = if silent { 0.0 } else { 1.0 };
        self.gain += (target - self.gain).clamp(-step, step);
        LinkStatus {
            device: self.newest.map(|d| DeviceState {
                position_m: d.position_m,
                velocity_mps: d.velocity_mps,
                buttons: d.flags,
            }),
            sequence: self.newest.map(|d| d.sequence),
            fresh,
            silent,
            gain: self.gain,
        }
    }

    /// Sends `feedback` to the last valid datagram's address, if any. Never blocks; a refused send
    /// is counted, not an error (the device may have gone).
    pub fn reply(&mut self, feedback: &FeedbackDatagram) {
        let Some(peer) = self.peer else { return };
        match self.socket.send_to(&feedback.encode(), peer) {
            Ok(_) => self.counters.replies += 1,
            Err(_) => self.counters.send_errors += 1,
        }
    }
}
