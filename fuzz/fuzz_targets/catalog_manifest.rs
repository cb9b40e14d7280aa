//! The split form's manifest reader on arbitrary text: an error, never a panic,
//! whatever the numbers (entries, bytes, certificates) claim.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = reebcat::catalog::shards::parse_manifest(text, "fuzz/manifest.json");
    }
});
