//! `Corer::advance` allocates nothing and is deterministic.

use crate::common;

use common::counting_alloc::allocations_during;
use coresim::corer::{
    Corer, MountParams, RotaryFrictionParams, RotaryPercussiveParams, ToolSpec, UltrasonicParams,
};

fn specs() -> Vec<ToolSpec> {
    let mount = Some(MountParams::default());
    vec![
        ToolSpec::RotaryFriction(RotaryFrictionParams::default()),
        ToolSpec::RotaryPercussive(RotaryPercussiveParams::default()),
        ToolSpec::RotaryPercussive(RotaryPercussiveParams {
            mount: mount.clone(),
            ..Default::default()
        }),
        ToolSpec::Ultrasonic(UltrasonicParams {
            mount,
            ..Default::default()
        }),
    ]
}

#[test]
fn advance_never_allocates() {
    // The counter sees allocations at all.
    assert!(allocations_during(|| vec![0u8; 16]).0 >= 1);
    for spec in specs() {
        let mut corer = Corer::new(&spec).unwrap();
        // 200 ticks cover impacts (one every 25 ms), stick-slip switches and free-mass hops.
        let (allocations, sum) = allocations_during(|| {
            (0..200)
                .map(|_| corer.advance(0.001).torque_nm)
                .sum::<f64>()
        });
        assert_eq!(allocations, 0, "{:?} allocated", spec.kind());
        assert!(sum.is_finite());
    }
}

#[test]
fn same_spec_gives_the_same_numbers() {
    for spec in specs() {
        let (mut a, mut b) = (Corer::new(&spec).unwrap(), Corer::new(&spec).unwrap());
        for _ in 0..300 {
            assert_eq!(a.advance(0.001), b.advance(0.001), "{:?}", spec.kind());
        }
        assert_eq!(a.events(), b.events());
    }
}
