//! The per-tick traction evaluation never allocates (counted by a wrapping global allocator).

use crate::common;

use common::counting_alloc::allocations_during;
use coresim::soil::{ContactAngle, SoilSpec, WheelSoil, traction_n};

#[test]
fn six_wheel_traction_does_not_allocate() {
    let soil = SoilSpec::Preset("SandyLoam".into()).compile().unwrap();
    let wheels = [
        ContactAngle::default(),
        ContactAngle::Bekker,
        ContactAngle::SaiSinkage {
            theta_rad: 0.5,
            sinkage_m: 0.01,
        },
    ]
    .map(|contact_angle| WheelSoil {
        contact_angle,
        ..WheelSoil::ROCKY8
    });
    let loads = [30.0, 41.0, 36.0, 44.0, 33.0, 43.0];
    let (allocations, total) = allocations_during(|| {
        let mut total = 0.0;
        for _ in 0..1000 {
            for wheel in &wheels {
                for &w in &loads {
                    total += traction_n(&soil, wheel, w);
                }
            }
        }
        total
    });
    assert!(total > 0.0);
    assert_eq!(
        allocations, 0,
        "allocations during 18 000 traction evaluations"
    );
}
