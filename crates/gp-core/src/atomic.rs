//! Atomic file writes: the one writer of every output file of the project (checkpoints here;
//! `evobiped`'s outputs through its `fsutil`). The bytes go into a temporary file
//! `.{name}.{pid}.tmp` in the target's folder, which is synced and then renamed over the
//! target, so a failed or killed writer never leaves a partial file under the real name.
//!
//! What is at the path is respected: a symbolic link is followed and its target written (the
//! link stays), a FIFO or device (`/dev/stdout`, `/dev/full`) is written directly, never
//! replaced; a folder or a read-only file is an error.

use std::io::Write;
use std::path::{Path, PathBuf};

/// Why [`write_atomic`] failed; the message names the path (and the link's target).
#[derive(Debug, thiserror::Error)]
#[error("{}{}: {kind}", path.display(), via.as_ref().map(|t| format!(" (link to {})", t.display())).unwrap_or_default())]
pub struct WriteError {
    /// The path given.
    pub path: PathBuf,
    /// The file written instead, when `path` is a symbolic link.
    pub via: Option<PathBuf>,
    /// What went wrong.
    pub kind: WriteErrorKind,
}

/// The kinds of [`WriteError`].
#[derive(Debug, thiserror::Error)]
pub enum WriteErrorKind {
    /// A folder is at the path.
    #[error("is a folder, not a file")]
    Folder,
    /// A read-only file is at the path.
    #[error("the file is read-only; refusing to replace it (make it writable or remove it)")]
    ReadOnly,
    /// A chain of more than 40 links.
    #[error("too many levels of symbolic links")]
    Links,
    /// The path names no file (`/`, `..`).
    #[error("not a file name")]
    NoFileName,
    /// The operating system refused.
    #[error("cannot write: {0}")]
    Io(#[from] std::io::Error),
}

/// Follow symbolic links from `path` to the file they name (which may not exist yet).
pub fn resolve_links(path: &Path) -> Result<PathBuf, WriteErrorKind> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = std::fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if target.is_relative() => dir.join(target),
                    _ => target,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(WriteErrorKind::Links)
}

/// The temporary file [`write_atomic`] writes `target` through, for this process.
pub fn temp_path(target: &Path) -> Option<PathBuf> {
    let name = target.file_name()?.to_string_lossy();
    Some(target.with_file_name(format!(".{name}.{}.tmp", std::process::id())))
}

/// Write `bytes` to `path` atomically (temp file + fsync + rename); through a symbolic link to
/// its target (the link stays); directly into a FIFO or device. A folder or a read-only file
/// at `path` is an error naming it.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let target = resolve_links(path).map_err(|kind| WriteError {
        path: path.to_path_buf(),
        via: None,
        kind,
    })?;
    let fail = |kind: WriteErrorKind| WriteError {
        path: path.to_path_buf(),
        via: (target != path).then(|| target.clone()),
        kind,
    };
    if let Ok(m) = std::fs::metadata(&target) {
        if m.is_dir() {
            return Err(fail(WriteErrorKind::Folder));
        }
        if !m.is_file() {
            // A FIFO, a terminal, a device: write into it, as a shell redirection would.
            let direct = || -> std::io::Result<()> {
                let mut f = std::fs::OpenOptions::new().write(true).open(&target)?;
                f.write_all(bytes)?;
                f.flush()
            };
            return direct().map_err(|e| fail(e.into()));
        }
        if m.permissions().readonly() {
            return Err(fail(WriteErrorKind::ReadOnly));
        }
    }
    let tmp = temp_path(&target).ok_or_else(|| fail(WriteErrorKind::NoFileName))?;
    let write = || -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, &target)
    };
    write().map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        fail(e.into())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("gp-core-atomic-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn writes_whole_file_and_leaves_no_temp() {
        let dir = scratch("whole");
        let target = dir.join("out.txt");
        write_atomic(&target, b"hello").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"hello");
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .map(|e| e.file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("out.txt")]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn a_link_is_followed_and_kept() {
        let dir = scratch("link");
        let target = dir.join("real.bin");
        std::fs::write(&target, b"old").unwrap();
        let link = dir.join("link.bin");
        std::os::unix::fs::symlink("real.bin", &link).unwrap();
        write_atomic(&link, b"new").unwrap();
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read(&target).unwrap(), b"new");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn errors_name_the_path() {
        let err = write_atomic(Path::new("/nonexistent-dir-gp-core/x.bin"), b"x").unwrap_err();
        assert!(
            err.to_string().contains("/nonexistent-dir-gp-core/x.bin"),
            "{err}"
        );
        let dir = scratch("folder");
        let err = write_atomic(&dir, b"x").unwrap_err();
        assert!(matches!(err.kind, WriteErrorKind::Folder), "{err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
