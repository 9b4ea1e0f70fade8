//! UDP device link, wire format v1: one datagram each way per tick, little-endian, fixed size.
//!
//! device → coresim, [`DEVICE_LEN`] = 72 bytes ([`DeviceDatagram`]):
//!
//! | offset | type | field |
//! |---|---|---|
//! | 0 | `[u8; 4]` | magic `b"CSD1"` |
//! | 4 | u32 | flags: bit 0 engaged |
//! | 8 | u64 | sequence (increasing) |
//! | 16 | f64 | device time, s |
//! | 24 | f64 × 3 | position, m, device workspace |
//! | 48 | f64 × 3 | velocity, m/s, device workspace |
//!
//! coresim → device, [`FEEDBACK_LEN`] = 96 bytes ([`FeedbackDatagram`]), to the address of the last
//! valid device datagram:
//!
//! | offset | type | field |
//! |---|---|---|
//! | 0 | `[u8; 4]` | magic `b"CSF1"` |
//! | 4 | u32 | flags: bit 0 coupling active, bit 1 force saturated, bit 2 rover slipping |
//! | 8 | u64 | sequence of the device datagram last applied |
//! | 16 | u64 | tick |
//! | 24 | f64 × 3 | force to render on the device, N, device frame |
//! | 48 | f64 × 3 | coupled point position, m, world |
//! | 72 | f64 × 3 | sum of ground reaction forces, N, world |
//!
//! A datagram of another length, with another magic, with a non-finite number, or with a position or
//! velocity beyond [`MAX_DEVICE_POSITION_M`] / [`MAX_DEVICE_SPEED_MPS`] is refused.

use crate::math::DVec3;

/// Magic of a device → coresim datagram.
pub const DEVICE_MAGIC: [u8; 4] = *b"CSD1";
/// Magic of a coresim → device datagram.
pub const FEEDBACK_MAGIC: [u8; 4] = *b"CSF1";
/// Bytes in a device datagram.
pub const DEVICE_LEN: usize = 72;
/// Bytes in a feedback datagram.
pub const FEEDBACK_LEN: usize = 96;

/// Device flag bit 0: the user holds the device engaged.
pub const DEVICE_ENGAGED: u32 = 1;
/// Feedback flag bit 0: the coupling is rendering force.
pub const FEEDBACK_ACTIVE: u32 = 1;
/// Feedback flag bit 1: the device force was clipped to the device's max force.
pub const FEEDBACK_SATURATED: u32 = 1 << 1;
/// Feedback flag bit 2: the rover is slipping.
pub const FEEDBACK_SLIPPING: u32 = 1 << 2;

/// What a device sends each tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DeviceDatagram {
    pub flags: u32,
    pub sequence: u64,
    /// The device's own clock, s.
    pub device_time_s: f64,
    /// m, device workspace.
    pub position_m: DVec3,
    /// m/s, device workspace.
    pub velocity_mps: DVec3,
}

/// What coresim sends back each tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FeedbackDatagram {
    pub flags: u32,
    /// Sequence of the device datagram last applied.
    pub sequence: u64,
    /// Physics tick.
    pub tick: u64,
    /// Force to render, N, device frame.
    pub force_n: DVec3,
    /// Coupled point, m, world.
    pub point_m: DVec3,
    /// Sum of the wheels' ground reaction forces, N, world.
    pub ground_reaction_n: DVec3,
}

/// Why a datagram was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum WireError {
    #[error("datagram of {0} bytes is shorter than the format's")]
    Short(usize),
    #[error("datagram does not start with the format's magic")]
    WrongMagic,
    #[error("datagram of {0} bytes is longer than the format's")]
    Long(usize),
    #[error("datagram carries a non-finite number")]
    NonFinite,
    #[error("datagram's position or velocity is beyond what a hand-held device reaches")]
    OutOfRange,
}

/// Farthest a device's reported position may lie from its workspace origin, m: desktop haptic
/// devices reach about 0.2 m and the largest grounded ones about 1 m; beyond it the number is a
/// fault (at the default 5× workspace scale it would stretch the coupling spring metres; the
/// coupling's clip on the rover force bounds what lies within).
pub const MAX_DEVICE_POSITION_M: f64 = 1.0;

/// Fastest a device's reported velocity may be, m/s: a hand moves under 3 m/s.
pub const MAX_DEVICE_SPEED_MPS: f64 = 10.0;

