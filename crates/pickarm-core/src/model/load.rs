//! Finding a model by name or path and loading it, whatever its format.
use std::path::Path;

use super::builtin::{BUILTIN_NAMES, builtin_source};
use super::compile::load_model_str;
use super::error::ModelError;
use super::robot::Model;
use super::text_file::read_model_text;
use super::urdf::load::load_urdf_str;
use super::urdf::options::UrdfOptions;

/// Reads, checks and compiles a model file (TOML).
pub fn load_model_file(path: &Path) -> Result<Model, ModelError> {
    let file = path.display().to_string();
    let text = read_model_text(path)?;
    load_model_str(&text, &file)
}

/// A built-in model by name, else a model file by path (what `--model` takes): TOML, or
/// URDF when the file name ends in `.urdf` (`.xml`) or the text starts with `<`.
pub fn load_model(name_or_path: &str) -> Result<Model, ModelError> {
    load_model_with(name_or_path, &UrdfOptions::default()).map(|(m, _)| m)
}

/// The text of a model, found by [`resolve_model_source`]: a built-in, a TOML file or a
/// URDF file.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelSource {
    /// The file's text.
    pub text: String,
    /// The name errors give: the path as written, or `<builtin:NAME>`.
    pub file: String,
    /// The folder relative paths in the file are resolved against (None for built-ins).
    pub dir: Option<std::path::PathBuf>,
    /// Whether the text is URDF (else a TOML model file).
    pub urdf: bool,
}

/// The one resolver for "a built-in name or a path" that every loader uses (models,
/// mechanisms, studies, scenarios): a built-in model's text, else the file's text (at
/// most [`MAX_MODEL_FILE_BYTES`](super::MAX_MODEL_FILE_BYTES), UTF-8). A file is URDF
/// when its name ends in `.urdf` (or `.xml`) or its text starts with `<`.
pub fn resolve_model_source(name_or_path: &str) -> Result<ModelSource, ModelError> {
    if let Some(text) = builtin_source(name_or_path) {
        return Ok(ModelSource {
            text: text.to_string(),
            file: format!("<builtin:{name_or_path}>"),
            dir: None,
            urdf: false,
        });
    }
    let path = Path::new(name_or_path);
    if path.is_file() {
        let text = read_model_text(path)?;
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let urdf =
            matches!(ext.as_deref(), Some("urdf" | "xml")) || text.trim_start().starts_with('<');
        return Ok(ModelSource {
            text,
            file: name_or_path.to_string(),
            dir: path.parent().map(Path::to_path_buf),
            urdf,
        });
    }
    if std::fs::symlink_metadata(path).is_ok() {
        // A directory, a dangling link or a link loop: say what the OS says.
        let message = match std::fs::metadata(path) {
            Err(e) => e.to_string(),
            Ok(m) if m.is_dir() => "is a directory, not a model file".to_string(),
            Ok(_) => "not a regular file".to_string(),
        };
        return Err(ModelError::Io {
            file: name_or_path.to_string(),
            message,
        });
    }
    Err(ModelError::UnknownModel {
        name: name_or_path.to_string(),
        builtins: BUILTIN_NAMES.join(", "),
    })
}

/// `--tip` / `--base` given for a TOML model: an error.
pub(crate) fn check_toml_options(
    source: &ModelSource,
    options: &UrdfOptions,
) -> Result<(), ModelError> {
    if !source.urdf && (options.tip.is_some() || options.base.is_some()) {
        return Err(ModelError::Options {
            message: format!(
                "--tip and --base choose a chain in a URDF file; `{}` is a TOML model",
                source.file
            ),
        });
    }
    if !source.urdf && options.tool.is_some() {
        return Err(ModelError::Options {
            message: format!(
                "--tool adds a tool frame to a URDF arm; the model file `{}` sets its own in [robot] tool",
                source.file
            ),
        });
    }
    Ok(())
}

/// [`load_model`] with the URDF chain options (`--tip`, `--base`, `--package-path`);
/// returns the model and its load warnings. The options are errors for TOML models.
pub fn load_model_with(
    name_or_path: &str,
    options: &UrdfOptions,
) -> Result<(Model, Vec<String>), ModelError> {
    let source = resolve_model_source(name_or_path)?;
    check_toml_options(&source, options)?;
    if source.urdf {
        return load_urdf_str(&source.text, &source.file, source.dir.as_deref(), options);
    }
    Ok((load_model_str(&source.text, &source.file)?, Vec::new()))
}
