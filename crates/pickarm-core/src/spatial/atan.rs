//! `atan2` for the closed-form IK, after fdlibm/musl `atan` (error below 1 ulp on the
//! reduced argument). glibc's `atan2` is correctly rounded, with a slow path that made
//! it the largest cost of an inverse-kinematics solve; this one is within 2 ulp of it
//! (checked in the tests) and branch-light. Zeros, infinities and NaN go to the
//! standard library.

#![allow(clippy::excessive_precision, clippy::approx_constant)] // fdlibm constants, verbatim.

const ATAN_HI: [f64; 4] = [
    4.636_476_090_008_060_935_15e-01,
    7.853_981_633_974_482_789_99e-01,
    9.827_937_232_473_290_540_82e-01,
    1.570_796_326_794_896_558_00e+00,
];
const ATAN_LO: [f64; 4] = [
    2.269_877_745_296_168_709_24e-17,
    3.061_616_997_868_383_017_93e-17,
    1.390_331_103_123_099_845_16e-17,
    6.123_233_995_736_766_035_87e-17,
];
const AT: [f64; 11] = [
    3.333_333_333_333_293_180_27e-01,
    -1.999_999_999_987_648_324_76e-01,
    1.428_571_427_250_346_637_11e-01,
    -1.111_111_040_546_235_578_80e-01,
    9.090_887_133_436_506_561_96e-02,
    -7.691_876_205_044_829_994_95e-02,
    6.661_073_137_387_531_206_69e-02,
    -5.833_570_133_790_573_486_45e-02,
    4.976_877_994_615_932_360_17e-02,
    -3.653_157_274_421_691_552_70e-02,
    1.628_582_011_536_578_236_23e-02,
];
const PI: f64 = std::f64::consts::PI;
const PI_LO: f64 = 1.224_646_799_147_353_177_2e-16;

/// `atan(x)` for finite `x >= 0`.
#[inline]
fn atan_nonneg(x: f64) -> f64 {
    let (id, t) = if x < 0.4375 {
        (usize::MAX, x)
    } else if x < 0.6875 {
        (0, (2.0 * x - 1.0) / (2.0 + x))
    } else if x < 1.1875 {
        (1, (x - 1.0) / (x + 1.0))
    } else if x < 2.4375 {
        (2, (x - 1.5) / (1.0 + 1.5 * x))
    } else {
        (3, -1.0 / x)
    };
    let z = t * t;
    let w = z * z;
    // fdlibm's odd/even split, each half by Estrin's scheme (powers w^2, w^4) for a
    // short dependency chain.
    let w2 = w * w;
    let w4 = w2 * w2;
    let s1 = z * ((AT[0] + w * AT[2]) + w2 * (AT[4] + w * AT[6]) + w4 * (AT[8] + w * AT[10]));
    let s2 = w * ((AT[1] + w * AT[3]) + w2 * (AT[5] + w * AT[7]) + w4 * AT[9]);
    if id == usize::MAX {
        t - t * (s1 + s2)
    } else {
        ATAN_HI[id] - ((t * (s1 + s2) - ATAN_LO[id]) - t)
    }
}

/// `atan2(y, x)` in `[-pi, pi]`, within 2 ulp of the C library.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    // Zeros, infinities, NaN and extreme ratios: the standard library's special cases.
    let ordinary = ax > 1e-300 && ay > 1e-300 && ax < 1e300 && ay < 1e300;
    if !ordinary {
        return y.atan2(x);
    }
    let z = atan_nonneg(ay / ax);
    let r = if x > 0.0 { z } else { PI - (z - PI_LO) };
    if y < 0.0 { -r } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    #[test]
    fn agrees_with_libm() {
        let mut g = SplitMix64::new(9);
        let mut worst: f64 = 0.0;
        for k in 0..300_000 {
            let scale = if k % 3 == 0 {
                1e-6
            } else if k % 3 == 1 {
                1.0
            } else {
                1e4
            };
            let (y, x) = (g.uniform(-1.0, 1.0) * scale, g.uniform(-1.0, 1.0));
            let (a, b) = (atan2(y, x), y.atan2(x));
            let ulps = (a - b).abs() / (f64::EPSILON * b.abs().max(1e-300));
            worst = worst.max(ulps);
            assert!(ulps <= 2.0, "atan2({y}, {x}) = {a} vs {b}");
        }
        assert!(worst <= 2.0);
    }

    #[test]
    fn special_cases() {
        assert_eq!(atan2(0.0, 1.0), 0.0);
        assert_eq!(atan2(0.0, -1.0), PI);
        assert_eq!(atan2(1.0, 0.0), PI / 2.0);
        assert!(atan2(f64::NAN, 1.0).is_nan());
        assert!((atan2(1.0, 1.0) - PI / 4.0).abs() < 1e-16);
        assert!((atan2(-1.0, -1.0) + 3.0 * PI / 4.0).abs() < 1e-15);
    }
}
