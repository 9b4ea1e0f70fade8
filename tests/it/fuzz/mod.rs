//! Fuzz test (issues 12 and 19): seeded and bounded, one file per input kind. `proptest` generates
//! cases that mutate an input — numbers replaced by extreme values, fields injected, bytes deleted or
//! inserted — and run the real `coresim` binary on it under a per-case time limit:
//!
//! - [`scenarios`]: the bundled scenarios (`assets/scenarios/*.ron`, the all-defaults `()` and the
//!   rover descriptions given inline) with the arguments of `run`, `render`, `tool` and `traction`;
//! - [`programs`], [`device_scripts`], [`couplings`], [`tool_specs`], [`replays`], [`dems`],
//!   [`descriptions`] (a rover description file, RON or URDF) and [`study_plans`]: the other inputs,
//!   each with the command that reads it (a refusal of one names that file);
//! - [`udp`]: datagrams from a device with finite extreme values, sent to a paced run.
//!
//! Every case must show: no panic, no hang, no non-finite number in any file it wrote, no output lost
//! (a requested record or summary missing after a run that ran, or a `.partial` or temporary file left
//! behind), and a refusal that names what it refuses: a `--flag` among the arguments given, a
//! backticked field, clap's name of a positional argument (`'[TOOL]'`), or the file's `line:column`;
//! what clap adds to every usage error (the `Usage:` paragraph and "For more information, try
//! '--help'.") does not count ([`refusals`]).
//!
//! CI runs each test's default number of cases (all of them together well under a minute on 2 cores).
//! A longer run, printing each test's table:
//!
//! ```sh
//! CORESIM_FUZZ_CASES=2000 cargo test --release --test it fuzz:: -- --nocapture
//! ```
//!
//! (`CORESIM_FUZZ_CASES` is then the number of cases of each test.) `CORESIM_FUZZ_SEED` (a number)
//! picks another seed.

mod couplings;
mod dems;
mod descriptions;
mod device_scripts;
mod programs;
mod refusals;
mod replays;
mod scenarios;
mod study_plans;
mod tool_specs;
mod udp;

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::sample::{Index, select};
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

/// Seed used unless `CORESIM_FUZZ_SEED` is set.
const DEFAULT_SEED: u64 = 12;
/// Longest one case may take before it counts as a hang.
const CASE_LIMIT: Duration = Duration::from_secs(30);

/// Values that break things: zero, signs, extremes, non-finite, integer limits, and ordinary ones.
pub(super) fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => select(vec![
            "0", "-0.0", "-1", "1", "0.5", "2", "155", "1e-300", "1e300", "NaN", "inf", "-inf",
            "1e-9", "1e9", "4294967295", "4294967296", "18446744073709551616", "-2147483649",
            "1e-7", "3600", "20000", "0.001", "1e6", "-1e6",
        ])
        .prop_map(String::from),
        2 => (-320i32..320).prop_map(|e| format!("1e{e}")),
        2 => any::<f64>().prop_map(|v| format!("{v:?}")),
        1 => (0u32..100_000).prop_map(|v| v.to_string()),
    ]
}

