//! One pseudo-random generator for deterministic sample points, starts and tests: Knuth's MMIX
//! linear congruential generator, `s ← 6364136223846793005 s + c (mod 2⁶⁴)`. Every user draws the
//! same sequence from the same seed, so outputs built on it are the same byte for byte on every
//! run and machine. Floats in [0, 1) and [−1, 1) from it are the numeric layer's
//! (`lie_dynamics::numeric::{unit, symmetric}`): this layer does no float arithmetic.

/// The generator's state and increment.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Lcg {
    state: u64,
    increment: u64,
}

impl Lcg {
    /// The multiplier.
    pub const MULTIPLIER: u64 = 6_364_136_223_846_793_005;
    /// The usual increment.
    pub const INCREMENT: u64 = 1_442_695_040_888_963_407;

    /// A generator from `seed` (its state before the first draw) with the usual increment.
    pub fn new(seed: u64) -> Lcg {
        Lcg::with_increment(seed, Lcg::INCREMENT)
    }

    /// A generator from `seed` with another increment (odd, for the full period).
    pub fn with_increment(seed: u64, increment: u64) -> Lcg {
        Lcg {
            state: seed,
            increment,
        }
    }

    /// The next state, which is the draw.
    #[allow(clippy::should_implement_trait)]
    pub fn next(&mut self) -> u64 {
        self.state = self
            .state
            .wrapping_mul(Lcg::MULTIPLIER)
            .wrapping_add(self.increment);
        self.state
    }

    /// A draw in `0..m` from the high bits (`(s >> 33) mod m`).
    pub fn below(&mut self, m: u64) -> u64 {
        (self.next() >> 33) % m
    }

    /// The top 53 bits of a draw, for a float in [0, 1).
    pub fn bits53(&mut self) -> u64 {
        self.next() >> 11
    }
}

#[cfg(test)]
mod tests {
    use super::Lcg;

    #[test]
    fn the_sequence_is_mmix() {
        let mut r = Lcg::new(0);
        assert_eq!(r.next(), 1_442_695_040_888_963_407);
        assert_eq!(
            r.next(),
            1_442_695_040_888_963_407u64
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407)
        );
        let mut a = Lcg::new(7);
        let mut b = a.clone();
        assert_eq!(a.below(10), (b.next() >> 33) % 10);
        assert_eq!(a.bits53(), b.next() >> 11);
        let mut c = Lcg::with_increment(7, 1);
        assert_eq!(c.next(), 7u64.wrapping_mul(Lcg::MULTIPLIER).wrapping_add(1));
    }
}
