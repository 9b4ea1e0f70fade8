//! The bundled scenarios (and the rover descriptions given inline), mutated, under the arguments of
//! `run`, `render`, `tool` and `traction` (see the [module](super)).

use super::*;

/// Cases per CI run.
const DEFAULT_CASES: u32 = 300;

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
    prop_oneof![14 => run, 1 => render, 2 => tool, 2 => traction]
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

fn run_case(
    case: &Case,
    bases: &[(String, String)],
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
    let args = args_of(&case.cmd, &dir, &scenario);
    let what = format!("{base_name} + {:?}: coresim {}", case.edits, args.join(" "));
    let expected = match &case.cmd {
        Cmd::Run {
            record, summary, ..
        } => [record, summary]
            .into_iter()
            .flatten()
            .map(|f| dir.join(f))
            .collect(),
        _ => Vec::new(),
    };
    check(
        &Checked {
            args,
            dir: &dir,
            scenario: &scenario,
            input: None,
            expected,
            what,
        },
        tally,
    )
}

#[test]
fn mutated_scenarios_and_arguments_never_panic_hang_lie_or_lose_files() {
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
    for (name, text) in bundled("rovers") {
        bases.push((format!("rover {name}"), format!("Scenario(rover: {text})")));
    }

    let root = common::scratch("fuzz");
    let tally = Tally::default();
    let start = Instant::now();
    let result = runner("scenarios", cases(DEFAULT_CASES))
        .run(&case(), |c| run_case(&c, &bases, &root, &tally))
        .map_err(|e| e.to_string());
    report("scenarios", start, &tally, result);
}
