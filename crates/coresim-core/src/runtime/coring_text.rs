//! The coring verdict for people: one block of the run summary.

use super::coring::{CoreQuality, CoringSummary, Verdict};

/// Writes the verdict, the figures while coring, and Λ at the tool tip.
pub fn write(
    f: &mut std::fmt::Formatter<'_>,
    c: &CoringSummary,
    q: &CoreQuality,
) -> std::fmt::Result {
    match c.verdict {
        Verdict::Held if !c.started => {
            return writeln!(
                f,
                "  coring: NOT STARTED: the run ended at t = {:.3} s, before the tool was pressed on",
                c.time_s
            );
        }
        Verdict::Held => writeln!(
            f,
            "  coring: HELD the hole for {:.3} s (to t = {:.3} s)",
            c.cored_s, c.time_s
        )?,
        Verdict::Aborted => writeln!(
            f,
            "  coring: ABORTED at t = {:.3} s {}: {} ({})",
            c.time_s,
            if c.started {
                format!("after {:.3} s", c.cored_s)
            } else {
                "before the tool was pressed on".to_string()
            },
            c.reason.map_or("", |r| match r {
                super::Reason::Slip => "slip",
                super::Reason::Tip => "tip",
                super::Reason::Limit => "limit",
                super::Reason::LostContact => "lost contact",
            }),
            c.detail
        )?,
    }
    let (Some([rx, ry, rz]), Some([gx, gy, gz])) = (c.rock_force_n, c.grf_sum_n) else {
        return writeln!(
            f,
            "    no loads, core quality or Λ while coring: the tool was never pressed on"
        );
    };
    writeln!(
        f,
        "    while coring: rock on tool ({rx:.2}, {ry:.2}, {rz:.2}) N, GRF sum ({gx:.2}, {gy:.2}, {gz:.2}) N"
    )?;
    if let Some(why) = &c.shortfall {
        writeln!(f, "    {why}")?;
    }
    writeln!(
        f,
        "    tip drift from the hole: peak {:.3} mm, RMS {:.3} mm; tilt: peak {:.4} rad, RMS {:.4} rad",
        1e3 * q.lateral_drift_peak_m,
        1e3 * q.lateral_drift_rms_m,
        q.tilt_peak_rad,
        q.tilt_rms_rad
    )?;
    let Some(l) = c.lambda_kg else {
        return Ok(());
    };
    let along = match c.tool_effective_mass_kg {
        Some(m) => format!("{m:.3} kg"),
        None => "unbounded (the arm is singular along its axis: the rock feels the rover)".into(),
    };
    writeln!(
        f,
        "    effective mass at the tool tip along its axis {along} (1/(aᵀ·Λ⁻¹·a), the mass felt when \
         only the axis is pushed; Λ's diagonal holds the other directions fixed)"
    )?;
    writeln!(
        f,
        "    Λ (kg, world) = [{:.3} {:.3} {:.3}; {:.3} {:.3} {:.3}; {:.3} {:.3} {:.3}]",
        l[0][0], l[0][1], l[0][2], l[1][0], l[1][1], l[1][2], l[2][0], l[2][1], l[2][2]
    )
}
