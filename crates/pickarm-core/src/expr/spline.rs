//! Spline tables for CUBSPL (natural cubic) and AKISPL (Akima).

use std::collections::BTreeMap;
use std::sync::Arc;

use super::ast::SplineKind;
use super::error::ExprError;

/// A table of `(x, y)` points with the coefficients of both its natural cubic spline
/// (CUBSPL) and its Akima spline (AKISPL), computed once.
///
/// Inside `[x_first, x_last]` the splines are piecewise cubic; at an interior knot the
/// piece to the right of the knot is used (at the last knot, the last piece), which
/// matters only for the second and third derivatives. Outside the table both splines
/// continue as straight lines with the end slope (zero second derivative).
///
/// A table of two points is a straight line; Akima with three or four points uses
/// Akima's end extrapolation of the slopes.
#[derive(Debug, Clone, PartialEq)]
pub struct SplineTable {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Per interval `i`: `y = c0 + c1*h + c2*h^2 + c3*h^3` with `h = x - x[i]`.
    cubic: Vec<[f64; 4]>,
    akima: Vec<[f64; 4]>,
}

impl SplineTable {
    /// A table from its points. `x` must be finite and strictly increasing, `y` finite,
    /// both of the same length, at least 2 points.
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<SplineTable, ExprError> {
        let invalid = |reason: &str| {
            Err(ExprError::InvalidTable {
                reason: reason.to_string(),
            })
        };
        if x.len() != y.len() {
            return invalid("x and y have different lengths");
        }
        if x.len() < 2 {
            return invalid("a spline needs at least 2 points");
        }
        if x.iter().chain(&y).any(|v| !v.is_finite()) {
            return invalid("points must be finite");
        }
        if x.windows(2).any(|w| w[0] >= w[1]) {
            return invalid("x values must be strictly increasing");
        }
        if x.windows(2).any(|w| !(w[1] - w[0]).is_finite()) {
            return invalid("x values too far apart");
        }
        let cubic = natural_cubic(&x, &y);
        let akima = akima(&x, &y);
        Ok(SplineTable { x, y, cubic, akima })
    }

    /// The table's x values.
    pub fn x(&self) -> &[f64] {
        &self.x
    }

    /// The table's y values.
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// The derivative of order `order` (0 = value, up to 3) of the spline at `x`.
    pub(crate) fn eval(&self, kind: SplineKind, x: f64, order: u8) -> f64 {
        let coeffs = match kind {
            SplineKind::Cubic => &self.cubic,
            SplineKind::Akima => &self.akima,
        };
        let n = self.x.len();
        let (first, last) = (self.x[0], self.x[n - 1]);
        if x < first || x > last {
            // Straight-line extrapolation with the end slope.
            let (x_end, y_end, slope) = if x < first {
                (first, self.y[0], coeffs[0][1])
            } else {
                let c = coeffs[n - 2];
                let h = last - self.x[n - 2];
                (
                    last,
                    self.y[n - 1],
                    c[1] + h * (2.0 * c[2] + 3.0 * h * c[3]),
                )
            };
            return match order {
                0 => y_end + slope * (x - x_end),
                1 => slope,
                _ => 0.0,
            };
        }
        let i = self
            .x
            .partition_point(|&xi| xi <= x)
            .saturating_sub(1)
            .min(n - 2);
        let [c0, c1, c2, c3] = coeffs[i];
        let h = x - self.x[i];
        match order {
            0 => c0 + h * (c1 + h * (c2 + h * c3)),
            1 => c1 + h * (2.0 * c2 + 3.0 * h * c3),
            2 => 2.0 * c2 + 6.0 * h * c3,
            3 => 6.0 * c3,
            _ => 0.0,
        }
    }
}

