//! Witness files (JSON mesh and map) on arbitrary text: loading and validating the
//! mesh may fail, never panic or allocate by an unchecked count.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(w) = serde_json::from_slice::<reebcat::witness::Witness>(data) {
        let _ = w.mesh();
    }
});
