//! The compiled rover as MJCF (MuJoCo's XML), written by hand from the `Model` (so a family rover, a
//! tree description and a URDF rover all export the same way) at a given configuration (the settled
//! start, from `runtime::prepare`).
//!
//! What is written:
//! - `<option>`: the tick as the time step, the scenario's gravity, elliptic friction cones.
//! - The ground as a plane through the terrain's reference plane (only a bare plane is exported).
//! - One `<body>` per dynamic body of the tree, nested as the tree is, each at its joint frame at the
//!   configuration (`pos` = joint point in the parent's frame, `quat` = the joint's turn), with its
//!   `<inertial>` (mass, centre of mass, full inertia about it). The chassis is a free body.
//! - The suspension's revolute joints as hinges (`ref` = the configuration's angle, so MuJoCo's joint
//!   values are coresim's); a joint coupled to another (the rocker differential) is a hinge of its own
//!   tied to the first by a joint `<equality>` with the coupling ratio.
//! - The arm welded at the configuration's angles (no joint elements): coresim holds it with a PD
//!   servo with gravity compensation, which MJCF's position actuators do not reproduce. The wheels are
//!   braked, part of their rocker's or bogie's body, as in coresim.
//! - Each wheel as a sphere of the wheel radius at the wheel centre (one contact point on the plane,
//!   like coresim's wheel), with the scenario's static μ and a `solref`/`solimp` from the normal
//!   stiffness and damping ([`contact_solref`]).

use std::fmt::Write;

use crate::dynamics::Configuration;
use crate::math::{DQuat, DVec3};
use crate::model::Model;

/// Impedance (`solimp` dmin = dmax) of the wheel contacts: constant over the penetration.
pub const CONTACT_IMPEDANCE: f64 = 0.9;

/// Why a model cannot be exported.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error(
        "{file}: the terrain is not a bare plane (a heightfield or rocks): only plane ground is exported to MJCF"
    )]
    NotAPlane { file: String },
}

/// MuJoCo `solref` in its negative (direct) form, `(-K, -B)`, for a wheel contact of normal stiffness
/// `k_n_per_m` (N/m) and damping `c_ns_per_m` (N·s/m) carrying `share_kg` of the rover's mass (its
/// static share). MuJoCo's `K` and `B` act on the constraint's acceleration (1/s², 1/s): with a
/// constant impedance `d` (both geoms of a contact carrying the same `solref`/`solimp`, so nothing is
/// mixed) a contact at rest pushes `f = K·r / ((1 − d)·a)` for a penetration `r`, and its damping
/// `B·v / ((1 − d)·a)`, where `a` is MuJoCo's approximate inverse effective mass of the contact
/// (`efc_diagApprox`, 1/kg). So `K = k·(1 − d)/m` and `B = c·(1 − d)/m` give coresim's spring and
/// damper where `1/a = m`; the exporter takes the wheel's static share of the mass for `m`
/// (`scripts/mjcf_rest_loads.py` prints the stiffness each contact then has).
pub fn contact_solref(k_n_per_m: f64, c_ns_per_m: f64, share_kg: f64) -> (f64, f64) {
    let soft = 1.0 - CONTACT_IMPEDANCE;
    (-k_n_per_m * soft / share_kg, -c_ns_per_m * soft / share_kg)
}

/// The MJCF document of `model` at configuration `at`.
pub fn mjcf(model: &Model, at: &Configuration) -> Result<String, ExportError> {
    if !model.terrain.is_bare_plane() {
        return Err(ExportError::NotAPlane {
            file: model.source.clone(),
        });
    }
    let mut x = String::new();
    let g = model.gravity;
    let share_kg = model.mass_kg() / model.wheels.len() as f64;
    let (k, b) = contact_solref(
        model.contact.stiffness_n_per_m,
        model.contact.damping_ns_per_m,
        share_kg,
    );
    let d = CONTACT_IMPEDANCE;
    let contact = format!(
        "friction=\"{mu} 0.005 0.0001\" solref=\"{k} {b}\" solimp=\"{d} {d} 0.001 0.5 2\"",
        mu = model.friction.static_mu
    );
    let _ = writeln!(
        x,
        "<!-- {} ({}), exported by `coresim export mjcf`. -->",
        xml_escape(&model.name),
        xml_escape(&model.source)
    );
    let _ = writeln!(x, "<mujoco model=\"{}\">", xml_escape(&model.name));
    x.push_str("  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n");
    let _ = writeln!(
        x,
        "  <option timestep=\"{}\" gravity=\"{}\" cone=\"elliptic\"/>",
        model.dt_s,
        vec(g)
    );
    x.push_str("  <worldbody>\n");
    let t = &model.terrain;
    let _ = writeln!(
        x,
        "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" pos=\"{}\" quat=\"{}\" condim=\"3\" {contact}/>",
        vec(t.origin),
        quat(DQuat::from_rotation_arc(DVec3::Z, t.normal))
    );
    let names = Names::of(model);
    body(&mut x, model, at, &names, &contact, 0, 2);
    x.push_str("  </worldbody>\n");
    equalities(&mut x, model, &names);
    x.push_str("</mujoco>\n");
    Ok(x)
}

