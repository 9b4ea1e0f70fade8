//! `coresim reach`: where on the deck the full arm and its three-DOF variant put the tool into a sample
//! container (and into a bit station), as text maps, a CSV, a JSON file and one picture.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context;

use super::common::{parse_vec3, progress_bar, write_json};
use crate::math::DVec3;
use crate::model::reach::{self, Deck, Grid, Levels, Map, Target, Variant, Verdict};
use crate::model::{self, Model};
use crate::plot::CategoryMap;
use crate::scenario;

/// Most levels along one grid axis.
const MAX_LEVELS: usize = 200;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (RON), e.g. assets/scenarios/rocky8_flat.ron; its arm's set-points hold the yaw and
    /// roll of the three-DOF variant.
    pub scenario: PathBuf,
    /// Folder for reach.csv, reach.json and reach.png.
    #[arg(long, default_value = "out/reach")]
    pub out: PathBuf,
    /// Container positions along x (forward), rover frame, "FROM,TO,N" in m (default: the deck's
    /// length every 2 cm through the arm's yaw axis).
    #[arg(long, allow_hyphen_values = true)]
    pub x: Option<String>,
    /// Container positions along y (left), rover frame, "FROM,TO,N" in m (default: the deck's width
    /// every 2 cm through the arm's yaw axis).
    #[arg(long, allow_hyphen_values = true)]
    pub y: Option<String>,
    /// Height of the containers' mouths above the deck top, m (default 0.10).
    #[arg(long, allow_hyphen_values = true)]
    pub z: Option<f64>,
    /// Tool axis at the mouth, rover frame, "X,Y,Z" (normalised; default straight down, 0,0,-1).
    #[arg(long, allow_hyphen_values = true)]
    pub approach: Option<String>,
    /// A bit station's mouth, rover frame, "X,Y,Z" in m: reported reached or not for both arms, with
    /// the same approach.
    #[arg(long, allow_hyphen_values = true)]
    pub station: Option<String>,
    /// Set a field of the scenario as if its file said so (a RON value; repeatable, applied in order):
    /// `arm.mount_m=(0.1,0.0,0.395)`, `arm.joint_targets_deg[0]=90`.
    #[arg(long = "set", value_name = "PATH=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
}

/// Parses "FROM,TO,N": finite, FROM ≤ TO, 1 ≤ N ≤ [`MAX_LEVELS`], one level only where FROM = TO.
fn parse_levels(flag: &str, text: &str) -> anyhow::Result<Levels> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    anyhow::ensure!(
        parts.len() == 3,
        "{flag} {text:?}: expected FROM,TO,N (two lengths in m and a count)"
    );
    let length = |p: &str| -> anyhow::Result<f64> {
        let v: f64 = p
            .parse()
            .with_context(|| format!("{flag} {text:?}: {p:?} is not a number"))?;
        anyhow::ensure!(v.is_finite(), "{flag} {text:?}: {p} is not finite");
        Ok(v)
    };
    let (from_m, to_m) = (length(parts[0])?, length(parts[1])?);
    let n: usize = parts[2]
        .parse()
        .with_context(|| format!("{flag} {text:?}: N = {:?} is not a whole number", parts[2]))?;
    anyhow::ensure!(
        (1..=MAX_LEVELS).contains(&n),
        "{flag} {text:?}: N = {n} must be 1 to {MAX_LEVELS}"
    );
    anyhow::ensure!(from_m <= to_m, "{flag} {text:?}: FROM must not exceed TO");
    anyhow::ensure!(
        n > 1 || from_m == to_m,
        "{flag} {text:?}: one level needs FROM = TO"
    );
    Ok(Levels { from_m, to_m, n })
}

/// What the flags ask for, each checked.
struct Asked {
    x: Option<Levels>,
    y: Option<Levels>,
    /// Mouths' height above the deck top, m.
    z_m: Option<f64>,
    approach: Option<DVec3>,
    station: Option<DVec3>,
}

