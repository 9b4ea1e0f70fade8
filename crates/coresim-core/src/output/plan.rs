//! The output paths of one command, checked together before any work starts: no output is an input or
//! another output, every output folder is writable, a frames folder is empty unless `--overwrite`, and
//! the partial files and frames an earlier run left are removed. The earlier run's files stay until
//! this run replaces them as it ends (`cli::run` removes any it could not replace), so an older
//! summary never sits beside a newer record and a killed run leaves the last good outputs.

use std::path::{Path, PathBuf};

use super::atomic::{names_a_stream, through_links};
use super::partial::partial_path;

/// Why a command's outputs were refused. Each names the argument and the path.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("{flag} {path}: is also {other}; choose another path")]
    Same {
        flag: String,
        path: String,
        other: String,
    },
    #[error(
        "{flag} {path}: the folder is not empty ({count} entries, e.g. {example}); empty it, choose \
         another, or pass --overwrite to replace its frames"
    )]
    NotEmpty {
        flag: String,
        path: String,
        count: usize,
        example: String,
    },
    #[error("{flag} {path}: exists and is not a regular file; leave {flag} out to write nothing")]
    NotAFile { flag: String, path: String },
    #[error(
        "{flag} {path}: a link to one of this process's streams, not a file; name a file (or redirect \
         the shell's output)"
    )]
    Stream { flag: String, path: String },
    #[error("{flag} {path}: ends in a slash, which names a folder; give a file name")]
    FolderName { flag: String, path: String },
    #[error("{flag} {path}: is a file, not a folder")]
    NotAFolder { flag: String, path: String },
    #[error("{flag} {path}: cannot write there ({reason})")]
    NotWritable {
        flag: String,
        path: String,
        reason: String,
    },
    #[error("{flag} {path}: cannot remove the earlier run's file ({reason})")]
    Stale {
        flag: String,
        path: String,
        reason: String,
    },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Role {
    Input,
    File,
    Folder { overwrite: bool },
}

#[derive(Clone, Debug)]
struct Entry {
    flag: String,
    path: PathBuf,
    role: Role,
}

/// A command's inputs and outputs.
#[derive(Clone, Debug, Default)]
pub struct OutputPlan {
    entries: Vec<Entry>,
}

/// What the file system calls `path`, as far as it exists: each existing prefix canonical, the rest
/// (not yet created) resolved component by component, so `out/../out/a.csv`, `./out/a.csv`,
/// `new/../a.csv` and a symlinked folder compare equal.
fn identity(path: &Path) -> PathBuf {
    let absolute = std::env::current_dir()
        .map(|d| d.join(path))
        .unwrap_or_else(|_| path.to_path_buf());
    if let Ok(p) = absolute.canonicalize() {
        return p;
    }
    let mut known = PathBuf::new();
    for part in absolute.components() {
        match part {
            std::path::Component::ParentDir => {
                known.pop();
            }
            std::path::Component::CurDir => {}
            other => {
                known.push(other);
                if let Ok(p) = known.canonicalize() {
                    known = p;
                }
            }
        }
    }
    known
}

fn display(p: &Path) -> String {
    p.display().to_string()
}

/// Is `name` one of the frames `coresim run --frames` writes (`frame_00012.png`)?
fn is_frame(name: &str) -> bool {
    name.strip_prefix("frame_")
        .and_then(|n| n.strip_suffix(".png"))
        .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
}

