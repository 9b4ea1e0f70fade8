//! `coresim traction`: the paper's Table 2 (rover traction on Mars soils, flat and on a slope) against
//! the model, the Earth sandy-loam figure, critical slopes, and a plot of traction vs slope.

use std::path::PathBuf;

use anyhow::Context as _;
use serde::Serialize;

mod text;

use crate::plot::LinePlot;
use crate::soil::table2::{self, EarthComparison, RowComparison};
use crate::soil::{
    ContactAngle, EARTH_GRAVITY_MPS2, MARS_GRAVITY_MPS2, PRESETS, ROCKY8_MASS_KG, Rover,
    SANDY_LOAM, Soil, WheelSoil, critical_slope_rad, preset, rover_traction_n,
};

/// How the contact angle θ is chosen (see `soil::ContactAngle`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Serialize)]
pub enum ContactModel {
    /// Constant θ (`--theta`), as in the paper.
    Fixed,
    /// θ from each wheel's Bekker sinkage under its load.
    Bekker,
    /// The paper's SAI approximation: area grown with the sinkage depth (`--sinkage`).
    Sai,
}

/// Options of `coresim traction`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Soil presets to show, comma separated (VK1, VK2, PF, MER, SandyLoam); default: all.
    #[arg(long, value_delimiter = ',')]
    pub soil: Vec<String>,
    /// Slope of the slope column, degrees (the paper's Table 2 uses 25).
    #[arg(long, allow_hyphen_values = true, default_value_t = table2::PAPER_SLOPE_DEG)]
    pub slope: f64,
    /// Rover mass, kg.
    #[arg(long, allow_hyphen_values = true, default_value_t = ROCKY8_MASS_KG)]
    pub mass: f64,
    /// Gravity for the Mars soils, m/s² (the Earth row always uses 9.81).
    #[arg(long, allow_hyphen_values = true, default_value_t = MARS_GRAVITY_MPS2)]
    pub gravity: f64,
    /// Contact angle θ, degrees (fixed and SAI contact; the paper's value is not stated, 30 fits).
    #[arg(long, allow_hyphen_values = true, default_value_t = 30.0)]
    pub theta: f64,
    /// Contact-angle model.
    #[arg(long, value_enum, default_value_t = ContactModel::Fixed)]
    pub contact: ContactModel,
    /// Expected sinkage depth for `--contact sai`, m.
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.01)]
    pub sinkage: f64,
    /// Print the results as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Output folder for table2.txt, table2.json and traction_vs_slope.png.
    #[arg(long, default_value = "out/traction")]
    pub out: PathBuf,
}

/// Everything the command reports (also its JSON form).
#[derive(Debug, Serialize)]
struct Report {
    rover: Rover,
    contact_model: ContactModel,
    agreement_n: f64,
    soils: Vec<&'static str>,
    rows: Vec<RowComparison>,
    earth: Option<EarthReport>,
    inconsistent_rows: Vec<&'static str>,
}

#[derive(Debug, Serialize)]
struct EarthReport {
    #[serde(flatten)]
    comparison: EarthComparison,
    critical_slope_deg: Option<f64>,
}

