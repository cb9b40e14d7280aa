//! What a census will cost, before it runs (issue 27, item 14: `classify` of a
//! random map on a 25³ box went past 6.1 GB in two minutes without a word).
//!
//! After the Jacobi set, a seeded sample of pairs of Jacobi edges, drawn
//! uniformly, is tested with the search's exact crossing test
//! ([`crossing_of`]): the share that cross, times the number of pairs, is the
//! number of crossings (every pair is tested when there are few). A few hundred
//! of the sampled crossings that are not separated by their edge types are
//! walked and assessed without a catalogue, as the run will: that gives the
//! share that become items, what an item weighs, and how long a walk takes. The
//! census holds the mesh and its items only ([`super::classify_with`]), so its
//! memory beyond the mesh is the items'.
//!
//! Pairs are drawn uniformly rather than grid cells: on a random map the edge
//! images are long, the grid has a few crowded cells, and the crossings per
//! tested pair vary between them so much that a sample of cells missed three in
//! four crossings of a 12³ box. An estimate, not a bound: exact when every pair
//! is tested, otherwise within a few percent for the crossings (binomial), and
//! within tens of percent for the items, whose share comes from fewer walks.

use std::time::Instant;

use crate::bivariate::crossing::{crossing_of, BoxGrid, Crossing};
use crate::bivariate::fiber::BivariateMesh;
use crate::bivariate::jacobi::JacobiSet;
use crate::bivariate::outer_walk::crossing_outer_walked;
use crate::error::Result;
use crate::generate::rng::SplitMix64;

use super::{assess, crossing_local, separated_by_edges, Entry, Item, Outcome};

/// Pairs of Jacobi edges tested (all of them when there are fewer).
const SAMPLE_PAIRS: u64 = 400_000;
/// At most this many sampled crossings are walked.
const SAMPLE_WALKS: usize = 1000;
/// Heap overhead per allocation (glibc's malloc: a 16-byte header, rounding).
const PER_ALLOCATION: usize = 24;

/// The cost of a census, estimated.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    /// Crossings of Jacobi edge images.
    pub crossings: u64,
    /// Of them, those whose outer fibers are walked (not separated by their edge types).
    pub walked: u64,
    /// Items of the census: singular vertices and Jacobi edges (counted) and crossings (estimated).
    pub items: u64,
    /// Memory the items take, in bytes (beyond the mesh, already in memory).
    pub bytes: u64,
    /// Time of the search and the walks on this machine's threads, in seconds.
    pub seconds: f64,
    /// Pairs of Jacobi edges tested for the estimate.
    pub pairs_tested: u64,
    /// Crossings among them.
    pub sampled: u64,
}

/// The estimate for the census of `mesh`, with its Jacobi set `js`, the grid of
/// the images of its Jacobi edges `edges`, and `counted = [singular vertices,
/// Jacobi edges]`.
pub(super) fn estimate(
    mesh: &BivariateMesh,
    js: &JacobiSet,
    edges: &[u32],
    grid: &BoxGrid,
    counted: [usize; 2],
) -> Result<Estimate> {
    let n = edges.len() as u64;
    let pairs = n * n.saturating_sub(1) / 2;
    let mut rng = SplitMix64(0x5a3b_1e5);
    // The pairs tested: every one, or a uniform sample with replacement.
    let exhaustive = pairs <= SAMPLE_PAIRS;
    let tested = if exhaustive { pairs } else { SAMPLE_PAIRS };
    let mut draw = {
        let (mut i, mut j) = (0u64, 0u64);
        move |rng: &mut SplitMix64| -> (u32, u32) {
            if exhaustive {
                j += 1;
                if j >= n {
                    i += 1;
                    j = i + 1;
                }
                (edges[i as usize], edges[j as usize])
            } else {
                let a = rng.next_u64() % n;
                let b = (a + 1 + rng.next_u64() % (n - 1)) % n;
                (edges[a as usize], edges[b as usize])
            }
        }
    };
    let (mut found, mut to_walk) = (0u64, 0u64);
    let mut sample: Vec<Crossing> = Vec::new();
    let start = Instant::now();
    for _ in 0..tested {
        let (a, b) = draw(&mut rng);
        let Some(c) = crossing_of(mesh, a, b) else { continue };
        found += 1;
        if separated_by_edges(&js.edges[c.e1 as usize], &js.edges[c.e2 as usize])? {
            continue;
        }
        to_walk += 1;
        // A reservoir: every crossing to walk equally likely to be kept.
        if sample.len() < SAMPLE_WALKS {
            sample.push(c);
        } else if let Some(slot) = sample.get_mut((rng.next_u64() % to_walk) as usize) {
            *slot = c;
        }
    }
    let per_test = if tested > 0 { start.elapsed().as_secs_f64() / tested as f64 } else { 0.0 };
    let (mut items, mut item_bytes) = (0usize, 0usize);
    let start = Instant::now();
    for c in &sample {
        let (t1, t2) = (&js.edges[c.e1 as usize], &js.edges[c.e2 as usize]);
        let outer = crossing_outer_walked(mesh, c, t1, t2)?;
        if let Entry::Item(it) = assess(crossing_local(t1, t2, outer.partner)?, None)? {
            items += 1;
            item_bytes += weight(&it);
        }
    }
    let walked = sample.len();
    let per_walk = if walked > 0 { start.elapsed().as_secs_f64() / walked as f64 } else { 0.0 };
    let scale = if tested > 0 { pairs as f64 / tested as f64 } else { 0.0 };
    let crossings = (found as f64 * scale).round() as u64;
    let walked_all = (to_walk as f64 * scale).round() as u64;
    let share = if walked > 0 { items as f64 / walked as f64 } else { 0.0 };
    let crossing_items = (walked_all as f64 * share).round() as u64;
    // An item of a vertex or edge weighs about what a crossing's does (its
    // signature is of the same size); without a sample, a typical item.
    let per_item = if items > 0 { item_bytes / items } else { std::mem::size_of::<Item>() + 8 * PER_ALLOCATION + 160 };
    let others = (counted[0] + counted[1]) as u64;
    let n_items = crossing_items + others;
    let threads = rayon::current_num_threads().max(1) as f64;
    // The search tests every pair of its cells (a random pair's exact test is
    // dearer than the box test most of them stop at: an upper estimate).
    let search = per_test * grid.candidate_pairs() as f64;
    Ok(Estimate {
        crossings,
        walked: walked_all,
        items: n_items,
        // The item vectors grow by doubling: up to twice the inline part.
        bytes: n_items * (per_item + std::mem::size_of::<Item>()) as u64,
        seconds: (search + per_walk * (walked_all + others) as f64) / threads,
        pairs_tested: tested,
        sampled: found,
    })
}

/// The bytes an item holds: inline, and each of its heap blocks with malloc's overhead.
fn weight(it: &Item) -> usize {
    let block = |cap: usize| if cap == 0 { 0 } else { cap + PER_ALLOCATION };
    let outcome = match &it.outcome {
        Outcome::Found(id) => block(id.capacity()),
        Outcome::KnownClass { class, entries } => {
            block(class.capacity()) + block(entries.capacity() * 24) + entries.iter().map(|e| block(e.capacity())).sum::<usize>()
        }
        _ => 0,
    };
    std::mem::size_of::<Item>()
        + block(it.simplex.capacity())
        + block(it.vertices.capacity() * 4)
        + block(it.params.capacity() * 4)
        + block(it.jacobi_type.capacity())
        + block(it.signature.capacity())
        + it.boundary_signature.as_ref().map_or(0, |s| block(s.capacity()))
        + outcome
}