/// Creates and removes a probe file named as the atomic writer's temporary file, so a folder that
/// refuses new files is found before the run, not after it.
fn probe(flag: &str, shown: &Path, dir: &Path, target: &Path) -> Result<(), OutputError> {
    let fail = |e: std::io::Error| OutputError::NotWritable {
        flag: flag.to_string(),
        path: display(shown),
        reason: e.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(fail)?;
    let probe = super::atomic::temp_path(target);
    std::fs::File::create(&probe).map_err(fail)?;
    std::fs::remove_file(&probe).map_err(fail)
}

impl OutputPlan {
    pub fn new() -> Self {
        Self::default()
    }

    /// A file the command reads; `what` names it in errors (e.g. "the scenario"); `None` adds nothing.
    pub fn input(mut self, what: &str, path: Option<&Path>) -> Self {
        if let Some(path) = path {
            self.entries.push(Entry {
                flag: what.to_string(),
                path: path.to_path_buf(),
                role: Role::Input,
            });
        }
        self
    }

    /// A file the command writes, named by its argument (e.g. `--record`); `None` adds nothing.
    pub fn file(mut self, flag: &str, path: Option<&Path>) -> Self {
        if let Some(path) = path {
            self.entries.push(Entry {
                flag: flag.to_string(),
                path: path.to_path_buf(),
                role: Role::File,
            });
        }
        self
    }

    /// A folder the command fills with numbered frames; it must be empty unless `overwrite`.
    pub fn frames(mut self, flag: &str, path: Option<&Path>, overwrite: bool) -> Self {
        if let Some(path) = path {
            self.entries.push(Entry {
                flag: flag.to_string(),
                path: path.to_path_buf(),
                role: Role::Folder { overwrite },
            });
        }
        self
    }

    fn outputs(&self) -> impl Iterator<Item = &Entry> {
        self.entries.iter().filter(|e| e.role != Role::Input)
    }

    /// Checks every output (creating missing folders) without removing anything.
    pub fn check(&self) -> Result<(), OutputError> {
        let ids: Vec<PathBuf> = self.entries.iter().map(|e| identity(&e.path)).collect();
        for (i, e) in self.entries.iter().enumerate() {
            if e.role == Role::Input {
                continue;
            }
            if let Some(j) = (0..self.entries.len()).find(|&j| j != i && ids[j] == ids[i]) {
                let o = &self.entries[j];
                if j < i || o.role == Role::Input {
                    return Err(OutputError::Same {
                        flag: e.flag.clone(),
                        path: display(&e.path),
                        other: match o.role {
                            Role::Input => format!("{} (an input)", o.flag),
                            _ => format!("the output of {}", o.flag),
                        },
                    });
                }
            }
        }
        for e in self.outputs() {
            match e.role {
                Role::File => self.check_file(e)?,
                Role::Folder { overwrite } => self.check_folder(e, overwrite)?,
                Role::Input => {}
            }
        }
        Ok(())
    }

    fn check_file(&self, e: &Entry) -> Result<(), OutputError> {
        if e.path.as_os_str().as_encoded_bytes().ends_with(b"/") {
            return Err(OutputError::FolderName {
                flag: e.flag.clone(),
                path: display(&e.path),
            });
        }
        if names_a_stream(&e.path) {
            return Err(OutputError::Stream {
                flag: e.flag.clone(),
                path: display(&e.path),
            });
        }
        let target = through_links(&e.path);
        for p in [target.clone(), partial_path(&target)] {
            if let Ok(meta) = std::fs::metadata(&p)
                && !meta.is_file()
            {
                return Err(OutputError::NotAFile {
                    flag: e.flag.clone(),
                    path: display(&p),
                });
            }
        }
        let dir = match target.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        probe(&e.flag, &e.path, &dir, &target)
    }

    fn check_folder(&self, e: &Entry, overwrite: bool) -> Result<(), OutputError> {
        if e.path.exists() && !e.path.is_dir() {
            return Err(OutputError::NotAFolder {
                flag: e.flag.clone(),
                path: display(&e.path),
            });
        }
        if e.path.is_dir() && !overwrite {
            let names = self.folder_entries(e)?;
            if let Some(example) = names.first() {
                return Err(OutputError::NotEmpty {
                    flag: e.flag.clone(),
                    path: display(&e.path),
                    count: names.len(),
                    example: example.clone(),
                });
            }
        }
        probe(&e.flag, &e.path, &e.path, &e.path.join("frame.png"))
    }

    fn folder_entries(&self, e: &Entry) -> Result<Vec<String>, OutputError> {
        let fail = |err: std::io::Error| OutputError::NotWritable {
            flag: e.flag.clone(),
            path: display(&e.path),
            reason: err.to_string(),
        };
        let mut names = Vec::new();
        for entry in std::fs::read_dir(&e.path).map_err(fail)? {
            names.push(
                entry
                    .map_err(fail)?
                    .file_name()
                    .to_string_lossy()
                    .into_owned(),
            );
        }
        names.sort();
        Ok(names)
    }

    /// Removes what an earlier run left at the output paths that this run would not replace whole: each
    /// output file's `.partial`, and the frames in an overwritten frames folder (other files there are
    /// kept). The output files themselves stay until the run replaces them when it ends, so a run
    /// killed outright leaves the last good ones. Call after [`check`].
    ///
    /// [`check`]: OutputPlan::check
    pub fn clear_stale(&self) -> Result<(), OutputError> {
        for e in self.outputs() {
            let stale: Vec<PathBuf> = match e.role {
                Role::File => vec![partial_path(&through_links(&e.path))],
                Role::Folder { .. } if e.path.is_dir() => self
                    .folder_entries(e)?
                    .into_iter()
                    .filter(|n| is_frame(n))
                    .map(|n| e.path.join(n))
                    .collect(),
                _ => Vec::new(),
            };
            for p in stale {
                match std::fs::remove_file(&p) {
                    Ok(()) => {}
                    Err(err) if err.kind() == std::io::ErrorKind::NotFound => {}
                    Err(err) => {
                        return Err(OutputError::Stale {
                            flag: e.flag.clone(),
                            path: display(&p),
                            reason: err.to_string(),
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// [`check`](OutputPlan::check), then [`clear_stale`](OutputPlan::clear_stale).
    pub fn prepare(&self) -> Result<(), OutputError> {
        self.check()?;
        self.clear_stale()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_names_are_recognised_and_nothing_else() {
        assert!(is_frame("frame_00000.png"));
        assert!(is_frame("frame_123456.png"));
        assert!(!is_frame("frame_.png"));
        assert!(!is_frame("frame_0001.jpg"));
        assert!(!is_frame("notes.txt"));
    }
}
