//! Reachability of sample containers on the deck: for a grid of container mouths over the chassis top,
//! whether the arm puts its tool tip at the mouth with the tool axis along the approach (straight down:
//! the sleeve inserted into the container) within the joint stops and with the arm clear of the deck,
//! for the full arm and for the three-DOF variant (yaw and roll held at their set-points, the pitches
//! free: [`ik::task_joints`]). Pure kinematics of the compiled model, the IK of [`ik::nearest`] point by
//! point; nothing is simulated. Not checked: the arm against itself, the mast, the container's walls.

use serde::Serialize;

use super::ik::{self, IkArm};
use super::layout::CHASSIS;
use super::{Model, VisualShape};
use crate::control::ArmArray;
use crate::math::DVec3;

/// Default height of a container's mouth above the deck top, m.
pub const CONTAINER_HEIGHT_M: f64 = 0.10;
/// Default grid spacing, m.
pub const GRID_STEP_M: f64 = 0.02;

/// `n` evenly spaced levels of one grid axis from `from_m` to `to_m` (one level: `from_m`), m.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Levels {
    pub from_m: f64,
    pub to_m: f64,
    pub n: usize,
}

impl Levels {
    /// The levels, m.
    pub fn values(&self) -> Vec<f64> {
        if self.n == 1 {
            return vec![self.from_m];
        }
        let step = (self.to_m - self.from_m) / (self.n - 1) as f64;
        (0..self.n).map(|i| self.from_m + step * i as f64).collect()
    }

    /// The levels `at + k·step` (integer k) within `[lo, hi]`: a grid through `at`.
    fn through(at: f64, lo: f64, hi: f64, step: f64) -> Levels {
        let below = ((at - lo) / step + 1e-9).floor();
        let above = ((hi - at) / step + 1e-9).floor();
        Levels {
            from_m: at - below * step,
            to_m: at + above * step,
            n: (below + above) as usize + 1,
        }
    }
}

/// The chassis top, rover frame (x forward, y left, z up, origin on the ground under the chassis
/// centre): the first box of the chassis body, m.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Deck {
    /// Extent along x, (min, max), m.
    pub x_m: (f64, f64),
    /// Extent along y, (min, max), m.
    pub y_m: (f64, f64),
    /// Height of the top, m.
    pub top_m: f64,
}

impl Deck {
    /// The deck of `model`: the bounding box of its chassis's first box; `None` without one.
    pub fn of(model: &Model) -> Option<Deck> {
        let body = &model.bodies[CHASSIS];
        let (center, half) = body.shapes.iter().find_map(|s| match s {
            VisualShape::Box {
                center,
                half_extents,
            } => Some((*center, *half_extents)),
            _ => None,
        })?;
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for corner in 0..8 {
            let sign = |bit: usize| if corner & bit == 0 { -1.0 } else { 1.0 };
            let local = center + half * DVec3::new(sign(1), sign(2), sign(4));
            let p = model.chassis_com + body.offset.transform_point(local);
            (lo, hi) = (lo.min(p), hi.max(p));
        }
        Some(Deck {
            x_m: (lo.x, hi.x),
            y_m: (lo.y, hi.y),
            top_m: hi.z,
        })
    }

    /// Whether a ball of radius `r` (m) at `p` dips below the top over the deck.
    fn under(&self, p: DVec3, r: f64) -> bool {
        let over = |v: f64, (lo, hi): (f64, f64)| v + r > lo && v - r < hi;
        over(p.x, self.x_m) && over(p.y, self.y_m) && p.z - r < self.top_m - 1e-9
    }
}

/// Which arm a map is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Variant {
    /// Every joint but the roll (which turns about the tool axis) moves.
    Full,
    /// The yaw and the roll held at their set-points: the pitches move, in the arm's vertical plane.
    ThreeDof,
}

impl Variant {
    pub const BOTH: [Variant; 2] = [Variant::Full, Variant::ThreeDof];

