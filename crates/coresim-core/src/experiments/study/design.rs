//! From factors and a design to the list of points: a full grid, given points, or a seeded Latin
//! hypercube. A point is the label each factor takes there and the `--set` edits that make it.

use super::plan::{CaseSpec, DesignSpec, FactorSpec, Levels};

/// A factor, resolved: its column name and how a label becomes `--set` edits.
#[derive(Clone, Debug)]
pub struct Factor {
    /// Column name (the path, unless the plan names it).
    pub name: String,
    /// The levels a grid or a hypercube draws from, as labels.
    pub levels: Vec<String>,
    /// For a `Range`, its ends (the hypercube samples between them, not only at the levels).
    pub range: Option<(f64, f64)>,
    /// Whether every label is a number (a plot axis).
    pub numeric: bool,
    kind: Kind,
}

#[derive(Clone, Debug)]
enum Kind {
    Path(String),
    Cases(Vec<CaseSpec>),
}

/// One point of the design.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// The label of each factor, in the plan's order.
    pub labels: Vec<String>,
    /// The `--set` edits that make the point, in the plan's order.
    pub sets: Vec<String>,
    /// The base scenario a case chose, relative to the plan's folder (`None`: the plan's).
    pub base: Option<std::path::PathBuf>,
}

/// A number as the text a field is set to: rounded to ten significant digits (so a range's
/// `0.30000000000000004` is set as `0.3`), as Rust writes it, in scientific notation when that is long.
pub fn number_text(x: f64) -> String {
    let y: f64 = format!("{x:.9e}").parse().unwrap_or(x);
    let plain = format!("{y}");
    if plain.len() <= 20 {
        plain
    } else {
        format!("{y:e}")
    }
}

impl Factor {
    /// Resolves a factor of the plan; the error says what is wrong, for the caller to place.
    pub fn resolve(spec: &FactorSpec) -> Result<Factor, String> {
        let kind = match (&spec.path, &spec.levels) {
            (None, Levels::Cases(cases)) => Kind::Cases(cases.clone()),
            (Some(_), Levels::Cases(_)) => {
                return Err(
                    "`Cases` set their own fields: give the factor a `name`, not a `path`".into(),
                );
            }
            (Some(p), _) => Kind::Path(p.trim().to_string()),
            (None, _) => {
                return Err("needs a `path` (the field it sets, as `--set` names it)".into());
            }
        };
        let name = match (&spec.name, &kind) {
            (Some(n), _) => n.clone(),
            (None, Kind::Path(p)) => p.clone(),
            (None, Kind::Cases(_)) => return Err("`Cases` need a `name`".into()),
        };
        let finite = |x: f64, what: &str| {
            if x.is_finite() {
                Ok(x)
            } else {
                Err(format!("{what} {x} is not a finite number"))
            }
        };
        let (levels, range): (Vec<String>, _) = match &spec.levels {
            Levels::Numbers(xs) => (
                xs.iter()
                    .map(|&x| finite(x, "the level").map(number_text))
                    .collect::<Result<_, _>>()?,
                None,
            ),
            Levels::Range { from, to, count } => {
                let (from, to) = (finite(*from, "`from`")?, finite(*to, "`to`")?);
                let n = *count;
                let at = |i: u32| match n {
                    1 => from,
                    _ => from + (to - from) * f64::from(i) / f64::from(n - 1),
                };
                (
                    (0..n).map(|i| number_text(at(i))).collect(),
                    Some((from, to)),
                )
            }
            Levels::Values(vs) => (vs.iter().map(|v| v.trim().to_string()).collect(), None),
            Levels::Cases(cs) => (cs.iter().map(|c| c.label.clone()).collect(), None),
        };
        if levels.is_empty() {
            return Err("has no levels (an empty list, or a range of count 0)".into());
        }
        if let Some(l) = levels
            .iter()
            .enumerate()
            .find_map(|(i, l)| levels[..i].contains(l).then_some(l))
        {
            return Err(format!("has the level {l:?} twice"));
        }
        let numeric = levels
            .iter()
            .all(|l| l.parse::<f64>().is_ok_and(f64::is_finite));
        Ok(Factor {
            name,
            levels,
            range,
            numeric,
            kind,
        })
    }

