//! The largest horizontal force a set of Coulomb contacts can resist before the rover slides.
//!
//! With traction capacities Hᵢ (μ·Nᵢ for Coulomb friction, the soil's H(Nᵢ) on soil) at ground points rᵢ,
//! a force of direction u applied at horizontal position p is resisted up to
//!
//! `F_max = min over planar motions (v, ω) with u·v(p) = 1 of Σ Hᵢ·|v(rᵢ)|`,   `v(x) = v + ω ẑ × x`
//!
//! (the upper-bound theorem of limit analysis: the power friction can dissipate in any virtual motion
//! bounds the power the load can put in). A dead load G at c (the in-plane pull of gravity on a slope)
//! puts in power too: `F_max = min Σ Hᵢ·|v(rᵢ)| − G·v(c)`, negative when the rover slides under its own
//! weight. For a force through the centre of the contacts the minimum is a
//! pure translation and `F_max = ΣHᵢ`; for an off-centre force (the arm at the front left) the rover
//! fails by yawing about an instantaneous centre, and `F_max < μ·ΣNᵢ`.
//!
//! The objective is convex in (ω, v⊥), the two free components once the constraint fixes v∥, so nested
//! golden-section searches find its minimum to machine precision without derivatives.

use glam::DVec2;

/// One ground contact, horizontal projection.
#[derive(Clone, Copy, Debug)]
pub struct PlanarContact {
    /// Contact point, m.
    pub position: DVec2,
    /// Largest tangential force the contact can carry, N.
    pub capacity_n: f64,
}

/// A constant load the contacts carry besides the pushed one (gravity's in-plane component on a slope).
#[derive(Clone, Copy, Debug, Default)]
pub struct DeadLoad {
    /// Where it acts (horizontal or in-plane projection), m.
    pub point: DVec2,
    /// The force, N.
    pub force: DVec2,
}

/// Result of [`planar_slip_limit`].
#[derive(Clone, Copy, Debug)]
pub struct SlipLimit {
    /// Largest resisted force, N.
    pub force_n: f64,
    /// Yaw rate of the failure motion per unit speed of the load point, rad/m (0: pure translation).
    pub yaw_per_m: f64,
    /// Instantaneous centre of the failure motion, m (None for a pure translation).
    pub instant_center: Option<DVec2>,
}

/// Bound on |ω| and |v⊥| in the search: an instantaneous centre closer than 1 cm to the load point is not
/// a failure mode of a rover.
const SEARCH_BOUND: f64 = 100.0;
const ITERATIONS: usize = 120;

fn golden_min(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> (f64, f64) {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut a = hi - g * (hi - lo);
    let mut b = lo + g * (hi - lo);
    let (mut fa, mut fb) = (f(a), f(b));
    for _ in 0..ITERATIONS {
        if fa < fb {
            hi = b;
            (b, fb) = (a, fa);
            a = hi - g * (hi - lo);
            fa = f(a);
        } else {
            lo = a;
            (a, fa) = (b, fb);
            b = lo + g * (hi - lo);
            fb = f(b);
        }
    }
    if fa < fb { (a, fa) } else { (b, fb) }
}

/// The slip limit of a force along `direction` applied at `point`, with `dead` carried as well
/// (projections into the ground plane, m).
pub fn planar_slip_limit(
    contacts: &[PlanarContact],
    point: DVec2,
    direction: DVec2,
    dead: DeadLoad,
) -> SlipLimit {
    let u = direction.normalize();
    let perp = u.perp();
    // v(x) = v∥·u + v⊥·perp + ω·(x.perp()), with u·v(p) = 1 fixing v∥.
    let motion = |w: f64, v_perp: f64| {
        let v_par = 1.0 - w * u.dot(point.perp());
        move |x: DVec2| u * v_par + perp * v_perp + x.perp() * w
    };
    let power = |w: f64, v_perp: f64| {
        let v = motion(w, v_perp);
        contacts
            .iter()
            .map(|c| c.capacity_n * v(c.position).length())
            .sum::<f64>()
            - dead.force.dot(v(dead.point))
    };
    let inner = |w: f64| golden_min(-SEARCH_BOUND, SEARCH_BOUND, |vp| power(w, vp));
    let (w, force_n) = golden_min(-SEARCH_BOUND, SEARCH_BOUND, |w| inner(w).1);
    let (v_perp, _) = inner(w);
    let v_par = 1.0 - w * u.dot(point.perp());
    let instant_center = (w.abs() > 1e-9).then(|| {
        // v + ω·c.perp() = 0 ⇒ c = (v.perp()) / ω with v = v∥u + v⊥perp.
        let v = u * v_par + perp * v_perp;
        v.perp() / w
    });
    SlipLimit {
        force_n,
        yaw_per_m: w,
        instant_center,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(n: f64) -> Vec<PlanarContact> {
        [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)]
            .map(|(x, y)| PlanarContact {
                position: DVec2::new(x, y),
                capacity_n: 0.5 * n,
            })
            .to_vec()
    }

    #[test]
    fn a_centred_force_needs_full_coulomb_friction() {
        let l = planar_slip_limit(&square(10.0), DVec2::ZERO, DVec2::X, DeadLoad::default());
        assert!((l.force_n - 20.0).abs() < 1e-6, "{l:?}");
        assert!(l.instant_center.is_none() || l.yaw_per_m.abs() < 1e-6);
    }

    #[test]
    fn an_offset_force_slips_earlier_by_yawing() {
        let l = planar_slip_limit(
            &square(10.0),
            DVec2::new(0.0, 3.0),
            DVec2::X,
            DeadLoad::default(),
        );
        assert!(l.force_n < 20.0 && l.force_n > 5.0, "{l:?}");
        // Resisting moment balances: the limit is where friction's moment capacity runs out.
        assert!(l.instant_center.is_some());
    }

    #[test]
    fn a_dead_load_along_the_push_lowers_the_limit_by_itself() {
        // A centred push and a centred dead load of 5 N in the same direction: 20 N − 5 N.
        let dead = DeadLoad {
            point: DVec2::ZERO,
            force: DVec2::X * 5.0,
        };
        let l = planar_slip_limit(&square(10.0), DVec2::ZERO, DVec2::X, dead);
        assert!((l.force_n - 15.0).abs() < 1e-6, "{l:?}");
        // Against the push, it raises it.
        let against = DeadLoad {
            force: -DVec2::X * 5.0,
            ..dead
        };
        let l = planar_slip_limit(&square(10.0), DVec2::ZERO, DVec2::X, against);
        assert!((l.force_n - 25.0).abs() < 1e-6, "{l:?}");
    }

    #[test]
    fn a_single_contact_pivot_matches_the_closed_form() {
        // Two contacts on the y axis at ±1 with equal loads; force along x at (0, d).
        // Failure is rotation about the far contact when d is large: F·(d + 1) = μN·2 ⇒ F = 2μN/(d+1).
        let contacts = [
            PlanarContact {
                position: DVec2::new(0.0, 1.0),
                capacity_n: 10.0,
            },
            PlanarContact {
                position: DVec2::new(0.0, -1.0),
                capacity_n: 10.0,
            },
        ];
        let d = 5.0;
        let l = planar_slip_limit(&contacts, DVec2::new(0.0, d), DVec2::X, DeadLoad::default());
        // Pivoting about (0, −1): the other contact at distance 2, the load at distance d + 1.
        let closed = 10.0 * 2.0 / (d + 1.0);
        assert!(
            (l.force_n - closed).abs() < 1e-6 * closed,
            "{} vs {closed}",
            l.force_n
        );
    }
}