    /// Its name in files: `full`, `three_dof`.
    pub fn key(self) -> &'static str {
        match self {
            Variant::Full => "full",
            Variant::ThreeDof => "three_dof",
        }
    }

    /// Its name for people, with the model's joint counts, e.g. "full 5-joint arm (4 joints move the
    /// tip)".
    pub fn describe(self, model: &Model) -> String {
        let n = model.layout.arm.count;
        let free = self.free(model).iter().filter(|&&f| f).count();
        match self {
            Variant::Full => format!("full {n}-joint arm ({free} joints move the tip)"),
            Variant::ThreeDof => format!(
                "three-DOF variant (yaw and roll at their set-points; {free} pitches move the tip)"
            ),
        }
    }

    /// The joints its IK moves.
    pub fn free(self, model: &Model) -> ArmArray<bool> {
        ik::task_joints(model.layout.arm, self == Variant::ThreeDof)
    }
}

/// Whether the arm reaches a container.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Tip at the mouth, axis along the approach, within the stops, arm clear of the deck.
    Reached,
    /// The IK meets the target, but a point of the arm (`deck_hit`) is in the deck.
    ThroughDeck,
    /// The IK cannot meet the target within 1 mm and 0.01 rad inside the joint stops.
    OutOfReach,
}

impl Verdict {
    /// Its name in files: `reached`, `through_deck`, `out_of_reach`.
    pub fn key(self) -> &'static str {
        match self {
            Verdict::Reached => "reached",
            Verdict::ThroughDeck => "through_deck",
            Verdict::OutOfReach => "out_of_reach",
        }
    }
}

/// One arm's try at one container.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Attempt {
    pub verdict: Verdict,
    /// Distance of the tip from the mouth in the pose the IK reached (the nearest when out of reach), m.
    pub tip_error_m: f64,
    /// Angle of the tool axis from the approach there, rad.
    pub axis_error_rad: f64,
    /// Arm joint angles there, deg, base to tool.
    pub joints_deg: Vec<f64>,
    /// The first arm point (`model.arm_points`) found in the deck, for `ThroughDeck`.
    pub deck_hit: Option<String>,
}

impl Attempt {
    pub fn reached(&self) -> bool {
        self.verdict == Verdict::Reached
    }
}

/// Both arms' tries at one container.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Target {
    /// The container's mouth, rover frame, m.
    pub point_m: [f64; 3],
    pub full: Attempt,
    pub three_dof: Attempt,
}

impl Target {
    pub fn attempt(&self, v: Variant) -> &Attempt {
        match v {
            Variant::Full => &self.full,
            Variant::ThreeDof => &self.three_dof,
        }
    }
}

/// The containers to try.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Grid {
    pub x: Levels,
    pub y: Levels,
    /// Height of the mouths, rover frame, m.
    pub z_m: f64,
    /// Tool axis at the mouth, rover frame, unit (straight down: (0, 0, −1)).
    pub approach: [f64; 3],
}

impl Grid {
    /// Over the deck of `model` every [`GRID_STEP_M`] through the arm's yaw axis (so the three-DOF
    /// arm's plane, at a yaw set-point of 0, is a row), mouths [`CONTAINER_HEIGHT_M`] above the deck,
    /// the axis straight down.
    pub fn over_deck(deck: &Deck, yaw_axis: [f64; 2]) -> Grid {
        Grid {
            x: Levels::through(yaw_axis[0], deck.x_m.0, deck.x_m.1, GRID_STEP_M),
            y: Levels::through(yaw_axis[1], deck.y_m.0, deck.y_m.1, GRID_STEP_M),
            z_m: deck.top_m + CONTAINER_HEIGHT_M,
            approach: [0.0, 0.0, -1.0],
        }
    }
}

/// Both arms' reach over a grid of containers and at an optional bit station.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Map {
    pub deck: Deck,
    pub grid: Grid,
    /// Where the yaw axis stands, rover frame x and y, m.
    pub yaw_axis_m: [f64; 2],
    /// `cells[j][i]` is at (`grid.x` level i, `grid.y` level j).
    pub cells: Vec<Vec<Target>>,
    /// The bit station, if one was asked for (same approach).
    pub station: Option<Target>,
}

