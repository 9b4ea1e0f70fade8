//! Running a study into a folder, resumably, on worker threads, whole or one interleaved share of it
//! (`--shard I/N`: the points whose index is I − 1 modulo N); and merging shares.
//!
//! The folder holds `study_meta.json` (written first) and `points.jsonl`, one record per line,
//! appended and flushed as each point finishes. A rerun into the same folder keeps the records there
//! (a line cut short by an interruption is dropped and its point rerun) and computes the rest; a folder
//! of another study, or another share, is refused and left as it is. When every point of the share is
//! in, `points.jsonl` is rewritten in index order and, for a whole study, the tables and plots are
//! written ([`super::report`]).

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use super::record::{Meta, Record};
use super::{Plan, StudyError, report};

/// The description of the study a folder holds.
pub const META_FILE: &str = "study_meta.json";
/// The records, one JSON object per line.
pub const POINTS_FILE: &str = "points.jsonl";

/// `--shard I/N`: the I-th (from 1) of N interleaved shares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || format!("--shard {s:?}: expected I/N with 1 ≤ I ≤ N, e.g. 2/8");
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            i.trim().parse::<usize>().map_err(|_| bad())?,
            n.trim().parse::<usize>().map_err(|_| bad())?,
        );
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

impl Shard {
    fn has(&self, point: usize) -> bool {
        point % self.count == self.index - 1
    }
}

/// How far a run got.
#[derive(Debug)]
pub struct Done {
    /// The study's description as written to the folder.
    pub meta: Meta,
    /// The share's records, in index order.
    pub records: Vec<Record>,
    /// Points of the share, all told.
    pub share: usize,
    /// Records that were already in the folder.
    pub kept: usize,
}

impl Done {
    pub fn complete(&self) -> bool {
        self.records.len() == self.share
    }
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> StudyError + '_ {
    move |source| StudyError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// Runs `plan` (or its share `shard`) into `out` on `threads` workers. `progress(done, share)` is
/// called as points finish; workers stop taking points once `stop()` says so (an interrupt), and the
/// records written so far stay for a rerun.
pub fn run(
    plan: &Plan,
    out: &Path,
    shard: Option<Shard>,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<Done, StudyError> {
    let meta = plan.meta(shard.map(|s| [s.index, s.count]));
    let share: Vec<usize> = (0..plan.points.len())
        .filter(|&i| shard.is_none_or(|s| s.has(i)))
        .collect();
    let mut kept = resume(out, &meta, plan)?;
    kept.retain(|i, _| share.contains(i));
    let kept_count = kept.len();
    std::fs::create_dir_all(out).map_err(io(out))?;
    write_json(&out.join(META_FILE), &meta)?;
    let points_path = out.join(POINTS_FILE);
    write_records(&points_path, kept.values())?;
    let file = std::fs::OpenOptions::new()
        .append(true)
        .open(&points_path)
        .map_err(io(&points_path))?;
    let todo: Vec<usize> = share
        .iter()
        .copied()
        .filter(|i| !kept.contains_key(i))
        .collect();
    let sink = Mutex::new((file, kept, None::<StudyError>));
    let next = AtomicUsize::new(0);
    progress(kept_count, share.len());
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            scope.spawn(|| {
                while !stop() {
                    let Some(&i) = todo.get(next.fetch_add(1, Ordering::Relaxed)) else {
                        break;
                    };
                    let record = plan.evaluate(i);
                    let line = serde_json::to_string(&record).expect("records serialise");
                    let mut guard = sink.lock().unwrap_or_else(|e| e.into_inner());
                    let (file, records, failed) = &mut *guard;
                    if failed.is_some() {
                        break;
                    }
                    match writeln!(file, "{line}").and_then(|()| file.flush()) {
                        Ok(()) => {
                            records.insert(i, record);
                            progress(records.len(), share.len());
                        }
                        Err(e) => *failed = Some(io(&points_path)(e)),
                    }
                }
            });
        }
    });
    let (_, records, failed) = sink.into_inner().unwrap_or_else(|e| e.into_inner());
    if let Some(e) = failed {
        return Err(e);
    }
    let done = Done {
        meta,
        records: records.into_values().collect(),
        share: share.len(),
        kept: kept_count,
    };
    if done.complete() {
        write_records(&points_path, done.records.iter())?;
        if shard.is_none() {
            report::write(out, &done.meta, &done.records)?;
        }
    }
    Ok(done)
}

/// The records a folder already holds for this study and share; an error if it holds another.
fn resume(out: &Path, meta: &Meta, plan: &Plan) -> Result<BTreeMap<usize, Record>, StudyError> {
    let meta_path = out.join(META_FILE);
    if !meta_path.exists() {
        if out.join(POINTS_FILE).exists() {
            return Err(folder(
                out,
                format!(
                    "has a {POINTS_FILE} but no {META_FILE}: not a study folder coresim wrote; choose another --out"
                ),
            ));
        }
        return Ok(BTreeMap::new());
    }
    let there = read_meta(&meta_path)?;
    if there.fingerprint != meta.fingerprint {
        return Err(folder(
            out,
            format!(
                "holds another study (\"{}\" from {}, or this plan before an edit): choose another --out or remove the folder",
                there.study, there.plan
            ),
        ));
    }
    if there.shard != meta.shard {
        let name = |s: Option<[usize; 2]>| {
            s.map_or("the whole study".to_string(), |[i, n]| {
                format!("shard {i}/{n}")
            })
        };
        return Err(folder(
            out,
            format!(
                "holds {} of this study, not {}: choose another --out",
                name(there.shard),
                name(meta.shard)
            ),
        ));
    }
    let records = read_records(&out.join(POINTS_FILE), true)?;
    for r in records.values() {
        let expected = plan.factor_fields(r.index);
        if expected.as_ref() != Some(&r.factors) {
            return Err(folder(
                out,
                format!(
                    "{POINTS_FILE}: point {} has factors that are not this plan's",
                    r.index
                ),
            ));
        }
    }
    Ok(records)
}