/// Fields injected at the top of a scenario; `{}` is replaced by a generated number.
const FIELDS: &[&str] = &[
    "tick_rate_hz: {},",
    "duration_s: {},",
    "gravity_mps2: {},",
    "slip_threshold_m: {},",
    "terrain: (slope_deg: {}),",
    "rover: (wheel_radius_m: {}),",
    "rover: (total_mass_kg: {}),",
    "rover: (wheel_spacing_m: {}),",
    "contact: (stiffness_n_per_m: {}),",
    "contact: (damping_ns_per_m: {}),",
    "friction: (static_mu: {}, dynamic_mu: 0.1),",
    "friction: (grip_n_per_m: {}),",
    "arm: (joint_targets_deg: (0, {}, 0, 0, 0)),",
    "arm: (kp_nm_per_rad: ({}, 8000, 5000, 2000, 300)),",
    "arm: (torque_limit_nm: (80, {}, 110, 60, 30)),",
    "tool: Some(RotaryFriction((rpm: {}))),",
    "tool: Some(RotaryFriction((preload_n: {}))),",
    "tool: Some(RotaryFriction((drill: (max_substep_s: {})))),",
    "tool: Some(RotaryFriction((drill: (bit_mass_kg: {})))),",
    "tool: Some(RotaryPercussive((impact: (substeps_per_impact: {})))),",
    "tool: Some(RotaryPercussive((impact: (amplitude_n: {})))),",
    "tool: Some(RotaryPercussive((mount: Some((damping_n_s_per_m: {}))))),",
    "tool: Some(RotaryPercussive((mount: Some((stiffness_n_per_m: {}))))),",
    "tool: Some(Ultrasonic((horn_frequency_hz: {}))),",
    "tool: Some(Ultrasonic((max_substep_s: {}))),",
    "tool_start_s: {},",
    "push: Some((point: ToolTip, force_n: ({}, 0, 0))),",
    "push: Some((point: Chassis, force_n: (0, 0, -50), ramp_s: {})),",
    "soil: Some(Preset(\"VK2\")), soil_contact_angle: Fixed(theta_rad: {}),",
];

/// One change to a scenario's text.
#[derive(Clone, Debug)]
pub(super) enum Edit {
    /// Replace the n-th number literal.
    Number(Index, String),
    /// Insert a field (from [`FIELDS`]) at the top of the scenario struct.
    Field(Index, String),
    /// Delete up to 3 characters at a position and insert a fragment.
    Bytes(Index, usize, &'static str),
}

pub(super) fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        3 => (any::<Index>(), number()).prop_map(|(i, v)| Edit::Number(i, v)),
        4 => (any::<Index>(), number()).prop_map(|(i, v)| Edit::Field(i, v)),
        1 => (
            any::<Index>(),
            0usize..4,
            select(vec!["", ",", "(", ")", "\"", "x", ":", "\u{0}", "é", "Some(", "1e", "//"]),
        )
            .prop_map(|(i, n, s)| Edit::Bytes(i, n, s)),
    ]
}

/// Durations: mostly short valid runs (a valid long one would only cost time), and bad ones.
pub(super) fn duration() -> impl Strategy<Value = &'static str> {
    prop_oneof![
        6 => select(vec!["0.05", "0.1", "0.2"]),
        3 => select(vec!["0", "-1", "0.0004", "NaN", "inf", "1e300", "4000", "abc", ""]),
    ]
}

/// Byte spans of the number literals in `text` (not inside identifiers such as `rocky8`).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut spans = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts =
            b[i].is_ascii_digit() || (b[i] == b'-' && b.get(i + 1).is_some_and(u8::is_ascii_digit));
        let after_ident = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        if starts && !after_ident {
            let start = i;
            i += 1;
            while i < b.len() && (b[i].is_ascii_digit() || b"._eE+-".contains(&b[i])) {
                i += 1;
            }
            spans.push((start, i));
        } else {
            i += 1;
        }
    }
    spans
}

/// Just after the scenario's opening parenthesis (skipping `//` comments).
fn top(text: &str) -> usize {
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        if !line.trim_start().starts_with("//")
            && let Some(p) = line.find('(')
        {
            return offset + p + 1;
        }
        offset += line.len();
    }
    0
}

pub(super) fn apply(text: &str, e: &Edit) -> String {
    let mut t = text.to_string();
    match e {
        Edit::Number(i, v) => {
            let spans = numbers(&t);
            if !spans.is_empty() {
                let (a, b) = spans[i.index(spans.len())];
                t.replace_range(a..b, v);
            }
        }
        Edit::Field(i, v) => {
            let field = FIELDS[i.index(FIELDS.len())].replace("{}", v);
            t.insert_str(top(&t), &field);
        }
        Edit::Bytes(i, n, s) => {
            let chars: Vec<(usize, char)> = t.char_indices().collect();
            let k = i.index(chars.len() + 1);
            let start = chars.get(k).map_or(t.len(), |c| c.0);
            let end = chars.get(k + n).map_or(t.len(), |c| c.0);
            t.replace_range(start..end, s);
        }
    }
    t
}

