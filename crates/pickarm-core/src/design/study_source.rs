//! The text of a study file being read (zone and scenario studies alike): where its
//! errors point, and the checks every study section shares.
use std::ops::Range;

use toml::Spanned;

use super::error::DesignError;
use crate::model::{ModelError, SourcePos};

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
}
