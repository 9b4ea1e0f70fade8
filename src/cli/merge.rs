//! `coresim merge OUT SHARD_DIR...`: joins the shards of a study (`coresim study --shard I/N`) into
//! the folder the whole study would have written, byte for byte.

use std::path::PathBuf;

use crate::experiments::study::execute::merge;
use crate::experiments::study::report::CSV_FILE;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Folder for the merged study.
    pub out: PathBuf,
    /// The shard folders, one per share, every one complete.
    #[arg(required = true)]
    pub shards: Vec<PathBuf>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let (meta, records) = merge(&args.out, &args.shards)?;
    crate::plot::study::write(&args.out, &meta, &records)?;
    println!(
        "merged {} shards of \"{}\" ({} points) into {}",
        args.shards.len(),
        meta.study,
        meta.points,
        args.out.join(CSV_FILE).display()
    );
    Ok(())
}
