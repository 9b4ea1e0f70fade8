//! `coresim inject SCENARIO --script FILE.ron`: a force-injection experiment. Runs the program (any
//! number of loads, each a timeline) in place of the scenario's pushes, with every output of `coresim run`,
//! and reports a timeline — each load's start and end, the first break-away, the slip and the tip with
//! the force applied at each — and, at the start, what each injection point presents to a force: its
//! effective mass and how a steady force there redistributes onto the wheels.

use std::path::PathBuf;

use anyhow::Context;

use crate::experiments::injection::{PointReport, point_report};
use crate::input::program::{self, PointNames, Program, body_names};
use crate::math::DMat3;
use crate::model::LoadPoint;
use crate::runtime::{Summary, prepare, resolve_load_point};
use crate::scenario;

#[derive(Debug, clap::Args)]
#[group(id = "inject_args")]
pub struct Args {
    #[command(flatten)]
    pub run: super::run::Args,
    /// The force program (RON, `Program(loads: [...])`; see assets/programs/): its loads replace the
    /// scenario's `push` and `pushes`.
    #[arg(long, value_name = "FILE.ron")]
    pub script: PathBuf,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.run.overrides.push.is_empty(),
        "--push and --script both give the loads: put every load in the script"
    );
    anyhow::ensure!(
        args.run.replay.is_none(),
        "--replay re-applies a record's loads: use `coresim run --replay`, not inject"
    );
    let file = args.run.scenario.display().to_string();
    let mut s = scenario::set::load_with(&args.run.scenario, &args.run.set)?;
    args.run.overrides.apply(&mut s)?;
    let spec = program::load(&args.script)?;
    s.push = None;
    s.pushes = spec.loads.clone();
    // Compile the program against the plant first, so its errors name the script, not the scenario.
    let plant = crate::model::compile(&s, &file)?;
    let bodies = body_names(&plant);
    let names = PointNames::of(&plant, &bodies);
    let script_file = args.script.display().to_string();
    let compiled = Program::compile(&spec, &script_file, &names, plant.dt_s)?;
    let prepared = prepare(&s, &file)?;
    let reports = injection_points(&prepared, &compiled)?;
    println!("coresim inject: {} with {}", s.name, script_file);
    print_points(&reports);
    super::run::execute(&args.run, prepared, Some(&args.script), |summary| {
        print_timeline(&compiled, summary);
        serde_json::json!({
            "run": summary,
            "script": script_file,
            "loads": compiled.loads.iter().map(|l| {
                let (start, end) = l.span_s().unwrap_or((f64::NAN, f64::NAN));
                serde_json::json!({
                    "name": l.name,
                    "start_s": start,
                    "end_s": if end.is_finite() { Some(end) } else { None },
                })
            }).collect::<Vec<_>>(),
            "injection_points": reports,
        })
    })
}

/// One report per distinct point the program's loads act at, at the start.
fn injection_points(
    prepared: &crate::runtime::Prepared,
    program: &Program,
) -> anyhow::Result<Vec<PointReport>> {
    let mut points: Vec<(LoadPoint, String)> = Vec::new();
    for load in &program.loads {
        let (point, _) = resolve_load_point(&prepared.model, &prepared.start.snapshot, load.point);
        match points.iter_mut().find(|(p, _)| *p == point) {
            Some((_, names)) => {
                names.push_str(", ");
                names.push_str(&load.name);
            }
            None => points.push((point, load.name.clone())),
        }
    }
    points
        .iter()
        .map(|(p, name)| {
            point_report(prepared, *p, name).with_context(|| format!("probing {name}"))
        })
        .collect()
}

/// The mass felt pushing along each world axis and measuring the motion along it, `1/(Λ⁻¹)ₐₐ`, kg.
fn along_axes(rows: &[[f64; 3]; 3]) -> [f64; 3] {
    let inv = DMat3::from_cols_array_2d(rows).transpose().inverse();
    [0, 1, 2].map(|a| 1.0 / inv.col(a)[a])
}

fn print_points(reports: &[PointReport]) {
    println!(
        "  injection points at the start, felt along x, y, z: effective mass Λ = (J·M⁻¹·Jᵀ)⁻¹ with the \
         joints free; per-tick impedance (J·A⁻¹·Jᵀ)⁻¹, A = M + h·D + h²·K, servo and contacts holding \
         (kg, but not a mass: it includes their damping and stiffness)"
    );
    for r in reports {
        let [px, py, pz] = r.position_m;
        let [fx, fy, fz] = along_axes(&r.effective_mass_free_kg);
        let [tx, ty, tz] = along_axes(&r.tick_impedance_kg);
        println!("    {} at ({px:.3}, {py:.3}, {pz:.3}) m", r.name);
        println!(
            "      mass, joints free: {fx:8.3} {fy:8.3} {fz:8.3} kg   per-tick impedance: {tx:8.3} {ty:8.3} {tz:8.3} kg"
        );
        let normal = |axis: usize| {
            r.grf_per_newton[axis]
                .iter()
                .map(|f| format!("{:+.3}", f[2]))
                .collect::<Vec<_>>()
                .join(" ")
        };
        println!(
            "      wheel load change per N ({}), program off, {} N held {} s from the start: of +z {}; of +x {}",
            r.wheels.join(" "),
            crate::experiments::injection::PROBE_N,
            crate::experiments::injection::PROBE_S,
            normal(2),
            normal(0)
        );
    }
}

fn print_timeline(program: &Program, summary: &Summary) {
    let mut rows: Vec<(f64, String)> = Vec::new();
    for l in &program.loads {
        if let Some((start, end)) = l.span_s() {
            rows.push((start, format!("{} starts", l.name)));
            if end.is_finite() {
                rows.push((end, format!("{} ends", l.name)));
            }
        }
    }
    let events = [
        ("first break-away", &summary.events.breakaway),
        ("slip", &summary.events.slip),
        ("tip", &summary.events.tip),
    ];
    for (what, e) in events {
        if let Some(e) = e {
            let [x, y, z] = e.applied_force_n;
            rows.push((
                e.time_s,
                format!(
                    "{what} at wheel {} with ({x:.2}, {y:.2}, {z:.2}) N applied (|F| = {:.2} N)",
                    e.wheel, e.applied_force_magnitude_n
                ),
            ));
        }
    }
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    println!("  timeline:");
    for (t, what) in rows {
        println!("    t = {t:7.3} s  {what}");
    }
}
