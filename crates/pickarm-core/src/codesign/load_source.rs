//! Where a scenario study's errors point: the study text and its file.
use std::ops::Range;

use toml::Spanned;

use crate::design::DesignError;
use crate::model::{ModelError, SourcePos};

/// The study text being read: where its errors point.
pub(super) struct Src<'a> {
    pub(super) text: &'a str,
    pub(super) file: &'a str,
}

impl Src<'_> {
    pub(super) fn at(&self, span: Range<usize>, message: String) -> DesignError {
        DesignError::Model(ModelError::Invalid {
            file: self.file.to_string(),
            pos: SourcePos::from_offset(self.text, span.start),
            message,
        })
    }

    /// An optional integer in `lo..=hi`.
    pub(super) fn int_in(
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
}
