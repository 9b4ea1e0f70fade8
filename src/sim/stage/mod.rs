//! The stages of one tick, in order (after MuJoCo's `mj_fwdPosition → fwdVelocity → control →
//! fwdActuation → fwdAcceleration → fwdConstraint`): each reads what the previous ones left in the
//! state's scratch and adds its part to the linearly-implicit system
//! `(M + h·D + h²·K)·v⁺ = M·v + h·f₀`.

mod actuate;
mod applied_loads;
mod assemble;
mod contacts;
mod publish;
mod solve;
mod update;

pub(super) use actuate::actuate;
pub(super) use applied_loads::{applied_loads, locate, resolve_springs};
pub(super) use assemble::assemble;
pub(super) use contacts::contacts;
pub(super) use publish::{publish, publish_pose};
pub(super) use solve::solve;
pub(super) use update::{integrate, update};
