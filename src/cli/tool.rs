//! `coresim tool`: one coring-tool model on its own. Prints the statistics of the load on the arm and
//! writes its time history as CSV and PNG (the paper's Figs. 4, 6, 7 and 8).

use std::path::{Path, PathBuf};

use anyhow::{Context, bail};

use crate::check::Checker;
use crate::corer::{
    Drive, FrictionLawParams, MountParams, Quantity, RotaryFrictionParams, RotaryPercussiveParams,
    ToolKind, ToolSpec, Trace, TraceOptions, UltrasonicParams, trace_with_progress,
};
use crate::plot::LinePlot;

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ToolArg {
    /// Honeybee Mini-Corer style rotary-friction drill (paper eqs. 1–2, Fig. 4).
    RotaryFriction,
    /// Rotary-percussive drill: the same with 3 impacts per revolution (eqs. 7–10, Figs. 6–7).
    RotaryPercussive,
    /// Ultrasonic drill/corer: horn, free mass, stem (Table 1, Fig. 8).
    Ultrasonic,
}

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Which tool model to run, at its defaults (or give --spec instead).
    #[arg(value_enum, required_unless_present = "spec", conflicts_with = "spec")]
    pub tool: Option<ToolArg>,
    /// A tool spec file (RON): what a scenario's `tool:` field holds, e.g.
    /// `RotaryFriction((preload_n: 155.0, drill: (friction_law: Coulomb(kinetic_ratio: 0.6))))`;
    /// every model parameter can be set (all of them: assets/tools/honeybee.ron). The flags below,
    /// where given, win over the file's values.
    #[arg(long, value_name = "FILE.ron")]
    pub spec: Option<PathBuf>,
    /// Axial preload, N [default: 155 for the rotary tools, 8 for the ultrasonic one].
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub preload: Option<f64>,
    /// Stem speed, rev/min (rotary tools) [default: 200 rotary-friction, 800 rotary-percussive].
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    pub rpm: Option<f64>,
    /// Simulated time, s [default: 0.5 for the rotary tools, 1 for the ultrasonic one].
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Folder for the CSV and the plots.
    #[arg(long, value_name = "DIR", default_value = "out/tool")]
    pub out: PathBuf,
    /// Hold the tool through the testbed's compliant mount (paper section 6), the default mount unless
    /// the spec file has one (a spec with a mount is always run mounted); the plots show the rigidly
    /// held tool beside it.
    #[arg(long)]
    pub mount: bool,
    /// Turn the stem at exactly --rpm (the paper's Fig. 3 drive) instead of through the motor's
    /// torque–speed line (rotary tools).
    #[arg(long)]
    pub constant_speed: bool,
    /// Sample interval of the history, µs [default: 20 rotary-friction, 10 otherwise].
    #[arg(long, value_name = "US", allow_hyphen_values = true)]
    pub sample_us: Option<f64>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let spec = spec_from(&args)?;
    let kind = spec.kind();
    let mounted_run = spec.mount().is_some();
    let mut options = TraceOptions::for_tool(kind);
    if let Some(d) = args.duration {
        if !(d.is_finite() && d > 0.0) {
            bail!(
                "--duration {d}: the simulated time must be a finite, positive number of seconds"
            );
        }
        options.duration_s = d;
    }
    if let Some(us) = args.sample_us {
        if !(us.is_finite() && us >= 0.001) {
            bail!("--sample-us {us}: the sample interval must be finite and at least 0.001 µs");
        }
        options.sample_s = us * 1e-6;
    }
    options
        .validate()
        .context("--duration and --sample-us together")?;

    let stem = if mounted_run {
        format!("{}-mount", kind.name())
    } else {
        kind.name().to_string()
    };
    super::outputs::tool_plan(args.spec.as_deref(), &args.out, &stem).check()?;
    let bar = indicatif::ProgressBar::new(100);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {percent}%")
            .expect("static template")
            .progress_chars("=> "),
    );
    let runs = if mounted_run { 2 } else { 1 };
    let run_one = |spec: &ToolSpec, label: &str, index: u64| {
        bar.set_message(format!("{} ({label})", kind.name()));
        trace_with_progress(spec, &options, |f| {
            bar.set_position(((index as f64 + f) * 100.0 / runs as f64) as u64)
        })
    };
    let rigid = run_one(&spec.with_mount(None), "rigid", 0)?;
    let mounted = if mounted_run {
        Some(run_one(&spec, "mounted", 1)?)
    } else {
        None
    };
    bar.finish_and_clear();

    let main = mounted.as_ref().unwrap_or(&rigid);
    print_summary(main, mounted_run);
    if let Some(m) = &mounted {
        let q = rigid.stats.quantity;
        println!(
            "  rigidly held, for comparison: steady mean {:.3} {u}, steady peak {:.3} {u}, peak axial force {:.1} N \
             (mounted: {:.1} N)",
            rigid.stats.mean,
            rigid.stats.steady_peak,
            peak_axial(&rigid),
            peak_axial(m),
            u = q.unit()
        );
    }

    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let csv = args.out.join(format!("{stem}.csv"));
    main.write_csv(&csv)
        .with_context(|| format!("writing {}", csv.display()))?;
    let full = args.out.join(format!("{stem}.png"));
    let zoom = args.out.join(format!("{stem}-zoom.png"));
    let end = main.options.duration_s;
    let q = main.stats.quantity;
    write_plot(
        &rigid,
        mounted.as_ref(),
        q,
        (0.0, end),
        &title(main, q, ""),
        &full,
    )?;
    let span = zoom_span(main);
    write_plot(
        &rigid,
        mounted.as_ref(),
        q,
        (end - span, end),
        &title(main, q, ", last cycles"),
        &zoom,
    )?;
    let mut written = vec![full, zoom];
    // The percussive tool's axial force around its last impact: the 0.1 ms pulse, and what the mount
    // makes of it.
    if let (ToolKind::RotaryPercussive, Some(t)) = (kind, main.last_event_s()) {
        let impact = args.out.join(format!("{stem}-impact.png"));
        let window = (t - 0.5e-3, t + 1.5e-3);
        let title = title(main, Quantity::AxialForce, ", around the last impact");
        write_plot(
            &rigid,
            mounted.as_ref(),
            Quantity::AxialForce,
            window,
            &title,
            &impact,
        )?;
        written.push(impact);
    }
    let names: Vec<String> = written.iter().map(|p| p.display().to_string()).collect();
    println!(
        "  wrote {} ({} rows), {}",
        csv.display(),
        main.samples.len(),
        names.join(", ")
    );
    Ok(())
}

