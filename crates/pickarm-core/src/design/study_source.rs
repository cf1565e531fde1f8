//! The text of a study file being read (zone and scenario studies alike): where its
//! errors point, and the checks every study section shares.
use std::ops::Range;

use toml::Spanned;

use super::error::DesignError;
use crate::model::{ModelError, SourcePos};
use crate::workspace::WorkspaceOptions;

/// The study text being read: where its errors point.
pub(crate) struct StudySource<'a> {
    /// The study's text.
    pub(crate) text: &'a str,
    /// Its file name.
    pub(crate) file: &'a str,
}

impl StudySource<'_> {
    /// The error `message` located at the start of `span`.
    pub(crate) fn at(&self, span: Range<usize>, message: String) -> DesignError {
        DesignError::Model(ModelError::Invalid {
            file: self.file.to_string(),
            pos: SourcePos::from_offset(self.text, span.start),
            message,
        })
    }

    /// An optional integer setting, which must lie in `lo..=hi`.
    pub(crate) fn int_in(
        &self,
        v: Option<&Spanned<i64>>,
        lo: i64,
        hi: i64,
        what: &str,
    ) -> Result<Option<i64>, DesignError> {
        match v {
            None => Ok(None),
            Some(x) if (lo..=hi).contains(x.get_ref()) => Ok(Some(*x.get_ref())),
            Some(x) => Err(self.at(
                x.span(),
                format!("{what} must be in {lo}..={hi}, got {}", x.get_ref()),
            )),
        }
    }

    /// A variable's name: trimmed, not empty, not `taken` by an earlier variable, and
    /// printable as a name.
    pub(crate) fn variable_name(
        &self,
        name: &Spanned<String>,
        taken: impl Fn(&str) -> bool,
    ) -> Result<String, DesignError> {
        let trimmed = name.get_ref().trim().to_string();
        if trimmed.is_empty() || taken(&trimmed) {
            return Err(self.at(
                name.span(),
                format!(
                    "variable name `{}` is empty or repeated",
                    crate::text::excerpt(&trimmed)
                ),
            ));
        }
        if let Some(p) = crate::text::name_problem(&trimmed) {
            return Err(self.at(name.span(), format!("the variable name {p}")));
        }
        Ok(trimmed)
    }

    /// `[workspace]` of a study: the sampling of its area, volume and coverage terms
    /// (200,000 samples, 200 section cells, 64 voxels a side by default), seeded as the
    /// search; `section_cells` is `None` where the study has no such key.
    pub(crate) fn workspace_options(
        &self,
        samples: Option<&Spanned<i64>>,
        section_cells: Option<&Spanned<i64>>,
        voxel_cells: Option<&Spanned<i64>>,
        seed: u64,
    ) -> Result<WorkspaceOptions, DesignError> {
        use crate::limits::{MAX_SAMPLES, MAX_SECTION_CELLS, MAX_VOXEL_CELLS};
        let mut options = WorkspaceOptions {
            samples: 200_000,
            section_cells: 200,
            voxel_cells: 64,
            seed,
        };
        if let Some(n) = self.int_in(samples, 1, MAX_SAMPLES as i64, "workspace samples")? {
            options.samples = n as u64;
        }
        let cells = self.int_in(
            section_cells,
            4,
            MAX_SECTION_CELLS as i64,
            "workspace section_cells",
        )?;
        if let Some(n) = cells {
            options.section_cells = n as usize;
        }
        let voxels = self.int_in(
            voxel_cells,
            4,
            MAX_VOXEL_CELLS as i64,
            "workspace voxel_cells",
        )?;
        if let Some(n) = voxels {
            options.voxel_cells = n as usize;
        }
        Ok(options)
    }
}
