//! Writes every snapshot to CSV: one row per tick, nothing dropped. Numbers are printed in Rust's
//! shortest round-trip form, so two identical runs give byte-identical files.

use std::io::Write;
use std::path::Path;
use std::sync::Arc;

use crate::output::PartialFile;

use super::load_columns;
use crate::model::Model;
use crate::sim::snapshot::Snapshot;

/// The CSV header of `model`'s records, column names with units; wheel and joint columns are named by
/// the model's wheel and joint names.
pub fn csv_header(model: &Model) -> String {
    let names = &model.layout;
    let arm = names.arm;
    let (wheels, joints) = (&names.wheel_names, &names.joint_names);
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
    let arm_names = &joints[arm.first_dof..];
    cols.extend(arm_names.iter().map(|j| format!("{j}_rad")));
    cols.extend(arm_names.iter().map(|j| format!("{j}_torque_nm")));
    for w in wheels {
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
    // Velocities over the tick (v⁺). A record is read back only by the version that wrote it: replay
    // refuses any other header (`runtime::replay`), so column positions carry no promise.
    for c in [
        "chassis_vx_mps",
        "chassis_vy_mps",
        "chassis_vz_mps",
        "chassis_wx_radps",
        "chassis_wy_radps",
        "chassis_wz_radps",
    ] {
        cols.push(c.to_string());
    }
    for j in &joints[..arm.first_dof] {
        cols.push(format!("{j}_rad"));
    }
    for j in joints {
        cols.push(format!("{j}_radps"));
    }
    for c in [
        "tool_tip_x_m",
        "tool_tip_y_m",
        "tool_tip_z_m",
        "tool_tip_vx_mps",
        "tool_tip_vy_mps",
        "tool_tip_vz_mps",
    ] {
        cols.push(c.to_string());
    }
    for w in wheels {
        for c in ["vx_mps", "vy_mps", "vz_mps"] {
            cols.push(format!("{w}_{c}"));
        }
    }
    for c in [
        "rock_in_contact",
        "rock_fx_n",
        "rock_fy_n",
        "rock_fz_n",
        "rock_normal_n",
        "rock_slipping",
        "arm_in_ground_m",
    ] {
        cols.push(c.to_string());
    }
    for j in joints {
        cols.push(format!("{j}_at_stop"));
    }
    for j in joints {
        cols.push(format!("{j}_rate_limited"));
    }
    for j in arm_names {
        cols.push(format!("{j}_saturated"));
    }
    cols.extend(load_columns::header(model));
    if model.has_operation() {
        // The operation's phase (`-` between phases), last: a record without an operation is unchanged.
        cols.push("phase".to_string());
    }
    cols.join(",")
}

/// Appends snapshots to a CSV file, streamed to `PATH.partial` and renamed to `PATH` by
/// [`CsvRecorder::finish`] (see [`crate::output::partial`]).
pub struct CsvRecorder {
    out: PartialFile,
    model: Arc<Model>,
    /// The row's input fields, reused from row to row.
    inputs: String,
}

impl CsvRecorder {
    /// Creates (or truncates) `PATH.partial` and writes the header; `model` names the bodies loads act on.
    pub fn create(path: &Path, model: Arc<Model>) -> std::io::Result<Self> {
        let mut out = PartialFile::create(path)?;
        writeln!(out, "{}", csv_header(&model))?;
        Ok(Self {
            out,
            model,
            inputs: String::new(),
        })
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
        let applied = s.applied_force_sum();
        write!(
            o,
            ",{},{},{},{},{},{},{},{},{}",
            tf.x, tf.y, tf.z, tt.x, tt.y, tt.z, applied.x, applied.y, applied.z
        )?;
        let (v, w) = (s.chassis_velocity, s.chassis_angular_velocity);
        write!(o, ",{},{},{},{},{},{}", v.x, v.y, v.z, w.x, w.y, w.z)?;
        let rates = s.suspension_rates.iter().chain(&s.joint_rates);
        for x in s.suspension_angles.iter().chain(rates) {
            write!(o, ",{x}")?;
        }
        let (p, v) = (s.tool_tip, s.tool_tip_velocity);
        write!(o, ",{},{},{},{},{},{}", p.x, p.y, p.z, v.x, v.y, v.z)?;
        for w in &s.wheels {
            write!(o, ",{},{},{}", w.velocity.x, w.velocity.y, w.velocity.z)?;
        }
        let r = &s.rock;
        write!(
            o,
            ",{},{},{},{},{},{},{}",
            u8::from(r.in_contact),
            r.force.x,
            r.force.y,
            r.force.z,
            r.normal_n,
            u8::from(r.slipping),
            s.arm_in_ground_m
        )?;
        let flags = s.at_stop.iter().chain(&s.rate_limited);
        for b in flags.chain(&s.joint_saturated) {
            write!(o, ",{}", u8::from(*b))?;
        }
        self.inputs.clear();
        load_columns::write_fields(&self.model, &s.inputs, &mut self.inputs);
        write!(o, "{}", self.inputs)?;
        if self.model.has_operation() {
            write!(o, ",{}", self.model.phase_at(s.time_s).unwrap_or("-"))?;
        }
        writeln!(o)
    }

    /// Flushes buffered rows to disk and gives the file its final name.
    pub fn finish(self) -> std::io::Result<()> {
        self.out.finish()
    }
}
