//! Fuzz test (issue 12): seeded and bounded. `proptest` generates cases that mutate the bundled
//! scenarios (`assets/scenarios/*.ron`, the all-defaults `()` and the rover descriptions of
//! `assets/rovers/` given inline) — numbers replaced by extreme values,
//! fields injected, bytes deleted or inserted — and the command-line arguments of `run`, `render`,
//! `tool` and `traction`; each case runs the real `coresim` binary under a per-case time limit.
//! Issue 19 added the other inputs, mutated the same way: force programs (`inject --script`), device
//! scripts, couplings, tool specs, replayed records and CSV DEMs (a refusal of one names that file).
//!
//! Every case must show: no panic, no hang, no non-finite number in any file it wrote, no output lost
//! (a requested record or summary missing after a run that ran, or a `.partial` or temporary file left
//! behind), and a refusal that names what it refuses: a `--flag` among the arguments given, a
//! backticked field, clap's name of a positional argument (`'[TOOL]'`), or the file's `line:column`;
//! what clap adds to every usage error (the `Usage:` paragraph and "For more information, try
//! '--help'.") does not count.
//!
//! CI runs [`DEFAULT_CASES`] cases (well under 60 s on 2 cores). A longer run, printing the table:
//!
//! ```sh
//! CORESIM_FUZZ_CASES=2000 cargo test --release --test fuzz -- --nocapture
//! ```
//!
//! `CORESIM_FUZZ_SEED` (a number) picks another seed.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::sample::{Index, select};
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

/// Cases per CI run.
const DEFAULT_CASES: u32 = 400;
/// Seed used unless `CORESIM_FUZZ_SEED` is set.
const DEFAULT_SEED: u64 = 12;
/// Longest one case may take before it counts as a hang.
const CASE_LIMIT: Duration = Duration::from_secs(30);

