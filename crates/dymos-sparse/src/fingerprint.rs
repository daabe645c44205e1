//! A stable 64-bit fingerprint of a pattern (the key of cached colorings).

use crate::Pattern;

/// FNV-1a offset basis and prime (64-bit).
const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const PRIME: u64 = 0x0000_0100_0000_01b3;

/// An FNV-1a hasher over `u64` words; stable across processes, platforms and Rust
/// versions (unlike `std`'s `DefaultHasher`), so it can name files.
#[derive(Clone, Copy, Debug)]
pub struct Fnv64(u64);

impl Default for Fnv64 {
    fn default() -> Self {
        Fnv64(OFFSET)
    }
}

impl Fnv64 {
    /// Mix in one word (its eight little-endian bytes).
    pub fn word(&mut self, w: u64) -> &mut Self {
        for b in w.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(PRIME);
        }
        self
    }

    /// The hash so far.
    pub fn finish(&self) -> u64 {
        self.0
    }
}

impl Pattern {
    /// A stable hash of the shape and every nonzero's position: equal patterns have equal
    /// fingerprints in every process; different ones collide with probability about
    /// `2^-64`, so a user of the fingerprint as a cache key still validates what it loads.
    pub fn fingerprint(&self) -> u64 {
        let mut h = Fnv64::default();
        h.word(self.nrows() as u64).word(self.ncols() as u64);
        for &v in self.col_ptr().iter().chain(self.row_idx()) {
            h.word(v as u64);
        }
        h.finish()
    }
}

#[cfg(test)]
mod tests {
    use crate::Pattern;

    #[test]
    fn fingerprints_tell_patterns_apart_and_are_stable() {
        let a = Pattern::new(3, 3, [(0, 0), (1, 1)]).unwrap();
        let b = Pattern::new(3, 3, [(0, 0), (1, 2)]).unwrap();
        let c = Pattern::new(3, 4, [(0, 0), (1, 1)]).unwrap();
        assert_eq!(a.fingerprint(), a.clone().fingerprint());
        assert_ne!(a.fingerprint(), b.fingerprint());
        assert_ne!(a.fingerprint(), c.fingerprint());
        // FNV-1a of the empty input is its offset basis.
        assert_eq!(super::Fnv64::default().finish(), 0xcbf2_9ce4_8422_2325);
    }
}
