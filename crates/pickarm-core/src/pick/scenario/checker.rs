//! Value checks of a scenario's numbers, every error located in the file.
use toml::Spanned;

use crate::model::{Locator, ModelError};

/// Value checks with located errors.
pub(crate) struct Checker<'a> {
    pub loc: &'a Locator<'a>,
    /// Largest magnitude of any number.
    pub max_abs: f64,
}

impl Checker<'_> {
    fn too_large(&self, x: f64, what: &str) -> String {
        crate::limits::exceeded(
            what,
            format!("{x:e}"),
            format!(
                "{:e} (1000 km in the scenario's length unit; every number of a scenario is held to it)",
                self.max_abs
            ),
        )
    }
    pub fn finite(&self, v: &Spanned<f64>, what: &str) -> Result<f64, ModelError> {
        let x = *v.get_ref();
        if !x.is_finite() {
            return Err(self
                .loc
                .at(v.span(), format!("{what} must be a finite number, got {x}")));
        }
        if x.abs() > self.max_abs {
            return Err(self.loc.at(v.span(), self.too_large(x, what)));
        }
        Ok(x)
    }
    pub fn positive(&self, v: &Spanned<f64>, what: &str) -> Result<f64, ModelError> {
        let x = self.finite(v, what)?;
        if x <= 0.0 {
            return Err(self
                .loc
                .at(v.span(), format!("{what} must be positive, got {x}")));
        }
        Ok(x)
    }
    /// A speed, acceleration, jerk or scale: positive and at least
    /// [`MIN_RATE`](crate::limits::MIN_RATE) in the file's units.
    pub fn rate(&self, v: &Spanned<f64>, what: &str) -> Result<f64, ModelError> {
        let x = self.positive(v, what)?;
        let min = crate::limits::MIN_RATE;
        if x < min {
            return Err(self.loc.at(
                v.span(),
                format!(
                    "{what} is {x:e}, less than the smallest accepted {min:e} (see the README's Limits section)"
                ),
            ));
        }
        Ok(x)
    }
    pub fn non_negative(&self, v: &Spanned<f64>, what: &str) -> Result<f64, ModelError> {
        let x = self.finite(v, what)?;
        if x < 0.0 {
            return Err(self
                .loc
                .at(v.span(), format!("{what} must not be negative, got {x}")));
        }
        Ok(x)
    }
    /// A length or time that may be 0, times `scale`; `default` when not given.
    pub fn non_negative_or(
        &self,
        v: Option<&Spanned<f64>>,
        what: &str,
        default: f64,
        scale: f64,
    ) -> Result<f64, ModelError> {
        scaled_or(v, default, scale, |x| self.non_negative(x, what))
    }
    /// A [`rate`](Self::rate) times `scale`; `default` when not given.
    pub fn rate_or(
        &self,
        v: Option<&Spanned<f64>>,
        what: &str,
        default: f64,
        scale: f64,
    ) -> Result<f64, ModelError> {
        scaled_or(v, default, scale, |x| self.rate(x, what))
    }
    pub fn finite_list(&self, v: &Spanned<Vec<f64>>, what: &str) -> Result<Vec<f64>, ModelError> {
        if let Some(x) = v.get_ref().iter().find(|x| !x.is_finite()) {
            return Err(self
                .loc
                .at(v.span(), format!("{what}: {x} is not a finite number")));
        }
        if let Some(x) = v.get_ref().iter().find(|x| x.abs() > self.max_abs) {
            return Err(self.loc.at(v.span(), self.too_large(*x, what)));
        }
        Ok(v.get_ref().clone())
    }
    /// Exactly `n` finite numbers.
    pub fn exact(
        &self,
        v: &Spanned<Vec<f64>>,
        n: usize,
        what: &str,
    ) -> Result<Vec<f64>, ModelError> {
        let l = self.finite_list(v, what)?;
        if l.len() != n {
            return Err(self.loc.at(
                v.span(),
                format!("{what} needs {n} numbers, got {}", l.len()),
            ));
        }
        Ok(l)
    }
    pub fn vec3(&self, v: Option<&Spanned<Vec<f64>>>, what: &str) -> Result<[f64; 3], ModelError> {
        match v {
            None => Ok([0.0; 3]),
            Some(v) => {
                let l = self.exact(v, 3, what)?;
                Ok([l[0], l[1], l[2]])
            }
        }
    }
    /// `[min, max]` with min <= max.
    pub fn range(&self, v: &Spanned<Vec<f64>>, what: &str) -> Result<[f64; 2], ModelError> {
        let l = self.exact(v, 2, what)?;
        if l[0] > l[1] {
            return Err(self
                .loc
                .at(v.span(), format!("{what}: lower {} > upper {}", l[0], l[1])));
        }
        Ok([l[0], l[1]])
    }
}

/// `default` when `v` is not given, else `v` as `check` reads it, times `scale`: the
/// optional values of a scenario.
fn scaled_or(
    v: Option<&Spanned<f64>>,
    default: f64,
    scale: f64,
    check: impl FnOnce(&Spanned<f64>) -> Result<f64, ModelError>,
) -> Result<f64, ModelError> {
    v.map_or(Ok(default), |x| check(x).map(|c| c * scale))
}