/// Natural cubic spline (zero second derivative at both ends), by the tridiagonal
/// solve for the knot second derivatives.
fn natural_cubic(x: &[f64], y: &[f64]) -> Vec<[f64; 4]> {
    let n = x.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let slope: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    let mut m = vec![0.0; n];
    if n > 2 {
        // Thomas algorithm over the interior knots 1..n-1.
        let k = n - 2;
        let mut diag = vec![0.0; k];
        let mut rhs = vec![0.0; k];
        for j in 0..k {
            let i = j + 1;
            diag[j] = 2.0 * (h[i - 1] + h[i]);
            rhs[j] = 6.0 * (slope[i] - slope[i - 1]);
            if j > 0 {
                let w = h[i - 1] / diag[j - 1];
                diag[j] -= w * h[i - 1];
                rhs[j] -= w * rhs[j - 1];
            }
        }
        for j in (0..k).rev() {
            let upper = if j + 1 < k { h[j + 1] * m[j + 2] } else { 0.0 };
            m[j + 1] = (rhs[j] - upper) / diag[j];
        }
    }
    (0..n - 1)
        .map(|i| {
            [
                y[i],
                slope[i] - h[i] * (2.0 * m[i] + m[i + 1]) / 6.0,
                m[i] / 2.0,
                (m[i + 1] - m[i]) / (6.0 * h[i]),
            ]
        })
        .collect()
}

/// Akima (1970) spline: knot slopes weighted by the differences of neighbouring chord
/// slopes, two extra chord slopes extrapolated linearly at each end.
fn akima(x: &[f64], y: &[f64]) -> Vec<[f64; 4]> {
    let n = x.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let chord: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    let t: Vec<f64> = if n == 2 {
        vec![chord[0]; 2]
    } else {
        // m[k + 2] = chord[k]; two extrapolated chords at each end.
        let mut m = vec![0.0; n + 3];
        m[2..n + 1].copy_from_slice(&chord);
        m[1] = 2.0 * m[2] - m[3];
        m[0] = 2.0 * m[1] - m[2];
        m[n + 1] = 2.0 * m[n] - m[n - 1];
        m[n + 2] = 2.0 * m[n + 1] - m[n];
        (0..n)
            .map(|i| {
                let w1 = (m[i + 3] - m[i + 2]).abs();
                let w2 = (m[i + 1] - m[i]).abs();
                if w1 + w2 > 0.0 {
                    (w1 * m[i + 1] + w2 * m[i + 2]) / (w1 + w2)
                } else {
                    0.5 * (m[i + 1] + m[i + 2])
                }
            })
            .collect()
    };
    (0..n - 1)
        .map(|i| {
            [
                y[i],
                t[i],
                (3.0 * chord[i] - 2.0 * t[i] - t[i + 1]) / h[i],
                (t[i] + t[i + 1] - 2.0 * chord[i]) / (h[i] * h[i]),
            ]
        })
        .collect()
}

/// Spline tables by name, as a model file supplies them to `CUBSPL(x, 0, name)` and
/// `AKISPL(x, 0, name)`. Names are case-insensitive.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SplineTables {
    tables: BTreeMap<String, Arc<SplineTable>>,
}

static NO_TABLES: SplineTables = SplineTables {
    tables: BTreeMap::new(),
};

impl SplineTables {
    /// No tables.
    pub fn new() -> Self {
        Self::default()
    }

    /// A shared empty set of tables.
    pub fn empty() -> &'static SplineTables {
        &NO_TABLES
    }

    /// Checks a table's name as a front end was given it: letters, digits and `_`,
    /// not empty (what `CUBSPL(time, 0, NAME)` can name).
    pub fn check_name(name: &str) -> Result<(), String> {
        if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            Err(format!("`{name}` is not a valid table name"))
        } else {
            Ok(())
        }
    }

    /// Adds (or replaces) the table `name`.
    pub fn insert(&mut self, name: &str, table: SplineTable) {
        self.tables
            .insert(name.to_ascii_uppercase(), Arc::new(table));
    }

    /// The table `name`, if present.
    pub fn get(&self, name: &str) -> Option<&Arc<SplineTable>> {
        self.tables.get(&name.to_ascii_uppercase())
    }

    /// Number of tables.
    pub fn len(&self) -> usize {
        self.tables.len()
    }

    /// True when there are no tables.
    pub fn is_empty(&self) -> bool {
        self.tables.is_empty()
    }
}

#[cfg(test)]
mod name_tests {
    use super::SplineTables;

    #[test]
    fn table_names_are_letters_digits_and_underscores() {
        assert_eq!(SplineTables::check_name("cam_2"), Ok(()));
        assert_eq!(SplineTables::check_name("X"), Ok(()));
        assert_eq!(
            SplineTables::check_name("c-m").unwrap_err(),
            "`c-m` is not a valid table name"
        );
        assert_eq!(
            SplineTables::check_name("").unwrap_err(),
            "`` is not a valid table name"
        );
        assert!(SplineTables::check_name("caf\u{e9}").is_err());
    }
}
