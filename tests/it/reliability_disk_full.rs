//! Issue 19 item 2: a disk that fills during the record. Each test mounts a small tmpfs (we run as
//! root here and in CI); where it cannot, it says so and is skipped. Every command runs the real
//! `coresim` binary under a time limit.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::Duration;

/// Longest one command may take: a hang fails.
const LIMIT: Duration = Duration::from_secs(60);

/// A tmpfs of a few hundred KiB, unmounted when dropped.
struct SmallDisk(PathBuf);

impl SmallDisk {
    /// Mounts `size` (as `mount -o size=` reads it) at a scratch folder, or `None` after saying why.
    fn mount(name: &str, size: &str) -> Option<Self> {
        let dir = common::scratch(name).join("disk");
        std::fs::create_dir_all(&dir).unwrap();
        let out = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(&dir)
            .output();
        match out {
            Ok(o) if o.status.success() => Some(Self(dir)),
            Ok(o) => {
                println!(
                    "skipped: cannot mount a tmpfs here ({})",
                    String::from_utf8_lossy(&o.stderr).trim()
                );
                None
            }
            Err(e) => {
                println!("skipped: cannot run mount ({e})");
                None
            }
        }
    }
}

impl Drop for SmallDisk {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.0).status();
    }
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// A 5 s coring run recording to `record` (about 3 KB a row: a few hundred KiB fill within 0.1 s).
fn run(record: &Path, summary: &Path) -> Output {
    let scenario = common::asset("rocky8_core_vertical.ron");
    let child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args(["run", s(&scenario), "--duration", "5", "--record"])
        .arg(record)
        .arg("--summary")
        .arg(summary)
        .env("XDG_RUNTIME_DIR", "/tmp")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("coresim starts");
    common::wait_limited(child, LIMIT, "a run onto a small disk")
}

/// The `.partial` holds the header and whole rows only (each with the header's column count, the last
/// ending in a newline); returns the data rows.
fn whole_rows(partial: &Path) -> usize {
    let text = std::fs::read_to_string(partial).expect("the .partial is kept");
    assert!(text.ends_with('\n'), "the last row is torn");
    let mut lines = text.lines();
    let columns = lines.next().expect("header").split(',').count();
    let rows: Vec<&str> = lines.collect();
    assert!(
        rows.iter().all(|r| r.split(',').count() == columns),
        "a torn row in {}",
        partial.display()
    );
    rows.len()
}

/// No `.NAME.tmp-PID` file in `dir`.
fn assert_no_temporary_files(dir: &Path) {
    let left: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp-"))
        .collect();
    assert!(
        left.is_empty(),
        "temporary files left in {}: {left:?}",
        dir.display()
    );
}

#[test]
fn a_full_disk_stops_the_physics_keeps_whole_rows_and_the_summary_elsewhere_says_so() {
    // The run exited 1 with no console report, no summary (though the summary's disk was healthy)
    // and a `.partial` whose last row was torn.
    let Some(disk) = SmallDisk::mount("rel_disk_full", "400k") else {
        return;
    };
    let healthy = common::scratch("rel_disk_full_summary");
    let (record, summary) = (disk.0.join("run.csv"), healthy.join("summary.json"));
    std::fs::write(&record, "an earlier run's record\n").unwrap();
    let out = run(&record, &summary);
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        stderr.contains(s(&record)) && stderr.contains("No space left on device"),
        "the error names the record and the full disk:\n{stderr}"
    );
    assert!(
        stdout.contains("RECORD STOPPED") && stdout.contains("ground reaction forces"),
        "the console report says what the run did and why it stopped:\n{stdout}"
    );
    let partial = disk.0.join("run.csv.partial");
    let rows = whole_rows(&partial);
    assert!(
        rows > 10,
        "rows were written before the disk filled ({rows})"
    );
    assert!(
        !record.exists(),
        "an earlier run's record must not sit beside this run's summary"
    );
    let json = common::json(&summary);
    let why = json["record_error"]
        .as_str()
        .expect("record_error in the summary");
    assert!(
        why.contains(&format!("keeps the {rows} whole rows")),
        "the summary counts the rows kept ({rows}): {why}"
    );
    let ticks = json["ticks"].as_u64().unwrap();
    assert!(
        ticks >= rows as u64 && ticks < 5000,
        "the physics stopped early, after the rows recorded ({ticks} ticks, {rows} rows)"
    );
    assert_no_temporary_files(&disk.0);
    assert_no_temporary_files(&healthy);
}

#[test]
fn a_full_disk_under_record_and_summary_leaves_no_temporary_file_and_still_reports() {
    let Some(disk) = SmallDisk::mount("rel_disk_full_both", "400k") else {
        return;
    };
    let (record, summary) = (disk.0.join("run.csv"), disk.0.join("summary.json"));
    let out = run(&record, &summary);
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        stderr.contains(s(&record)) && stderr.contains(s(&summary)),
        "both failures are named:\n{stderr}"
    );
    assert!(stdout.contains("RECORD STOPPED"), "{stdout}");
    whole_rows(&disk.0.join("run.csv.partial"));
    assert!(!summary.exists(), "no torn summary");
    assert_no_temporary_files(&disk.0);
}
