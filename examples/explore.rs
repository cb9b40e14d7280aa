use reebcat::dtp::Dtp;
use reebcat::enumerate::vertex::{tally_star, RegularVertexStats};
use reebcat::enumerate::Tally;
use reebcat::fiber::star::StarFiber;
use reebcat::sphere::Sphere;

fn spheres(n: usize) -> Vec<Sphere> {
    let text = std::fs::read_to_string(format!("fixtures/spheres/sphere_tri_n{n}.txt")).unwrap();
    text.lines().filter(|l| !l.trim().is_empty()).map(|l| {
        let tris: Vec<[u32;3]> = l.split(';').map(|t| {
            let v: Vec<u32> = t.split_whitespace().map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        }).collect();
        Sphere::from_triangles(n, &tris).unwrap()
    }).collect()
}

fn all_dtps(n: usize, f: &mut impl FnMut(Dtp)) {
    // pos[0] = 0; lines of vertices 1..n-1 are a permutation of 1..n-1; bars free; pos[1] < n.
    let mut lines: Vec<usize> = (1..n).collect();
    let perms = itertools::Itertools::permutations(lines.drain(..), n - 1);
    for p in perms {
        for bars in 0..(1u32 << (n - 1)) {
            if bars & 1 != 0 { continue; }
            let mut pos = vec![0u16; n];
            for i in 1..n {
                let l = p[i - 1];
                pos[i] = if bars >> (i - 1) & 1 == 1 { (l + n) as u16 } else { l as u16 };
            }
            f(Dtp::from_positions(pos).unwrap());
        }
    }
}

fn main() {
    for n in 4..=6 {
        for (si, s) in spheres(n).iter().enumerate() {
            let mut tally = Tally::new();
            let mut reg = RegularVertexStats::default();
            let mut count = 0u64;
            let mut viol = (0, 0);
            all_dtps(n, &mut |d| {
                count += 1;
                let sf = StarFiber::new(s, &d);
                viol.0 += sf.sector_violations; viol.1 += sf.regular_ray_violations;
                tally_star(&sf, 1, "", &d.to_string(), &mut tally, &mut reg);
            });
            println!("n={n} sphere {si}: {count} dtps, raw {} + regular {} (multi {}), violations {:?}, classes {}", tally.total(), reg.configurations, reg.multi_component, viol, tally.classes.len());
            for (sig, c) in tally.sorted() {
                println!("   {:?} sheets {:?} o={} no={}  {}", sig.labels(), sig.sheets(), c.orientable, c.non_orientable, sig.to_text());
            }
        }
    }
}