impl Map {
    /// How many grid containers `v` reaches.
    pub fn count(&self, v: Variant) -> usize {
        self.cells
            .iter()
            .flatten()
            .filter(|t| t.attempt(v).reached())
            .count()
    }

    /// How many containers the grid holds.
    pub fn containers(&self) -> usize {
        self.grid.x.n * self.grid.y.n
    }
}

/// Where the yaw axis (the first arm joint's) stands at the set-points, rover frame x and y, m.
pub fn yaw_axis(model: &Model) -> [f64; 2] {
    let arm = IkArm::of(model, ik::task_joints(model.layout.arm, false));
    let first = model.layout.arm.dof(0);
    let body = model
        .tree
        .bodies
        .iter()
        .position(|b| b.dof.is_some_and(|(d, _)| d == first))
        .expect("the arm's first joint moves a body");
    let p = arm.kinematics(&ik::set_points(model)).pose[body].position;
    [p.x, p.y]
}

/// Arm `v`'s try at the tool tip at `point` (rover frame, m) with the axis along `approach` (unit),
/// from the set-points, checking the arm's points against `deck`.
pub fn attempt(model: &Model, deck: &Deck, v: Variant, point: DVec3, approach: DVec3) -> Attempt {
    let arm = IkArm::of(model, v.free(model));
    let near = ik::nearest(&arm, point, approach, ik::set_points(model));
    let deck_hit = near.meets().then(|| {
        let kin = arm.kinematics(&near.q_rad);
        model
            .arm_points
            .iter()
            .filter(|p| !p.tool_tip)
            .find(|p| deck.under(kin.pose[p.dyn_body].transform_point(p.local), p.radius_m))
            .map(|p| p.name.clone())
    });
    let verdict = match deck_hit {
        None => Verdict::OutOfReach,
        Some(None) => Verdict::Reached,
        Some(Some(_)) => Verdict::ThroughDeck,
    };
    Attempt {
        verdict,
        tip_error_m: near.tip_error_m,
        axis_error_rad: near.axis_error_rad,
        joints_deg: near.q_rad[..model.layout.arm.count]
            .iter()
            .map(|q| q.to_degrees())
            .collect(),
        deck_hit: deck_hit.flatten(),
    }
}

/// Both arms' tries at `point` (rover frame, m).
pub fn target(model: &Model, deck: &Deck, point: DVec3, approach: DVec3) -> Target {
    Target {
        point_m: point.to_array(),
        full: attempt(model, deck, Variant::Full, point, approach),
        three_dof: attempt(model, deck, Variant::ThreeDof, point, approach),
    }
}

/// Both arms' reach over `grid` and at `station` (rover frame, m), the rows shared among the
/// machine's threads; `done` is called after each row.
pub fn map(
    model: &Model,
    deck: &Deck,
    grid: &Grid,
    station: Option<DVec3>,
    done: impl Fn() + Sync,
) -> Map {
    let approach = DVec3::from_array(grid.approach).normalize();
    let (xs, ys) = (grid.x.values(), grid.y.values());
    let row = |y: f64| -> Vec<Target> {
        let r = xs
            .iter()
            .map(|&x| target(model, deck, DVec3::new(x, y, grid.z_m), approach))
            .collect();
        done();
        r
    };
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut cells: Vec<Vec<Target>> = vec![Vec::new(); ys.len()];
    let chunk = ys.len().div_ceil(threads).max(1);
    std::thread::scope(|scope| {
        for (out, ys) in cells.chunks_mut(chunk).zip(ys.chunks(chunk)) {
            let row = &row;
            scope.spawn(move || {
                for (slot, &y) in out.iter_mut().zip(ys) {
                    *slot = row(y);
                }
            });
        }
    });
    Map {
        deck: *deck,
        grid: grid.clone(),
        yaw_axis_m: yaw_axis(model),
        cells,
        station: station.map(|p| target(model, deck, p, approach)),
    }
}
