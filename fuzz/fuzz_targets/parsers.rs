//! Every mesh parser on arbitrary bytes: it may return an error, never panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = reebcat::io::parse_vtk(data, "fuzz.vtk");
    let _ = reebcat::io::parse_vtu(data, "fuzz.vtu");
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = reebcat::io::parse_rsd(text, "fuzz.rsd");
        let _ = reebcat::io::parse_tet(text, "fuzz.tet");
    }
});
