//! Design studies (`coresim study PLAN.ron`): a base scenario, factors (any field a `--set` can name,
//! or named cases that set several), a design (a full grid, given points, a seeded Latin hypercube)
//! and responses (held slip force, minimum mass, largest held preload, the coring verdict, tip margin,
//! peak traction use, core quality). Each point is the base scenario's text with the point's `--set`
//! edits applied, read and validated exactly as a file is, and measured by the experiments the
//! commands use. A plan is checked whole before anything runs: every level of every factor is applied
//! to the base scenario and validated, so a typo fails in a second, not after an hour.
//!
//! A study writes into a folder ([`execute`]): `points.jsonl` as points finish (so a rerun resumes),
//! `study_meta.json` (which study, which shard), then `study.csv`, `study.json` and plots
//! ([`report`]). The output is a function of the plan alone: any thread count, a resumed run, and a
//! merge of shards give the same bytes.

pub mod design;
pub mod execute;
pub mod plan;
pub mod record;
pub mod report;
mod responses;

use std::path::{Path, PathBuf};

use design::{Factor, Point};
use plan::{DesignSpec, PlanSpec, ResponseSpec};
use record::{FactorInfo, Fields, Meta, Record, label_value};

use crate::scenario::{self, Scenario, ScenarioError, set::SetError};

/// Why a plan, a study folder or a merge was refused.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The plan file could not be read or parsed (file, line and column).
    #[error(transparent)]
    Read(#[from] ScenarioError),
    /// The plan says something that cannot be run.
    #[error("{file}: {reason}")]
    Plan { file: String, reason: String },
    /// An output folder holds something else, or a merge's shards do not make one study.
    #[error("{dir}: {reason}")]
    Folder { dir: String, reason: String },
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
}

/// A plan, read and checked.
#[derive(Debug)]
pub struct Plan {
    pub name: String,
    /// The plan file, as given.
    pub file: String,
    /// The base scenarios, with their text: the plan's first, then those its cases choose (paths
    /// relative to the working folder).
    bases: Vec<(PathBuf, String)>,
    /// Which base each point starts from.
    point_bases: Vec<usize>,
    base_sets: Vec<String>,
    pub factors: Vec<Factor>,
    pub points: Vec<Point>,
    pub responses: Vec<ResponseSpec>,
    grid: bool,
    fingerprint: String,
}

impl Plan {
    /// Reads the plan at `path` and checks it whole: its base scenario, every factor level applied to
    /// it alone (for a hypercube, each range's ends; for given points, each point), the design and
    /// the responses. `sets` (the command line's `--set`) are applied to the base scenario after the
    /// plan's own `set`. Errors name the plan file and what is wrong.
    pub fn load(path: &Path, sets: &[String]) -> Result<Plan, StudyError> {
        let file = path.display().to_string();
        let text = scenario::read_text(path)?;
        let options = ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
        let mut spec: PlanSpec = scenario::from_ron_with(options, &text, &file)?;
        spec.set.extend(sets.iter().cloned());
        let bad = |reason: String| StudyError::Plan {
            file: file.clone(),
            reason,
        };
        let at = |p: &Path| match path.parent() {
            Some(dir) if p.is_relative() => dir.join(p),
            _ => p.to_path_buf(),
        };
        let read = |p: &Path, what: &str| {
            scenario::read_text(&at(p))
                .map(|text| (at(p), text))
                .map_err(|e| bad(format!("{what} {p:?}: {e}")))
        };
        let check = |base: &(PathBuf, String), sets: &[String], what: &str| {
            scenario::set::from_text_with(&base.1, &base.0, sets)
                .map(|_| ())
                .map_err(|e| bad(format!("{what}: {e}")))
        };
        let mut bases = vec![read(&spec.scenario, "scenario")?];
        check(&bases[0], &spec.set, "set")?;
        if spec.factors.is_empty() {
            return Err(bad(
                "factors: none (a study varies at least one field)".into()
            ));
        }
        let factors = spec
            .factors
            .iter()
            .enumerate()
            .map(|(i, f)| Factor::resolve(f).map_err(|e| bad(format!("factor {}: {e}", i + 1))))
            .collect::<Result<Vec<_>, _>>()?;
        if let Some(f) = factors
            .iter()
            .enumerate()
            .find_map(|(i, f)| factors[..i].iter().any(|g| g.name == f.name).then_some(f))
        {
            return Err(bad(format!("factor `{}` is named twice", f.name)));
        }
        check_responses(&spec.responses).map_err(bad)?;
        let points =
            design::points(&factors, &spec.design).map_err(|e| bad(format!("design: {e}")))?;
        // Each case's own base scenario, read once.
        let mut base_of = |b: &Option<PathBuf>| -> Result<usize, StudyError> {
            let Some(b) = b else { return Ok(0) };
            if let Some(i) = bases.iter().position(|(q, _)| *q == at(b)) {
                return Ok(i);
            }
            bases.push(read(b, "case scenario")?);
            Ok(bases.len() - 1)
        };
        let point_bases = points
            .iter()
            .map(|p| base_of(&p.base))
            .collect::<Result<Vec<_>, _>>()?;
        let level_bases = factors
            .iter()
            .map(|f| f.levels.iter().map(|l| base_of(&f.base(l))).collect())
            .collect::<Result<Vec<Vec<usize>>, _>>()?;
        let with_base =
            |sets: Vec<String>| spec.set.iter().cloned().chain(sets).collect::<Vec<_>>();
        match &spec.design {
            DesignSpec::Points(_) => {
                for (i, p) in points.iter().enumerate() {
                    let what = format!("point {}", i + 1);
                    check(&bases[point_bases[i]], &with_base(p.sets.clone()), &what)?;
                }
            }
            design => {
                for (f, level_base) in factors.iter().zip(&level_bases) {
                    let levels = match (design, f.range) {
                        (DesignSpec::LatinHypercube { .. }, Some((from, to))) => {
                            vec![design::number_text(from), design::number_text(to)]
                        }
                        _ => f.levels.clone(),
                    };
                    for (k, l) in levels.iter().enumerate() {
                        let sets = f
                            .sets(l)
                            .map_err(|e| bad(format!("factor `{}`: {e}", f.name)))?;
                        let base = &bases[level_base.get(k).copied().unwrap_or(0)];
                        check(
                            base,
                            &with_base(sets),
                            &format!("factor `{}` = {l}", f.name),
                        )?;
                    }
                }
            }
        }
        let mut parts = vec![env!("CARGO_PKG_VERSION"), &text];
        parts.extend(bases.iter().map(|(_, t)| t.as_str()));
        parts.extend(sets.iter().map(String::as_str));
        let fingerprint = record::fingerprint(&parts);
        Ok(Plan {
            name: spec.name,
            file,
            bases,
            point_bases,
            base_sets: spec.set,
            factors,
            points,
            responses: spec.responses,
            grid: matches!(spec.design, DesignSpec::Grid),
            fingerprint,
        })
    }

