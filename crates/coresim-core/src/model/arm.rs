//! The arm's controller, the rock face and the mechanism limits, compiled from the scenario.

use super::layout::ArmJoints;
use super::limits::Limits;
use super::rock::Rock;
use super::terrain::Terrain;
use crate::check::Checker;
use crate::control::{Anchor, ArmArray, ArmController, ForceTask, JointPd, MAX_ARM_JOINTS, Osc};
use crate::dynamics::{BodyJacobian, Configuration, Coords, Kinematics, Tree};
use crate::math::{DVec3, Pose};
use crate::scenario::{ControllerSpec, OscSpec, Scenario, ScenarioError};

/// How long the arm takes to press the tool onto the rock, s: the force-controlled preload ramps over
/// it, as the ideal tool force does without a rock (`runtime::ToolSource`).
pub const PRESS_ON_S: f64 = 0.5;

/// Least motion of the tool tip along the tool axis per radian of a task joint, m/rad, for force control
/// along the axis: below it the arm is straight along its axis (fully extended), `τ = Jᵀ·F` is zero for a
/// push along it, and the arm could not press the rock. A 30° bend at the elbow gives ≈ 0.1 m/rad.
const MIN_AXIAL_REACH_M_PER_RAD: f64 = 0.01;

/// What `compile` needs to know of the rover to build the arm's parts.
pub struct ArmContext<'a> {
    pub tree: &'a Tree,
    pub terrain: &'a Terrain,
    pub tool_body: usize,
    /// Tool tip in the tool body's frame, m.
    pub tip: DVec3,
    /// Tool axis in the tool body's frame, unit.
    pub tool_axis: DVec3,
    /// The arm's coordinates.
    pub arm: ArmJoints,
    /// Suspension coordinates after the differential (one per bogie: 2 or 0).
    pub bogies: usize,
    pub placement: Pose,
    pub placement_q: Coords,
    pub targets_rad: ArmArray<f64>,
}

/// The compiled controller, rock and limits.
pub struct ArmParts {
    pub controller: ArmController,
    pub rock: Option<Rock>,
    pub limits: Limits,
}

/// The arm at the placement.
struct PlacedTool {
    kin: Kinematics,
    /// The tool body's pose, world.
    pose: Pose,
    /// Tool tip, m, world.
    tip: DVec3,
    /// Tool axis (toward the rock), unit, world.
    axis: DVec3,
}

fn placed_tool(ctx: &ArmContext) -> PlacedTool {
    let kin = Kinematics::at_rest(ctx.tree, &ctx.placement, &ctx.placement_q);
    let pose = kin.pose[ctx.tool_body];
    PlacedTool {
        kin,
        pose,
        tip: pose.transform_point(ctx.tip),
        axis: pose.rotation * ctx.tool_axis,
    }
}

/// Compiles `s.arm.controller`, `s.rock` and `s.limits`.
pub fn compile_arm(c: &Checker, s: &Scenario, ctx: &ArmContext) -> Result<ArmParts, ScenarioError> {
    let a = &s.arm;
    let limits = Limits::compile(c, &s.limits, ctx.bogies, ctx.arm, &ctx.targets_rad)?;
    let per_joint = |v: &[f64]| {
        let mut out = [0.0; MAX_ARM_JOINTS];
        out[..v.len()].copy_from_slice(v);
        out
    };
    let (kp, kd, torque_limit_nm) = (
        per_joint(&a.kp_nm_per_rad),
        per_joint(&a.kd_nms_per_rad),
        per_joint(&a.torque_limit_nm),
    );
    let placed = placed_tool(ctx);
    let rock = match &s.rock {
        Some(spec) => Some(Rock::compile(
            c,
            spec,
            ctx.terrain,
            placed.tip,
            placed.axis,
        )?),
        None => None,
    };
    let controller = match &a.controller {
        ControllerSpec::JointPd => ArmController::JointPd(Box::new(JointPd {
            arm: ctx.arm,
            targets_rad: ctx.targets_rad,
            kp,
            kd,
            torque_limit_nm,
            gravity_compensation: a.gravity_compensation,
        })),
        ControllerSpec::Osc(o) => {
            let preload = match (o.preload_n, &s.tool) {
                (Some(p), _) => c.in_range(
                    "arm.controller.preload_n",
                    p,
                    0.0,
                    crate::corer::MAX_PRELOAD_N,
                )?,
                (None, Some(tool)) => tool.preload_n(),
                (None, None) => 0.0,
            };
            // A stabilization decides the accommodation (`Arm`, `ArmWheels`: on).
            let mut o = o.clone();
            if let Some(st) = &s.stabilization {
                o.accommodation = st.strategy.uses_arm();
            }
            let mut osc = osc(c, &o, ctx, kp, kd, torque_limit_nm)?;
            if rock.is_some() {
                check_axial_reach(c, a, ctx, &placed, &osc.active)?;
            }
            osc.force = rock.as_ref().map(|_| ForceTask {
                preload_n: preload,
                start_s: s.tool_start_s,
                ramp_s: PRESS_ON_S,
                damping_ns_per_m: o.axial_damping_ns_per_m,
            });
            osc.anchor_here(
                &ctx.placement,
                &placed.pose,
                &ctx.targets_rad[..ctx.arm.count],
            );
            ArmController::Osc(Box::new(osc))
        }
    };
    Ok(ArmParts {
        controller,
        rock,
        limits,
    })
}

