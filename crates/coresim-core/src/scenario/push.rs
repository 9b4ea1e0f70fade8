//! The scenario's `push`, read as a one-load program: `push: Some((point: ToolTip, force_n: (-40, 0,
//! 0), start_s: 0.5, ramp_s: 1.0))` is the load `Load(name: "push", point: ToolTip, force:
//! [RampHold(start_s: 0.5, ramp_s: 1.0, to: (-40, 0, 0))])`, applied with `pushes` (first).

use super::ScenarioError;
use crate::input::program::{LoadPointSpec, LoadSpec};
use serde::{Deserialize, Deserializer};

/// The fields `push` is written with, in file order.
pub const FIELDS: [&str; 4] = ["point", "force_n", "start_s", "ramp_s"];

/// What a `push` says, as written; read straight into a [`LoadSpec`].
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Written {
    point: LoadPointSpec,
    /// Final force, N, world frame.
    force_n: [f64; 3],
    /// Start of the ramp, s.
    #[serde(default)]
    start_s: f64,
    /// Ramp duration, s (0: a step).
    #[serde(default)]
    ramp_s: f64,
}

/// Reads `push: Some((..))` as its load.
pub(super) fn read<'de, D: Deserializer<'de>>(d: D) -> Result<Option<LoadSpec>, D::Error> {
    Ok(Option::<Written>::deserialize(d)?
        .map(|w| LoadSpec::ramp_hold("push".into(), w.point, w.force_n, w.start_s, w.ramp_s)))
}

/// An error in the push's load (compiled at field `push`), naming the field as the user wrote it:
/// `push.force[0].to` is `push.force_n`, `push.force[0].start_s` is `push.start_s`.
pub fn as_written(e: ScenarioError) -> ScenarioError {
    match e {
        ScenarioError::Invalid(mut f) => {
            f.field = f
                .field
                .replace("push.force[0].to", "push.force_n")
                .replace("push.force[0].", "push.");
            ScenarioError::Invalid(f)
        }
        e => e,
    }
}
