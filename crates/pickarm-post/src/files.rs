//! Output files: written atomically (a temporary file in the same folder, then a
//! rename), output folders created; nothing is ever deleted.
use std::io::Write;
use std::path::Path;

use crate::error::{PostError, Result};

/// Writes `bytes` to `path` atomically, creating the parent folder if needed. A reader
/// sees either the old file or the complete new one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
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
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let result = (|| -> Result<()> {
        let mut f = std::fs::File::create(&tmp)
            .map_err(|e| PostError::io(&tmp, format!("cannot create: {e}")))?;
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
