//! The hasher of the enumeration's memos and tallies (their keys are short byte
//! strings and small graphs under our control, so hash flooding is no concern
//! and a multiply-rotate hash beats SipHash).

/// Builds [`FxHasher`]s.
#[derive(Default, Clone, Copy)]
pub struct FxBuild;

/// The FxHash function (as in rustc): multiply-rotate per word.
#[derive(Default)]
pub struct FxHasher(u64);

impl std::hash::BuildHasher for FxBuild {
    type Hasher = FxHasher;
    fn build_hasher(&self) -> FxHasher {
        FxHasher(0)
    }
}

impl std::hash::Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut w = [0u8; 8];
            w[..chunk.len()].copy_from_slice(chunk);
            self.0 = (self.0.rotate_left(5) ^ u64::from_le_bytes(w)).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
        }
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

