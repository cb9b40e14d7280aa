//! The signature text parser and the canonical form on what it accepts: an error or
//! a valid graph whose canonical form is idempotent and round-trips through its
//! text, never a panic or an unbounded allocation.
#![no_main]

use libfuzzer_sys::fuzz_target;
use reebcat::signature::RawSignature;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(sig) = RawSignature::from_text(text) {
        let c = sig.canonical();
        assert_eq!(c.canonical(), c);
        assert_eq!(RawSignature::from_text(&c.to_text()).unwrap(), c);
    }
});
