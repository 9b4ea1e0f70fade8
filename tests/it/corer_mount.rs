//! The compliant mount (paper section 6) against the percussive tool's load: lower peaks, same mean.

use coresim::corer::{MountParams, RotaryPercussiveParams, ToolSpec, Trace, TraceOptions, trace};

fn percussive(mount: Option<MountParams>) -> Trace {
    let spec = ToolSpec::RotaryPercussive(RotaryPercussiveParams {
        mount,
        ..Default::default()
    });
    trace(
        &spec,
        &TraceOptions {
            duration_s: 1.0,
            ..TraceOptions::for_tool(spec.kind())
        },
    )
    .unwrap()
}

/// Mean and peak of one load component over the second half (steady for both).
fn mean_and_peak(t: &Trace, pick: impl Fn(&coresim::corer::ToolLoad) -> f64) -> (f64, f64) {
    let late = &t.samples[t.samples.len() / 2..];
    let mean = late.iter().map(|s| pick(&s.load)).sum::<f64>() / late.len() as f64;
    let peak = late.iter().map(|s| pick(&s.load)).fold(f64::MIN, f64::max);
    (mean, peak)
}

#[test]
fn mount_lowers_the_percussive_peaks_and_keeps_the_mean() {
    let rigid = percussive(None);
    let mounted = percussive(Some(MountParams::default()));

    // Axial: 155 N preload plus a 200 N, 0.1 ms pulse 40 times a second. The 16 Hz mount spreads each
    // pulse's 0.013 N·s over its period: peaks fall from ≈ 355 N to within a few newtons of the mean.
    let (rigid_mean, rigid_peak) = mean_and_peak(&rigid, |l| l.axial_force_n);
    let (mount_mean, mount_peak) = mean_and_peak(&mounted, |l| l.axial_force_n);
    assert!(rigid_peak > 340.0, "rigid axial peak {rigid_peak}");
    assert!(
        mount_peak - mount_mean < 0.05 * (rigid_peak - rigid_mean),
        "mounted axial peak {mount_peak}"
    );
    assert!(
        (mount_mean - rigid_mean).abs() < 0.005 * rigid_mean,
        "axial mean {mount_mean} vs {rigid_mean}"
    );

    // Torque: the impacts' ripple is smaller through the mount, the mean the same.
    let (rigid_mean, rigid_peak) = mean_and_peak(&rigid, |l| l.torque_nm);
    let (mount_mean, mount_peak) = mean_and_peak(&mounted, |l| l.torque_nm);
    assert!(
        mount_peak - mount_mean < rigid_peak - rigid_mean,
        "torque peaks {mount_peak} vs {rigid_peak}"
    );
    assert!(
        (mount_mean - rigid_mean).abs() < 0.01 * rigid_mean,
        "torque mean {mount_mean} vs {rigid_mean}"
    );
}
