//! plantri's planar_code reader on arbitrary bytes: an error, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = reebcat::sphere::planar_code::read_all(data, "fuzz.pc");
});
