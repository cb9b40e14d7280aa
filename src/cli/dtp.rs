//! `reebcat dtp …`: dihedral top permutations of a vertex link (THEORY §4.2–4.5).
//!
//! Spheres are given as triangles text (`"0 1 2;0 1 3;0 2 3;1 2 3"`); the automorphism
//! group used for orbits is [`reebcat::dtp::orbit::sphere_group_by_search`].

use clap::{Args, Subcommand};

use reebcat::dtp::active::{
    active_per_region, exit_triangles, walk_regions, ActiveSet, Region, WalkRegion,
};
use reebcat::dtp::orbit::{burnside, sphere_group_by_search};
use reebcat::dtp::{canonical_count, orbits, Dtp};
use reebcat::error::{Error, Result};
use reebcat::jacobi::{edge_types, vertex_type};
use reebcat::predicates::Sign;
use reebcat::sphere::{parse_triangles, Sphere};

/// Largest vertex count for which the CLI enumerates DTPs (`8! · 2^7` = 5 160 960
/// labelled DTPs at `n = 9`).
const MAX_ENUMERATE: usize = 9;
/// Largest vertex count for the labelled count alone (fits in a `u64`).
const MAX_COUNT: usize = 16;

#[derive(Args, Debug)]
pub struct DtpArgs {
    #[command(subcommand)]
    command: DtpCommand,
}

#[derive(Subcommand, Debug)]
enum DtpCommand {
    /// Count canonical DTPs: labelled, and with --sphere the orbits under Aut × mirror.
    Count {
        /// Number of link vertices n.
        #[arg(long)]
        vertices: usize,
        /// Sphere as triangles text, e.g. "0 1 2;0 1 3;0 2 3;1 2 3".
        #[arg(long)]
        sphere: Option<String>,
    },
    /// One representative DTP per orbit under Aut(sphere) × mirror, with orbit sizes.
    List {
        /// Sphere as triangles text.
        #[arg(long)]
        sphere: String,
    },
    /// Jacobi types, exit triangles and active simplices per walk region of one DTP.
    Show {
        /// Sphere as triangles text.
        #[arg(long)]
        sphere: String,
        /// The DTP: a half word like "v0 ~v4 ~v5 v1 ~v2 v3" or a full word.
        dtp: String,
    },
}

/// Runs a `dtp` subcommand, printing to stdout.
pub fn run(args: DtpArgs) -> Result<()> {
    match args.command {
        DtpCommand::Count { vertices, sphere } => count(vertices, sphere.as_deref()),
        DtpCommand::List { sphere } => list(&sphere),
        DtpCommand::Show { sphere, dtp } => show(&sphere, &dtp),
    }
}

/// A sphere given as triangles text (`0 1 2;0 1 3;…`) or as a sphere code
/// (`4:bcd,adc,abd,acb`, as printed by `reebcat spheres --format code`).
fn sphere_arg(text: &str) -> Result<Sphere> {
    let s = if text.contains(':') {
        Sphere::from_code(text).map_err(|e| Error::Input(format!("--sphere: {e}")))?
    } else {
        parse_triangles(text).map_err(|e| Error::Input(format!("--sphere: {e}")))?
    };
    if s.n() > MAX_ENUMERATE {
        return Err(Error::Input(format!(
            "--sphere: {} vertices; DTP enumeration is limited to n <= {MAX_ENUMERATE}",
            s.n()
        )));
    }
    Ok(s)
}

fn count(n: usize, sphere: Option<&str>) -> Result<()> {
    if !(4..=MAX_COUNT).contains(&n) {
        return Err(Error::Input(format!(
            "--vertices {n} out of range 4..={MAX_COUNT}"
        )));
    }
    let labelled =
        canonical_count(n).ok_or_else(|| Error::Internal(format!("count overflow at n = {n}")))?;
    let s = match sphere {
        Some(text) => {
            let s = sphere_arg(text)?;
            if s.n() != n {
                return Err(Error::Input(format!(
                    "--sphere has {} vertices but --vertices is {n}",
                    s.n()
                )));
            }
            Some(s)
        }
        None => None,
    };
    outln!("vertices: {n}");
    outln!("labelled canonical DTPs ((n-1)! * 2^(n-2)): {labelled}");
    let Some(s) = s else { return Ok(()) };
    let g = sphere_group_by_search(&s);
    let o = orbits(n, &g)?;
    let total: u64 = o.iter().map(|x| x.orbit_size).sum();
    let (fix, order) = burnside(n, &g)?;
    outln!("automorphisms (incl. orientation-reversing): {order}");
    outln!("orbits under Aut x mirror: {}", o.len());
    outln!("certificate: sum of orbit sizes = {total} (labelled {labelled})");
    outln!(
        "certificate: Burnside sum of fixed points / |G| = {fix} / {order} = {}",
        fix as f64 / order as f64
    );
    if total != labelled || fix % order != 0 || fix / order != o.len() as u64 {
        return Err(Error::Internal("orbit certificates disagree".into()));
    }
    outln!("certificates: ok");
    Ok(())
}

