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

/// `(integral of f, integral of (b - t) f)` over `[a, b]` on one Gauss-Legendre panel.
fn panel(f: &MotionFunction, a: f64, b: f64, end: f64) -> Result<(f64, f64), String> {
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let (mut i0, mut i1) = (0.0, 0.0);
    for (x, w) in GL5 {
        let t = c + h * x;
        let v = f.value(t)?;
        i0 += w * v;
        i1 += w * (end - t) * v;
    }
    Ok((i0 * h, i1 * h))
}

/// `(integral_a^b f dt, integral_a^b (b - t) f dt)` to near machine precision, by
/// adaptive Gauss-Legendre panels (the second integral advances an acceleration motion:
/// `x(b) = x(a) + v(a) (b - a) + integral (b - t) f dt`).
pub(crate) fn integrate(f: &MotionFunction, a: f64, b: f64) -> Result<(f64, f64), String> {
    fn rec(
        f: &MotionFunction,
        a: f64,
        b: f64,
        end: f64,
        whole: (f64, f64),
        depth: u32,
    ) -> Result<(f64, f64), String> {
        let m = 0.5 * (a + b);
        let l = panel(f, a, m, end)?;
        let r = panel(f, m, b, end)?;
        let sum = (l.0 + r.0, l.1 + r.1);
        let scale = sum.0.abs().max(1e-300) + sum.1.abs() / (b - a).abs().max(1e-300);
        let err = (sum.0 - whole.0).abs() + (sum.1 - whole.1).abs() / (b - a).abs().max(1e-300);
        if depth >= 24 || err <= 1e-14 * scale || err < 1e-300 {
            return Ok(sum);
        }
        let l = rec(f, a, m, end, l, depth + 1)?;
        let r = rec(f, m, b, end, r, depth + 1)?;
        Ok((l.0 + r.0, l.1 + r.1))
    }
    if b == a {
        return Ok((0.0, 0.0));
    }
    let whole = panel(f, a, b, b)?;
    rec(f, a, b, b, whole, 0)
}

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
}