fn folder(dir: &Path, reason: String) -> StudyError {
    StudyError::Folder {
        dir: dir.display().to_string(),
        reason,
    }
}

fn read_meta(path: &Path) -> Result<Meta, StudyError> {
    let text = std::fs::read_to_string(path).map_err(io(path))?;
    serde_json::from_str(&text).map_err(|e| StudyError::Folder {
        dir: path.display().to_string(),
        reason: format!("not a study description: {e}"),
    })
}

/// The records of a `points.jsonl`; with `forgiving`, a last line cut short (an interrupted write) is
/// dropped, any other bad line is an error.
fn read_records(path: &Path, forgiving: bool) -> Result<BTreeMap<usize, Record>, StudyError> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if forgiving && e.kind() == std::io::ErrorKind::NotFound => {
            return Ok(BTreeMap::new());
        }
        Err(e) => return Err(io(path)(e)),
    };
    let lines: Vec<&str> = text.split('\n').collect();
    let mut records = BTreeMap::new();
    for (n, line) in lines.iter().enumerate() {
        if line.is_empty() {
            continue;
        }
        match serde_json::from_str::<Record>(line) {
            Ok(r) => {
                records.insert(r.index, r);
            }
            Err(_) if forgiving && n + 1 == lines.len() => {}
            Err(e) => {
                return Err(StudyError::Folder {
                    dir: path.display().to_string(),
                    reason: format!("line {} is not a record: {e}", n + 1),
                });
            }
        }
    }
    Ok(records)
}

fn write_json(path: &Path, value: &impl serde::Serialize) -> Result<(), StudyError> {
    let text = serde_json::to_string_pretty(value).expect("serialises") + "\n";
    crate::output::write_bytes(path, text.as_bytes()).map_err(io(path))
}

fn write_records<'a>(
    path: &Path,
    records: impl Iterator<Item = &'a Record>,
) -> Result<(), StudyError> {
    let mut text = String::new();
    for r in records {
        text += &serde_json::to_string(r).expect("records serialise");
        text.push('\n');
    }
    crate::output::write_bytes(path, text.as_bytes()).map_err(io(path))
}

/// Joins the shard folders `shards` (every share of one study, each complete) into `out`: its
/// `points.jsonl`, description and tables equal those of the study run whole. Checked before anything
/// is written. Returns the whole study's description and records (for its plots).
pub fn merge(out: &Path, shards: &[PathBuf]) -> Result<(Meta, Vec<Record>), StudyError> {
    let first = shards
        .first()
        .ok_or_else(|| folder(out, "no shard folders given".into()))?;
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if let Some(dir) = shards.iter().find(|d| same(d, out)) {
        return Err(folder(
            out,
            format!(
                "is the shard folder {}: merge into another folder",
                dir.display()
            ),
        ));
    }
    let mut meta = read_meta(&first.join(META_FILE))?;
    let Some([_, count]) = meta.shard else {
        return Err(folder(first, "holds a whole study, not a shard".into()));
    };
    let mut seen = vec![None::<&Path>; count];
    let mut all = BTreeMap::new();
    for dir in shards {
        let m = read_meta(&dir.join(META_FILE))?;
        if m.fingerprint != meta.fingerprint {
            return Err(folder(
                dir,
                format!(
                    "is a shard of another study (\"{}\" from {}) than {} (\"{}\" from {})",
                    m.study,
                    m.plan,
                    first.display(),
                    meta.study,
                    meta.plan
                ),
            ));
        }
        let [i, n] = m
            .shard
            .ok_or_else(|| folder(dir, "holds a whole study, not a shard".into()))?;
        if n != count {
            return Err(folder(
                dir,
                format!("is shard {i}/{n}; {} is of {count}", first.display()),
            ));
        }
        if let Some(other) = seen[i - 1].replace(dir) {
            return Err(folder(
                dir,
                format!("is shard {i}/{n}, as {} is", other.display()),
            ));
        }
        let records = read_records(&dir.join(POINTS_FILE), false)?;
        let share = (0..meta.points).filter(|p| p % n == i - 1).count();
        if records.len() != share || records.keys().any(|p| p % n != i - 1) {
            return Err(folder(
                dir,
                format!(
                    "shard {i}/{n} is incomplete: {} of its {share} points; rerun it",
                    records.len()
                ),
            ));
        }
        all.extend(records);
    }
    if let Some(i) = seen.iter().position(Option::is_none) {
        return Err(folder(out, format!("shard {}/{count} is missing", i + 1)));
    }
    meta.shard = None;
    let records: Vec<Record> = all.into_values().collect();
    std::fs::create_dir_all(out).map_err(io(out))?;
    write_json(&out.join(META_FILE), &meta)?;
    write_records(&out.join(POINTS_FILE), records.iter())?;
    report::write(out, &meta, &records)?;
    Ok((meta, records))
}
