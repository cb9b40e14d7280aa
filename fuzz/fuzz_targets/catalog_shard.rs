//! The split form's shard reader past the file and its hash, on arbitrary bytes
//! (the inflater, bounded to 64 times their size) and on the same bytes gzip'd
//! (the streaming JSON parser, the kind, structure and derived-field checks): an
//! error, never a panic, no unbounded allocation.
#![no_main]

use std::io::Write;

use libfuzzer_sys::fuzz_target;
use reebcat::catalog::shards::{decode_shard, Shard};
use reebcat::catalog::Kind;

fn record(bytes: &[u8], kind: Kind, degree: Option<u32>) -> Shard {
    Shard {
        file: "fuzz.json.gz".into(),
        kind,
        degree,
        entries: 1,
        bytes: bytes.len() as u64,
        sha256: reebcat::catalog::json::sha256_hex(bytes),
        sites: Vec::new(),
    }
}

fuzz_target!(|data: &[u8]| {
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    gz.write_all(data).unwrap();
    let inflated = gz.finish().unwrap();
    for bytes in [data, &inflated[..]] {
        let _ = decode_shard(bytes, &record(bytes, Kind::Edge, None), "fuzz.json.gz");
        let _ = decode_shard(bytes, &record(bytes, Kind::Vertex, Some(6)), "fuzz.json.gz");
    }
});
