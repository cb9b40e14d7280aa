//! Enumerates the marked classes of boundary vertices of degree 3..=N and prints
//! the certificates (proofs/boundary.md, "Boundary vertices"):
//! `cargo run --release --example boundary_vertices -- 6`; with `-- 7 --reaching`
//! the interior vertices whose outer fiber reaches the boundary instead.

use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let max: usize = std::env::args().nth(1).map(|a| a.parse()).transpose()?.unwrap_or(6);
    println!("| n | disk types | DTPs per disk | orbits | Burnside | raw configurations | Jacobi-free stars | reduced fibers | classes | with an orientable / non-orientable pairing | s |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let reaching = std::env::args().nth(2).as_deref() == Some("--reaching");
    if reaching {
        println!("(interior vertices whose outer fiber reaches the boundary: sphere types in the 'disk types' column)");
    }
    for n in (if reaching { 4 } else { 3 })..=max {
        let t = Instant::now();
        let (classes, c) = if reaching {
            reebcat::enumerate::boundary_vertex::enumerate_reaching(n)?
        } else {
            reebcat::enumerate::boundary_vertex::enumerate(n)?
        };
        let or = classes.values().filter(|c| c.orientable > 0).count();
        let non = classes.values().filter(|c| c.non_orientable > 0).count();
        println!(
            "| {n} | {} | {} | {} | {} | {} | {} | {} | {} | {or} / {non} | {:.2} |",
            c.disks,
            c.dtps_per_disk,
            c.orbits,
            c.orbits_by_burnside,
            c.raw_configurations,
            c.jacobi_free,
            c.reduced_fibers,
            classes.len(),
            t.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
