//! The stages of one tick, in order (after MuJoCo's `mj_fwdPosition → fwdVelocity → control →
//! fwdActuation → fwdAcceleration → fwdConstraint`): each reads what the previous ones left in the
//! state's scratch and adds its part to the linearly-implicit system
//! `(M + h·D + h²·K)·v⁺ = M·v + h·f₀`.

mod actuate;
mod applied_loads;
mod arm_ground;
mod assemble;
mod compliant;
mod contacts;
mod limits;
mod publish;
mod rock_contact;
mod solve;
mod update;
mod wheel_drive;

pub(super) use actuate::actuate;
pub(super) use applied_loads::{applied_loads, locate, resolve_springs};
pub(super) use arm_ground::arm_ground;
pub(super) use assemble::assemble;
pub(crate) use compliant::ContactWork;
pub(super) use contacts::contacts;
pub(super) use limits::limits;
pub(super) use publish::{publish, publish_pose};
pub(super) use rock_contact::{rock_contact, rock_update};
pub(super) use solve::solve;
pub(super) use update::{integrate, update};
pub use wheel_drive::WheelSpin;