/// Refuses force control along a tool axis the arm cannot push along (see
/// [`MIN_AXIAL_REACH_M_PER_RAD`]), naming the pose.
fn check_axial_reach(
    c: &Checker,
    a: &crate::scenario::ArmSpec,
    ctx: &ArmContext,
    placed: &PlacedTool,
    active: &ArmArray<bool>,
) -> Result<(), ScenarioError> {
    let jac = BodyJacobian::at(ctx.tree, &placed.kin, ctx.tool_body, placed.tip);
    let reach = ctx
        .arm
        .joints()
        .filter(|&j| active[j])
        .map(|j| jac.linear_col(ctx.arm.col(j)).dot(placed.axis).abs())
        .fold(0.0, f64::max);
    if reach >= MIN_AXIAL_REACH_M_PER_RAD {
        return Ok(());
    }
    let (field, value) = match &a.tool_target {
        Some(t) => ("arm.tool_target", format!("{t:?}")),
        None => (
            "arm.joint_targets_deg",
            format!("{:?}", a.joint_targets_deg),
        ),
    };
    Err(c.custom(
        field,
        value,
        &format!(
            "leaves the arm straight along its tool axis (the tip moves at most {reach:.4} m/rad along \
             it): the operational-space force control cannot press the rock; bend the elbow, e.g. \
             (0, -15, 30, -15, 0), or use the joint PD with the tool's ideal force (rock: None)"
        ),
    ))
}

fn osc(
    c: &Checker,
    o: &OscSpec,
    ctx: &ArmContext,
    kp: ArmArray<f64>,
    kd: ArmArray<f64>,
    torque_limit_nm: ArmArray<f64>,
) -> Result<Osc, ScenarioError> {
    let f = "arm.controller";
    c.positive(&format!("{f}.position_hz"), o.position_hz)?;
    c.positive(&format!("{f}.damping_ratio"), o.damping_ratio)?;
    c.positive(&format!("{f}.axis_hz"), o.axis_hz)?;
    c.positive(&format!("{f}.axis_damping_ratio"), o.axis_damping_ratio)?;
    c.positive(
        &format!("{f}.axial_damping_ns_per_m"),
        o.axial_damping_ns_per_m,
    )?;
    let step = match &o.step {
        Some(st) => {
            c.non_negative(&format!("{f}.step.at_s"), st.at_s)?;
            for (i, x) in st.offset_m.iter().enumerate() {
                c.finite(&format!("{f}.step.offset_m[{i}]"), *x)?;
            }
            Some((st.at_s, DVec3::from_array(st.offset_m)))
        }
        None => None,
    };
    // Roll (the last joint) turns about the tool axis: it moves neither the tip nor the axis. The
    // three-DOF variant also freezes the yaw (the paper's proposal: accommodation in the arm's
    // vertical plane).
    let active = super::ik::task_joints(ctx.arm, o.three_dof);
    let placeholder = DVec3::ZERO;
    Ok(Osc {
        tool_body: ctx.tool_body,
        tip: ctx.tip,
        axis: ctx.tool_axis,
        anchor: if o.accommodation {
            Anchor::World {
                tip: placeholder,
                axis: DVec3::X,
            }
        } else {
            Anchor::Chassis {
                tip: placeholder,
                axis: DVec3::X,
            }
        },
        step,
        omega_radps: 2.0 * std::f64::consts::PI * o.position_hz,
        zeta: o.damping_ratio,
        axis_omega_radps: 2.0 * std::f64::consts::PI * o.axis_hz,
        axis_zeta: o.axis_damping_ratio,
        force: None,
        path: None,
        arm: ctx.arm,
        active,
        hold_rad: ctx.targets_rad,
        hold_kp: kp,
        hold_kd: kd,
        joint_damping_nms_per_rad: 0.5,
        torque_limit_nm,
    })
}

/// Anchors the model's task to the settled start `at`: the operational-space target becomes the
/// tool's settled tip and axis, and a rock placed `AtToolTip` is put through the settled tip.
pub fn anchor_to_start(
    model: &mut super::Model,
    s: &Scenario,
    file: &str,
    at: &Configuration,
) -> Result<(), ScenarioError> {
    let kin = Kinematics::at_rest(&model.tree, &at.base, &at.q);
    let pose = kin.pose[model.tool_dyn_body];
    model.controller.anchor_here(&at.base, &pose, &at.q);
    if let Some(spec) = &s.rock {
        let tip = pose.transform_point(model.tool.tip);
        model.rock = Some(Rock::compile(
            &Checker::new(file),
            spec,
            &model.terrain,
            tip,
            pose.rotation * model.tool.axis,
        )?);
    }
    Ok(())
}
