//! Where an expression is sampled: the time grid of `expr --time T0:T1:STEP`, and the
//! most samples a table (a grid, or the times Python's `expr` is given) may have.
use crate::limits::{MAX_EXPRESSION_SAMPLES, exceeded};

/// More samples than [`MAX_EXPRESSION_SAMPLES`]: "more than 1000000 samples"; with the
/// count, [`TooManySamples::counted`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("more than {MAX_EXPRESSION_SAMPLES} samples")]
pub struct TooManySamples {
    /// The samples asked for (saturated at `usize::MAX`).
    pub samples: usize,
}

impl TooManySamples {
    /// The message naming the count and the limit ([`exceeded`]).
    pub fn counted(&self) -> String {
        exceeded(
            "the number of samples",
            self.samples,
            MAX_EXPRESSION_SAMPLES,
        )
    }
}

/// Checks the number of sample times of an expression table against
/// [`MAX_EXPRESSION_SAMPLES`].
pub fn check_sample_count(samples: usize) -> Result<(), TooManySamples> {
    if samples > MAX_EXPRESSION_SAMPLES {
        Err(TooManySamples { samples })
    } else {
        Ok(())
    }
}

/// Why a time grid `T0:T1:STEP` has no samples, or too many.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum TimeGridError {
    /// A step of zero or less.
    #[error("the step must be positive, got {0}")]
    Step(f64),
    /// The end before the start.
    #[error("the end {end} is before the start {start}")]
    Backwards {
        /// T0.
        start: f64,
        /// T1.
        end: f64,
    },
    /// More samples than the limit.
    #[error(transparent)]
    TooMany(#[from] TooManySamples),
}

/// `t0, t0 + step, ...` up to `t1` included (within a rounding tolerance): a positive
/// step, `t1` not before `t0`, at most [`MAX_EXPRESSION_SAMPLES`] times.
pub fn grid_times(t0: f64, t1: f64, step: f64) -> Result<Vec<f64>, TimeGridError> {
    if step <= 0.0 {
        return Err(TimeGridError::Step(step));
    }
    if t1 < t0 {
        return Err(TimeGridError::Backwards { start: t0, end: t1 });
    }
    let intervals = ((t1 - t0) / step + 1e-9).floor();
    let n = (intervals as usize).saturating_add(1);
    check_sample_count(n)?;
    Ok((0..n).map(|i| t0 + i as f64 * step).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_and_their_limits() {
        assert_eq!(grid_times(0.0, 1.0, 0.5).unwrap(), vec![0.0, 0.5, 1.0]);
        assert_eq!(grid_times(0.0, 0.3, 0.1).unwrap().len(), 4);
        assert_eq!(grid_times(2.0, 2.0, 1.0).unwrap(), vec![2.0]);
        assert_eq!(
            grid_times(0.0, 999_999.0, 1.0).unwrap().len(),
            MAX_EXPRESSION_SAMPLES
        );
        let e = grid_times(0.0, 1e6, 1.0).unwrap_err();
        assert_eq!(e.to_string(), "more than 1000000 samples");
        assert_eq!(
            grid_times(0.0, 1e300, 1e-300).unwrap_err().to_string(),
            "more than 1000000 samples"
        );
        assert_eq!(
            grid_times(0.0, 1.0, 0.0).unwrap_err().to_string(),
            "the step must be positive, got 0"
        );
        assert_eq!(
            grid_times(1.0, 0.0, 0.1).unwrap_err().to_string(),
            "the end 0 is before the start 1"
        );
    }

    #[test]
    fn sample_counts_at_the_limit() {
        assert_eq!(check_sample_count(MAX_EXPRESSION_SAMPLES), Ok(()));
        let e = check_sample_count(MAX_EXPRESSION_SAMPLES + 1).unwrap_err();
        assert_eq!(e.to_string(), "more than 1000000 samples");
        assert_eq!(
            e.counted(),
            "the number of samples is 1000001, more than the limit of 1000000 (see the README's Limits section)"
        );
    }
}
