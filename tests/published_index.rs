//! Issue 26, item 1, on the published catalogue itself: entries found through the
//! index of `catalog/v2/split` (built if missing, as a user would) equal the
//! entries parsed here from the JSON shards, in every shard, the degree-9 one
//! included; the manifest's site counts are those of the shards.

mod cli_support;

use std::io::{BufRead, BufReader};

use reebcat::catalog::lookup::Index;
use reebcat::catalog::shards;
use reebcat::catalog::Entry;

/// Every 97th entry of every shard (and each shard's first and last), parsed
/// from the gzip'd JSON by this test's own reader — one entry per line, as the
/// shards are written — is what the index returns by id, by its signature text,
/// and by its site; every shard's entry count and site counts are the manifest's.
#[test]
fn entries_through_the_index_are_the_entries_of_the_json_shards() {
    let dir = cli_support::published_with_index();
    let index = Index::load(&dir).unwrap();
    assert!(index.note().is_none(), "the published catalogue has its index");
    let opened = shards::open(&dir).unwrap();
    let mut checked = 0;
    for s in &opened.manifest.shards {
        let f = std::fs::File::open(dir.join(&s.file)).unwrap();
        let lines = BufReader::with_capacity(1 << 20, flate2::read::GzDecoder::new(f)).lines();
        let mut n = 0u64;
        let mut counts = reebcat::catalog::summary::SiteCounter::default();
        let mut last = None;
        for line in lines {
            let line = line.unwrap();
            let body = line.trim().trim_start_matches('[').trim_end_matches(']').trim_end_matches(',');
            if body.is_empty() {
                continue;
            }
            // Counting needs every entry parsed; the comparison a sample.
            let e: Entry = serde_json::from_str(body).unwrap_or_else(|x| panic!("{}: entry {n}: {x}", s.file));
            counts.add(&e);
            if n % 97 == 0 {
                compare(&index, &e, &s.file);
                checked += 1;
            }
            n += 1;
            last = Some(e);
        }
        compare(&index, &last.expect("no shard is empty"), &s.file);
        assert_eq!(n, s.entries, "{}", s.file);
        let sites: Vec<_> = counts.finish().into_iter().map(|(_, c)| c).collect();
        assert_eq!(sites, s.sites, "{}: the manifest's site counts", s.file);
    }
    assert!(checked > 7000, "{checked}");
}

fn compare(index: &Index, e: &Entry, shard: &str) {
    let got = index.entry(&e.id).unwrap().unwrap_or_else(|| panic!("{shard}: {} not found by id", e.id));
    assert_eq!(got, e, "{shard}: {}", e.id);
    let by_text = index.by_text(&e.signature.text).unwrap();
    assert!(by_text.contains(&e), "{shard}: {} not found by its signature", e.id);
    let placed = if e.kind.is_marked() {
        index.place_marked(&e.site(), &e.signature.text).unwrap()
    } else {
        index.place(&e.site(), &e.signature.graph).unwrap()
    };
    assert_eq!(placed, reebcat::catalog::lookup::Placement::Entry(e), "{shard}: {} by its site", e.id);
}
