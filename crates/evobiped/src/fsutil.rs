//! Output files: written atomically by gp-core's one writer ([`gp_core::atomic`]: a temporary
//! file in the same folder, synced, renamed over the target; a symbolic link followed and its
//! target written, a FIFO or device written directly, a folder or read-only file an error),
//! and [`check_writable`], which checks an output before the work that produces it.

use anyhow::{bail, Result};
use gp_core::atomic::resolve_links;
use std::path::Path;

/// Check, before any long work, that [`write_atomic`] can write `path` (named `what` in
/// errors, e.g. `--out`): not a folder, not a read-only file, in an existing folder.
pub fn check_writable(path: &Path, what: &str) -> Result<()> {
    let target = resolve_links(path).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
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

/// Write `bytes` to `path` atomically ([`gp_core::atomic::write_atomic`]); the error names
/// the path.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    Ok(gp_core::atomic::write_atomic(path, bytes)?)
}
