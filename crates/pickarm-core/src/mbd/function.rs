//! Motion functions of time, and the quadrature that integrates velocity and
//! acceleration motions.
use std::fmt;
use std::sync::Arc;

/// A function of time with its exact first and second derivatives, as a motion needs.
/// Implemented for ADAMS expressions ([`crate::expr::DriveFunction`]); implement it to
/// drive a mechanism from Rust code.
pub trait TimeFunction: Send + Sync + fmt::Debug {
    /// `[f(t), f'(t), f''(t)]`, or a message when the function is undefined at `time`.
    fn eval(&self, time: f64) -> Result<[f64; 3], String>;
    /// `f(t)` alone (defaults to the first element of [`TimeFunction::eval`]).
    fn value(&self, time: f64) -> Result<f64, String> {
        Ok(self.eval(time)?[0])
    }
}

/// A motion's function: its source text, a scale from file units to SI, and the
/// compiled function.
#[derive(Clone)]
pub struct MotionFunction {
    source: String,
    scale: f64,
    func: Arc<dyn TimeFunction>,
}

impl fmt::Debug for MotionFunction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("MotionFunction")
            .field("source", &self.source)
            .field("scale", &self.scale)
            .finish()
    }
}

impl MotionFunction {
    /// Wraps a function; its values are multiplied by `scale` (file unit to SI).
    pub fn new(source: impl Into<String>, scale: f64, func: Arc<dyn TimeFunction>) -> Self {
        Self {
            source: source.into(),
            scale,
            func,
        }
    }

    /// The constant zero (used for generated motions).
    pub fn zero() -> Self {
        Self::new("0", 1.0, Arc::new(Constant(0.0)))
    }

    /// The text the function was written as.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// `[f, f', f'']` at `time`, SI.
    #[inline]
    pub fn eval(&self, time: f64) -> Result<[f64; 3], String> {
        let [a, b, c] = self.func.eval(time)?;
        Ok([a * self.scale, b * self.scale, c * self.scale])
    }

    /// `f(time)`, SI.
    #[inline]
    pub fn value(&self, time: f64) -> Result<f64, String> {
        Ok(self.func.value(time)? * self.scale)
    }
}

impl TimeFunction for crate::expr::DriveFunction {
    fn eval(&self, time: f64) -> Result<[f64; 3], String> {
        let s = crate::expr::DriveFunction::eval(self, time).map_err(|e| e.to_string())?;
        Ok([s.value, s.d1, s.d2])
    }
    fn value(&self, time: f64) -> Result<f64, String> {
        crate::expr::DriveFunction::value(self)
            .eval(time)
            .map_err(|e| e.to_string())
    }
}

/// A constant function.
#[derive(Debug, Clone, Copy)]
pub struct Constant(pub f64);

impl TimeFunction for Constant {
    fn eval(&self, _time: f64) -> Result<[f64; 3], String> {
        Ok([self.0, 0.0, 0.0])
    }
}

/// A function given by three closures (value, first and second derivative), for
/// programmatic drives and tests.
pub struct ClosureFunction<F, D1, D2> {
    /// f(t).
    pub f: F,
    /// f'(t).
    pub d1: D1,
    /// f''(t).
    pub d2: D2,
}

impl<F, D1, D2> fmt::Debug for ClosureFunction<F, D1, D2> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("ClosureFunction")
    }
}

impl<F, D1, D2> TimeFunction for ClosureFunction<F, D1, D2>
where
    F: Fn(f64) -> f64 + Send + Sync,
    D1: Fn(f64) -> f64 + Send + Sync,
    D2: Fn(f64) -> f64 + Send + Sync,
{
    fn eval(&self, time: f64) -> Result<[f64; 3], String> {
        Ok([(self.f)(time), (self.d1)(time), (self.d2)(time)])
    }
    fn value(&self, time: f64) -> Result<f64, String> {
        Ok((self.f)(time))
    }
}

/// Gauss-Legendre nodes and weights on [-1, 1], 5 points (exact for degree 9).
const GL5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// One Gauss-Legendre panel over `[a, b]`: `(integral of f, integral of (end - t) f)`
/// and the same two integrals of `|f|` (the scale round-off is measured against).
fn panel(f: &MotionFunction, a: f64, b: f64, end: f64) -> Result<[f64; 4], String> {
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut sums = [0.0; 4];
    for (x, w) in GL5 {
        let t = c + h * x;
        let v = f.value(t)?;
        sums[0] += w * v;
        sums[1] += w * (end - t) * v;
        sums[2] += w * v.abs();
        sums[3] += w * (end - t) * v.abs();
    }
    Ok(sums.map(|x| x * h))
}