impl Asked {
    fn parse(args: &Args) -> anyhow::Result<Asked> {
        let levels = |flag: &str, v: &Option<String>| {
            v.as_deref().map(|v| parse_levels(flag, v)).transpose()
        };
        let vec3 =
            |flag: &str, v: &Option<String>| v.as_deref().map(|v| parse_vec3(flag, v)).transpose();
        if let Some(z) = args.z {
            anyhow::ensure!(
                z.is_finite() && z >= 0.0,
                "--z {z}: the mouths' height above the deck must be ≥ 0 m"
            );
        }
        let approach = vec3("--approach", &args.approach)?;
        if let Some(a) = approach {
            anyhow::ensure!(a.length() > 1e-9, "--approach {a}: must not be zero");
        }
        Ok(Asked {
            x: levels("--x", &args.x)?,
            y: levels("--y", &args.y)?,
            z_m: args.z,
            approach,
            station: vec3("--station", &args.station)?,
        })
    }

    /// The grid over `deck`, defaults where a flag is absent.
    fn grid(&self, deck: &Deck, yaw_axis: [f64; 2]) -> Grid {
        let mut g = Grid::over_deck(deck, yaw_axis);
        g.x = self.x.unwrap_or(g.x);
        g.y = self.y.unwrap_or(g.y);
        g.z_m = self.z_m.map_or(g.z_m, |z| deck.top_m + z);
        g.approach = self
            .approach
            .map_or(g.approach, |a| a.normalize().to_array());
        g
    }
}

pub fn run(args: Args) -> anyhow::Result<()> {
    // Every flag is checked before the scenario is compiled or anything is written.
    let asked = Asked::parse(&args)?;
    let file = args.scenario.display().to_string();
    let s = scenario::set::load_with(&args.scenario, &args.set)?;
    let model = model::compile(&s, &file)?;
    let deck = Deck::of(&model).with_context(|| {
        format!("{file}: the rover's chassis has no box: there is no deck to place containers on")
    })?;
    let yaw_axis = reach::yaw_axis(&model);
    let grid = asked.grid(&deck, yaw_axis);
    let (csv, json, png) = (
        args.out.join("reach.csv"),
        args.out.join("reach.json"),
        args.out.join("reach.png"),
    );
    super::outputs::reach_plan(&args, &csv, &json, &png).prepare()?;

    let bar = progress_bar(grid.y.n as u64, "solving the arm at each container");
    let map = reach::map(&model, &deck, &grid, asked.station, || bar.inc(1));
    bar.finish_and_clear();

    println!("{}", s.name);
    println!(
        "  containers' mouths {:.3} m up (deck top {:.3} m), tool axis ({:.2}, {:.2}, {:.2}); yaw axis at \
         x {:.3}, y {:.3} m",
        grid.z_m,
        deck.top_m,
        grid.approach[0],
        grid.approach[1],
        grid.approach[2],
        yaw_axis[0],
        yaw_axis[1]
    );
    for v in Variant::BOTH {
        print!("{}", text_map(&model, &map, v));
    }
    if let Some(t) = &map.station {
        println!(
            "  bit station at ({:.3}, {:.3}, {:.3}) m:",
            t.point_m[0], t.point_m[1], t.point_m[2]
        );
        for v in Variant::BOTH {
            println!("    {}: {}", v.describe(&model), verdict_text(t, v));
        }
    }
    write_csv(&csv, &model, &map)?;
    write_json(&json, &summary(&s.name, &model, &map))?;
    picture(&s.name, &map).write_png(&png)?;
    println!(
        "  wrote {}, {}, {}",
        csv.display(),
        json.display(),
        png.display()
    );
    Ok(())
}

/// "reached", "arm through the deck (elbow)" or "out of reach (nearest tip 0.123 m off)".
fn verdict_text(t: &Target, v: Variant) -> String {
    let a = t.attempt(v);
    match a.verdict {
        Verdict::Reached => "reached".into(),
        Verdict::ThroughDeck => format!(
            "the IK meets it but the arm passes through the deck ({})",
            a.deck_hit.as_deref().unwrap_or("?")
        ),
        Verdict::OutOfReach => format!(
            "out of reach (the nearest pose's tip is {:.3} m off, its axis {:.3} rad)",
            a.tip_error_m, a.axis_error_rad
        ),
    }
}

