//! A file streamed while a run goes on: written as `NAME.partial` and renamed to `NAME` only when it is
//! complete. A run killed outright (SIGKILL, power loss) leaves `NAME.partial`, never a `NAME` that
//! looks finished; the final name always holds whole rows.

use std::fs::File;
use std::io::{BufRead, BufWriter, Write};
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

    /// After a failed write (a full disk): drops what is still buffered and cuts `NAME.partial` after
    /// its last newline, so it holds whole rows only; returns the rows it keeps (the header counts
    /// as one). Shortening a file needs no free space.
    pub fn keep_whole_rows(self) -> std::io::Result<u64> {
        let (file, _unwritten) = self.out.into_parts();
        drop(file);
        let mut file = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .open(&self.partial)?;
        let (keep, rows) = whole_rows(&mut file)?;
        file.set_len(keep)?;
        Ok(rows)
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

/// The length of `file` up to and including its last newline, and the number of newlines.
fn whole_rows(file: &mut File) -> std::io::Result<(u64, u64)> {
    let mut reader = std::io::BufReader::with_capacity(1 << 16, file);
    let (mut at, mut keep, mut rows) = (0u64, 0u64, 0u64);
    loop {
        let chunk = reader.fill_buf()?;
        if chunk.is_empty() {
            return Ok((keep, rows));
        }
        let n = chunk.len();
        for (i, _) in chunk.iter().enumerate().filter(|(_, b)| **b == b'\n') {
            keep = at + i as u64 + 1;
            rows += 1;
        }
        at += n as u64;
        reader.consume(n);
    }
}

/// Seeking within the stream (MCAP's writer patches its header): flushes the buffer first.
impl std::io::Seek for PartialFile {
    fn seek(&mut self, pos: std::io::SeekFrom) -> std::io::Result<u64> {
        self.out.seek(pos)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_torn_last_row_is_cut_and_whole_rows_kept() {
        let dir = std::env::temp_dir().join(format!("coresim-partial-{}", std::process::id()));
        let target = dir.join("r.csv");
        let mut f = PartialFile::create(&target).unwrap();
        f.write_all(b"h\n1,2\n3,4\n").unwrap();
        f.flush().unwrap();
        // A write cut short by a full disk: part of a row reached the file, the rest is buffered.
        f.out.get_mut().write_all(b"5,").unwrap();
        f.write_all(b"6\n7,8").unwrap();
        assert_eq!(f.keep_whole_rows().unwrap(), 3);
        let kept = std::fs::read(partial_path(&target)).unwrap();
        assert_eq!(kept, b"h\n1,2\n3,4\n");
        assert!(
            !target.exists(),
            "an incomplete record keeps the .partial name"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
