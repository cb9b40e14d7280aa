//! Exponents of the simulation-of-simplicity infinitesimal `ε_s`, stored by their
//! set bits.
//!
//! THEORY §1 and [`crate::predicates`]: vertex `i` moves by `ε_s^(2^(2i))` and
//! `ε_s^(2^(2i+1))`, so the monomials of a predicate of degree `d` in the perturbed
//! coordinates have exponents that are sums of at most `d` powers of two with
//! exponents up to `2V`. As big integers they carry `2V` bits (thousands of machine
//! words on a mesh of 10⁵ vertices) although at most `d` of them are set: adding
//! and comparing them dominated `classify` on tie-rich maps (docs/PERFORMANCE.md).
//! [`Exponent`] keeps the set bits only, highest first. It is the same natural
//! number: sums carry exactly as in binary (`ε_k · ε_k = ε_s^(2^(k+1))`, the
//! exponent of `ε_(k+1)`), so polynomials merge exactly the terms a big-integer
//! exponent would merge, and the order is numeric order (Edelsbrunner & Mücke
//! 1990 compare perturbation orders the same way, by the highest differing
//! index).
//!
//! Complexity: O(b₁ · b₂) for a sum with b₁, b₂ set bits (both at most the degree
//! of the predicate, 5 here), O(min(b₁, b₂)) for a comparison.

use std::cmp::Ordering;

/// A natural number as its set bits in decreasing order (`[]` is zero).
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct Exponent(Vec<u32>);

impl Exponent {
    /// Zero.
    pub fn zero() -> Exponent {
        Exponent(Vec::new())
    }
    /// `2^k`.
    pub fn power_of_two(k: u32) -> Exponent {
        Exponent(vec![k])
    }
    /// Whether this is zero.
    pub fn is_zero(&self) -> bool {
        self.0.is_empty()
    }
    /// The set bits, highest first.
    pub fn bits(&self) -> &[u32] {
        &self.0
    }
    /// `self + 2^k`: binary addition of one bit, carrying through the run of set
    /// bits at `k, k + 1, …`.
    fn add_bit(&mut self, mut k: u32) {
        loop {
            // Bits are decreasing: the position of `k`, or where it would go.
            match self.0.binary_search_by(|b| k.cmp(b)) {
                Ok(i) => {
                    self.0.remove(i);
                    k = k.checked_add(1).expect("an SoS exponent beyond 2^(2^32)");
                }
                Err(i) => {
                    self.0.insert(i, k);
                    return;
                }
            }
        }
    }
    /// `self + other`.
    pub fn add(&self, other: &Exponent) -> Exponent {
        let (mut sum, other) = if self.0.len() >= other.0.len() {
            (self.clone(), other)
        } else {
            (other.clone(), self)
        };
        for &k in &other.0 {
            sum.add_bit(k);
        }
        sum
    }
}

impl Ord for Exponent {
    /// Numeric order: the highest bit where the two differ decides, and a number
    /// whose bits extend the other's is the larger (lexicographic order of the
    /// decreasing bit lists).
    fn cmp(&self, other: &Exponent) -> Ordering {
        self.0.cmp(&other.0)
    }
}

impl PartialOrd for Exponent {
    fn partial_cmp(&self, other: &Exponent) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_bigint::BigUint;
    use num_traits::{One, Zero};
    use proptest::prelude::*;

    fn big(e: &Exponent) -> BigUint {
        e.bits()
            .iter()
            .fold(BigUint::zero(), |acc, &k| acc + (BigUint::one() << k))
    }

    /// A sum of powers of two (with repeats, so that carries happen), built by
    /// [`Exponent::add`] and as a big integer.
    fn build(bits: &[u32]) -> (Exponent, BigUint) {
        let mut e = Exponent::zero();
        let mut b = BigUint::zero();
        for &k in bits {
            e = e.add(&Exponent::power_of_two(k));
            b += BigUint::one() << k;
        }
        (e, b)
    }

    proptest! {
        #[test]
        fn sums_and_order_agree_with_big_integers(
            xs in proptest::collection::vec(0u32..12, 0..8),
            ys in proptest::collection::vec(0u32..12, 0..8),
            far in proptest::collection::vec(100_000u32..100_004, 0..3),
        ) {
            // Small positions collide and carry; the far ones are the big vertex
            // indices of a real mesh.
            let xs: Vec<u32> = xs.into_iter().chain(far.iter().copied()).collect();
            let (ex, bx) = build(&xs);
            let (ey, by) = build(&ys);
            prop_assert_eq!(big(&ex), bx.clone());
            prop_assert!(ex.bits().windows(2).all(|w| w[0] > w[1]));
            let sum = ex.add(&ey);
            prop_assert_eq!(big(&sum), &bx + &by);
            prop_assert_eq!(sum.clone(), ey.add(&ex));
            prop_assert_eq!(ex.cmp(&ey), bx.cmp(&by));
            prop_assert_eq!(ex == ey, bx == by);
            prop_assert_eq!(ex.is_zero(), bx.is_zero());
        }
    }
}
