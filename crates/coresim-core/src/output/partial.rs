//! A file streamed while a run goes on: written as `NAME.partial` and renamed to `NAME` only when it is
//! complete. A run killed outright (SIGKILL, power loss) leaves `NAME.partial`, never a `NAME` that
//! looks finished; the final name always holds whole rows.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// `NAME.partial` beside `target`.
pub fn partial_path(target: &Path) -> PathBuf {
    let mut name = target.file_name().unwrap_or_default().to_os_string();
    name.push(".partial");
    target.with_file_name(name)
}

/// A stream to `NAME.partial` that [`PartialFile::finish`] renames to `NAME`.
pub struct PartialFile {
    target: PathBuf,
    partial: PathBuf,
    out: BufWriter<File>,
}

impl PartialFile {
    /// Creates (or truncates) `NAME.partial`, creating the folder; where `NAME` is a link, the stream
    /// goes beside its target and replaces the target.
    pub fn create(target: &Path) -> std::io::Result<Self> {
        let target = &super::atomic::through_links(target);
        super::atomic::create_parent(target)?;
        let partial = partial_path(target);
        let out = BufWriter::new(File::create(&partial)?);
        Ok(Self {
            target: target.to_path_buf(),
            partial,
            out,
        })
    }

    /// The final name.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Flushes, syncs and renames `NAME.partial` to `NAME`.
    pub fn finish(self) -> std::io::Result<()> {
        let file = self.out.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&self.partial, &self.target)
    }
}

impl Write for PartialFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.out.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.out.flush()
    }
}

/// Seeking within the stream (MCAP's writer patches its header): flushes the buffer first.
impl std::io::Seek for PartialFile {
    fn seek(&mut self, pos: std::io::SeekFrom) -> std::io::Result<u64> {
        self.out.seek(pos)
    }
}