/// What the table counts.
#[derive(Default)]
pub(super) struct Tally {
    pub tried: AtomicUsize,
    pub accepted: AtomicUsize,
    pub clear: AtomicUsize,
    pub unclear: AtomicUsize,
    pub panics: AtomicUsize,
    pub hangs: AtomicUsize,
    pub non_finite: AtomicUsize,
    pub lost: AtomicUsize,
}

pub(super) fn count(c: &AtomicUsize) {
    c.fetch_add(1, Ordering::Relaxed);
}

/// The number of cases a test runs: `CORESIM_FUZZ_CASES`, else `default`.
pub(super) fn cases(default: u32) -> u32 {
    std::env::var("CORESIM_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The seed of the test named `name`: `CORESIM_FUZZ_SEED` (or [`DEFAULT_SEED`]) and the name, so
/// each test draws its own cases.
pub(super) fn seed(name: &str) -> u64 {
    let base = std::env::var("CORESIM_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(DEFAULT_SEED);
    name.bytes()
        .fold(base, |h, b| h.rotate_left(5) ^ u64::from(b))
}

/// A seeded runner of `cases` cases for the test named `name`.
pub(super) fn runner(name: &str, cases: u32) -> TestRunner {
    let mut seed_bytes = [0u8; 32];
    seed_bytes[..8].copy_from_slice(&seed(name).to_le_bytes());
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 32,
        ..Config::default()
    };
    TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &seed_bytes),
    )
}

/// Prints the test's table (`--nocapture` shows it).
pub(super) fn print_tally(name: &str, start: Instant, tally: &Tally) {
    let n = |c: &AtomicUsize| c.load(Ordering::Relaxed);
    eprintln!(
        "fuzz {name} (seed {}, {:.1} s): | cases tried | accepted | clear errors | unclear errors | panics \
         | hangs | non-finite outputs | files lost |\n| {} | {} | {} | {} | {} | {} | {} | {} |",
        seed(name),
        start.elapsed().as_secs_f64(),
        n(&tally.tried),
        n(&tally.accepted),
        n(&tally.clear),
        n(&tally.unclear),
        n(&tally.panics),
        n(&tally.hangs),
        n(&tally.non_finite),
        n(&tally.lost),
    );
}

/// Prints the test's table and fails on the runner's failure or when the cases reached only one
/// outcome (all accepted, or all refused: the mutations missed what they fuzz).
pub(super) fn report(name: &str, start: Instant, tally: &Tally, result: Result<(), String>) {
    print_tally(name, start, tally);
    let n = |c: &AtomicUsize| c.load(Ordering::Relaxed);
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(
        n(&tally.accepted) > 0 && n(&tally.clear) > 0,
        "the cases reach both outcomes"
    );
}

/// The bundled `.ron` files of `assets/REL` (name, text), sorted.
pub(super) fn bundled(rel: &str) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = std::fs::read_dir(asset_file(rel))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    v.sort();
    v
}

/// A bundled file's path, `assets/REL`.
pub(super) fn asset_file(rel: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets")
        .join(rel)
        .display()
        .to_string()
}

/// `parts` as owned arguments.
pub(super) fn strings(parts: &[&str]) -> Vec<String> {
    parts.iter().map(|s| s.to_string()).collect()
}

/// One case to run and judge.
pub(super) struct Checked<'a> {
    pub args: Vec<String>,
    /// The case folder: every file in it but the inputs is an output of the case.
    pub dir: &'a Path,
    pub scenario: &'a Path,
    /// The second input, if any (a refusal may name it).
    pub input: Option<&'a Path>,
    /// Outputs that must exist once the command ran (completed or diverged).
    pub expected: Vec<PathBuf>,
    /// What the case is, for a failure's message.
    pub what: String,
}