/// Values that break things: zero, signs, extremes, non-finite, integer limits, and ordinary ones.
fn number() -> impl Strategy<Value = String> {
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
enum Edit {
    /// Replace the n-th number literal.
    Number(Index, String),
    /// Insert a field (from [`FIELDS`]) at the top of the scenario struct.
    Field(Index, String),
    /// Delete up to 3 characters at a position and insert a fragment.
    Bytes(Index, usize, &'static str),
}

fn edit() -> impl Strategy<Value = Edit> {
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

/// The command a case runs (the scenario is written to `s.ron` in the case folder).
#[derive(Clone, Debug)]
enum Cmd {
    Run {
        duration: &'static str,
        push: Option<(String, String, String, &'static str)>,
        ramp: Option<String>,
        soil: Option<&'static str>,
        record: Option<&'static str>,
        summary: Option<&'static str>,
        frames: Option<(&'static str, &'static str)>,
    },
    Render {
        at: &'static str,
        size: &'static str,
    },
    Tool {
        kind: &'static str,
        duration: &'static str,
        rpm: Option<String>,
        preload: Option<String>,
    },
    Traction {
        slope: String,
        mass: String,
        gravity: String,
        theta: String,
    },
    /// A command reading a second input, `in.*` in the case folder: a mutated copy of one of
    /// [`InputKind`]'s bundled files (issue 19: every input kind, not only scenarios).
    Input {
        kind: InputKind,
        base: Index,
        edits: Vec<Edit>,
        duration: &'static str,
    },
}

/// The other inputs a command reads, each with the command that reads it.
#[derive(Clone, Copy, Debug)]
enum InputKind {
    /// `inject s.ron --script in.ron` (assets/programs).
    Program,
    /// `run s.ron --device script:in.ron` (assets/devices).
    DeviceScript,
    /// `run s.ron --device script:PUSH_TOOL --coupling in.ron`.
    Coupling,
    /// `tool --spec in.ron` (assets/tools).
    ToolSpec,
    /// `run rocky8_flat.ron --replay in.csv`: a record of it, mutated.
    Replay,
    /// A scenario on the heightfield `in.csv` (a CSV DEM), mutated.
    Dem,
}

const INPUT_KINDS: [InputKind; 6] = [
    InputKind::Program,
    InputKind::DeviceScript,
    InputKind::Coupling,
    InputKind::ToolSpec,
    InputKind::Replay,
    InputKind::Dem,
];

/// A 12×12 CSV DEM, gently sloped, for [`InputKind::Dem`].
fn dem_text() -> String {
    (0..12)
        .map(|r| {
            (0..12)
                .map(|c| format!("{:.3}", 0.01 * f64::from(r + c)))
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

/// The scenario an [`InputKind::Dem`] case runs: Rocky 8 on `in.csv`.
const DEM_SCENARIO: &str = "Scenario(terrain: (surface: HeightField((source: Csv(path: \"in.csv\", height_scale: 1.0), \
     cell_m: 0.2))))";

/// Durations: mostly short valid runs (a valid long one would only cost time), and bad ones.
fn duration() -> impl Strategy<Value = &'static str> {
    prop_oneof![
        6 => select(vec!["0.05", "0.1", "0.2"]),
        3 => select(vec!["0", "-1", "0.0004", "NaN", "inf", "1e300", "4000", "abc", ""]),
    ]
}

fn cmd() -> impl Strategy<Value = Cmd> {
    let output = || {
        select(vec![
            "run.csv",
            "summary.json",
            "s.ron",
            "sub/dir/out.csv",
            ".",
        ])
    };
    let run = (
        duration(),
        proptest::option::weighted(
            0.4,
            (
                number(),
                number(),
                number(),
                select(vec!["tool", "chassis", "lf", "rr", "nose", ""]),
            ),
        ),
        proptest::option::weighted(0.2, number()),
        proptest::option::weighted(0.2, select(vec!["VK1", "MER", "SandyLoam", "Moon", ""])),
        proptest::option::weighted(0.6, output()),
        proptest::option::weighted(0.6, output()),
        proptest::option::weighted(
            0.05,
            (
                select(vec!["16x12", "32x24", "0x0", "8200x8200", "70000x1", "abc"]),
                select(vec!["25", "0", "7", "1000"]),
            ),
        ),
    )
        .prop_map(
            |(duration, push, ramp, soil, record, summary, frames)| Cmd::Run {
                duration,
                push,
                ramp,
                soil,
                record,
                summary,
                frames,
            },
        );
    let render = (
        select(vec!["0", "0.01", "-1", "NaN", "1e300", "4000"]),
        select(vec!["16x12", "0x0", "8200x8200", "x", "99999x99999"]),
    )
        .prop_map(|(at, size)| Cmd::Render { at, size });
    let tool = (
        select(vec![
            "rotary-friction",
            "rotary-percussive",
            "ultrasonic",
            "drill",
        ]),
        select(vec!["0.01", "0.02", "0", "-1", "NaN", "1e300", "1e-9"]),
        proptest::option::weighted(0.5, number()),
        proptest::option::weighted(0.5, number()),
    )
        .prop_map(|(kind, duration, rpm, preload)| Cmd::Tool {
            kind,
            duration,
            rpm,
            preload,
        });
    let traction =
        (number(), number(), number(), number()).prop_map(|(slope, mass, gravity, theta)| {
            Cmd::Traction {
                slope,
                mass,
                gravity,
                theta,
            }
        });
    let input = (
        select(INPUT_KINDS.to_vec()),
        any::<Index>(),
        proptest::collection::vec(edit(), 0..3),
        duration(),
    )
        .prop_map(|(kind, base, edits, duration)| Cmd::Input {
            kind,
            base,
            edits,
            duration,
        });
    prop_oneof![14 => run, 1 => render, 2 => tool, 2 => traction, 6 => input]
}

#[derive(Clone, Debug)]
struct Case {
    base: Index,
    edits: Vec<Edit>,
    cmd: Cmd,
}

fn case() -> impl Strategy<Value = Case> {
    (
        any::<Index>(),
        proptest::collection::vec(edit(), 0..3),
        cmd(),
    )
        .prop_map(|(base, edits, cmd)| Case { base, edits, cmd })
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

fn apply(text: &str, e: &Edit) -> String {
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
struct Tally {
    tried: AtomicUsize,
    accepted: AtomicUsize,
    clear: AtomicUsize,
    unclear: AtomicUsize,
    panics: AtomicUsize,
    hangs: AtomicUsize,
    non_finite: AtomicUsize,
    lost: AtomicUsize,
}

fn count(c: &AtomicUsize) {
    c.fetch_add(1, Ordering::Relaxed);
}

fn args_of(cmd: &Cmd, dir: &Path, scenario: &Path) -> Vec<String> {
    let p = |name: &str| dir.join(name).display().to_string();
    let mut a: Vec<String> = Vec::new();
    let mut push = |parts: &[&str]| a.extend(parts.iter().map(|s| s.to_string()));
    let file = scenario.display().to_string();
    match cmd {
        Cmd::Run {
            duration,
            push: force,
            ramp,
            soil,
            record,
            summary,
            frames,
        } => {
            push(&["run", &file, "--duration", duration]);
            if let Some((x, y, z, at)) = force {
                push(&[&format!("--push={x},{y},{z}"), "--push-at", at]);
            }
            if let Some(r) = ramp {
                push(&[&format!("--ramp={r}")]);
            }
            if let Some(s) = soil {
                push(&["--soil", s]);
            }
            if let Some(r) = record {
                push(&["--record", &p(r)]);
            }
            if let Some(s) = summary {
                push(&["--summary", &p(s)]);
            }
            if let Some((size, fps)) = frames {
                push(&["--frames", &p("frames"), "--size", size, "--fps", fps]);
            }
        }
        Cmd::Render { at, size } => push(&[
            "render",
            &file,
            &format!("--at={at}"),
            "--size",
            size,
            "--out",
            &p("still.png"),
        ]),
        Cmd::Tool {
            kind,
            duration,
            rpm,
            preload,
        } => {
            push(&[
                "tool",
                kind,
                &format!("--duration={duration}"),
                "--out",
                &p("tool"),
            ]);
            if let Some(r) = rpm {
                push(&[&format!("--rpm={r}")]);
            }
            if let Some(l) = preload {
                push(&[&format!("--preload={l}")]);
            }
        }
        Cmd::Input { kind, duration, .. } => {
            let input = p(input_name(*kind));
            match kind {
                InputKind::Program => {
                    push(&["inject", &file, "--script", &input, "--duration", duration])
                }
                InputKind::DeviceScript => push(&[
                    "run",
                    &file,
                    "--duration",
                    duration,
                    "--device",
                    &format!("script:{input}"),
                ]),
                InputKind::Coupling => push(&[
                    "run",
                    &file,
                    "--duration",
                    duration,
                    "--device",
                    &format!("script:{}", asset_file("devices/push_tool.ron")),
                    "--coupling",
                    &input,
                ]),
                InputKind::ToolSpec => push(&[
                    "tool",
                    "--spec",
                    &input,
                    "--duration=0.01",
                    "--out",
                    &p("tool"),
                ]),
                InputKind::Replay => push(&[
                    "run",
                    &common::asset("rocky8_flat.ron").display().to_string(),
                    "--replay",
                    &input,
                ]),
                InputKind::Dem => push(&["run", &file, "--duration", duration]),
            }
        }
        Cmd::Traction {
            slope,
            mass,
            gravity,
            theta,
        } => push(&[
            "traction",
            &format!("--slope={slope}"),
            &format!("--mass={mass}"),
            &format!("--gravity={gravity}"),
            &format!("--theta={theta}"),
            "--out",
            &p("traction"),
        ]),
    }
    a
}

/// The name of an [`InputKind`]'s file in the case folder.
fn input_name(kind: InputKind) -> &'static str {
    match kind {
        InputKind::Replay | InputKind::Dem => "in.csv",
        _ => "in.ron",
    }
}

/// A bundled file's path, `assets/REL`.
fn asset_file(rel: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets")
        .join(rel)
        .display()
        .to_string()
}

/// Every bundled file of an input kind (name, text), and the texts made for those with none.
fn input_bases(kind: InputKind, record: &str) -> Vec<(String, String)> {
    let folder = |rel: &str| -> Vec<(String, String)> {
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
    };
    match kind {
        InputKind::Program => folder("programs"),
        InputKind::DeviceScript => folder("devices"),
        InputKind::ToolSpec => folder("tools"),
        InputKind::Coupling => vec![
            ("default coupling".into(), "Coupling()".into()),
            (
                "chassis coupling".into(),
                "Coupling(point: Chassis, workspace_scale: 5.0, stiffness_n_per_m: 2000.0, \
                 damping_ns_per_m: 10.0, force_scale: 0.1)"
                    .into(),
            ),
        ],
        InputKind::Replay => vec![("a record of rocky8_flat".into(), record.to_string())],
        InputKind::Dem => vec![("a sloped 12×12 DEM".into(), dem_text())],
    }
}

/// Every file under `dir` (recursively).
fn files(dir: &Path) -> Vec<PathBuf> {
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
fn non_finite_token(text: &str) -> Option<String> {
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
    "breakaway",
    "cohesion_pa",
    "critical_slope_deg",
    "diverged",
    "divergence_cause",
    "earth",
    "failed_phase",
    "depth_m",
    "balance_error",
    "failure_below",
    "friction_angle_deg",
    "horn_power_w",
    "instant_center",
    "lift_time_s",
    "lifted_wheel",
    "mean_rpm",
    "paper_slope",
    "quasi_static_n",
    "pacing",
    "preload_n",
    "cpu_pinning",
    "rt_priority",
    "device",
    "link",
    "limit",
    "coring",
    "core_quality",
    "reason",
    "tool_effective_mass_kg",
    "rock_force_n",
    "grf_sum_n",
    "lambda_kg",
    "axial_force_n",
    "shortfall",
    "tool_force_n",
    "slip",
    "slip_applied_force_n",
    "slip_time_s",
    "slope_agrees",
    "steady_state_s",
    "theta_deg",
    "tip",
];

/// The path of a `null` that stands for a non-finite number; strings (messages) are not numbers.
fn non_finite_json(v: &serde_json::Value, path: &str) -> Option<String> {
    use serde_json::Value;
    match v {
        Value::Array(items) => items.iter().enumerate().find_map(|(i, x)| match x {
            Value::Null => Some(format!("{path}[{i}] = null")),
            x => non_finite_json(x, &format!("{path}[{i}]")),
        }),
        Value::Object(map) => map.iter().find_map(|(k, x)| match x {
            Value::Null if !OPTIONAL_KEYS.contains(&k.as_str()) => {
                Some(format!("{path}.{k} = null"))
            }
            x => non_finite_json(x, &format!("{path}.{k}")),
        }),
        _ => None,
    }
}

/// The line clap closes every usage error with: it names `--help` whatever was refused.
const CLAP_TRY_HELP: &str = "For more information, try '--help'.";

/// `err` without what clap adds to every usage error whatever it refuses: the `Usage:` paragraph (the
/// command's grammar) and [`CLAP_TRY_HELP`].
fn without_clap_boilerplate(err: &str) -> String {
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
fn flags_in(text: &str) -> Vec<&str> {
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
fn backticked_field(text: &str) -> Option<&str> {
    text.split('`').skip(1).step_by(2).find(|t| {
        t.starts_with(|c: char| c.is_ascii_alphabetic())
            && t.chars()
                .all(|c| c.is_ascii_alphanumeric() || "_.[]".contains(c))
    })
}

/// Clap's name for a positional argument, quoted: `'[TOOL]'` or `'<SCENARIO>'` (capitals and `_`).
fn clap_positional(text: &str) -> Option<&str> {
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
fn names_something(err: &str, args: &[String], scenario: &str, input: Option<&str>) -> bool {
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

#[test]
fn a_refusal_names_a_given_flag_a_field_a_positional_or_a_location_not_clap_boilerplate() {
    let args: Vec<String> = [
        "run",
        "s.ron",
        "--duration",
        "-1",
        "--push=1,2,3",
        "--push-at",
        "nose",
    ]
    .map(String::from)
    .to_vec();
    let clap = |message: &str| {
        format!("error: {message}\n\nUsage: coresim run [OPTIONS] <SCENARIO>\n\n{CLAP_TRY_HELP}\n")
    };
    let names = |err: &str| names_something(err, &args, "s.ron", None);
    // What clap adds to every usage error names nothing: `--help`, the usage's `<SCENARIO>`.
    assert!(!names(&clap(
        "unexpected argument '-1' found\n\n  tip: to pass '-1' as a value, use '-- -1'"
    )));
    // A flag counts when it was given, `--push` not for `--push-at`, `--record` not when absent.
    assert!(names(&clap(
        "invalid value 'abc' for '--duration <DURATION>': invalid float literal"
    )));
    assert!(names("error: --push \"inf,0,0\": inf is not finite\n"));
    assert!(names(
        "error: --push-at \"nose\": expected tool, chassis or a wheel\n"
    ));
    assert!(!names("error: --record is also the scenario\n"));
    assert!(!names("error: --pushy 1\n"));
    // A backticked field, not a backticked sentence.
    assert!(names(
        "error: s.ron: field `arm.joint_targets_deg[1]` = 1e300: must be in [-180, 180]\n"
    ));
    assert!(!names(
        "error: plot `axial force (1e300 N preload)` has no finite data points\n"
    ));
    // Clap's name for a positional.
    assert!(names(&clap(
        "invalid value 'drill' for '[TOOL]'\n  [possible values: ultrasonic]"
    )));
    // The scenario's line and column, not only its name.
    assert!(names("error: s.ron:4:10: Expected string\n"));
    assert!(!names("error: s.ron: cannot read\n"));
}

fn run_case(
    case: &Case,
    bases: &[(String, String)],
    inputs: &[Vec<(String, String)>],
    root: &Path,
    tally: &Tally,
) -> Result<(), TestCaseError> {
    count(&tally.tried);
    let (base_name, base_text) = &bases[case.base.index(bases.len())];
    let text = case
        .edits
        .iter()
        .fold(base_text.clone(), |t, e| apply(&t, e));
    let n = tally.tried.load(Ordering::Relaxed);
    let dir = root.join(format!("case{n:05}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = dir.join("s.ron");
    std::fs::write(&scenario, &text).unwrap();
    let input = match &case.cmd {
        Cmd::Input {
            kind, base, edits, ..
        } => {
            let kinds = &inputs[*kind as usize];
            let (name, base) = &kinds[base.index(kinds.len())];
            let text = edits.iter().fold(base.clone(), |t, e| apply(&t, e));
            let path = dir.join(input_name(*kind));
            std::fs::write(&path, text).unwrap();
            if let InputKind::Dem = kind {
                std::fs::write(&scenario, DEM_SCENARIO).unwrap();
            }
            Some((name.clone(), path))
        }
        _ => None,
    };
    let args = args_of(&case.cmd, &dir, &scenario);
    let what = format!(
        "{base_name} + {:?}{}: coresim {}",
        case.edits,
        input
            .as_ref()
            .map_or(String::new(), |(n, _)| format!(", input {n}")),
        args.join(" ")
    );

    let child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args(&args)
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
    let written: Vec<PathBuf> = files(&dir)
        .into_iter()
        .filter(|p| *p != scenario && input.as_ref().is_none_or(|(_, i)| p != i))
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
    if let Cmd::Run {
        record, summary, ..
    } = &case.cmd
        && ran
    {
        for f in [record, summary].into_iter().flatten() {
            if !dir.join(f).is_file() {
                count(&tally.lost);
                return Err(TestCaseError::fail(format!(
                    "{f} missing after the run: {what}\n{err}"
                )));
            }
        }
    }
    if out.status.success() {
        count(&tally.accepted);
    } else if names_something(
        &err,
        &args,
        &scenario.display().to_string(),
        input
            .as_ref()
            .map(|(_, p)| p.display().to_string())
            .as_deref(),
    ) {
        count(&tally.clear);
    } else {
        count(&tally.unclear);
        return Err(TestCaseError::fail(format!(
            "refusal names nothing: {what}\n{err}"
        )));
    }
    let _ = std::fs::remove_dir_all(&dir);
    Ok(())
}

#[test]
fn mutated_scenarios_and_arguments_never_panic_hang_lie_or_lose_files() {
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    let cases = env("CORESIM_FUZZ_CASES").map_or(DEFAULT_CASES, |c| c as u32);
    let seed = env("CORESIM_FUZZ_SEED").unwrap_or(DEFAULT_SEED);

    let mut bases: Vec<(String, String)> = std::fs::read_dir(common::scenario_dir())
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            (p.file_name().unwrap().to_string_lossy().into_owned(), text)
        })
        .collect();
    bases.sort();
    assert!(bases.len() >= 8, "the bundled scenarios are found");
    bases.push(("(defaults)".into(), "()".into()));
    // Rover descriptions, inline, so their numbers are mutated too (the scenarios that name a rover
    // file are copied away from it and exercise the refusal of a file that is not there).
    let rovers = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/rovers");
    let mut descriptions: Vec<PathBuf> = std::fs::read_dir(rovers)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    descriptions.sort();
    for path in descriptions {
        let text = std::fs::read_to_string(&path).unwrap();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        bases.push((format!("rover {name}"), format!("Scenario(rover: {text})")));
    }

    let root = common::scratch("fuzz");
    let mut seed_bytes = [0u8; 32];
    seed_bytes[..8].copy_from_slice(&seed.to_le_bytes());
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 32,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &seed_bytes),
    );
    let tally = Tally::default();
    let start = Instant::now();
    let record = root.join("flat.csv");
    let made = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "run",
            &common::asset("rocky8_flat.ron").display().to_string(),
        ])
        .args([
            "--duration",
            "0.02",
            "--record",
            &record.display().to_string(),
        ])
        .stdout(Stdio::null())
        .status()
        .expect("coresim starts");
    assert!(made.success(), "the record to replay is written");
    let record = std::fs::read_to_string(&record).unwrap();
    let inputs: Vec<Vec<(String, String)>> = INPUT_KINDS
        .iter()
        .map(|k| input_bases(*k, &record))
        .collect();
    assert!(
        inputs.iter().all(|b| !b.is_empty()),
        "every input kind has a base"
    );
    let result = runner.run(&case(), |c| run_case(&c, &bases, &inputs, &root, &tally));
    let n = |c: &AtomicUsize| c.load(Ordering::Relaxed);
    eprintln!(
        "fuzz (seed {seed}, {:.1} s): | cases tried | accepted | clear errors | unclear errors | panics \
         | hangs | non-finite outputs | files lost |\n| {} | {} | {} | {} | {} | {} | {} | {} |",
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
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(
        n(&tally.accepted) > 0 && n(&tally.clear) > 0,
        "the cases reach both outcomes"
    );
}
