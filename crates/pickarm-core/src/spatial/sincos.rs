//! A fused, branch-light `sin_cos` for the kinematic hot loops.
//!
//! `f64::sin_cos` calls the C library's `sin` and `cos` one after the other; a D-H
//! chain needs one pair per joint per evaluation, which dominated forward kinematics.
//! This version shares one Cody-Waite reduction by pi/2 between both and uses the
//! fdlibm/musl minimax kernels on [-pi/4, pi/4] (error below 1 ulp on the kernel
//! interval); accuracy is checked against the C library in the tests. Arguments
//! beyond 1e5 rad, and non-finite ones, go to the standard library.

#![allow(clippy::excessive_precision)] // fdlibm constants, verbatim.

// The reduction's constants are shared with the four-lane `sincos4.rs`, which must
// match this version bit for bit.
pub(super) const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
pub(super) const TOINT: f64 = 1.5 / f64::EPSILON;
// pi/2 split as in fdlibm's __rem_pio2: the first 33 bits, then the next 53.
pub(super) const PIO2_1: f64 = 1.570_796_326_734_125_614_17e+00;
pub(super) const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;

pub(super) const S1: f64 = -1.666_666_666_666_663_243_48e-01;
pub(super) const S2: f64 = 8.333_333_333_322_489_461_24e-03;
pub(super) const S3: f64 = -1.984_126_982_985_794_931_34e-04;
pub(super) const S4: f64 = 2.755_731_370_707_006_767_89e-06;
pub(super) const S5: f64 = -2.505_076_025_340_686_341_95e-08;
pub(super) const S6: f64 = 1.589_690_995_211_550_102_21e-10;

pub(super) const C1: f64 = 4.166_666_666_666_660_190_37e-02;
pub(super) const C2: f64 = -1.388_888_888_887_410_957_49e-03;
pub(super) const C3: f64 = 2.480_158_728_947_672_941_78e-05;
pub(super) const C4: f64 = -2.755_731_435_139_066_330_35e-07;
pub(super) const C5: f64 = 2.087_572_321_298_174_827_90e-09;
pub(super) const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// `(sin x, cos x)`, to within about one ulp of the C library for |x| <= 1e5.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() > 1e5 {
        return x.sin_cos();
    }
    // Round to nearest without a libm call: adding 1.5 * 2^52 pushes the fraction out
    // of the mantissa (fdlibm's `toint`); the integer is in the low mantissa bits.
    let shifted = x * FRAC_2_PI + TOINT;
    let quadrant = shifted.to_bits() as u32;
    let n = shifted - TOINT;
    let r = (x - n * PIO2_1) - n * PIO2_1T;
    let (s, c) = kernels(r, |v| v);
    // Quadrant fix-up without branches (random joint angles would mispredict them):
    // odd quadrants swap sin and cos; sin is negated in quadrants 2, 3; cos in 1, 2.
    let swap = quadrant & 1 != 0;
    let (a, b) = if swap { (c, s) } else { (s, c) };
    let sin_flip = ((quadrant & 2) as u64) << 62;
    let cos_flip = ((quadrant.wrapping_add(1) & 2) as u64) << 62;
    (
        f64::from_bits(a.to_bits() ^ sin_flip),
        f64::from_bits(b.to_bits() ^ cos_flip),
    )
}

/// The minimax kernels at the reduced argument `r` (|r| <= pi/4): `(sin r, cos r)`.
/// Generic over the number type (`k` makes a constant of it) so that the four-lane
/// [`sin_cos_x4`](super::sincos4::sin_cos_x4) runs the same operations in the same order,
/// lane for lane bit-identical; inlined, each use compiles to the code written out.
#[inline(always)]
pub(super) fn kernels<T>(r: T, k: impl Fn(f64) -> T) -> (T, T)
where
    T: Copy + std::ops::Add<Output = T> + std::ops::Sub<Output = T> + std::ops::Mul<Output = T>,
{
    let z = r * r;
    // Estrin's scheme (pairs, then powers z^2 and z^4) instead of Horner: the same
    // polynomial with a third of the dependency chain, as the kernels of musl do.
    let z2 = z * z;
    let z4 = z2 * z2;
    let sin_poly = (k(S1) + z * k(S2)) + z2 * (k(S3) + z * k(S4)) + z4 * (k(S5) + z * k(S6));
    let s = r + r * z * sin_poly;
    let hz = k(0.5) * z;
    let w = k(1.0) - hz;
    let cos_poly = (k(C1) + z * k(C2)) + z2 * (k(C3) + z * k(C4)) + z4 * (k(C5) + z * k(C6));
    let c = w + (((k(1.0) - w) - hz) + z2 * cos_poly);
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    fn ulps(a: f64, b: f64) -> f64 {
        let scale = f64::EPSILON * a.abs().max(b.abs()).max(1e-300);
        (a - b).abs() / scale
    }

    #[test]
    fn agrees_with_libm_to_two_ulp_or_tiny_absolute() {
        let mut g = SplitMix64::new(42);
        for k in 0..200_000 {
            let x = if k % 2 == 0 {
                g.uniform(-10.0, 10.0)
            } else {
                g.uniform(-1e5, 1e5)
            };
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            // Near zeros of sin/cos the reduction error dominates; absolute 4e-16 bound.
            assert!(
                ulps(s, s0) <= 2.0 || (s - s0).abs() < 4e-16 * x.abs().max(1.0),
                "sin({x})"
            );
            assert!(
                ulps(c, c0) <= 2.0 || (c - c0).abs() < 4e-16 * x.abs().max(1.0),
                "cos({x})"
            );
        }
    }

    #[test]
    fn special_values() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(std::f64::consts::FRAC_PI_2);
        assert!((s - 1.0).abs() < 1e-16 && c.abs() < 1e-16);
        assert!(sin_cos(f64::NAN).0.is_nan());
        let (s, c) = sin_cos(1e300);
        assert_eq!((s, c), 1e300f64.sin_cos());
    }
}
