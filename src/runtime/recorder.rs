//! Writes every snapshot to CSV: one row per tick, nothing dropped. Numbers are printed in Rust's
//! shortest round-trip form, so two identical runs give byte-identical files.

use std::io::Write;
use std::path::Path;

use crate::output::PartialFile;

use crate::sim::snapshot::{ARM_JOINTS, Snapshot, WHEEL_NAMES};

/// The CSV header, column names with units.
pub fn csv_header() -> String {
    let mut cols: Vec<String> = [
        "tick",
        "time_s",
        "chassis_x_m",
        "chassis_y_m",
        "chassis_z_m",
        "chassis_qw",
        "chassis_qx",
        "chassis_qy",
        "chassis_qz",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    cols.extend((0..ARM_JOINTS).map(|j| format!("joint{}_rad", j + 1)));
    cols.extend((0..ARM_JOINTS).map(|j| format!("joint{}_torque_nm", j + 1)));
    for w in WHEEL_NAMES {
        for c in [
            "fx_n",
            "fy_n",
            "fz_n",
            "px_m",
            "py_m",
            "pz_m",
            "normal_n",
            "slip_vx_mps",
            "slip_vy_mps",
            "slip_vz_mps",
            "slipping",
        ] {
            cols.push(format!("{w}_{c}"));
        }
    }
    for c in [
        "tool_fx_n",
        "tool_fy_n",
        "tool_fz_n",
        "tool_tx_nm",
        "tool_ty_nm",
        "tool_tz_nm",
        "applied_fx_n",
        "applied_fy_n",
        "applied_fz_n",
    ] {
        cols.push(c.to_string());
    }
    cols.join(",")
}

/// Appends snapshots to a CSV file, streamed to `PATH.partial` and renamed to `PATH` by
/// [`CsvRecorder::finish`] (see [`crate::output::partial`]).
pub struct CsvRecorder {
    out: PartialFile,
}

impl CsvRecorder {
    /// Creates (or truncates) `PATH.partial` and writes the header.
    pub fn create(path: &Path) -> std::io::Result<Self> {
        let mut out = PartialFile::create(path)?;
        writeln!(out, "{}", csv_header())?;
        Ok(Self { out })
    }

    /// The final path (the rows are in `PATH.partial` until [`CsvRecorder::finish`]).
    pub fn path(&self) -> &Path {
        self.out.target()
    }

    /// Writes one row.
    pub fn write(&mut self, s: &Snapshot) -> std::io::Result<()> {
        let o = &mut self.out;
        let p = s.body_poses[0];
        write!(
            o,
            "{},{},{},{},{},{},{},{},{}",
            s.tick,
            s.time_s,
            p.position.x,
            p.position.y,
            p.position.z,
            p.rotation.w,
            p.rotation.x,
            p.rotation.y,
            p.rotation.z
        )?;
        for v in s.joint_angles.iter().chain(&s.joint_torques) {
            write!(o, ",{v}")?;
        }
        for w in &s.wheels {
            let (f, pt, v) = (w.force, w.point, w.slip_velocity);
            write!(
                o,
                ",{},{},{},{},{},{},{},{},{},{},{}",
                f.x,
                f.y,
                f.z,
                pt.x,
                pt.y,
                pt.z,
                w.normal_n,
                v.x,
                v.y,
                v.z,
                u8::from(w.slipping)
            )?;
        }
        let (tf, tt) = (s.tool_mount_wrench.force, s.tool_mount_wrench.torque);
        let applied = s.applied[..s.applied_count]
            .iter()
            .map(|a| a.wrench.force)
            .sum::<glam::DVec3>();
        writeln!(
            o,
            ",{},{},{},{},{},{},{},{},{}",
            tf.x, tf.y, tf.z, tt.x, tt.y, tt.z, applied.x, applied.y, applied.z
        )
    }

    /// Flushes buffered rows to disk and gives the file its final name.
    pub fn finish(self) -> std::io::Result<()> {
        self.out.finish()
    }
}