    /// The base scenario the case `label` chooses, if it chooses one.
    pub fn base(&self, label: &str) -> Option<std::path::PathBuf> {
        match &self.kind {
            Kind::Path(_) => None,
            Kind::Cases(cases) => cases.iter().find(|c| c.label == label)?.scenario.clone(),
        }
    }

    /// The `--set` edits for `label`, or why there are none (an unknown case).
    pub fn sets(&self, label: &str) -> Result<Vec<String>, String> {
        match &self.kind {
            Kind::Path(p) => Ok(vec![format!("{p}={label}")]),
            Kind::Cases(cases) => cases
                .iter()
                .find(|c| c.label == label)
                .map(|c| c.set.clone())
                .ok_or_else(|| {
                    let labels: Vec<&str> = cases.iter().map(|c| c.label.as_str()).collect();
                    format!("no case {label:?} (the cases are {})", labels.join(", "))
                }),
        }
    }
}

/// Largest number of points a plan may have.
pub const MAX_POINTS: usize = 1_000_000;

/// The points of `design` over `factors`, or why the design cannot be made.
pub fn points(factors: &[Factor], design: &DesignSpec) -> Result<Vec<Point>, String> {
    let rows: Vec<Vec<String>> = match design {
        DesignSpec::Grid => grid(factors)?,
        DesignSpec::Points(rows) => {
            if rows.is_empty() {
                return Err("`Points` lists no points".into());
            }
            if let Some((i, r)) = rows
                .iter()
                .enumerate()
                .find(|(_, r)| r.len() != factors.len())
            {
                return Err(format!(
                    "point {} has {} values; the plan has {} factors",
                    i + 1,
                    r.len(),
                    factors.len()
                ));
            }
            rows.iter()
                .map(|r| r.iter().map(|v| v.trim().to_string()).collect())
                .collect()
        }
        DesignSpec::LatinHypercube { points, seed } => {
            if *points == 0 || *points as usize > MAX_POINTS {
                return Err(format!(
                    "`LatinHypercube` points {points}: must be 1 to {MAX_POINTS}"
                ));
            }
            hypercube(factors, *points as usize, *seed)
        }
    };
    rows.into_iter()
        .enumerate()
        .map(|(i, labels)| {
            let mut sets = Vec::new();
            let mut base = None;
            for (f, l) in factors.iter().zip(&labels) {
                sets.extend(
                    f.sets(l)
                        .map_err(|e| format!("point {}: factor `{}`: {e}", i + 1, f.name))?,
                );
                if let Some(b) = f.base(l)
                    && base.replace(b).is_some()
                {
                    return Err(format!(
                        "point {}: two factors choose the base scenario",
                        i + 1
                    ));
                }
            }
            Ok(Point { labels, sets, base })
        })
        .collect()
}

fn grid(factors: &[Factor]) -> Result<Vec<Vec<String>>, String> {
    let total = factors
        .iter()
        .try_fold(1usize, |n, f| n.checked_mul(f.levels.len()))
        .filter(|&n| n <= MAX_POINTS)
        .ok_or_else(|| format!("the grid has more than {MAX_POINTS} points"))?;
    Ok((0..total)
        .map(|mut k| {
            let mut idx = vec![0; factors.len()];
            for (slot, f) in idx.iter_mut().zip(factors).rev() {
                *slot = k % f.levels.len();
                k /= f.levels.len();
            }
            idx.iter()
                .zip(factors)
                .map(|(&i, f)| f.levels[i].clone())
                .collect()
        })
        .collect())
}