/// `(integral_a^b f dt, integral_a^b (b - t) f dt)` to near machine precision, by
/// adaptive Gauss-Legendre panels (the second integral advances an acceleration motion:
/// `x(b) = x(a) + v(a) (b - a) + integral (b - t) f dt`).
///
/// A panel is split until its two halves agree with it to 1e-12 of the integral of
/// `|f|` (not of `f`: a step over which `f` changes sign has an integral near 0), and
/// at most [`MAX_PANELS`] panels are split per call: a function whose values carry
/// round-off of their own (`180d*sin(75d*time - 90d) + 180d` near t = 0 cancels to a
/// few ulps of pi) never meets a tolerance near machine precision, and split every
/// panel 24 times (10 million panels for one step).
pub(crate) fn integrate(f: &MotionFunction, a: f64, b: f64) -> Result<(f64, f64), String> {
    fn rec(
        f: &MotionFunction,
        a: f64,
        b: f64,
        end: f64,
        whole: [f64; 4],
        budget: &mut usize,
    ) -> Result<(f64, f64), String> {
        let m = 0.5 * (a + b);
        let l = panel(f, a, m, end)?;
        let r = panel(f, m, b, end)?;
        let sum = [l[0] + r[0], l[1] + r[1]];
        let width = (b - a).abs().max(1e-300);
        let scale = l[2] + r[2] + (l[3] + r[3]) / width;
        let err = (sum[0] - whole[0]).abs() + (sum[1] - whole[1]).abs() / width;
        if *budget == 0 || err <= 1e-12 * scale || err < 1e-300 {
            return Ok((sum[0], sum[1]));
        }
        *budget -= 1;
        let l = rec(f, a, m, end, l, budget)?;
        let r = rec(f, m, b, end, r, budget)?;
        Ok((l.0 + r.0, l.1 + r.1))
    }
    if b == a {
        return Ok((0.0, 0.0));
    }
    let whole = panel(f, a, b, b)?;
    let mut budget = MAX_PANELS;
    rec(f, a, b, b, whole, &mut budget)
}

/// Most panels [`integrate`] splits in one call (about 10,000 function values).
const MAX_PANELS: usize = 1000;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadrature_of_a_sine() {
        let f = MotionFunction::new(
            "sin",
            1.0,
            Arc::new(ClosureFunction {
                f: f64::sin,
                d1: f64::cos,
                d2: |t: f64| -t.sin(),
            }),
        );
        let (i0, i1) = integrate(&f, 0.3, 2.0).unwrap();
        assert!((i0 - (0.3f64.cos() - 2.0f64.cos())).abs() < 1e-14);
        // integral (b - t) sin t = b(cos a - cos b) - [sin t - t cos t]_a^b
        let (a, b) = (0.3f64, 2.0f64);
        let exact = b * (a.cos() - b.cos()) - ((b.sin() - b * b.cos()) - (a.sin() - a * a.cos()));
        assert!((i1 - exact).abs() < 1e-14, "{i1} {exact}");
    }

    /// An integrand with round-off of its own (cancellation near t = 0) is integrated
    /// with a bounded number of values, to the precision its values carry.
    #[test]
    fn noisy_integrand_stops_within_the_panel_budget() {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static CALLS: AtomicUsize = AtomicUsize::new(0);
        let d = std::f64::consts::PI / 180.0;
        let f = MotionFunction::new(
            "180d*sin(75d*time - 90d) + 180d",
            1.0,
            Arc::new(ClosureFunction {
                f: move |t: f64| {
                    CALLS.fetch_add(1, Ordering::Relaxed);
                    180.0 * d * (75.0 * d * t - 90.0 * d).sin() + 180.0 * d
                },
                d1: |_| 0.0,
                d2: |_| 0.0,
            }),
        );
        let b = 1.0 / 26.0;
        let (i0, _) = integrate(&f, 0.0, b).unwrap();
        // pi (t - sin(w t) / w), w = 75 deg/s.
        let w = 75.0 * d;
        let exact = std::f64::consts::PI * (b - (w * b).sin() / w);
        assert!(
            (i0 - exact).abs() < 1e-12 * exact.abs().max(1e-6),
            "{i0} {exact}"
        );
        assert!(CALLS.load(Ordering::Relaxed) < 25_000, "{CALLS:?}");
    }

    /// Over an interval where the integrand changes sign and its integral is near 0,
    /// the quadrature stops at the round-off of the integral of |f| (it split every
    /// panel 24 times before: 12.6 s for a 5-step run with one velocity motion).
    #[test]
    fn sign_changing_integrand_converges_quickly() {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static CALLS: AtomicUsize = AtomicUsize::new(0);
        let f = MotionFunction::new(
            "cos",
            1.0,
            Arc::new(ClosureFunction {
                f: |t: f64| {
                    CALLS.fetch_add(1, Ordering::Relaxed);
                    t.cos()
                },
                d1: |t: f64| -t.sin(),
                d2: |t: f64| -t.cos(),
            }),
        );
        // integral of cos over [0, pi] is 0; of (b - t) cos t it is 2.
        let (i0, i1) = integrate(&f, 0.0, std::f64::consts::PI).unwrap();
        assert!(i0.abs() < 1e-14, "{i0}");
        assert!((i1 - 2.0).abs() < 1e-13, "{i1}");
        assert!(CALLS.load(Ordering::Relaxed) < 2000, "{CALLS:?}");
    }
}
