//! The window's drag source on its own (no window): it couples the grabbed body point to the proxy with
//! the drag spring, the rover feels k·stretch, its history is kept, release ends it, and a tick with a
//! drag allocates nothing.

use crate::common;

use common::counting_alloc::allocations_during;
use coresim::math::DVec3;
use coresim::model::LoadPoint;
use coresim::runtime::{ForceSource, tick_once};
use coresim::window::DragHandle;
use coresim::window::drag::{DRAG_STIFFNESS_N_PER_M, DragCommand};

#[test]
fn a_held_drag_on_an_arm_link_pulls_by_its_stretch_and_release_ends_it() {
    let p = common::prepared("rocky8_flat.ron");
    let (model, mut state) = (p.model, p.start);
    let (handle, source) = DragHandle::new();
    let mut sources: Vec<Box<dyn ForceSource>> = vec![Box::new(source)];
    // A point 5 cm along the elbow link, held 1 cm above where it starts.
    let link = model_elbow(&model);
    let offset = DVec3::new(0.05, 0.0, 0.0);
    let at = state.snapshot.body_poses[link].transform_point(offset);
    let proxy = at + DVec3::new(0.0, 0.0, 0.01);
    handle.set(Some(DragCommand {
        point: LoadPoint::Body {
            body: link,
            offset_m: offset,
        },
        proxy_m: proxy,
    }));
    let (allocations, ()) = allocations_during(|| {
        for _ in 0..2000 {
            tick_once(&model, &mut state, &mut sources).expect("tick");
        }
    });
    assert_eq!(allocations, 0, "allocations during 2000 ticks with a drag");
    let f = state.snapshot.spring_forces[0];
    let x = state.snapshot.body_poses[link].transform_point(offset);
    let stretch = (proxy - x) * DRAG_STIFFNESS_N_PER_M;
    assert!(f.z > 5.0, "pulls up: {f:?}");
    assert!(
        (f - stretch).length() < 1e-3 * f.length(),
        "{f:?} vs k·stretch {stretch:?}"
    );
    let stats = handle.stats();
    assert_eq!(
        stats.active_ticks, 1999,
        "every tick but the last is sampled"
    );
    assert!(stats.peak_magnitude_n >= f.length() - 1e-9);
    handle.set(None);
    tick_once(&model, &mut state, &mut sources).expect("tick");
    assert_eq!(state.snapshot.inputs.springs().count(), 0, "released");
    assert_eq!(state.snapshot.applied_count, 0);
}

/// The elbow link's index in `Model::bodies`.
fn model_elbow(model: &coresim::model::Model) -> usize {
    model
        .bodies
        .iter()
        .position(|b| b.name == "arm_elbow")
        .expect("Rocky 8 has an elbow link")
}
