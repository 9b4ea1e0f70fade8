//! `coresim fields`: every scenario field a `--set` path or a study factor can name, with its unit,
//! value (the defaults', or a scenario's), the bounds the validators enforce and its meaning.

use std::path::PathBuf;

use crate::scenario::fields::{self, Field};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (RON) whose values to show; without one, the defaults (Rocky 8).
    pub scenario: Option<PathBuf>,
    /// Set a field first, as `run --set` does (a RON value; repeatable).
    #[arg(long = "set", value_name = "PATH=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
    /// Only the fields whose path contains this text, e.g. `friction` or `arm.controller.`.
    #[arg(long, value_name = "TEXT")]
    pub grep: Option<String>,
    /// Print the list as JSON (path, unit, value, bounds, meaning) instead of a table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let mut list = fields::of(args.scenario.as_deref(), &args.set)?;
    if let Some(text) = &args.grep {
        list.retain(|f| f.path.contains(text.as_str()));
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&list)?);
    } else {
        print!("{}", table(&list));
    }
    Ok(())
}

/// One line a field: path, unit, value, bounds and meaning in aligned columns (a value or bounds
/// longer than its column pushes the rest of its line right).
fn table(list: &[Field]) -> String {
    let bounds: Vec<String> = list.iter().map(|f| f.bounds.to_string()).collect();
    let path = width(list.iter().map(|f| f.path.as_str()), 40).max(4);
    let unit = width(list.iter().map(|f| f.unit), 12).max(4);
    let value = width(list.iter().map(|f| f.value.as_str()), 16).max(5);
    let bound = width(bounds.iter().map(String::as_str), 16).max(6);
    let mut out = format!(
        "{:path$}  {:unit$}  {:value$}  {:bound$}  meaning\n",
        "path", "unit", "value", "bounds"
    );
    for (f, b) in list.iter().zip(&bounds) {
        let unit_text = if f.unit.is_empty() { "-" } else { f.unit };
        let line = format!(
            "{:path$}  {unit_text:unit$}  {:value$}  {b:bound$}  {}",
            f.path, f.value, f.meaning
        );
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// The widest of `cells`, in characters, at most `cap`.
fn width<'a>(cells: impl Iterator<Item = &'a str>, cap: usize) -> usize {
    cells.map(|c| c.chars().count()).max().unwrap_or(0).min(cap)
}
