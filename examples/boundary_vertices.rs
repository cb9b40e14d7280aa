//! Enumerates the marked classes of boundary vertices of degree 3..=N and prints
//! the certificates (proofs/boundary.md, "Boundary vertices"):
//! `cargo run --release --example boundary_vertices -- 6`; with `-- 7 --reaching`
//! the interior vertices whose outer fiber reaches the boundary instead.
//!
//! `--part I/N` enumerates only the link types numbered `I (mod N)` (a sample of a
//! large degree); `--dump PATH` writes the classes of the largest degree, sorted by
//! text, one a line: `text<TAB>orientable<TAB>non-orientable<TAB>example`
//! (atomically), so that two versions' class maps can be compared by a hash.
//! `--estimate` prints, instead of enumerating, the number of disk types on `N`
//! vertices and `Σ (N − 1)!·2^(N−2) / |G|` over them (Burnside's identity term,
//! the DTP orbit count up to the few DTPs a non-trivial automorphism fixes).

use std::io::Write;
use std::time::Instant;

use reebcat::enumerate::boundary_vertex::{self, Part};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let max: usize = args.next().map(|a| a.parse()).transpose()?.unwrap_or(6);
    let (mut reaching, mut part, mut dump, mut estimate) = (false, Part::WHOLE, None, false);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--reaching" => reaching = true,
            "--estimate" => estimate = true,
            "--part" => part = args.next().ok_or("--part needs I/N")?.parse()?,
            "--dump" => dump = Some(std::path::PathBuf::from(args.next().ok_or("--dump needs a path")?)),
            other => return Err(format!("unknown argument {other:?}").into()),
        }
    }
    if estimate {
        let disks = reebcat::disk::generate::all_disks(max)?;
        let labelled = (1..max as u64).product::<u64>() << (max - 2);
        let orbits: f64 = disks.iter().map(|d| labelled as f64 / d.group().len() as f64).sum();
        println!("n = {max}: {} disk types, {labelled} DTPs per disk, about {orbits:.4e} DTP orbits", disks.len());
        return Ok(());
    }
    println!("| n | disk types | DTPs per disk | orbits | Burnside | raw configurations | Jacobi-free stars | reduced fibers | classes | with an orientable / non-orientable pairing | s |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    if reaching {
        println!("(interior vertices whose outer fiber reaches the boundary: sphere types in the 'disk types' column)");
    }
    if part != Part::WHOLE {
        println!("(part {part} of the link types)");
    }
    for n in (if reaching { 4 } else { 3 })..=max {
        let t = Instant::now();
        let (classes, c) = if reaching {
            boundary_vertex::enumerate_reaching_part(n, part)?
        } else {
            boundary_vertex::enumerate_part(n, part)?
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
        if let (Some(path), true) = (&dump, n == max) {
            reebcat::io::write_atomic_with(path, &mut |w: &mut dyn Write| {
                let mut w = std::io::BufWriter::new(w);
                for (text, c) in &classes {
                    let (disk, dtp, pairing) = &c.example;
                    writeln!(w, "{text}\t{}\t{}\t{disk} {dtp:?} {pairing:?}", c.orientable, c.non_orientable)?;
                }
                w.flush()
            })?;
        }
    }
    Ok(())
}