/// The tool's parameters: the spec file's (checked on their own, so that an error names the file) or
/// the paper defaults, then the flags, which win over the file. Both go through the one validator,
/// [`ToolSpec::check`]; an error after the flags names them as its origin.
fn spec_from(args: &Args) -> anyhow::Result<ToolSpec> {
    let mut spec = match (&args.spec, args.tool) {
        (Some(path), _) => crate::scenario::load_tool(path)?,
        (None, Some(ToolArg::RotaryFriction)) => {
            ToolSpec::RotaryFriction(RotaryFrictionParams::default())
        }
        (None, Some(ToolArg::RotaryPercussive)) => {
            ToolSpec::RotaryPercussive(RotaryPercussiveParams::default())
        }
        (None, Some(ToolArg::Ultrasonic)) => ToolSpec::Ultrasonic(UltrasonicParams::default()),
        (None, None) => {
            bail!("name a tool (rotary-friction, rotary-percussive, ultrasonic) or give --spec")
        }
    };
    if spec.kind() == ToolKind::Ultrasonic {
        if args.rpm.is_some() {
            bail!("--rpm does not apply to the ultrasonic tool (it does not turn)");
        }
        if args.constant_speed {
            bail!("--constant-speed does not apply to the ultrasonic tool (it has no drive)");
        }
    }
    let mut flags = Vec::new();
    if args.mount && spec.mount().is_none() {
        spec = spec.with_mount(Some(MountParams::default()));
        flags.push("--mount".to_string());
    }
    if let Some(p) = args.preload {
        *spec.preload_mut() = p;
        flags.push(format!("--preload {}", crate::number::shown(p)));
    }
    if let Some((rpm, drill)) = spec.rotary_mut() {
        if let Some(r) = args.rpm {
            *rpm = r;
            flags.push(format!("--rpm {}", crate::number::shown(r)));
        }
        if args.constant_speed {
            drill.drive = Drive::ConstantSpeed;
            flags.push("--constant-speed".to_string());
        }
    }
    // The defaults and the file are valid already: only the flags can have made it invalid.
    if !flags.is_empty() {
        spec.check(&Checker::new(&flags.join(" ")))?;
    }
    Ok(spec)
}

fn setup(spec: &ToolSpec) -> String {
    let mount = if spec.mount().is_some() {
        "compliant mount"
    } else {
        "held rigidly"
    };
    match (spec, spec.rotary()) {
        (_, Some((rpm, drill))) => format!(
            "preload {} N, {rpm} RPM, {}{}, {mount}",
            spec.preload_n(),
            drive_name(&drill.drive),
            match drill.friction_law {
                FrictionLawParams::Batako => String::new(),
                FrictionLawParams::Coulomb { kinetic_ratio } => {
                    format!(", Coulomb friction (kinetic/static {kinetic_ratio})")
                }
            }
        ),
        (ToolSpec::Ultrasonic(p), None) => format!(
            "preload {} N, horn {} kHz, free mass {} g, {mount}",
            p.preload_n,
            p.horn_frequency_hz / 1000.0,
            p.free_mass_kg * 1000.0
        ),
        (_, None) => unreachable!("only the ultrasonic tool has no drill"),
    }
}