fn put_u32(b: &mut [u8], at: usize, v: u32) {
    b[at..at + 4].copy_from_slice(&v.to_le_bytes());
}
fn put_u64(b: &mut [u8], at: usize, v: u64) {
    b[at..at + 8].copy_from_slice(&v.to_le_bytes());
}
fn put_f64(b: &mut [u8], at: usize, v: f64) {
    b[at..at + 8].copy_from_slice(&v.to_le_bytes());
}
fn put_vec(b: &mut [u8], at: usize, v: DVec3) {
    for (i, x) in v.to_array().into_iter().enumerate() {
        put_f64(b, at + 8 * i, x);
    }
}
fn get_u32(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
}
fn get_u64(b: &[u8], at: usize) -> u64 {
    let mut x = [0; 8];
    x.copy_from_slice(&b[at..at + 8]);
    u64::from_le_bytes(x)
}
fn get_f64(b: &[u8], at: usize) -> f64 {
    f64::from_bits(get_u64(b, at))
}
fn get_vec(b: &[u8], at: usize) -> DVec3 {
    DVec3::new(get_f64(b, at), get_f64(b, at + 8), get_f64(b, at + 16))
}

/// Checks length and magic (in the order a reader meets them: short, magic, long).
fn frame(b: &[u8], len: usize, magic: [u8; 4]) -> Result<(), WireError> {
    if b.len() < len {
        Err(WireError::Short(b.len()))
    } else if b[..4] != magic {
        Err(WireError::WrongMagic)
    } else if b.len() > len {
        Err(WireError::Long(b.len()))
    } else {
        Ok(())
    }
}

impl DeviceDatagram {
    pub fn encode(&self) -> [u8; DEVICE_LEN] {
        let mut b = [0; DEVICE_LEN];
        b[..4].copy_from_slice(&DEVICE_MAGIC);
        put_u32(&mut b, 4, self.flags);
        put_u64(&mut b, 8, self.sequence);
        put_f64(&mut b, 16, self.device_time_s);
        put_vec(&mut b, 24, self.position_m);
        put_vec(&mut b, 48, self.velocity_mps);
        b
    }

    pub fn decode(b: &[u8]) -> Result<Self, WireError> {
        frame(b, DEVICE_LEN, DEVICE_MAGIC)?;
        let d = Self {
            flags: get_u32(b, 4),
            sequence: get_u64(b, 8),
            device_time_s: get_f64(b, 16),
            position_m: get_vec(b, 24),
            velocity_mps: get_vec(b, 48),
        };
        if !(d.device_time_s.is_finite() && d.position_m.is_finite() && d.velocity_mps.is_finite())
        {
            Err(WireError::NonFinite)
        } else if d.position_m.length() > MAX_DEVICE_POSITION_M
            || d.velocity_mps.length() > MAX_DEVICE_SPEED_MPS
        {
            Err(WireError::OutOfRange)
        } else {
            Ok(d)
        }
    }

    /// Whether the engaged bit is set.
    pub fn engaged(&self) -> bool {
        self.flags & DEVICE_ENGAGED != 0
    }
}

impl FeedbackDatagram {
    pub fn encode(&self) -> [u8; FEEDBACK_LEN] {
        let mut b = [0; FEEDBACK_LEN];
        b[..4].copy_from_slice(&FEEDBACK_MAGIC);
        put_u32(&mut b, 4, self.flags);
        put_u64(&mut b, 8, self.sequence);
        put_u64(&mut b, 16, self.tick);
        put_vec(&mut b, 24, self.force_n);
        put_vec(&mut b, 48, self.point_m);
        put_vec(&mut b, 72, self.ground_reaction_n);
        b
    }

