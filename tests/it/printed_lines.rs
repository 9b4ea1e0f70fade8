//! Printed lines that must match what happened (issue 18): a sweep with no answer says why and writes
//! nothing; a sweep keeping the scenario's tool says so; a slope sweep drops μ·m·g; `render --at` draws
//! the tick it names, with its contact forces, even at t = 0.

use crate::common;

fn text(out: &std::process::Output) -> (String, String) {
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_sweep_where_every_point_fails_gives_each_reason_and_writes_nothing() {
    // On the 25° slope μ = 0.2 and 0.3 are below tan 25° = 0.466: the rover slides with no push.
    let dir = common::scratch("sweep_all_failed");
    let out_dir = dir.join("out");
    let scenario = common::asset("rocky8_slope25.ron");
    let out = common::coresim(&[
        "sweep",
        scenario.to_str().unwrap(),
        "--mu",
        "0.2,0.3",
        "--iterations",
        "2",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    let (_, err) = text(&out);
    assert!(!out.status.success());
    for mu in ["0.2", "0.3"] {
        assert!(
            err.contains(&format!(
                "no point for μ = {mu}: with a push of 0.00 N the rover slips"
            )),
            "{err}"
        );
    }
    assert!(
        err.contains("none of the 2 points has an answer") && err.contains("nothing was written"),
        "{err}"
    );
    assert!(!err.contains("no finite data points"), "{err}");
    assert!(
        !out_dir.join("slip_boundary.json").exists(),
        "no empty result left behind"
    );
}

#[test]
fn a_sweep_says_the_scenario_s_tool_presses_on_during_every_push() {
    let dir = common::scratch("sweep_tool_note");
    let scenario = common::asset("rocky8_core_horizontal_rotary.ron");
    let out = common::coresim(&[
        "sweep",
        scenario.to_str().unwrap(),
        "--mu",
        "0.5",
        "--iterations",
        "1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let (out_text, err) = text(&out);
    assert!(
        format!("{out_text}{err}")
            .contains("the scenario's rotary-friction tool presses on during every push"),
        "{out_text}{err}"
    );
}

#[test]
fn a_slope_sweep_leaves_out_mu_m_g_which_bounds_nothing_there() {
    let dir = common::scratch("sweep_slope_columns");
    let scenario = common::asset("rocky8_slope25.ron");
    let out = common::coresim(&[
        "sweep",
        scenario.to_str().unwrap(),
        "--mu",
        "0.6",
        "--iterations",
        "1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let (out_text, err) = text(&out);
    assert!(out.status.success(), "{out_text}{err}");
    assert!(out_text.contains("on a 25° slope"), "{out_text}");
    assert!(!out_text.contains("μ·m·g N"), "{out_text}");
}

/// The time and the vertical GRF sum `render` prints.
fn rendered(at: &str, name: &str) -> (f64, f64) {
    let png = common::scratch(name).join("still.png");
    let scenario = common::asset("rocky8_flat.ron");
    let out = common::coresim(&[
        "render",
        scenario.to_str().unwrap(),
        "--at",
        at,
        "--out",
        png.to_str().unwrap(),
    ]);
    let (out_text, err) = text(&out);
    assert!(out.status.success(), "{out_text}{err}");
    let number_after = |key: &str| -> f64 {
        let rest = &out_text[out_text
            .find(key)
            .unwrap_or_else(|| panic!("{key}: {out_text}"))
            + key.len()..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    (number_after("at t = "), number_after("vertical GRF sum "))
}

#[test]
fn render_at_draws_the_tick_it_names_with_its_ground_reaction_even_at_zero() {
    let weight_n = common::prepared("rocky8_flat.ron").model.weight_n();
    for (at, name) in [("0", "render_at_0"), ("0.01", "render_at_10ms")] {
        let (t, grf) = rendered(at, name);
        assert_eq!(t, at.parse::<f64>().unwrap(), "--at {at}");
        assert!(
            (grf - weight_n).abs() < 0.005 * weight_n,
            "--at {at}: vertical GRF sum {grf} N vs m·g {weight_n} N (the wheels rest on the ground)"
        );
    }
}

/// Runs `coresim run` on a bundled scenario with `extra` arguments and a summary; returns the console
/// (stdout and stderr) and the summary JSON.
fn run_with_summary(name: &str, scenario: &str, extra: &[&str]) -> (String, serde_json::Value) {
    let summary = common::scratch(name).join("summary.json");
    let path = common::asset(scenario);
    let mut args = vec![
        "run",
        path.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let out = common::coresim(&args);
    let (o, e) = text(&out);
    assert!(out.status.success(), "{o}{e}");
    (format!("{o}{e}"), common::json(&summary))
}

#[test]
fn coring_that_tips_before_the_press_on_reports_no_loads_and_nulls() {
    // At the Honeybee preload the vertical pose lifts the front-left wheel before the tool is on.
    let (console, s) = run_with_summary(
        "tips_before_press_on",
        "rocky8_core_vertical.ron",
        &["--set", "tool=Some(RotaryFriction((preload_n: 155.0)))"],
    );
    assert!(
        console.contains("coring: ABORTED at t = 0.745 s before the tool was pressed on: tip"),
        "{console}"
    );
    for wrong in ["could not react more", "unbounded", "the rock got"] {
        assert!(!console.contains(wrong), "`{wrong}` printed:\n{console}");
    }
    // The tip is tool-driven: it names the rock's push on the tool at that tick, part of the 155 N ramp.
    let tool_n = s["events"]["tip"]["tool_force_n"]
        .as_f64()
        .expect("the tool's force at the tip");
    assert!(tool_n > 10.0 && tool_n < 155.0, "{tool_n} N");
    assert!(
        console.contains(&format!("tool {tool_n:>7.2} N")),
        "{console}"
    );
    let c = &s["coring"];
    assert_eq!(c["started"], false);
    for key in [
        "grf_sum_n",
        "lambda_kg",
        "rock_force_n",
        "axial_force_n",
        "tool_effective_mass_kg",
    ] {
        assert!(
            c[key].is_null(),
            "coring.{key} = {} for a start that never was",
            c[key]
        );
    }
}

#[test]
fn a_shortfall_caused_by_the_shove_is_not_blamed_on_the_ground() {
    // Without accommodation the sideways shove pushes the bit off the rock: coring is aborted, and the
    // short preload is that of the aborted period, not a ground that could not react more.
    let (console, s) = run_with_summary(
        "shove_shortfall",
        "rocky8_slip_accommodation.ron",
        &["--accommodation", "off"],
    );
    assert_eq!(s["coring"]["verdict"], "aborted", "{console}");
    let why = s["coring"]["shortfall"]
        .as_str()
        .expect("a shortfall reason");
    assert!(why.contains("until coring was aborted"), "{why}");
    assert!(!console.contains("could not react more"), "{console}");
    assert!(console.contains(why), "{console}");
}

#[test]
fn the_end_of_run_lines_say_the_last_tick_and_that_the_rover_still_moves() {
    let (console, s) = run_with_summary(
        "still_moving",
        "rocky8_flat.ron",
        &["--push=-130,0,0", "--ramp", "5", "--duration", "5"],
    );
    assert!(console.contains("GRF sum at the last tick"), "{console}");
    let speed = s["chassis_speed_mps"].as_f64().unwrap();
    assert!(
        speed > 1e-3,
        "pushed past slip, the rover moves: {speed} m/s"
    );
    assert!(
        console.contains(&format!("still moving at the end: chassis {speed:.3} m/s")),
        "{console}"
    );
    assert!(
        console.contains("GRF sum mean over the last 0.500 s"),
        "{console}"
    );
    let (rest, s) = run_with_summary("at_rest_end", "rocky8_flat.ron", &["--duration", "1"]);
    assert!(s["chassis_speed_mps"].as_f64().unwrap() < 1e-3);
    assert!(!rest.contains("still moving"), "{rest}");
}

#[test]
fn a_record_replayed_onto_another_scenario_is_warned_with_what_differs() {
    let dir = common::scratch("replay_elsewhere");
    let record = dir.join("flat.csv");
    let flat = common::asset("rocky8_flat.ron");
    let recorded = common::coresim(&[
        "run",
        flat.to_str().unwrap(),
        "--duration",
        "0.2",
        "--push=-20,0,0",
        "--record",
        record.to_str().unwrap(),
    ]);
    assert!(recorded.status.success());
    let replay = |scenario: &str| {
        let path = common::asset(scenario);
        let out = common::coresim(&[
            "run",
            path.to_str().unwrap(),
            "--replay",
            record.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    let same = replay("rocky8_flat.ron");
    assert!(!same.contains("recorded from another start"), "{same}");
    let slope = replay("rocky8_slope25.ron");
    assert!(slope.contains("recorded from another start"), "{slope}");
    assert!(
        slope.contains("tilted 25.0"),
        "the slope's tilt is named: {slope}"
    );
}

#[test]
fn the_end_of_run_mean_is_the_record_s_mean_over_its_last_half_second() {
    let record = common::scratch("end_mean").join("run.csv");
    let (_, s) = run_with_summary(
        "end_mean_summary",
        "rocky8_core_horizontal_rotary.ron",
        &["--record", record.to_str().unwrap()],
    );
    let text = std::fs::read_to_string(&record).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let fx: Vec<usize> = ["lf", "lm", "lr", "rf", "rm", "rr"]
        .iter()
        .map(|w| {
            header
                .iter()
                .position(|h| *h == format!("{w}_fx_n"))
                .unwrap()
        })
        .collect();
    assert_eq!(fx.len(), 6, "six wheels' fx columns: {fx:?}");
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    let last = &rows[rows.len() - 500..];
    let mean = |axis: usize| {
        last.iter()
            .map(|r| fx.iter().map(|&c| r[c + axis]).sum::<f64>())
            .sum::<f64>()
            / 500.0
    };
    let json = &s["grf_sum_end_mean_n"];
    assert_eq!(s["end_mean_s"].as_f64().unwrap(), 0.5);
    for axis in 0..3 {
        let (want, got) = (mean(axis), json[axis].as_f64().unwrap());
        assert!(
            (want - got).abs() < 1e-9 * (1.0 + want.abs()),
            "axis {axis}: {got} vs {want}"
        );
    }
}