/// Runs `c` and judges it: no panic, no hang, no non-finite number in a file it wrote, no `.partial`
/// or temporary file left, the expected outputs there after a run that ran, and a refusal that names
/// what it refuses.
pub(super) fn check(c: &Checked, tally: &Tally) -> Result<(), TestCaseError> {
    let (args, dir, what) = (&c.args, c.dir, &c.what);
    let child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args(args)
        .env("XDG_RUNTIME_DIR", "/tmp")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("coresim starts");
    let Some(out) = common::try_wait_limited(child, CASE_LIMIT) else {
        count(&tally.hangs);
        return Err(TestCaseError::fail(format!(
            "hang (> {CASE_LIMIT:?}): {what}"
        )));
    };
    let err = String::from_utf8_lossy(&out.stderr);
    if err.contains("panicked") || out.status.code() == Some(101) {
        count(&tally.panics);
        return Err(TestCaseError::fail(format!("panic: {what}\n{err}")));
    }
    let written: Vec<PathBuf> = files(dir)
        .into_iter()
        .filter(|p| p != c.scenario && c.input.is_none_or(|i| p != i))
        .collect();
    for f in &written {
        if f.extension().is_some_and(|e| e == "png") {
            continue;
        }
        let content = String::from_utf8_lossy(&std::fs::read(f).unwrap()).into_owned();
        // A file is judged by what it holds (`--record x.json` writes CSV into a .json name).
        let bad = match serde_json::from_str::<serde_json::Value>(&content) {
            Ok(v) => non_finite_json(&v, ""),
            Err(_) => non_finite_token(&content),
        };
        if let Some(t) = bad {
            count(&tally.non_finite);
            return Err(TestCaseError::fail(format!(
                "non-finite `{t}` in {}: {what}",
                f.display()
            )));
        }
    }
    let name = |p: &PathBuf| p.file_name().unwrap().to_string_lossy().into_owned();
    if let Some(left) = written
        .iter()
        .find(|p| name(p).ends_with(".partial") || name(p).contains(".tmp-"))
    {
        count(&tally.lost);
        return Err(TestCaseError::fail(format!(
            "left {}: {what}",
            left.display()
        )));
    }
    let ran = out.status.success() || err.contains("the run stopped early");
    if ran && let Some(f) = c.expected.iter().find(|f| !f.is_file()) {
        count(&tally.lost);
        return Err(TestCaseError::fail(format!(
            "{} missing after the run: {what}\n{err}",
            f.display()
        )));
    }
    if out.status.success() {
        count(&tally.accepted);
    } else if names_something(
        &err,
        args,
        &c.scenario.display().to_string(),
        c.input.map(|p| p.display().to_string()).as_deref(),
    ) {
        count(&tally.clear);
    } else {
        count(&tally.unclear);
        return Err(TestCaseError::fail(format!(
            "refusal names nothing: {what}\n{err}"
        )));
    }
    let _ = std::fs::remove_dir_all(dir);
    Ok(())
}

/// One kind of second input and the command that reads it.
pub(super) struct InputFuzz {
    /// The test's name (its scratch folder, its seed).
    pub name: &'static str,
    /// The input's file name in the case folder (`in.ron`, `in.csv`).
    pub file: &'static str,
    /// The texts mutated (name, text).
    pub bases: Vec<(String, String)>,
    /// The scenario written to `s.ron` beside it.
    pub scenario: String,
    /// The arguments, from the case folder, the scenario's path, the input's path and a duration.
    pub args: fn(&Path, &str, &str, &str) -> Vec<String>,
}

