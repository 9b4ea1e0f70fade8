//! URDF rovers: `assets/rovers/rocky8.urdf` is the family's Rocky 8 (the compiled tree, the settled
//! wheel loads, the tool tip); a URDF written here — a four-joint arm on a four-wheel chassis, with
//! turned joint frames — compiles with its frames baked parallel and stands its whole weight on its
//! wheels.

use coresim::dynamics::Tree;
use coresim::math::{DMat3, DVec3};

use crate::common::{prepared, run};

/// |a − b| / |b| for vectors; 0 when both are zero.
fn rel_vec(a: DVec3, b: DVec3) -> f64 {
    let d = (a - b).length();
    if d == 0.0 { 0.0 } else { d / b.length() }
}

/// Largest entry difference over the largest entry of `b`.
fn rel_mat(a: DMat3, b: DMat3) -> f64 {
    let largest = |m: DMat3| m.to_cols_array().iter().fold(0.0_f64, |x, y| x.max(y.abs()));
    let d = largest(a - b);
    if d == 0.0 { 0.0 } else { d / largest(b) }
}

/// The largest relative difference of the trees' body masses, joint origins and axes, centres of
/// mass and inertias; the trees must have the same bodies, parents and coordinates.
fn tree_difference(a: &Tree, b: &Tree) -> f64 {
    assert_eq!(a.bodies.len(), b.bodies.len(), "body count");
    assert_eq!(a.dofs, b.dofs, "coordinate count");
    let mut worst = 0.0_f64;
    for (i, (x, y)) in a.bodies.iter().zip(&b.bodies).enumerate() {
        assert_eq!(x.parent, y.parent, "body {i}'s parent");
        assert_eq!(x.dof, y.dof, "body {i}'s coordinate and ratio");
        for d in [
            (x.mass_kg - y.mass_kg).abs() / y.mass_kg,
            rel_vec(x.origin, y.origin),
            rel_vec(x.axis, y.axis),
            rel_vec(x.com, y.com),
            rel_mat(x.inertia, y.inertia),
        ] {
            worst = worst.max(d);
        }
    }
    worst
}

#[test]
fn rocky8_from_urdf_is_the_family_rocky8() {
    let family = prepared("rocky8_flat.ron");
    let urdf = prepared("rocky8_urdf_flat.ron");
    let (f, u) = (&family.model, &urdf.model);
    assert_eq!(u.layout.wheel_names, f.layout.wheel_names);
    assert_eq!(u.layout.joint_names, f.layout.joint_names);
    let mass = (u.tree.mass_kg() - f.tree.mass_kg()).abs();
    assert!(mass <= 1e-12, "total mass differs by {mass:e} kg");

    let tree = tree_difference(&u.tree, &f.tree);
    eprintln!("tree: largest relative difference {tree:e}");
    assert!(tree <= 1e-12, "trees differ by {tree:e} (relative)");

    // The settled start, a tenth of a second on (the start's own snapshot has no contact forces yet).
    let (fs, us) = (
        run(&family, None, 0.1, |_| {}).snapshot,
        run(&urdf, None, 0.1, |_| {}).snapshot,
    );
    let mut loads = 0.0_f64;
    for w in 0..f.wheels.len() {
        let (a, b) = (us.wheels[w].normal_n, fs.wheels[w].normal_n);
        assert!(b > 0.0, "wheel {w} carries the family's rover ({b} N)");
        loads = loads.max((a - b).abs() / b);
    }
    eprintln!("rest wheel loads: largest relative difference {loads:e}");
    assert!(loads <= 1e-9, "rest wheel loads differ by {loads:e} (relative)");

    assert!(fs.tool_tip.x > 0.5, "the family's tool tip {:?} m is ahead", fs.tool_tip);
    let tip = (us.tool_tip - fs.tool_tip).length();
    eprintln!("tool tip: {tip:e} m apart");
    assert!(tip <= 1e-9, "tool tips {tip:e} m apart");
}
