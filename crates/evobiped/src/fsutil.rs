//! Output files are written atomically: into a temporary file in the same directory, flushed,
//! then renamed over the target, so a failed or killed run never leaves a partial file.
//!
//! What is at the path is respected: a symbolic link is followed and its target written (the
//! link stays), a FIFO or device (`/dev/stdout`, `/dev/full`) is written directly, never
//! replaced, a folder or a read-only file is an error.

use anyhow::{bail, Context, Result};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Follow symbolic links from `path` to the file they name (which may not exist yet).
fn resolve_links(path: &Path) -> Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = std::fs::read_link(&p)
                    .with_context(|| format!("{}: cannot read the link", path.display()))?;
                p = match p.parent() {
                    Some(dir) if target.is_relative() => dir.join(target),
                    _ => target,
                };
            }
            _ => return Ok(p),
        }
    }
    bail!("{}: too many levels of symbolic links", path.display())
}

/// Check, before any long work, that [`write_atomic`] can write `path` (named `what` in
/// errors, e.g. `--out`): not a folder, not a read-only file, in an existing folder.
pub fn check_writable(path: &Path, what: &str) -> Result<()> {
    let target = resolve_links(path)?;
    let shown = format!("{what} {}", path.display());
    if let Ok(m) = std::fs::metadata(&target) {
        if m.is_dir() {
            bail!("{shown}: is a folder, not a file");
        }
        if m.is_file() && m.permissions().readonly() {
            bail!("{shown}: the file is read-only; refusing to replace it");
        }
        return Ok(());
    }
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    match std::fs::metadata(dir) {
        Ok(m) if m.is_dir() => Ok(()),
        Ok(_) => bail!("{shown}: {} is not a folder", dir.display()),
        Err(e) => bail!("{shown}: folder {}: {e}", dir.display()),
    }
}

/// Write `bytes` to `path` atomically (temp file + fsync + rename); through a symbolic link to
/// its target; directly into a FIFO or device. A folder or a read-only file at `path` is an
/// error naming it.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let target = resolve_links(path)?;
    let via = if target == path {
        String::new()
    } else {
        format!(" (link to {})", target.display())
    };
    if let Ok(m) = std::fs::metadata(&target) {
        if m.is_dir() {
            bail!("{}{via}: is a folder, not a file", path.display());
        }
        if !m.is_file() {
            // A FIFO, a terminal, a device: write into it, as a shell redirection would.
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .open(&target)
                .with_context(|| format!("{}{via}: cannot open for writing", path.display()))?;
            return f
                .write_all(bytes)
                .and_then(|()| f.flush())
                .with_context(|| format!("{}{via}: cannot write", path.display()));
        }
        if m.permissions().readonly() {
            bail!(
                "{}{via}: the file is read-only; refusing to replace it (make it writable or remove it)",
                path.display()
            );
        }
    }
    let path = target.as_path();
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .with_context(|| format!("{}: not a file name", path.display()))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(e).with_context(|| format!("{}: cannot write", path.display()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_whole_file_and_leaves_no_temp() {
        let dir = std::env::temp_dir().join(format!("evobiped-fsutil-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let target = dir.join("out.txt");
        write_atomic(&target, b"hello").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"hello");
        let leftovers: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
            .collect();
        assert!(leftovers.is_empty());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn missing_directory_is_an_error_naming_the_file() {
        let target = Path::new("/nonexistent-dir-evobiped/x.xml");
        let err = write_atomic(target, b"x").unwrap_err();
        assert!(format!("{err}").contains("/nonexistent-dir-evobiped/x.xml"));
    }
}
