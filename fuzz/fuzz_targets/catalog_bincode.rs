//! The binary catalogue loader on arbitrary bodies: an error, never a panic, and
//! no allocation beyond the byte limit tied to the input length (a corrupt length
//! field used to overflow or request a terabyte).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut bytes = reebcat::catalog::codec::MAGIC.to_vec();
    bytes.extend_from_slice(&reebcat::catalog::SCHEMA_VERSION.to_le_bytes());
    bytes.extend_from_slice(data);
    let _ = reebcat::catalog::codec::decode(&bytes, "fuzz.bin");
    // The raw input too, which exercises the header checks.
    let _ = reebcat::catalog::codec::decode(data, "fuzz.bin");
});
