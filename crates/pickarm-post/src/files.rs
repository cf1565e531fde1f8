//! Output files: written atomically (a temporary file in the same folder, then a
//! rename), output folders created; nothing of the user's is ever deleted.
//!
//! The temporary file is `.NAME.tmp-PID-N` next to `NAME`. A run killed between creating
//! and renaming it leaves it behind; the next write into that folder removes such files
//! of processes that no longer run (Linux: no `/proc/PID`). Every error names the file
//! being written, with what the operating system said ("No space left on device").
use std::io::Write;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::error::{PostError, Result};

/// Distinguishes the temporary files of concurrent writes in one process.
static WRITES: AtomicU64 = AtomicU64::new(0);

/// Writes `bytes` to `path` atomically, creating the parent folder if needed. A reader
/// sees either the old file or the complete new one.
///
/// An existing `path` must be a regular file, or a symbolic link to one (the file it
/// points to is replaced and the link kept). A device (`/dev/full`, `/dev/null`), a FIFO
/// or a folder there is refused: renaming over it would replace it.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let resolved;
    let path = match std::fs::symlink_metadata(path) {
        Err(_) => path,
        Ok(meta) if meta.file_type().is_symlink() => {
            resolved = std::fs::canonicalize(path).map_err(|e| {
                PostError::io(path, format!("cannot write through the symbolic link: {e}"))
            })?;
            resolved.as_path()
        }
        Ok(_) => path,
    };
    if let Ok(meta) = std::fs::metadata(path) {
        if !meta.is_file() {
            return Err(PostError::io(
                path,
                "cannot write: not a regular file (a folder, device or FIFO is never replaced)",
            ));
        }
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    std::fs::create_dir_all(dir)
        .map_err(|e| PostError::io(dir, format!("cannot create folder: {e}")))?;
    remove_stale_temporaries(dir);
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let n = WRITES.fetch_add(1, Ordering::Relaxed);
    let tmp = dir.join(format!(".{name}.tmp-{}-{n}", std::process::id()));
    let result = (|| -> Result<()> {
        let mut f = std::fs::File::create(&tmp).map_err(|e| {
            PostError::io(
                path,
                format!("cannot write (creating {}): {e}", tmp.display()),
            )
        })?;
        f.write_all(bytes)
            .map_err(|e| PostError::io(path, format!("cannot write: {e}")))?;
        f.sync_all()
            .map_err(|e| PostError::io(path, format!("cannot write: {e}")))?;
        std::fs::rename(&tmp, path)
            .map_err(|e| PostError::io(path, format!("cannot write: {e}")))?;
        Ok(())
    })();
    if result.is_err() {
        // Only our own temporary file, never the user's.
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// The process id of a temporary file name `.NAME.tmp-PID` or `.NAME.tmp-PID-N`.
fn temporary_owner(file_name: &str) -> Option<u32> {
    if !file_name.starts_with('.') {
        return None;
    }
    let (_, tail) = file_name.rsplit_once(".tmp-")?;
    let pid = tail.split_once('-').map_or(tail, |(p, n)| {
        if n.bytes().all(|b| b.is_ascii_digit()) && !n.is_empty() {
            p
        } else {
            ""
        }
    });
    if pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    pid.parse().ok()
}

/// Removes the temporary files of dead processes from `dir` (best effort; only where
/// `/proc` tells which processes run).
fn remove_stale_temporaries(dir: &Path) {
    let proc = Path::new("/proc");
    if !proc.join("self").exists() {
        return;
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let me = std::process::id();
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(temporary_owner) else {
            continue;
        };
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        if pid != me && is_file && !proc.join(pid.to_string()).exists() {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temporary_names_and_their_owners() {
        assert_eq!(temporary_owner(".results.csv.tmp-123"), Some(123));
        assert_eq!(temporary_owner(".results.csv.tmp-123-4"), Some(123));
        assert_eq!(temporary_owner("results.csv.tmp-123"), None);
        assert_eq!(temporary_owner(".results.csv.tmp-12a"), None);
        assert_eq!(temporary_owner(".results.csv.tmp-123-x"), None);
        assert_eq!(temporary_owner(".notes.txt"), None);
    }

    #[test]
    fn stale_temporaries_of_dead_processes_are_removed() {
        let dir = std::env::temp_dir().join(format!("pickarm-files-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        // A pid that does not run (beyond the kernel's maximum) and one that does (ours).
        let dead = dir.join(".results.csv.tmp-4194999999");
        let alive = dir.join(format!(".report.md.tmp-{}", std::process::id()));
        let user = dir.join(".keep.tmp-x");
        for f in [&dead, &alive, &user] {
            std::fs::write(f, b"partial").unwrap();
        }
        write_atomic(&dir.join("results.csv"), b"t\n").unwrap();
        assert!(!dead.exists());
        assert!(alive.exists() && user.exists());
        assert_eq!(std::fs::read(dir.join("results.csv")).unwrap(), b"t\n");
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.starts_with(".results.csv.tmp-"))
            .collect();
        assert!(left.is_empty(), "{left:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