    /// The scenario at point `index` and its file: the point's base scenario's text with the plan's
    /// and the point's edits.
    pub fn scenario(&self, index: usize) -> (Result<Scenario, SetError>, &Path) {
        let sets: Vec<String> = self
            .base_sets
            .iter()
            .chain(&self.points[index].sets)
            .cloned()
            .collect();
        let (path, text) = &self.bases[self.point_bases[index]];
        (scenario::set::from_text_with(text, path, &sets), path)
    }

    /// The response columns, in order.
    pub fn columns(&self) -> Vec<String> {
        self.responses
            .iter()
            .flat_map(|r| r.columns().iter().map(|c| c.to_string()))
            .collect()
    }

    /// The factors' values at point `index`, as its record has them (`None` past the design's end).
    pub fn factor_fields(&self, index: usize) -> Option<Fields> {
        let p = self.points.get(index)?;
        Some(Fields(
            self.factors
                .iter()
                .zip(&p.labels)
                .map(|(f, l)| (f.name.clone(), label_value(l)))
                .collect(),
        ))
    }

    /// Measures point `index` (of the design).
    pub fn evaluate(&self, index: usize) -> Record {
        let factors = self.factor_fields(index).unwrap_or_default();
        let (scenario, path) = self.scenario(index);
        let (responses, errors) = match scenario {
            Ok(s) => responses::evaluate(&s, &path.display().to_string(), &self.responses),
            Err(e) => (
                Fields(
                    self.columns()
                        .into_iter()
                        .map(|c| (c, serde_json::Value::Null))
                        .collect(),
                ),
                vec![format!("scenario: {e}")],
            ),
        };
        Record {
            index,
            factors,
            responses,
            errors,
        }
    }

    /// The description of this study (or of its share `shard`, `[I, N]`) its folder holds.
    pub fn meta(&self, shard: Option<[usize; 2]>) -> Meta {
        Meta {
            study: self.name.clone(),
            plan: self.file.clone(),
            fingerprint: self.fingerprint.clone(),
            points: self.points.len(),
            factors: self
                .factors
                .iter()
                .map(|f| FactorInfo {
                    name: f.name.clone(),
                    numeric: f.numeric,
                    grid_levels: if self.grid {
                        f.levels.clone()
                    } else {
                        Vec::new()
                    },
                })
                .collect(),
            columns: self.columns(),
            shard,
        }
    }
}

fn check_responses(responses: &[ResponseSpec]) -> Result<(), String> {
    if responses.is_empty() {
        return Err("responses: none (say what to measure, e.g. [SlipForce(), Verdict])".into());
    }
    for (i, r) in responses.iter().enumerate() {
        r.check()
            .map_err(|e| format!("responses: {}: {e}", r.name()))?;
        if responses[..i].iter().any(|q| q.name() == r.name()) {
            return Err(format!("responses: {} is listed twice", r.name()));
        }
    }
    Ok(())
}