/// Runs `cases` cases of `f`: a base, up to two edits, a duration.
pub(super) fn fuzz_input(f: InputFuzz, default_cases: u32) {
    assert!(!f.bases.is_empty(), "{}: a base to mutate", f.name);
    let root = common::scratch(&format!("fuzz_{}", f.name));
    let tally = Tally::default();
    let start = Instant::now();
    let strategy = (
        any::<Index>(),
        proptest::collection::vec(edit(), 0..3),
        duration(),
    );
    let result = runner(f.name, cases(default_cases))
        .run(&strategy, |(base, edits, duration)| {
            count(&tally.tried);
            let dir = root.join(format!("case{:05}", tally.tried.load(Ordering::Relaxed)));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir).unwrap();
            let scenario = dir.join("s.ron");
            std::fs::write(&scenario, &f.scenario).unwrap();
            let (base_name, text) = &f.bases[base.index(f.bases.len())];
            let text = edits.iter().fold(text.clone(), |t, e| apply(&t, e));
            let input = dir.join(f.file);
            std::fs::write(&input, text).unwrap();
            let args = (f.args)(
                &dir,
                &scenario.display().to_string(),
                &input.display().to_string(),
                duration,
            );
            let what = format!("{base_name} + {edits:?}: coresim {}", args.join(" "));
            check(
                &Checked {
                    args,
                    dir: &dir,
                    scenario: &scenario,
                    input: Some(&input),
                    expected: Vec::new(),
                    what,
                },
                &tally,
            )
        })
        .map_err(|e| e.to_string());
    report(f.name, start, &tally, result);
}

/// Every file under `dir` (recursively).
pub(super) fn files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                out.extend(files(&p));
            } else {
                out.push(p);
            }
        }
    }
    out
}

/// A token that is a non-finite number as Rust or JSON would print it.
pub(super) fn non_finite_token(text: &str) -> Option<String> {
    text.split(|c: char| c.is_whitespace() || ",:;[]{}()\"=".contains(c))
        .find(|t| {
            let t = t.trim_start_matches(['+', '-']).to_ascii_lowercase();
            t == "nan" || t == "inf" || t == "infinity"
        })
        .map(str::to_string)
}

/// Keys of `Option` fields in the JSON outputs, which are `null` when there is nothing to say (no slip,
/// no lift, no soil, not paced). `serde_json` writes a non-finite `f64` as `null` too: any other `null`
/// is one.
const OPTIONAL_KEYS: &[&str] = &[
    "axial_force_n",
    "balance_error",
    "breakaway",
    "cohesion_pa",
    "core_quality",
    "coring",
    "cpu_pinning",
    "critical_slope_deg",
    "depth_m",
    "device",
    "diverged",
    "divergence_cause",
    "earth",
    "failed_phase",
    "failure_below",
    "friction_angle_deg",
    "grf_sum_n",
    "horn_power_w",
    "instant_center",
    "lambda_kg",
    "lift_time_s",
    "lifted_wheel",
    "limit",
    "link",
    "mean_rpm",
    "pacing",
    "paper_slope",
    "preload_n",
    "quasi_static_n",
    "reason",
    "record_error",
    "rock_force_n",
    "rt_priority",
    "shard",
    "shortfall",
    "slip",
    "slip_applied_force_n",
    "slip_time_s",
    "slope_agrees",
    "steady_state_s",
    "theta_deg",
    "tip",
    "tool_effective_mass_kg",
    "tool_force_n",
];

/// The path of a `null` that stands for a non-finite number; strings (messages) are not numbers.
pub(super) fn non_finite_json(v: &serde_json::Value, path: &str) -> Option<String> {
    use serde_json::Value;
    match v {
        Value::Array(items) => items.iter().enumerate().find_map(|(i, x)| match x {
            Value::Null => Some(format!("{path}[{i}] = null")),
            x => non_finite_json(x, &format!("{path}[{i}]")),
        }),
        Value::Object(map) => {
            let errored = map
                .get("errors")
                .and_then(Value::as_array)
                .is_some_and(|e| !e.is_empty());
            map.iter().find_map(|(k, x)| match x {
                Value::Null if !OPTIONAL_KEYS.contains(&k.as_str()) => {
                    Some(format!("{path}.{k} = null"))
                }
                // A study point whose response could not be computed keeps `null` there and says
                // why in `errors`.
                Value::Object(responses) if errored && k == "responses" => responses
                    .iter()
                    .find_map(|(r, x)| non_finite_json(x, &format!("{path}.responses.{r}"))),
                x => non_finite_json(x, &format!("{path}.{k}")),
            })
        }
        _ => None,
    }
}

