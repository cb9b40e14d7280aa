//! Brute-force helpers shared by the boundary tests (independent of the library's
//! own recursions and union-find, which those tests check).
#![allow(dead_code)]

/// Every involution of `0..n` (own recursion: the smallest unassigned point is
/// fixed or paired with a later one).
pub fn involutions(n: usize) -> Vec<Vec<u8>> {
    fn go(p: &mut Vec<Option<u8>>, out: &mut Vec<Vec<u8>>) {
        match p.iter().position(|x| x.is_none()) {
            None => out.push(p.iter().map(|x| x.unwrap()).collect()),
            Some(x) => {
                p[x] = Some(x as u8);
                go(p, out);
                for y in x + 1..p.len() {
                    if p[y].is_none() {
                        p[x] = Some(y as u8);
                        p[y] = Some(x as u8);
                        go(p, out);
                        p[y] = None;
                    }
                }
                p[x] = None;
            }
        }
    }
    let mut out = Vec::new();
    go(&mut vec![None; n], &mut out);
    out
}

pub fn find(parent: &mut [usize], mut x: usize) -> usize {
    while parent[x] != x {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    x
}