fn drive_name(d: &Drive) -> &'static str {
    match d {
        Drive::ConstantSpeed => "constant-speed drive",
        Drive::Motor(_) => "motor drive",
    }
}

fn print_summary(t: &Trace, mounted: bool) {
    let s = &t.stats;
    let kind = t.spec.kind();
    let (q, u) = (s.quantity.label(), s.quantity.unit());
    println!(
        "{} corer: {}; {} s simulated",
        kind.name(),
        setup(&t.spec),
        t.options.duration_s
    );
    println!(
        "  {q}{}: steady mean {:.3} {u} (whole run {:.3}), peak {:.3} {u}, steady range {:.3} to {:.3} {u}",
        if mounted { " (through the mount)" } else { "" },
        s.mean,
        s.mean_all,
        s.peak,
        s.steady_min,
        s.steady_peak
    );
    match s.steady_state_s {
        Some(ts) => println!(
            "  steady state after {ts:.4} s (later {:.3} s window means within ±{:.0} % of the final mean{})",
            t.options.window_s,
            100.0 * t.options.band,
            if t.options.range_test {
                ", samples within the final range"
            } else {
                ""
            }
        ),
        None => println!(
            "  no steady state within the run (window {:.3} s, band ±{:.0} %); the mean is over its second half",
            t.options.window_s,
            100.0 * t.options.band
        ),
    }
    println!("  {}: {:.1} per second", kind.event_name(), s.event_rate_hz);
    if let Some(rpm) = s.mean_rpm {
        println!("  mean stem speed {rpm:.1} RPM");
    }
    if kind != ToolKind::Ultrasonic {
        let axial: f64 =
            t.samples.iter().map(|x| x.load.axial_force_n).sum::<f64>() / t.samples.len() as f64;
        println!(
            "  axial force on the arm: mean {axial:.1} N, peak {:.1} N",
            peak_axial(t)
        );
    }
    if let (Some(power), Some(rock), ToolSpec::Ultrasonic(p)) =
        (s.horn_power_w, s.rock_force_n, &t.spec)
    {
        println!(
            "  horn to free mass: {power:.2} W mechanical (device rating {} W); mean force on the rock {rock:.2} N",
            p.power_w
        );
    }
    let paper = match kind {
        ToolKind::RotaryFriction => {
            "about 2 N·m mean torque at about 200 RPM and 155 N (Honeybee Mini-Corer)"
        }
        ToolKind::RotaryPercussive => {
            "about 40 impacts per second; mean torque above the rotary-friction tool's"
        }
        ToolKind::Ultrasonic => "free mass hopping at around 1000 Hz",
    };
    println!("  paper: {paper}");
}

fn peak_axial(t: &Trace) -> f64 {
    t.samples
        .iter()
        .map(|s| s.load.axial_force_n)
        .fold(f64::MIN, f64::max)
}

fn title(t: &Trace, q: Quantity, suffix: &str) -> String {
    let name = match t.spec.kind() {
        ToolKind::RotaryFriction => "Rotary-friction corer",
        ToolKind::RotaryPercussive => "Rotary-percussive corer",
        ToolKind::Ultrasonic => "Ultrasonic corer",
    };
    format!(
        "{name}: {} ({} N preload){suffix}",
        q.label(),
        t.spec.preload_n()
    )
}

/// The zoomed plot's span: about five event periods (at least 10 ms), at most half the run.
fn zoom_span(t: &Trace) -> f64 {
    let rate = t.stats.event_rate_hz;
    let span = if rate > 0.0 {
        (5.0 / rate).max(0.01)
    } else {
        0.05
    };
    span.min(0.5 * t.options.duration_s)
}

/// Plots `q` over `window` (s): the rigidly held tool, and the mounted one beside it if there is one;
/// with the steady mean when `q` is the tool's primary quantity.
fn write_plot(
    rigid: &Trace,
    mounted: Option<&Trace>,
    q: Quantity,
    (from, to): (f64, f64),
    title: &str,
    path: &Path,
) -> anyhow::Result<()> {
    let main = mounted.unwrap_or(rigid);
    let mut plot = LinePlot::new(title, "time (s)", &format!("{} ({})", q.label(), q.unit()));
    plot = match mounted {
        Some(m) => plot
            .series("held rigidly", rigid.points(q, from, to, 3000))
            .series("through the compliant mount", m.points(q, from, to, 3000)),
        None => plot.series(q.label(), rigid.points(q, from, to, 4000)),
    };
    if q == main.stats.quantity {
        plot = plot.h_line(
            main.stats.mean,
            &format!("steady mean {:.3} {}", main.stats.mean, q.unit()),
        );
    }
    plot.write_png(path)
        .with_context(|| format!("writing {}", path.display()))
}
