//! Where a model came from: what `simulate`, `info` and `traj` reload it (or its
//! mechanism) from, and what a pickled `Model` is rebuilt from.
use pickarm_core::mbd::Mechanism;
use pickarm_core::model::{ModelError, UrdfOptions};
use pyo3::prelude::*;
use pyo3::types::{PyTuple, PyType};

/// Where a model came from: what `simulate` and `info` reload its mechanism from.
#[derive(Debug, Clone)]
pub enum Source {
    /// A built-in name or a file path, with the URDF chain options.
    Named {
        /// The name or path as given.
        name: String,
        /// `tip`, `base`, `package_path`.
        options: UrdfOptions,
    },
    /// Model-file text (`Model.from_toml`).
    Text {
        /// The TOML text.
        text: String,
        /// The name errors give.
        file: String,
    },
}

impl Source {
    /// The model's mechanism (its `[mechanism]`, or generated from the chain).
    pub fn mechanism(&self) -> Result<Mechanism, ModelError> {
        match self {
            Source::Named { name, options } => {
                pickarm_core::mbd::load_mechanism_with(name, options)
            }
            Source::Text { text, file } => pickarm_core::mbd::load_mechanism_str(text, file),
        }
    }

    /// `__reduce__`'s answer for a model of class `class` loaded from here: the class and
    /// the name or path (reloaded where unpickled), or `from_toml` and the TOML text.
    pub fn pickle<'py>(&self, class: Bound<'py, PyType>) -> PyResult<Bound<'py, PyTuple>> {
        let py = class.py();
        match self {
            Source::Named { name, options } => {
                let paths: Vec<String> = options
                    .package_paths
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect();
                let args = (
                    name.clone(),
                    options.tip.clone(),
                    options.base.clone(),
                    paths,
                )
                    .into_pyobject(py)?;
                PyTuple::new(py, [class.into_any(), args.into_any()])
            }
            Source::Text { text, file } => {
                let ctor = class.getattr("from_toml")?;
                let args = (text.clone(), file.clone()).into_pyobject(py)?;
                PyTuple::new(py, [ctor, args.into_any()])
            }
        }
    }
}
