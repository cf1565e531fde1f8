//! Four `sin_cos` at once, in SIMD lanes ([`wide::f64x4`]: AVX when the build targets
//! it, two SSE2 halves otherwise): the same reduction and minimax kernels as the scalar
//! [`sin_cos`](super::sin_cos), lane for lane, so the results are bit-identical to it.
//! Lanes beyond 1e5 rad or non-finite go to the scalar path.
//!
//! The polynomials are the scalar version's generic [`kernels`]; the reduction and the
//! quadrant fix-up are written again on `f64x4`, because there they differ in kind (a
//! lane mask and a select where the scalar version takes bits of one number), and
//! calling the scalar function per lane would give up the speed this file exists for.

use wide::{f64x4, u64x4};

use super::sincos::{FRAC_2_PI, PIO2_1, PIO2_1T, TOINT, kernels};

/// `(sin x, cos x)` of four angles; bit-identical to four scalar
/// [`sin_cos`](super::sin_cos) calls.
#[inline(always)]
pub fn sin_cos4(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
    let (s, c) = sin_cos_x4(f64x4::new(x));
    (s.to_array(), c.to_array())
}

/// [`sin_cos4`] on a SIMD vector.
#[inline(always)]
pub fn sin_cos_x4(x: f64x4) -> (f64x4, f64x4) {
    if !x.abs().simd_le(f64x4::splat(1e5)).all() {
        let lanes = x.to_array();
        let mut s = [0.0; 4];
        let mut c = [0.0; 4];
        for k in 0..4 {
            (s[k], c[k]) = super::sin_cos(lanes[k]);
        }
        return (f64x4::new(s), f64x4::new(c));
    }
    let toint = f64x4::splat(TOINT);
    let shifted = x * f64x4::splat(FRAC_2_PI) + toint;
    let quadrant: u64x4 = bytemuck::cast(shifted);
    let n = shifted - toint;
    let r = (x - n * f64x4::splat(PIO2_1)) - n * f64x4::splat(PIO2_1T);
    let (s, c) = kernels(r, f64x4::splat);
    // Odd quadrants swap sin and cos; sin is negated in quadrants 2, 3, cos in 1, 2.
    let one_u = u64x4::splat(1);
    let two_u = u64x4::splat(2);
    let swap: f64x4 = bytemuck::cast((quadrant & one_u).simd_eq(one_u));
    let a = swap.select(c, s);
    let b = swap.select(s, c);
    let sin_flip = (quadrant & two_u) << 62;
    let cos_flip = ((quadrant + one_u) & two_u) << 62;
    let a: f64x4 = bytemuck::cast(bytemuck::cast::<f64x4, u64x4>(a) ^ sin_flip);
    let b: f64x4 = bytemuck::cast(bytemuck::cast::<f64x4, u64x4>(b) ^ cos_flip);
    (a, b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    #[test]
    fn lanes_are_bit_identical_to_the_scalar_kernel() {
        let mut rng = SplitMix64::new(9);
        for k in 0..200_000 {
            let scale = [1.0, 10.0, 1e3, 9e4][k % 4];
            let x = [0; 4].map(|_| rng.uniform(-scale, scale));
            let (s, c) = sin_cos4(x);
            for i in 0..4 {
                let (ss, cc) = crate::spatial::sin_cos(x[i]);
                assert_eq!(
                    (s[i].to_bits(), c[i].to_bits()),
                    (ss.to_bits(), cc.to_bits()),
                    "{}",
                    x[i]
                );
            }
        }
        let odd = [f64::NAN, 2e5, -0.0, f64::INFINITY];
        let (s, c) = sin_cos4(odd);
        assert!(s[0].is_nan() && s[3].is_nan() && c[3].is_nan());
        assert_eq!(s[1], 2e5f64.sin());
        let (s0, c0) = crate::spatial::sin_cos(-0.0);
        assert_eq!((s[2].to_bits(), c[2]), (s0.to_bits(), c0));
    }
}
