//! Soil by region: polygons over the terrain, each with its traction law; each wheel's traction is the
//! law of the first region holding its contact point, the scenario's own law (`Model::traction`)
//! elsewhere.

use super::TractionLaw;
use crate::math::{DVec2, DVec3};

/// A region of one soil.
#[derive(Clone, Debug)]
pub struct SoilRegion {
    /// Corners in the world x–y plane, m.
    pub polygon: Vec<DVec2>,
    /// Traction there.
    pub law: TractionLaw,
}

impl SoilRegion {
    /// Whether world `xy` lies inside the polygon (even–odd crossing rule; Shimrat 1962, algorithm
    /// 112). Allocates nothing.
    #[inline]
    pub fn contains(&self, xy: DVec2) -> bool {
        let p = &self.polygon;
        let mut inside = false;
        let mut j = p.len() - 1;
        for i in 0..p.len() {
            let (a, b) = (p[i], p[j]);
            if (a.y > xy.y) != (b.y > xy.y) && xy.x < a.x + (xy.y - a.y) * (b.x - a.x) / (b.y - a.y)
            {
                inside = !inside;
            }
            j = i;
        }
        inside
    }
}

/// Regions of soil, in order: the first that holds a point decides.
#[derive(Clone, Debug, Default)]
pub struct SoilMap {
    pub regions: Vec<SoilRegion>,
}

impl SoilMap {
    /// The law of the region holding world point `p` (its x, y); `None` outside every region.
    #[inline]
    pub fn at(&self, p: DVec3) -> Option<&TractionLaw> {
        let xy = p.truncate();
        self.regions.iter().find(|r| r.contains(xy)).map(|r| &r.law)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_region_holding_a_point_decides() {
        let square = |x0: f64, x1: f64| SoilRegion {
            polygon: vec![
                DVec2::new(x0, -1.0),
                DVec2::new(x1, -1.0),
                DVec2::new(x1, 1.0),
                DVec2::new(x0, 1.0),
            ],
            law: TractionLaw::Coulomb,
        };
        let r = square(-1.0, 0.5);
        assert!(r.contains(DVec2::new(0.0, 0.0)) && r.contains(DVec2::new(0.49, 0.99)));
        assert!(!r.contains(DVec2::new(0.51, 0.0)) && !r.contains(DVec2::new(0.0, 1.01)));
        let map = SoilMap {
            regions: vec![square(0.0, 1.0), square(-1.0, 0.0)],
        };
        let at = |x| {
            map.at(DVec3::new(x, 0.0, 0.0))
                .map(|l| l as *const TractionLaw)
        };
        assert_eq!(at(0.5), Some(&map.regions[0].law as *const _));
        assert_eq!(at(-0.5), Some(&map.regions[1].law as *const _));
        assert_eq!(at(2.0), None);
    }
}
