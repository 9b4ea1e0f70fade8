//! Files that appear whole or not at all: written under a temporary name in the target's own folder,
//! flushed to disk, then renamed over the target. A failed or abandoned write leaves the target as it
//! was (absent, or the previous complete file) and removes its temporary file.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// A temporary file that becomes `target` on [`AtomicFile::commit`]; dropped uncommitted, it is removed.
pub struct AtomicFile {
    target: PathBuf,
    temp: PathBuf,
    out: Option<BufWriter<File>>,
}

/// The temporary name for `target`: hidden, in the same folder (so the rename never crosses file
/// systems), unique to this process, and with the target's extension kept (tools such as ffmpeg choose
/// the format by extension).
pub fn temp_path(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map_or_else(|| "output".into(), |n| n.to_string_lossy().into_owned());
    let ext = target
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    target.with_file_name(format!(".{name}.tmp-{}{ext}", std::process::id()))
}

/// The links from `path` to the file it finally names: `path` first, then each link's target (up to
/// 40 links).
fn link_chain(path: &Path) -> Vec<PathBuf> {
    let mut chain = vec![path.to_path_buf()];
    while chain.len() <= 40 {
        let p = &chain[chain.len() - 1];
        let Ok(to) = std::fs::read_link(p) else {
            break;
        };
        let next = match p.parent() {
            Some(dir) if to.is_relative() => dir.join(to),
            _ => to,
        };
        chain.push(next);
    }
    chain
}

/// The file a write to `path` should replace: `path` itself, or, where `path` is a symbolic link, the
/// file it finally points to, so an output written through a link updates its target and keeps the
/// link.
pub fn through_links(path: &Path) -> PathBuf {
    link_chain(path).pop().unwrap_or_else(|| path.to_path_buf())
}

/// Is `path`, or a link on the way to its file, in `/proc` or `/dev/fd` (`/dev/stdout`,
/// `/proc/self/fd/1`)? Such a path names one of this process's open streams, not a file a run could
/// replace.
pub fn names_a_stream(path: &Path) -> bool {
    link_chain(path)
        .iter()
        .any(|p| p.starts_with("/proc") || p.starts_with("/dev/fd"))
}

/// Creates the parent folder of `path` if it has one.
pub fn create_parent(path: &Path) -> std::io::Result<()> {
    match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) => std::fs::create_dir_all(dir),
        None => Ok(()),
    }
}

impl AtomicFile {
    /// Opens a temporary file beside `target` (creating the folder); a link is written through.
    pub fn create(target: &Path) -> std::io::Result<Self> {
        let target = &through_links(target);
        create_parent(target)?;
        let temp = temp_path(target);
        let out = BufWriter::new(File::create(&temp)?);
        Ok(Self {
            target: target.to_path_buf(),
            temp,
            out: Some(out),
        })
    }

    /// Flushes, syncs and renames the temporary file over the target.
    pub fn commit(mut self) -> std::io::Result<()> {
        let Some(out) = self.out.take() else {
            return Ok(());
        };
        let done = out
            .into_inner()
            .map_err(|e| e.into_error())
            .and_then(|file| file.sync_all())
            .and_then(|()| std::fs::rename(&self.temp, &self.target));
        if done.is_err() {
            // A full disk fails the flush or the sync: the temporary file must not stay behind.
            let _ = std::fs::remove_file(&self.temp);
        }
        done
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.out {
            Some(out) => out.write(buf),
            None => Err(std::io::Error::other("write after commit")),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.out {
            Some(out) => out.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.out.take().is_some() {
            // Best effort: an abandoned temporary file is never worth a second error.
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}

/// Writes `path` atomically with `fill`; if `fill` or the commit fails, `path` is left as it was.
pub fn write_atomic(
    path: &Path,
    fill: impl FnOnce(&mut AtomicFile) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let mut file = AtomicFile::create(path)?;
    fill(&mut file)?;
    file.commit()
}

/// Writes `bytes` to `path` atomically.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    write_atomic(path, |f| f.write_all(bytes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temp_name_is_hidden_beside_the_target_and_keeps_the_extension() {
        let t = temp_path(Path::new("out/run/video.mp4"));
        assert_eq!(t.parent(), Some(Path::new("out/run")));
        let name = t.file_name().unwrap().to_string_lossy().into_owned();
        assert!(name.starts_with(".video.mp4.tmp-"), "{name}");
        assert!(name.ends_with(".mp4"), "{name}");
    }
}