/// splitmix64: a small, fixed generator, so a seed gives the same design on every machine.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn hypercube(factors: &[Factor], n: usize, seed: u64) -> Vec<Vec<String>> {
    let mut rng = SplitMix(seed);
    let columns: Vec<Vec<String>> = factors
        .iter()
        .map(|f| {
            let mut strata: Vec<usize> = (0..n).collect();
            for i in (1..n).rev() {
                strata.swap(i, (rng.next() % (i as u64 + 1)) as usize);
            }
            strata
                .into_iter()
                .map(|s| {
                    let t = (s as f64 + rng.unit()) / n as f64;
                    match f.range {
                        Some((from, to)) => number_text(from + (to - from) * t),
                        None => {
                            let k = ((t * f.levels.len() as f64) as usize).min(f.levels.len() - 1);
                            f.levels[k].clone()
                        }
                    }
                })
                .collect()
        })
        .collect();
    (0..n)
        .map(|i| columns.iter().map(|c| c[i].clone()).collect())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn factor(path: &str, levels: Levels) -> Factor {
        Factor::resolve(&FactorSpec {
            path: Some(path.into()),
            name: None,
            levels,
        })
        .unwrap()
    }

    #[test]
    fn a_grid_varies_the_last_factor_fastest_and_sets_each_path() {
        let a = factor("a", Levels::Numbers(vec![1.0, 2.0]));
        let b = factor(
            "b.c[1]",
            Levels::Values(vec!["X".into(), "Some(Y)".into(), "Z".into()]),
        );
        let p = points(&[a, b], &DesignSpec::Grid).unwrap();
        assert_eq!(p.len(), 6);
        assert_eq!(p[1].labels, ["1", "Some(Y)"]);
        assert_eq!(p[1].sets, ["a=1", "b.c[1]=Some(Y)"]);
        assert_eq!(p[5].labels, ["2", "Z"]);
    }

    #[test]
    fn a_range_includes_both_ends_and_rounds_its_steps() {
        let f = factor(
            "x",
            Levels::Range {
                from: 0.0,
                to: 0.3,
                count: 4,
            },
        );
        assert_eq!(f.levels, ["0", "0.1", "0.2", "0.3"]);
        assert!(f.numeric);
        assert_eq!(number_text(0.1 + 0.2), "0.3");
        assert_eq!(number_text(1.0e-30), "1e-30");
        assert_eq!(number_text(105_369.324_412_3), "105369.3244");
    }

    #[test]
    fn a_hypercube_uses_each_stratum_once_and_repeats_for_a_seed() {
        let f = factor(
            "x",
            Levels::Range {
                from: 0.0,
                to: 1.0,
                count: 2,
            },
        );
        let g = factor("y", Levels::Numbers(vec![1.0, 2.0, 3.0, 4.0, 5.0]));
        let design = DesignSpec::LatinHypercube { points: 5, seed: 7 };
        let p = points(&[f.clone(), g.clone()], &design).unwrap();
        let mut strata: Vec<usize> = p
            .iter()
            .map(|q| (q.labels[0].parse::<f64>().unwrap() * 5.0) as usize)
            .collect();
        strata.sort();
        assert_eq!(strata, [0, 1, 2, 3, 4]);
        let mut ys: Vec<&str> = p.iter().map(|q| q.labels[1].as_str()).collect();
        ys.sort();
        assert_eq!(ys, ["1", "2", "3", "4", "5"]);
        assert_eq!(points(&[f.clone(), g.clone()], &design).unwrap(), p);
        let other = DesignSpec::LatinHypercube { points: 5, seed: 8 };
        assert_ne!(points(&[f, g], &other).unwrap(), p);
    }

    #[test]
    fn bad_factors_and_designs_say_what_is_wrong() {
        let empty = FactorSpec {
            path: Some("x".into()),
            name: None,
            levels: Levels::Numbers(vec![]),
        };
        assert!(Factor::resolve(&empty).unwrap_err().contains("no levels"));
        let twice = FactorSpec {
            path: Some("x".into()),
            name: None,
            levels: Levels::Numbers(vec![1.0, 1.0]),
        };
        assert!(Factor::resolve(&twice).unwrap_err().contains("twice"));
        let f = factor("x", Levels::Numbers(vec![1.0]));
        let short = DesignSpec::Points(vec![vec![]]);
        assert!(
            points(&[f], &short)
                .unwrap_err()
                .contains("point 1 has 0 values")
        );
    }
}
