//! Four `sin_cos` at once, in SIMD lanes ([`wide::f64x4`]: AVX when the build targets
//! it, two SSE2 halves otherwise): the same reduction and minimax kernels as the scalar
//! [`sin_cos`](super::sin_cos), lane for lane, so the results are bit-identical to it.
//! Lanes beyond 1e5 rad or non-finite go to the scalar path.
#![allow(clippy::excessive_precision)] // fdlibm constants, verbatim.

use wide::{f64x4, u64x4};

const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
const TOINT: f64 = 1.5 / f64::EPSILON;
const PIO2_1: f64 = 1.570_796_326_734_125_614_17e+00;
const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;
const S1: f64 = -1.666_666_666_666_663_243_48e-01;
const S2: f64 = 8.333_333_333_322_489_461_24e-03;
const S3: f64 = -1.984_126_982_985_794_931_34e-04;
const S4: f64 = 2.755_731_370_707_006_767_89e-06;
const S5: f64 = -2.505_076_025_340_686_341_95e-08;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;
const C1: f64 = 4.166_666_666_666_660_190_37e-02;
const C2: f64 = -1.388_888_888_887_410_957_49e-03;
const C3: f64 = 2.480_158_728_947_672_941_78e-05;
const C4: f64 = -2.755_731_435_139_066_330_35e-07;
const C5: f64 = 2.087_572_321_298_174_827_90e-09;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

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
    let z = r * r;
    let z2 = z * z;
    let z4 = z2 * z2;
    let sp = (f64x4::splat(S1) + z * f64x4::splat(S2))
        + z2 * (f64x4::splat(S3) + z * f64x4::splat(S4))
        + z4 * (f64x4::splat(S5) + z * f64x4::splat(S6));
    let s = r + r * z * sp;
    let half = f64x4::splat(0.5);
    let one = f64x4::splat(1.0);
    let hz = half * z;
    let w = one - hz;
    let cp = (f64x4::splat(C1) + z * f64x4::splat(C2))
        + z2 * (f64x4::splat(C3) + z * f64x4::splat(C4))
        + z4 * (f64x4::splat(C5) + z * f64x4::splat(C6));
    let c = w + (((one - w) - hz) + z2 * cp);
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