/// The line clap closes every usage error with: it names `--help` whatever was refused.
const CLAP_TRY_HELP: &str = "For more information, try '--help'.";

/// `err` without what clap adds to every usage error whatever it refuses: the `Usage:` paragraph (the
/// command's grammar) and [`CLAP_TRY_HELP`].
pub(super) fn without_clap_boilerplate(err: &str) -> String {
    let mut kept = String::new();
    let mut in_usage = false;
    for line in err.lines() {
        if line.starts_with("Usage:") {
            in_usage = true;
        } else if line.trim().is_empty() {
            in_usage = false;
        }
        if !in_usage && line.trim() != CLAP_TRY_HELP {
            kept.push_str(line);
            kept.push('\n');
        }
    }
    kept
}

/// The `--flag`s in `text` (a `--` after a space or punctuation, followed by letters, digits and `-`).
pub(super) fn flags_in(text: &str) -> Vec<&str> {
    let b = text.as_bytes();
    let name = |c: u8| c.is_ascii_alphanumeric() || c == b'-';
    text.match_indices("--")
        .filter(|&(i, _)| i == 0 || !name(b[i - 1]))
        .filter_map(|(i, _)| {
            let len = text[i + 2..].bytes().take_while(|&c| name(c)).count();
            (len > 0 && b[i + 2].is_ascii_alphabetic()).then(|| &text[i..i + 2 + len])
        })
        .collect()
}

/// A backticked field: `` `name` `` or `` `a.b[1].c` `` (letters, digits, `_`, `.` and `[ ]`, starting
/// with a letter).
pub(super) fn backticked_field(text: &str) -> Option<&str> {
    text.split('`').skip(1).step_by(2).find(|t| {
        t.starts_with(|c: char| c.is_ascii_alphabetic())
            && t.chars()
                .all(|c| c.is_ascii_alphanumeric() || "_.[]".contains(c))
    })
}

/// Clap's name for a positional argument, quoted: `'[TOOL]'` or `'<SCENARIO>'` (capitals and `_`).
pub(super) fn clap_positional(text: &str) -> Option<&str> {
    text.split('\'').skip(1).step_by(2).find(|t| {
        let inner = t
            .strip_prefix('[')
            .and_then(|t| t.strip_suffix(']'))
            .or_else(|| t.strip_prefix('<').and_then(|t| t.strip_suffix('>')));
        inner
            .is_some_and(|n| !n.is_empty() && n.chars().all(|c| c.is_ascii_uppercase() || c == '_'))
    })
}

/// A refusal names what it refuses (after [`without_clap_boilerplate`]): a `--flag` that is among the
/// arguments given (ours or clap's), a backticked field, clap's name of a positional argument, or the
/// scenario's `file:line:col`.
pub(super) fn names_something(
    err: &str,
    args: &[String],
    scenario: &str,
    input: Option<&str>,
) -> bool {
    let err = without_clap_boilerplate(err);
    let given: Vec<&str> = args
        .iter()
        .filter(|a| a.starts_with("--"))
        .map(|a| a.split_once('=').map_or(a.as_str(), |(flag, _)| flag))
        .collect();
    let number =
        |n: Option<&str>| n.is_some_and(|n| !n.is_empty() && n.bytes().all(|c| c.is_ascii_digit()));
    let location = err.match_indices(&format!("{scenario}:")).any(|(i, m)| {
        let mut parts = err[i + m.len()..].splitn(3, ':');
        number(parts.next()) && number(parts.next())
    });
    // A refusal of the second input names that file, with the line where it has one.
    let input_named = input.is_some_and(|i| err.contains(&format!("{i}:")));
    flags_in(&err).iter().any(|f| given.contains(f))
        || input_named
        || backticked_field(&err).is_some()
        || clap_positional(&err).is_some()
        || location
}