/// Prints the Table 2 comparison (or JSON) and writes it, with the traction-vs-slope plot, to `--out`.
pub fn run(args: Args) -> anyhow::Result<()> {
    let rover = rover_from(&args);
    if !(args.slope.is_finite() && (0.0..90.0).contains(&args.slope)) {
        anyhow::bail!("--slope = {}: must be in [0, 90) degrees", args.slope);
    }
    use crate::model::plausibility::{MAX_GRAVITY_MPS2, MAX_TOTAL_MASS_KG};
    for (flag, value, max) in [
        ("--mass", args.mass, MAX_TOTAL_MASS_KG),
        ("--gravity", args.gravity, MAX_GRAVITY_MPS2),
    ] {
        anyhow::ensure!(
            value <= max,
            "{flag} = {}: must be at most {max} (the scenario bound, model::plausibility)",
            crate::number::shown(value)
        );
    }
    let names: Vec<&'static str> = if args.soil.is_empty() {
        PRESETS.iter().map(|p| p.name).collect()
    } else {
        args.soil
            .iter()
            .map(|n| {
                preset(n)
                    .map(|p| p.name)
                    .with_context(|| format!("--soil {n:?}"))
            })
            .collect::<Result<_, _>>()?
    };
    for name in &names {
        rover.validate(&preset(name)?.soil()?).with_context(|| {
            format!("checking --mass/--gravity/--theta/--sinkage against soil {name}")
        })?;
    }
    let rows: Vec<RowComparison> = table2::TABLE2
        .iter()
        .filter(|row| names.contains(&row.preset.name))
        .map(|row| table2::compare_row(row, &rover, args.slope))
        .collect::<Result<_, _>>()?;
    let earth = if names.contains(&SANDY_LOAM.name) {
        let soil = SANDY_LOAM.soil()?;
        let comparison = table2::compare_earth(&soil, &rover);
        let on_earth = Rover {
            gravity_mps2: comparison.gravity_mps2,
            ..rover
        };
        let critical_slope_deg = critical_slope_rad(&soil, &on_earth).map(f64::to_degrees);
        Some(EarthReport {
            comparison,
            critical_slope_deg,
        })
    } else {
        None
    };
    let inconsistent_rows = rows
        .iter()
        .filter(|r| !r.consistent)
        .map(|r| r.name)
        .collect();
    let report = Report {
        rover,
        contact_model: args.contact,
        agreement_n: table2::AGREEMENT_N,
        soils: names.clone(),
        rows,
        earth,
        inconsistent_rows,
    };

    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let text = text::format_table(&report, args.slope);
    let json = serde_json::to_string_pretty(&report)?;
    write(&args.out.join("table2.txt"), &text)?;
    write(&args.out.join("table2.json"), &json)?;
    let png = args.out.join("traction_vs_slope.png");
    plot(&names, &rover, &report.rows)?.write_png(&png)?;
    if args.json {
        println!("{json}");
    } else {
        print!("{text}");
        println!(
            "wrote {}, table2.json, traction_vs_slope.png",
            args.out.join("table2.txt").display()
        );
    }
    Ok(())
}

fn rover_from(args: &Args) -> Rover {
    let theta_rad = args.theta.to_radians();
    let contact_angle = match args.contact {
        ContactModel::Fixed => ContactAngle::Fixed { theta_rad },
        ContactModel::Bekker => ContactAngle::Bekker,
        ContactModel::Sai => ContactAngle::SaiSinkage {
            theta_rad,
            sinkage_m: args.sinkage,
        },
    };
    Rover {
        mass_kg: args.mass,
        gravity_mps2: args.gravity,
        wheel: WheelSoil {
            contact_angle,
            ..WheelSoil::ROCKY8
        },
        ..Rover::ROCKY8_MARS
    }
}

fn write(path: &std::path::Path, text: &str) -> anyhow::Result<()> {
    crate::output::write_bytes(path, text.as_bytes())
        .with_context(|| format!("writing {}", path.display()))
}

fn plot(names: &[&'static str], rover: &Rover, rows: &[RowComparison]) -> anyhow::Result<LinePlot> {
    let title = format!(
        "Net traction vs slope: {:.0} kg, g = {:.3} m/s², {}",
        rover.mass_kg,
        rover.gravity_mps2,
        text::contact_line(rover)
    );
    let mut plot = LinePlot::new(
        &title,
        "slope (degrees)",
        "wheel traction − downslope weight (N)",
    )
    .h_line(0.0, "slips below 0");
    let curve = |soil: &Soil, gravity_mps2: f64| -> Vec<(f64, f64)> {
        let r = Rover {
            gravity_mps2,
            ..*rover
        };
        (0..=80)
            .map(|i| {
                let deg = f64::from(i) * 0.5;
                (deg, rover_traction_n(soil, &r, deg.to_radians()))
            })
            .collect()
    };
    for name in names {
        let p = preset(name)?;
        let soil = p.soil()?;
        // Short legend labels: the legend sits over the plot; c and φ are in the table.
        plot = if p.name == SANDY_LOAM.name {
            plot.series("sandy loam, Earth g", curve(&soil, EARTH_GRAVITY_MPS2))
        } else {
            plot.series(p.name, curve(&soil, rover.gravity_mps2))
        };
    }
    // Each inconsistent row, redrawn with the cohesion that reproduces the paper's flat number.
    for row in rows.iter().filter(|r| !r.consistent) {
        if let Some(c) = row.fit_flat.cohesion_pa {
            let soil = preset(row.name)?.soil()?.with_cohesion(c)?;
            let label = format!("{}, c = {:.2} kPa", row.name, c / 1e3);
            plot = plot.series(&label, curve(&soil, rover.gravity_mps2));
        }
    }
    Ok(plot)
}
