//! Inner pairings at an indefinite edge (thesis Lemma 7.3, the pair swap).
//!
//! An edge of type `k` has `2k` exit points `p_0 … p_{2k-1}` in circular order.
//! Above the edge the fiber inside the star joins `(p_0 p_1)(p_2 p_3)…`, below it
//! joins `(p_1 p_2)(p_3 p_4)…(p_{2k-1} p_0)`. (Which side is "above" depends on the
//! geometry; a rotation of the exit points by one swaps them, so nothing depends
//! on the choice.)

/// The inner pairing above an edge of type `k`: `p_{2i} ~ p_{2i+1}`.
pub fn inner_above(k: usize) -> Vec<u8> {
    (0..2 * k).map(|x| (x ^ 1) as u8).collect()
}

/// The inner pairing below an edge of type `k`: `p_{2i+1} ~ p_{2i+2 mod 2k}`.
pub fn inner_below(k: usize) -> Vec<u8> {
    let q = 2 * k;
    (0..q).map(|x| if x % 2 == 1 { ((x + 1) % q) as u8 } else { ((x + q - 1) % q) as u8 }).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pair_swap_is_a_rotation() {
        for k in 1..8 {
            let (a, b) = (inner_above(k), inner_below(k));
            let q = 2 * k;
            // Rotating the labels by one maps A to B.
            for x in 0..q {
                assert_eq!(b[(x + 1) % q] as usize, (a[x] as usize + 1) % q);
            }
            assert_eq!(crate::pairing::count_cycles(&a, &b), 1);
        }
    }
}
