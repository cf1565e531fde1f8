//! Output files: written atomically (a temporary file in the same folder, then a
//! rename), output folders created; nothing of the user's is ever deleted or written
//! through.
//!
//! The temporary file is `.NAME.RANDOM.tmp` next to `NAME`, created with `create_new`
//! (`O_CREAT | O_EXCL`: it fails on anything already there, a planted symbolic link
//! included, and never follows one), under a fresh unpredictable name. Only that file is
//! ever removed (when the write fails); a run killed between creating and renaming it
//! leaves it behind, hidden, never half-written under `NAME`. Every error names the
//! file being written, with what the operating system said ("No space left on device").
use std::io::Write;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::error::{PostError, Result};

/// Distinguishes the temporary files of concurrent writes in one process.
static WRITES: AtomicU64 = AtomicU64::new(0);

/// Tries of a fresh temporary name when one is taken (by another writer, or planted).
const NAME_TRIES: usize = 16;

/// Writes `bytes` to `path` atomically, creating the parent folder if needed. A reader
/// sees either the old file or the complete new one.
///
/// An existing `path` must be a regular file: a symbolic link there is refused (an
/// output folder is never written through a link), and so are a device (`/dev/full`),
/// a FIFO or a folder (renaming over them would replace them).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    if let Ok(meta) = std::fs::symlink_metadata(path) {
        if meta.file_type().is_symlink() {
            return Err(PostError::io(
                path,
                "cannot write: it is a symbolic link (pickarm never writes through a link in an \
                 output folder; remove it or choose another folder)",
            ));
        }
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
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let (tmp, mut f) = create_temporary(dir, &name).map_err(|e| {
        PostError::io(
            path,
            format!(
                "cannot write (creating a temporary file in {}): {e}",
                dir.display()
            ),
        )
    })?;
    let result = (|| -> Result<()> {
        f.write_all(bytes)
            .map_err(|e| PostError::io(path, format!("cannot write: {e}")))?;
        f.sync_all()
            .map_err(|e| PostError::io(path, format!("cannot write: {e}")))?;
        drop(f);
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

/// A new file `.NAME.RANDOM.tmp` in `dir`, created exclusively (never an existing file
/// or link), under a name no other process can guess.
fn create_temporary(
    dir: &Path,
    name: &str,
) -> std::io::Result<(std::path::PathBuf, std::fs::File)> {
    let mut last = None;
    for _ in 0..NAME_TRIES {
        let tmp = dir.join(format!(".{name}.{:016x}.tmp", unpredictable()));
        match std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)
        {
            Ok(f) => return Ok((tmp, f)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.unwrap_or_else(|| std::io::Error::other("no free temporary name")))
}

/// 64 bits no other process can predict: the clock's nanoseconds, the process id, a
/// per-process counter and the address of a stack variable, mixed by SplitMix64 (not
/// for cryptography; the exclusive create is what makes the write safe).
fn unpredictable() -> u64 {
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as u64);
    let local = 0u8;
    let seed = now
        ^ (u64::from(std::process::id()) << 32)
        ^ WRITES.fetch_add(1, Ordering::Relaxed).rotate_left(17)
        ^ (&local as *const u8 as u64);
    pickarm_core::rng::SplitMix64::new(seed).next_u64()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder(tag: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("pickarm-files-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// Nothing of the user's is deleted (a file named like an old temporary survives),
    /// the write leaves no temporary behind, and two writes use different names.
    #[test]
    fn writes_leave_the_users_files_and_no_temporaries() {
        let dir = folder("keep");
        let user = dir.join(".notes.tmp-4194000");
        std::fs::write(&user, b"mine").unwrap();
        write_atomic(&dir.join("results.csv"), b"t\n").unwrap();
        write_atomic(&dir.join("results.csv"), b"t2\n").unwrap();
        assert_eq!(std::fs::read(&user).unwrap(), b"mine");
        assert_eq!(std::fs::read(dir.join("results.csv")).unwrap(), b"t2\n");
        let names: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names.len(), 2, "{names:?}");
        assert_ne!(unpredictable(), unpredictable());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A symbolic link planted where the output goes is refused; the file it points to
    /// is untouched.
    #[cfg(unix)]
    #[test]
    fn a_link_in_the_output_folder_is_never_written_through() {
        let dir = folder("link");
        let target = dir.join("precious.txt");
        std::fs::write(&target, b"keep").unwrap();
        std::os::unix::fs::symlink(&target, dir.join("results.csv")).unwrap();
        let e = write_atomic(&dir.join("results.csv"), b"x")
            .unwrap_err()
            .to_string();
        assert!(e.contains("symbolic link"), "{e}");
        assert_eq!(std::fs::read(&target).unwrap(), b"keep");
        assert!(
            std::fs::symlink_metadata(dir.join("results.csv"))
                .unwrap()
                .file_type()
                .is_symlink()
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
