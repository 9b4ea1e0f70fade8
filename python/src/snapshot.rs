//! A tick's [`Snapshot`] as a dict of numpy arrays (SI units, world frame, the names say which), and
//! the run's first events.

use coresim_core::model::Model;
use coresim_core::sim::snapshot::Snapshot;
use coresim_core::sim::{Event, Events};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{rows, vec3};

/// `snapshot`'s fields by name; wheels in `Sim.wheel_names` order, bodies in `Sim.body_names` order.
pub fn to_dict<'py>(py: Python<'py>, s: &Snapshot) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let f64s = |v: &[f64]| PyArray1::from_slice(py, v);
    let bools = |v: &[bool]| PyArray1::from_slice(py, v);
    d.set_item("tick", s.tick)?;
    d.set_item("time_s", s.time_s)?;
    let poses = s.body_poses.iter();
    let positions = poses.clone().flat_map(|p| p.position.to_array()).collect();
    let quats = poses
        .flat_map(|p| {
            let q = p.rotation;
            [q.w, q.x, q.y, q.z]
        })
        .collect();
    d.set_item("body_positions_m", rows(py, positions, 3))?;
    d.set_item("body_quaternions_wxyz", rows(py, quats, 4))?;
    d.set_item("chassis_velocity_mps", vec3(py, s.chassis_velocity))?;
    d.set_item(
        "chassis_angular_velocity_radps",
        vec3(py, s.chassis_angular_velocity),
    )?;
    d.set_item("joint_positions_rad", f64s(&s.joint_angles))?;
    d.set_item("joint_rates_radps", f64s(&s.joint_rates))?;
    d.set_item("joint_torques_nm", f64s(&s.joint_torques))?;
    d.set_item("suspension_positions_rad", f64s(&s.suspension_angles))?;
    d.set_item("suspension_rates_radps", f64s(&s.suspension_rates))?;
    let wheels = s.wheels.iter();
    let per_wheel = |f: fn(&coresim_core::sim::snapshot::WheelContact) -> [f64; 3]| {
        rows(py, wheels.clone().flat_map(f).collect(), 3)
    };
    d.set_item("wheel_grf_n", per_wheel(|w| w.force.to_array()))?;
    d.set_item("wheel_contact_points_m", per_wheel(|w| w.point.to_array()))?;
    d.set_item(
        "wheel_slip_velocities_mps",
        per_wheel(|w| w.slip_velocity.to_array()),
    )?;
    let normal: Vec<f64> = wheels.clone().map(|w| w.normal_n).collect();
    let limit: Vec<f64> = wheels.clone().map(|w| w.traction_limit_n).collect();
    let slipping: Vec<bool> = wheels.clone().map(|w| w.slipping).collect();
    let touching: Vec<bool> = wheels.map(|w| w.in_contact).collect();
    d.set_item("wheel_normal_n", f64s(&normal))?;
    d.set_item("wheel_traction_limit_n", f64s(&limit))?;
    d.set_item("wheel_slipping", bools(&slipping))?;
    d.set_item("wheel_in_contact", bools(&touching))?;
    d.set_item("tool_force_n", vec3(py, s.tool_mount_wrench.force))?;
    d.set_item("tool_torque_nm", vec3(py, s.tool_mount_wrench.torque))?;
    d.set_item("tool_tip_m", vec3(py, s.tool_tip))?;
    d.set_item("tool_tip_velocity_mps", vec3(py, s.tool_tip_velocity))?;
    d.set_item("rock_in_contact", s.rock.in_contact)?;
    d.set_item("rock_force_n", vec3(py, s.rock.force))?;
    d.set_item("applied_force_n", vec3(py, s.applied_force_sum()))?;
    Ok(d)
}

/// The first break-away, slip and tip (`None` where there was none), each with its tick, time (s),
/// wheel name and the applied force then (N, world).
pub fn events<'py>(py: Python<'py>, model: &Model, e: &Events) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let one = |ev: &Option<Event>| -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(ev) = ev else { return Ok(None) };
        let x = PyDict::new(py);
        x.set_item("tick", ev.tick)?;
        x.set_item("time_s", ev.tick as f64 * model.dt_s)?;
        x.set_item("wheel", &model.layout.wheel_names[ev.wheel])?;
        x.set_item("applied_force_n", vec3(py, ev.applied_force_n))?;
        Ok(Some(x))
    };
    d.set_item("breakaway", one(&e.breakaway)?)?;
    d.set_item("slip", one(&e.slip)?)?;
    d.set_item("tip", one(&e.tip)?)?;
    Ok(d)
}
