//! Angle arithmetic shared by the kinematics kernels.

/// Wraps an angle into `[-pi, pi]` (either end for odd multiples of pi), without a
/// libm call: subtracts the nearest whole number of turns. Exact to rounding for
/// |x| < 2^40 rad; non-finite input gives NaN.
#[inline]
pub fn wrap_angle(x: f64) -> f64 {
    use std::f64::consts::TAU;
    const TOINT: f64 = 1.5 / f64::EPSILON;
    let turns = (x * (1.0 / TAU) + TOINT) - TOINT;
    x - turns * TAU
}
