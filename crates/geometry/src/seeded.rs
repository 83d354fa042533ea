//! A seeded xorshift generator (Marsaglia's 13/7/17 triple): the same
//! numbers on every platform and version, for reproducible query points in
//! the library, its tests and the benchmarks. Not for statistics or
//! cryptography.

/// The generator's state (never zero).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Xorshift(u64);

impl Xorshift {
    /// A generator from a seed, mixed with a constant so that small seeds
    /// do not start on a sparse state.
    pub fn new(seed: u64) -> Self {
        Self::from_state(seed ^ 0x9e37_79b9_7f4a_7c15)
    }

    /// A generator starting at `state` exactly (zero, a fixed point of
    /// xorshift, is replaced by one).
    pub fn from_state(state: u64) -> Self {
        Self(if state == 0 { 1 } else { state })
    }

    /// The next 64 bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut s = self.0;
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        self.0 = s;
        s
    }

    /// The next number in [0, 1), from the top 53 bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sequence_is_fixed() {
        let mut r = Xorshift::from_state(1);
        assert_eq!(r.next_u64(), 1_082_269_761);
        let x = Xorshift::new(42).next_f64();
        assert!((0.0..1.0).contains(&x));
        assert_eq!(Xorshift::from_state(0), Xorshift::from_state(1));
    }
}
