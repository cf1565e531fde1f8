//! A small deterministic pseudo-random generator (SplitMix64).
//!
//! Everything random in pickarm takes a seed; this generator keeps results
//! reproducible across platforms and releases without an extra dependency.

/// The default seed used where the caller gives none.
pub const DEFAULT_SEED: u64 = 0x0005_EED0_FE66_91A4;

/// SplitMix64 (Steele, Lea & Flood 2014): a 64-bit state, full period, passes BigCrush
/// as used here (as a seeder and for restart guesses, never for cryptography).
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator starting from `seed`.
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number in `[0, 1)` with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniform number in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

/// Roberts' R_d low-discrepancy sequence (M. Roberts, "The unreasonable effectiveness
/// of quasirandom sequences", 2018): the Kronecker sequence `u_n = frac(s + n * alpha)`
/// in `d` dimensions with `alpha_j = phi_d^-(j+1)`, `phi_d` the positive root of
/// `x^(d+1) = x + 1`, in 64-bit fixed point (exact, index-addressable, identical on
/// every platform). The seed picks the shift `s` (a Cranley-Patterson rotation, which
/// keeps the low discrepancy).
#[derive(Debug, Clone, PartialEq)]
pub struct Kronecker {
    step: Vec<u64>,
    shift: Vec<u64>,
}

impl Kronecker {
    /// The sequence in `d` dimensions, shifted by `seed`.
    pub fn new(d: usize, seed: u64) -> Self {
        let phi = plastic_root(d);
        let mut step = Vec::with_capacity(d);
        let mut a = 1.0;
        for _ in 0..d {
            a /= phi;
            step.push((a * 18_446_744_073_709_551_616.0) as u64);
        }
        let mut rng = SplitMix64::new(seed);
        let shift = (0..d).map(|_| rng.next_u64()).collect();
        Self { step, shift }
    }

    /// The fixed-point coordinate `k` of point `index` (`u * 2^64`).
    #[inline]
    pub fn fixed(&self, index: u64, k: usize) -> u64 {
        self.shift[k].wrapping_add(index.wrapping_mul(self.step[k]))
    }

    /// Coordinate `k` of point `index`, in `[0, 1)` with 53 bits.
    #[inline]
    pub fn unit(&self, index: u64, k: usize) -> f64 {
        (self.fixed(index, k) >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// The positive root of `x^(d+1) = x + 1` by Newton's method (`phi_1` is the golden
/// ratio, `phi_2` the plastic number).
pub(crate) fn plastic_root(d: usize) -> f64 {
    let p = (d + 1) as i32;
    let mut x: f64 = 2.0;
    for _ in 0..60 {
        let f = x.powi(p) - x - 1.0;
        let df = f64::from(p) * x.powi(p - 1) - 1.0;
        x -= f / df;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_values_from_the_published_algorithm() {
        // First outputs of SplitMix64 seeded with 1234567 (from the reference C code).
        let mut g = SplitMix64::new(1234567);
        assert_eq!(g.next_u64(), 6457827717110365317);
        assert_eq!(g.next_u64(), 3203168211198807973);
    }

    #[test]
    fn unit_interval() {
        let mut g = SplitMix64::new(7);
        for _ in 0..10_000 {
            let x = g.next_f64();
            assert!((0.0..1.0).contains(&x));
        }
    }
}