    pub fn decode(b: &[u8]) -> Result<Self, WireError> {
        frame(b, FEEDBACK_LEN, FEEDBACK_MAGIC)?;
        let f = Self {
            flags: get_u32(b, 4),
            sequence: get_u64(b, 8),
            tick: get_u64(b, 16),
            force_n: get_vec(b, 24),
            point_m: get_vec(b, 48),
            ground_reaction_n: get_vec(b, 72),
        };
        if f.force_n.is_finite() && f.point_m.is_finite() && f.ground_reaction_n.is_finite() {
            Ok(f)
        } else {
            Err(WireError::NonFinite)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f64_at(b: &[u8], at: usize) -> f64 {
        f64::from_le_bytes(b[at..at + 8].try_into().unwrap())
    }
    fn u64_at(b: &[u8], at: usize) -> u64 {
        u64::from_le_bytes(b[at..at + 8].try_into().unwrap())
    }
    fn u32_at(b: &[u8], at: usize) -> u32 {
        u32::from_le_bytes(b[at..at + 4].try_into().unwrap())
    }

    fn device() -> DeviceDatagram {
        DeviceDatagram {
            flags: 0x0102_0301,
            sequence: 0x1122_3344_5566_7788,
            device_time_s: 12.5,
            position_m: DVec3::new(0.01, -0.02, 0.03),
            velocity_mps: DVec3::new(-1.5, 2.5, -3.5),
        }
    }

    #[test]
    fn the_device_datagram_has_every_field_at_its_offset() {
        let b = device().encode();
        assert_eq!(b.len(), 72);
        assert_eq!(&b[0..4], b"CSD1");
        assert_eq!(u32_at(&b, 4), 0x0102_0301);
        assert_eq!(b[4], 0x01, "little-endian: the engaged bit is in byte 4");
        assert_eq!(u64_at(&b, 8), 0x1122_3344_5566_7788);
        assert_eq!(b[8], 0x88);
        assert_eq!(f64_at(&b, 16), 12.5);
        assert_eq!(
            [f64_at(&b, 24), f64_at(&b, 32), f64_at(&b, 40)],
            [0.01, -0.02, 0.03]
        );
        assert_eq!(
            [f64_at(&b, 48), f64_at(&b, 56), f64_at(&b, 64)],
            [-1.5, 2.5, -3.5]
        );
        assert_eq!(DeviceDatagram::decode(&b), Ok(device()));
        assert!(device().engaged());
    }

    #[test]
    fn the_feedback_datagram_has_every_field_at_its_offset() {
        let f = FeedbackDatagram {
            flags: FEEDBACK_ACTIVE | FEEDBACK_SLIPPING,
            sequence: 77,
            tick: 0xA0B0_C0D0_E0F0_0102,
            force_n: DVec3::new(1.0, 2.0, 3.0),
            point_m: DVec3::new(4.0, 5.0, 6.0),
            ground_reaction_n: DVec3::new(7.0, 8.0, 229.0),
        };
        let b = f.encode();
        assert_eq!(b.len(), 96);
        assert_eq!(&b[0..4], b"CSF1");
        assert_eq!(u32_at(&b, 4), 0b101);
        assert_eq!(u64_at(&b, 8), 77);
        assert_eq!(u64_at(&b, 16), 0xA0B0_C0D0_E0F0_0102);
        assert_eq!(b[16], 0x02, "little-endian tick");
        let at = |o: usize| [f64_at(&b, o), f64_at(&b, o + 8), f64_at(&b, o + 16)];
        assert_eq!(at(24), [1.0, 2.0, 3.0]);
        assert_eq!(at(48), [4.0, 5.0, 6.0]);
        assert_eq!(at(72), [7.0, 8.0, 229.0]);
        assert_eq!(FeedbackDatagram::decode(&b), Ok(f));
        assert_eq!(FEEDBACK_SATURATED, 2);
    }

    #[test]
    fn bad_datagrams_are_refused_with_the_reason() {
        let b = device().encode();
        assert_eq!(DeviceDatagram::decode(&b[..71]), Err(WireError::Short(71)));
        assert_eq!(DeviceDatagram::decode(&[]), Err(WireError::Short(0)));
        let mut long = [0u8; 80];
        long[..72].copy_from_slice(&b);
        assert_eq!(DeviceDatagram::decode(&long), Err(WireError::Long(80)));
        let mut magic = b;
        magic[3] = b'2';
        assert_eq!(DeviceDatagram::decode(&magic), Err(WireError::WrongMagic));
        let mut nan = b;
        nan[32..40].copy_from_slice(&f64::NAN.to_le_bytes());
        assert_eq!(DeviceDatagram::decode(&nan), Err(WireError::NonFinite));
        let feedback = FeedbackDatagram::default().encode();
        assert_eq!(
            DeviceDatagram::decode(&feedback),
            Err(WireError::WrongMagic)
        );
        assert_eq!(FeedbackDatagram::decode(&b), Err(WireError::Short(72)));
    }
}
