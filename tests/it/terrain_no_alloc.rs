//! A tick on rough ground with rocks and soil regions allocates nothing (the terrain queries included).

use crate::common;

use common::counting_alloc::allocations_during;

#[test]
fn a_tick_on_rough_ground_with_rocks_and_soil_regions_does_not_allocate() {
    use coresim::math::DVec3;
    use coresim::runtime::{ForceSource, ProgramSource, tick_once};
    let mut s = common::scenario("rocky8_rough.ron");
    s.soil = Some(coresim::soil::SoilSpec::Preset("VK2".into()));
    s.terrain.soil_regions = common::scenario("rocky8_mixed_soil.ron")
        .terrain
        .soil_regions;
    let p = common::prepared_from(&s, "rough + soil regions");
    let (model, mut state) = (p.model, p.start);
    let mut sources: Vec<Box<dyn ForceSource>> = vec![Box::new(ProgramSource(common::tool_push(
        DVec3::new(-200.0, 0.0, 0.0),
    )))];
    let (allocations, ()) = allocations_during(|| {
        for _ in 0..4000 {
            tick_once(&model, &mut state, &mut sources).expect("tick");
        }
    });
    assert!(
        state.events.slip.is_some(),
        "the run must reach the sliding branch"
    );
    assert_eq!(allocations, 0, "allocations during 4000 ticks");
}