/// Names of the dynamic bodies and of their joints in the file.
struct Names {
    /// Per dynamic body: the first drawn body on it.
    bodies: Vec<String>,
    /// Per dynamic body: its hinge's name (`None` for the chassis and for welded arm bodies).
    joints: Vec<Option<String>>,
}

impl Names {
    fn of(model: &Model) -> Self {
        let tree = &model.tree;
        let bodies = (0..tree.bodies.len())
            .map(|i| {
                model
                    .bodies
                    .iter()
                    .find(|b| b.dyn_body == i)
                    .map_or_else(|| format!("body{i}"), |b| b.name.clone())
            })
            .collect::<Vec<_>>();
        let arm = model.layout.arm;
        let mut joints = Vec::with_capacity(tree.bodies.len());
        for (i, b) in tree.bodies.iter().enumerate() {
            joints.push(match b.dof {
                Some((k, _)) if !(arm.dof(0)..arm.dof(arm.count)).contains(&k) => {
                    let first = tree
                        .bodies
                        .iter()
                        .position(|o| o.dof.is_some_and(|o| o.0 == k));
                    let name = &model.layout.joint_names[k];
                    Some(if first == Some(i) {
                        name.clone()
                    } else {
                        format!("{name}_{}", bodies[i])
                    })
                }
                _ => None,
            });
        }
        Self { bodies, joints }
    }
}

/// Writes body `i` and its subtree, indented by `depth` levels.
fn body(
    x: &mut String,
    model: &Model,
    at: &Configuration,
    names: &Names,
    contact: &str,
    i: usize,
    depth: usize,
) {
    let pad = "  ".repeat(depth);
    let b = &model.tree.bodies[i];
    let (pos, rot) = match (b.parent, b.dof) {
        (None, _) => (at.base.position, at.base.rotation),
        (Some(_), Some((k, ratio))) => (b.origin, DQuat::from_axis_angle(b.axis, ratio * at.q[k])),
        (Some(_), None) => (b.origin, DQuat::IDENTITY),
    };
    let _ = writeln!(
        x,
        "{pad}<body name=\"{}\" pos=\"{}\" quat=\"{}\">",
        xml_escape(&names.bodies[i]),
        vec(pos),
        quat(rot)
    );
    if b.parent.is_none() {
        let _ = writeln!(x, "{pad}  <freejoint name=\"root\"/>");
    }
    if let (Some(name), Some((k, ratio))) = (&names.joints[i], b.dof) {
        let _ = writeln!(
            x,
            "{pad}  <joint name=\"{}\" type=\"hinge\" axis=\"{}\" ref=\"{}\"/>",
            xml_escape(name),
            vec(b.axis),
            ratio * at.q[k]
        );
    }
    let m = &b.inertia;
    let _ = writeln!(
        x,
        "{pad}  <inertial pos=\"{}\" mass=\"{}\" fullinertia=\"{} {} {} {} {} {}\"/>",
        vec(b.com),
        b.mass_kg,
        m.x_axis.x,
        m.y_axis.y,
        m.z_axis.z,
        m.y_axis.x,
        m.z_axis.x,
        m.z_axis.y
    );
    for (w, wheel) in model.wheels.iter().enumerate() {
        if wheel.dyn_body == i {
            let _ = writeln!(
                x,
                "{pad}  <geom name=\"{}\" type=\"sphere\" size=\"{}\" pos=\"{}\" condim=\"3\" {contact}/>",
                xml_escape(&model.layout.wheel_names[w]),
                wheel.radius_m,
                vec(wheel.center)
            );
        }
    }
    for (c, child) in model.tree.bodies.iter().enumerate() {
        if child.parent == Some(i) {
            body(x, model, at, names, contact, c, depth + 1);
        }
    }
    let _ = writeln!(x, "{pad}</body>");
}

/// One joint equality per coupled joint: it turns by its ratio over the first joint on its coordinate.
fn equalities(x: &mut String, model: &Model, names: &Names) {
    let tree = &model.tree;
    let mut lines = Vec::new();
    for (i, b) in tree.bodies.iter().enumerate() {
        let (Some(name), Some((k, ratio))) = (&names.joints[i], b.dof) else {
            continue;
        };
        let first = tree
            .bodies
            .iter()
            .position(|o| o.dof.is_some_and(|o| o.0 == k))
            .expect("the body itself is on coordinate k");
        if first == i {
            continue;
        }
        let base_ratio = tree.bodies[first].dof.map_or(1.0, |d| d.1);
        lines.push(format!(
            "    <joint joint1=\"{}\" joint2=\"{}\" polycoef=\"0 {} 0 0 0\" solref=\"{} 1\"/>",
            xml_escape(name),
            xml_escape(&model.layout.joint_names[k]),
            ratio / base_ratio,
            2.0 * model.dt_s
        ));
    }
    if lines.is_empty() {
        return;
    }
    x.push_str("  <equality>\n");
    for l in lines {
        x.push_str(&l);
        x.push('\n');
    }
    x.push_str("  </equality>\n");
}

fn vec(v: DVec3) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

/// MuJoCo's quaternion order: w x y z.
fn quat(q: DQuat) -> String {
    format!("{} {} {} {}", q.w, q.x, q.y, q.z)
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