fn list(text: &str) -> Result<()> {
    let s = sphere_arg(text)?;
    let g = sphere_group_by_search(&s);
    let o = orbits(s.n(), &g)?;
    outln!(
        "# vertices {} automorphisms {} orbits {}",
        s.n(),
        g.len(),
        o.len()
    );
    outln!("# dtp\torbit_size\tstabiliser\tvertex_type");
    for x in &o {
        outln!(
            "{}\t{}\t{}\t{}",
            x.rep,
            x.orbit_size,
            x.stabiliser.len(),
            vertex_type(&s, &x.rep)
        );
    }
    Ok(())
}

fn fmt_set(a: &ActiveSet) -> String {
    let e: Vec<String> = a.inner_edges.iter().map(|v| format!("C{v}")).collect();
    let t: Vec<String> = a
        .inner_triangles
        .iter()
        .map(|[x, y]| format!("C{x}{}{y}", sep(*x, *y)))
        .collect();
    let k: Vec<String> = a
        .tets
        .iter()
        .map(|[x, y, z]| format!("C{x}.{y}.{z}"))
        .collect();
    let list = |v: Vec<String>| {
        if v.is_empty() {
            "-".to_string()
        } else {
            v.join(" ")
        }
    };
    format!(
        "edges {} | triangles {} | tets {}",
        list(e),
        list(t),
        list(k)
    )
}

/// Separator between two vertex numbers so that `C1.12` is not read as `C11.2`.
fn sep(x: u32, y: u32) -> &'static str {
    if x < 10 && y < 10 {
        ""
    } else {
        "."
    }
}

fn show(text: &str, word: &str) -> Result<()> {
    let s = sphere_arg(text)?;
    let d: Dtp = word.parse()?;
    if d.n() != s.n() {
        return Err(Error::Input(format!(
            "the DTP has {} vertices but the sphere has {}",
            d.n(),
            s.n()
        )));
    }
    outln!("dtp: {d}");
    outln!("canonical: {}", d.canonical());
    let types = edge_types(&s, &d);
    outln!("central edges:");
    for (i, t) in types.iter().enumerate() {
        outln!("  C v{i}: {t}");
    }
    outln!("vertex Jacobi type: {}", vertex_type(&s, &d));
    let exits = exit_triangles(&s, &d);
    outln!(
        "exit triangles ({}; sign of the image of the oriented link triangle):",
        exits.len()
    );
    for ([a, b, c], sign) in &exits {
        let ch = match sign {
            Sign::Positive => '+',
            Sign::Negative => '-',
            Sign::Zero => '0',
        };
        outln!("  {a} {b} {c} {ch}");
    }
    outln!(
        "walk regions, clockwise; active inner simplices (exit tetrahedra are active everywhere):"
    );
    let per: std::collections::HashMap<Region, ActiveSet> = active_per_region(&s, &d)
        .into_iter()
        .map(|r| (r.region, r.active))
        .collect();
    let piece = |r: Region| -> String {
        let name = match r {
            Region::Ray { vertex } => {
                let t = types[vertex as usize];
                let kind = if t.is_jacobi() {
                    t.to_string()
                } else {
                    "regular edge".to_string()
                };
                format!("ray v{vertex} ({kind})")
            }
            Region::Sector { start, end } => format!("sector v{start}..v{end}"),
        };
        format!("{name}: {}", fmt_set(&per[&r]))
    };
    for w in walk_regions(&d, &types) {
        match w {
            WalkRegion::Jacobi { vertex } => {
                outln!("  Jacobi region, {}", piece(Region::Ray { vertex }));
            }
            WalkRegion::Regular { pieces } => {
                outln!("  regular region:");
                for r in pieces {
                    outln!("    {}", piece(r));
                }
            }
        }
    }
    Ok(())
}