/// One arm's map as text: `#` reached, `~` reached through the deck, `.` out of reach; +y (left) up,
/// +x (forward) to the right.
fn text_map(model: &Model, map: &Map, v: Variant) -> String {
    let mut out = String::new();
    let (xs, ys) = (map.grid.x.values(), map.grid.y.values());
    let _ = writeln!(
        out,
        "\n  {}: {} of {} containers reached",
        v.describe(model),
        map.count(v),
        map.containers()
    );
    let _ = writeln!(out, "   y (m)");
    for (j, y) in ys.iter().enumerate().rev() {
        let row: String = map.cells[j]
            .iter()
            .map(|t| match t.attempt(v).verdict {
                Verdict::Reached => '#',
                Verdict::ThroughDeck => '~',
                Verdict::OutOfReach => '.',
            })
            .collect();
        let _ = writeln!(out, "  {y:>6.3} |{row}");
    }
    let _ = writeln!(out, "         +{}", "-".repeat(xs.len()));
    let _ = writeln!(
        out,
        "          x (m) from {:.3} to {:.3} in {} levels;  # reached, ~ arm through the deck, . out of reach",
        xs[0],
        xs[xs.len() - 1],
        xs.len()
    );
    out
}

fn write_csv(path: &Path, model: &Model, map: &Map) -> anyhow::Result<()> {
    let arm = model.layout.arm;
    let joints = &model.layout.joint_names[arm.dof(0)..arm.dof(arm.count)];
    let targets = map
        .cells
        .iter()
        .flatten()
        .map(|t| ("grid", t))
        .chain(map.station.iter().map(|t| ("station", t)));
    crate::output::write_atomic(path, |w| {
        write!(
            w,
            "place,x_m,y_m,z_m,arm,reachable,verdict,tip_error_m,axis_error_rad"
        )?;
        for j in joints {
            write!(w, ",{j}_deg")?;
        }
        writeln!(w)?;
        for (place, t) in targets {
            for v in Variant::BOTH {
                let a = t.attempt(v);
                let [x, y, z] = t.point_m;
                write!(
                    w,
                    "{place},{x:.6},{y:.6},{z:.6},{},{},{},{:e},{:e}",
                    v.key(),
                    u8::from(a.reached()),
                    a.verdict.key(),
                    a.tip_error_m,
                    a.axis_error_rad
                )?;
                for q in &a.joints_deg {
                    write!(w, ",{q:.4}")?;
                }
                writeln!(w)?;
            }
        }
        Ok(())
    })
    .with_context(|| format!("writing {}", path.display()))
}

/// The JSON report: each arm's description and count, and the whole map.
fn summary(name: &str, model: &Model, map: &Map) -> serde_json::Value {
    let arms: Vec<_> = Variant::BOTH
        .iter()
        .map(|&v| {
            serde_json::json!({
                "arm": v.key(),
                "description": v.describe(model),
                "reached": map.count(v),
                "containers": map.containers(),
                "station_reached": map.station.as_ref().map(|t| t.attempt(v).reached()),
            })
        })
        .collect();
    serde_json::json!({ "scenario": name, "arms": arms, "map": map })
}

/// Both arms on one picture: which of them reach each container; the yaw axis and the station marked.
fn picture(name: &str, map: &Map) -> CategoryMap {
    let category = |t: &Target| match (t.full.reached(), t.three_dof.reached()) {
        (true, true) => 0,
        (true, false) => 1,
        (false, true) => 2,
        (false, false) => 3,
    };
    let mut marks = vec![(map.yaw_axis_m[0], map.yaw_axis_m[1], "yaw axis".to_string())];
    if let Some(t) = &map.station {
        marks.push((t.point_m[0], t.point_m[1], "bit station".into()));
    }
    CategoryMap {
        title: format!(
            "{name}: containers reached, mouths at z = {:.3} m",
            map.grid.z_m
        ),
        x_label: "x (forward), m".into(),
        y_label: "y (left), m".into(),
        xs: map.grid.x.values(),
        ys: map.grid.y.values(),
        cells: map
            .cells
            .iter()
            .map(|row| row.iter().map(category).collect())
            .collect(),
        categories: vec![
            ("both arms".into(), [44, 160, 44]),
            ("full arm only".into(), [31, 119, 180]),
            ("three-DOF only".into(), [255, 127, 14]),
            ("neither".into(), [215, 215, 215]),
        ],
        marks,
        width: 900,
    }
}
