//! Reading a text input file (model, zone, study or scenario) within the size limit.
use std::path::Path;

use super::error::{ModelError, SourcePos};

/// Largest model, zone, study or scenario file read (bytes):
/// [`limits::MAX_FILE_BYTES`](crate::limits::MAX_FILE_BYTES).
pub const MAX_MODEL_FILE_BYTES: u64 = crate::limits::MAX_FILE_BYTES;

/// Reads a text file of at most [`MAX_MODEL_FILE_BYTES`]: a larger file (or a device that
/// never ends) and a file that is not UTF-8 are errors naming the file (and the line and
/// column of the first bad byte).
pub fn read_model_text(path: &Path) -> Result<String, ModelError> {
    use std::io::Read;
    let file = path.display().to_string();
    let io = |e: std::io::Error| ModelError::Io {
        file: file.clone(),
        message: e.to_string(),
    };
    // A FIFO, a device or a directory is refused before it is opened: opening a FIFO
    // blocks until something writes to it, and a device never ends.
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(ModelError::Io {
            file,
            message: "not a regular file".into(),
        });
    }
    let f = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    f.take(MAX_MODEL_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_MODEL_FILE_BYTES {
        return Err(ModelError::Io {
            file,
            message: format!("larger than the {MAX_MODEL_FILE_BYTES}-byte limit for model files"),
        });
    }
    String::from_utf8(bytes).map_err(|e| {
        let good = e.utf8_error().valid_up_to();
        let prefix = String::from_utf8_lossy(&e.as_bytes()[..good]).into_owned();
        ModelError::Invalid {
            file: file.clone(),
            pos: SourcePos::from_offset(&prefix, good),
            message: "not UTF-8 text".into(),
        }
    })
}
