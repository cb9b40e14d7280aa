//! `reebcat catalog …`, `reebcat lookup`, `reebcat simplify`, `reebcat draw`.

use std::path::{Path, PathBuf};

use clap::{Args, Subcommand, ValueEnum};

use reebcat::catalog::lookup::Index;
use reebcat::catalog::simplify::{parse_sheet, remove_sheet, Removal};
use reebcat::catalog::verify::{verify_with_progress, VerifyOptions};
use reebcat::catalog::{self, Catalogue, Entry, Kind};
use reebcat::{Error, Result};

use super::enumerate::print_summary;
use super::out::{folder_output, is_stdout, load_index, note, report, write_output, Progress, CATALOG_HELP};


/// `reebcat catalog …`.
#[derive(Args, Debug)]
pub struct CatalogArgs {
    #[command(subcommand)]
    command: CatalogCommand,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum Subset {
    Vertex,
    Edge,
    Crossing,
    /// Interior edges reaching the boundary.
    EdgeBoundary,
    /// Interior crossings reaching the boundary.
    CrossingBoundary,
    /// Edges of the boundary.
    BoundaryEdge,
    /// Crossings with an edge of the boundary.
    BoundaryCrossing,
    /// Interior vertices reaching the boundary.
    VertexBoundary,
    /// Vertices of the boundary.
    BoundaryVertex,
}

#[derive(Subcommand, Debug)]
enum CatalogCommand {
    /// Merge the parts of a split run into the catalogue a single run writes.
    Merge {
        /// The part files (JSON or binary).
        parts: Vec<PathBuf>,
        /// Output JSON file (`-`: standard output).
        #[arg(long)]
        out: PathBuf,
        /// Also write the binary form (.bin).
        #[arg(long)]
        binary: bool,
    },
    /// Extend a catalogue by the higher vertex degrees of another (e.g. degree 9 run
    /// with --edge-degree 0 --crossing-type 0) and by the boundary kinds' sites
    /// beyond its bounds (e.g. a run of the kinds of the boundary alone); what both
    /// hold must agree.
    Extend {
        /// The catalogue to extend.
        base: PathBuf,
        /// The catalogue with the higher vertex degrees.
        new: PathBuf,
        /// Output: a folder for the split form (manifest.json, shards and the
        /// index), or a JSON file.
        #[arg(long)]
        out: PathBuf,
        /// Write the split form into the folder OUT.
        #[arg(long)]
        split: bool,
    },
    /// Write a catalogue in the split form: DIR/manifest.json and one gzip'd shard
    /// per kind and vertex degree, each with its SHA-256, and its index DIR/index
    /// (docs/CATALOG.md).
    Split {
        /// The catalogue (JSON, binary or a manifest).
        file: PathBuf,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
    },
    /// Recompute every entry's transitions and the conventions with this
    /// reebcat's removal rule (THEORY §5, §9.4; proofs/simplification.md) and write
    /// the catalogue again, entries, bounds and certificates unchanged: a JSON
    /// file (with --binary also its .bin), or with --split the split form and its
    /// index into the folder OUT. What a change of the rule needs, without
    /// re-running the enumeration; prints what changed per kind.
    Transitions {
        /// The catalogue (JSON, binary or a split catalogue).
        file: PathBuf,
        /// Output: a JSON file, or with --split a folder.
        #[arg(long)]
        out: PathBuf,
        /// Also write the binary form (.bin) beside a JSON OUT.
        #[arg(long, conflicts_with = "split")]
        binary: bool,
        /// Write the split form into the folder OUT.
        #[arg(long)]
        split: bool,
    },
    /// Build the index of a split catalogue (DIR/index: per shard its entries by
    /// id and by signature, so that lookups read kilobytes, not shards;
    /// docs/CATALOG.md, "Index"), checking every shard as a full load does.
    Index {
        /// The split catalogue's folder (or its manifest).
        dir: PathBuf,
        /// Check the index instead: build it again and compare it byte for byte.
        #[arg(long)]
        check: bool,
    },
    /// Install a split catalogue (e.g. the published catalog/v2/split of a clone)
    /// where every reebcat finds it without --catalog: copied into the user's
    /// data folder (~/.local/share/reebcat/catalogue) or --to DIR, every shard
    /// checked, with its index built there (docs/CATALOG.md, "Finding the
    /// catalogue").
    Install {
        /// The split catalogue's folder (or its manifest).
        src: PathBuf,
        /// Where to install it [default: the user's data folder].
        #[arg(long)]
        to: Option<PathBuf>,
    },
    /// Print a catalogue file's schema version, bounds and summary table (schema 1
    /// files too); of a split catalogue from its manifest alone.
    Summary {
        /// The catalogue (JSON or binary).
        file: PathBuf,
        /// Print the header and the table as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Rewrite a catalogue in the other form: JSON to binary (OUT ending in .bin)
    /// or binary to JSON; the content (and its hash) is unchanged.
    Convert {
        /// The catalogue (JSON or binary).
        file: PathBuf,
        /// Output file: `.bin` for the binary form, anything else (and `-`,
        /// standard output) for JSON.
        #[arg(long)]
        out: PathBuf,
    },
    /// Map the ids of a schema-1 catalogue to those of a current one (JSON), as in
    /// catalog/v2/from-v1.json.
    Migrate {
        /// The schema-1 catalogue.
        old: PathBuf,
        /// The current catalogue.
        new: PathBuf,
        /// Output JSON file (`-`: standard output; the table then goes to standard error).
        #[arg(long)]
        out: PathBuf,
    },
    /// Re-run the enumeration and check that it reproduces the file exactly, and
    /// recheck its certificates and transitions.
    Verify {
        /// The catalogue (JSON or binary).
        file: PathBuf,
        /// Only this kind of entry.
        #[arg(long, value_enum)]
        subset: Option<Subset>,
        /// Re-run vertices only up to this degree.
        #[arg(long)]
        max_vertex_degree: Option<u32>,
        /// Also check the certificate data files in this folder (e.g. proofs/certificates).
        #[arg(long)]
        certificates: Option<PathBuf>,
        /// Also re-verify the witness meshes in this folder (e.g. proofs/witnesses)
        /// and report their coverage.
        #[arg(long)]
        witnesses: Option<PathBuf>,
        /// Print the report as JSON.
        #[arg(long)]
        json: bool,
        /// No progress on standard error.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Entries from which no sheet removal is permitted.
    Irreducible {
        /// The catalogue (JSON or binary).
        file: PathBuf,
    },
    /// Write a static browsable site of the catalogue: DIR/index.html, one
    /// script per kind and degree loaded on demand, a search index (works from file://).
    Html {
        /// The catalogue (JSON or binary).
        file: PathBuf,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
    },
    /// Write the certificate data files (edges/crossings/vertices.json) into a folder.
    Certificates {
        /// The catalogue (JSON or binary).
        file: PathBuf,
        /// Output folder (e.g. proofs/certificates).
        #[arg(long)]
        out: PathBuf,
    },
}

/// `reebcat lookup`.
#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("query").required(true).args(["signature", "signature_json", "vertex", "edge"])))]
pub struct LookupArgs {
    #[arg(long, help = CATALOG_HELP)]
    catalog: Option<PathBuf>,
    /// A signature graph as text, e.g. "R[0-0] J2:1 R[0-0,0-0] J2:1".
    #[arg(long)]
    signature: Option<String>,
    /// A file holding a signature graph as JSON (the `graph` form of the catalogue).
    #[arg(long)]
    signature_json: Option<PathBuf>,
    /// A vertex: its link sphere as triangles "0 1 2;0 1 3;…" or a sphere code "n:…".
    #[arg(long, requires_all = ["dtp", "pairing"])]
    vertex: Option<String>,
    /// The vertex's DTP half word, e.g. "v0 v1 ~v2 v3".
    #[arg(long)]
    dtp: Option<String>,
    /// The outer pairing "0-3,1-2" (vertices: exit triangles in triangle order; edges: exit points).
    #[arg(long)]
    pairing: Option<String>,
    /// An edge of type K (0 = definite), with --pairing; without it, every edge entry of type K.
    #[arg(long)]
    edge: Option<u32>,
    /// Print the signature graph of each entry found as Graphviz DOT (nodes
    /// R<i>.<x> and J<i>.<y>; the singular node of each Jacobi region white).
    #[arg(long, conflicts_with = "json")]
    dot: bool,
    /// Print the entries found as JSON (catalogue form), `[]` when none.
    #[arg(long)]
    json: bool,
}

/// `reebcat simplify`.
#[derive(Args, Debug)]
pub struct SimplifyArgs {
    /// The entry's id.
    entry: String,
    /// The sheet to remove, R<i>.<x>: node x of regular region R_i of the canonical
    /// signature (`reebcat show ID` lists them).
    #[arg(long)]
    sheet: String,
    #[arg(long, help = CATALOG_HELP)]
    catalog: Option<PathBuf>,
    /// Print the result as JSON.
    #[arg(long)]
    json: bool,
}

/// `reebcat draw`.
#[derive(Args, Debug)]
pub struct DrawArgs {
    /// The entry's id.
    entry: String,
    #[arg(long, help = CATALOG_HELP)]
    catalog: Option<PathBuf>,
    /// Output SVG file (`-`, the default: standard output, as every command
    /// prints); `--svg` is an old name for it.
    #[arg(long, alias = "svg", default_value = "-")]
    out: PathBuf,
}

/// `reebcat show`.
#[derive(Args, Debug)]
pub struct ShowArgs {
    /// The entry's id.
    entry: String,
    #[arg(long, help = CATALOG_HELP)]
    catalog: Option<PathBuf>,
    /// Print the entry as JSON (its catalogue form, with the sheet names).
    #[arg(long)]
    json: bool,
}

fn load(path: &Path) -> Result<Catalogue> {
    catalog::load(path)
}

/// Per kind: entries, transitions, permitted ones, regular ones, and entries
/// whose transitions differ from `before` (as they were loaded), to standard error
/// when the catalogue goes to standard output.
fn print_transition_table(cat: &Catalogue, before: &[Vec<catalog::Transition>], piped: bool) -> Result<()> {
    let mut rows: std::collections::BTreeMap<Kind, [u64; 5]> = std::collections::BTreeMap::new();
    for (e, old) in cat.entries.iter().zip(before) {
        let r = rows.entry(e.kind).or_default();
        r[0] += 1;
        r[1] += e.transitions.len() as u64;
        r[2] += e.transitions.iter().filter(|t| t.permitted()).count() as u64;
        r[3] += e.transitions.iter().filter(|t| t.regular).count() as u64;
        r[4] += u64::from(e.transitions != *old);
    }
    let mut table = format!(
        "{:<18} {:>9} {:>11} {:>11} {:>9} {:>9} {:>9}\n",
        "kind", "entries", "transitions", "permitted", "%", "regular", "changed"
    );
    for (kind, r) in rows {
        let pct = if r[1] == 0 { 0.0 } else { 100.0 * r[2] as f64 / r[1] as f64 };
        table += &format!(
            "{:<18} {:>9} {:>11} {:>11} {:>8.1}% {:>9} {:>9}\n",
            kind.as_str(),
            r[0],
            r[1],
            r[2],
            pct,
            r[3],
            r[4]
        );
    }
    report(piped, table.trim_end())
}

/// The catalogue's header as JSON: schema, generator, bounds, entries, part.
fn header_json(file: &Path, h: &catalog::Header) -> serde_json::Value {
    let b = &h.bounds;
    serde_json::json!({
        "file": file.display().to_string(),
        "schema_version": h.schema_version,
        "generator": {"name": h.generator.name, "version": h.generator.version},
        "bounds": {"vertex_degree": b.vertex_degree, "edge_degree": b.edge_degree, "crossing_type": b.crossing_type},
        "entries": h.entries,
        "part": h.part,
        "content_sha256": h.content_sha256,
    })
}

/// Schema version, bounds, entry count and part of a catalogue file.
fn print_header(file: &Path, h: &catalog::Header) -> Result<()> {
    let b = &h.bounds;
    outln!("file: {}", file.display());
    outln!("schema version: {} (written by {} {})", h.schema_version, h.generator.name, h.generator.version);
    outln!(
        "bounds: vertex degree <= {}, edge degree <= {}, crossing type <= {}",
        b.vertex_degree,
        b.edge_degree,
        b.crossing_type
    );
    if b.has_boundary_kinds() {
        outln!(
            "boundary kinds: edge_boundary types 2..={}, crossing_boundary with 2k+2m <= {} exit points",
            b.edge_boundary_type,
            b.crossing_boundary_points
        );
    }
    outln!("entries: {}", h.entries);
    match h.part.as_deref() {
        Some(p) => outln!("part: {p} of a split run (merge the parts with `reebcat catalog merge`)"),
        None => outln!("part: no (a whole run)"),
    }
    Ok(())
}

/// The summary of a split catalogue from its manifest: the header, and the rows
/// from every shard's site counts (a shard of a manifest written before them is
/// loaded to count them).
fn split_summary(path: &Path) -> Result<(catalog::Header, Vec<super::enumerate::Row>)> {
    let o = catalog::shards::open(path)?;
    let mut counts = Vec::new();
    for s in &o.manifest.shards {
        if s.sites.is_empty() {
            let entries = catalog::shards::load_shard(&o.dir, s, &o.name())?;
            counts.extend(catalog::summary::site_counts(&entries));
        } else {
            counts.extend(s.sites.iter().map(|c| (s.kind, c.clone())));
        }
    }
    counts.sort_by_key(|(kind, c)| (*kind, c.a, c.b));
    Ok((o.manifest.header(), super::enumerate::rows_of(counts)))
}

fn to_json_text(v: &impl serde::Serialize) -> Result<String> {
    serde_json::to_string_pretty(v).map_err(|e| Error::Internal(e.to_string()))
}

fn print_split(m: &catalog::shards::Manifest, dir: &std::path::Path) -> Result<()> {
    for s in &m.shards {
        outln!("{:<22} {:>8} entries {:>11} bytes  sha256 {}", s.file, s.entries, s.bytes, &s.sha256[..16]);
    }
    outln!("wrote {} and {} shards", dir.join("manifest.json").display(), m.shards.len());
    Ok(())
}

/// Runs `reebcat catalog …`.
pub fn run_catalog(a: CatalogArgs) -> Result<i32> {
    match a.command {
        CatalogCommand::Merge { parts, out, binary } => {
            let cats: Vec<Catalogue> = parts.iter().map(|p| load(p)).collect::<Result<_>>()?;
            let named: Vec<(String, &Catalogue)> = parts.iter().map(|p| p.display().to_string()).zip(&cats).collect();
            catalog::partition::check_split(&named)?;
            let merged = catalog::build::merge(&cats)?;
            // Each part was checked against its own work, so a failure here means
            // the parts' counts were altered consistently: the input's fault.
            reebcat::enumerate::check_certificates(&merged.certificates).map_err(|e| match e {
                Error::Internal(m) => Error::Input(format!(
                    "the merged parts fail the whole-run certificates ({m}): a part file was altered"
                )),
                e => e,
            })?;
            // Each part's sums were checked where its own certificates suffice
            // (`check_split`); the rest (interior vertices reaching ∂M of a degree the
            // parts share) only the whole can show.
            catalog::verify::check_multiplicities(&merged).map_err(|e| {
                Error::Input(format!("the merged parts do not add up to their certificates ({e}): a part file was altered"))
            })?;
            let piped = is_stdout(&out);
            if piped && binary {
                return Err(Error::Input("--binary needs --out FILE (the .bin goes next to it), not -".into()));
            }
            super::out::write_catalogue_files(&out, binary, &merged)?;
            if !piped {
                print_summary(&merged)?;
            }
            note(piped, &format!("wrote {} ({} entries) from {} parts", out.display(), merged.entries.len(), cats.len()))?;
        }
        CatalogCommand::Extend { base, new, out, split } => {
            let cat = catalog::build::extend(&load(&base)?, &load(&new)?)?;
            if split {
                print_split(&catalog::indexed::split(&cat, &out)?, &out)?;
            } else {
                catalog::json::save(&out, &cat)?;
                outln!("wrote {} ({} entries)", out.display(), cat.entries.len());
            }
        }
        CatalogCommand::Transitions { file, out, binary, split } => {
            let start = std::time::Instant::now();
            let mut cat = load(&file)?;
            let before: Vec<Vec<catalog::Transition>> = cat.entries.iter().map(|e| e.transitions.clone()).collect();
            catalog::simplify::add_transitions(&mut cat.entries)?;
            cat.conventions = catalog::build::conventions_for(&cat.bounds);
            catalog::json::seal(&mut cat);
            print_transition_table(&cat, &before, is_stdout(&out))?;
            if split {
                print_split(&catalog::indexed::split(&cat, &out)?, &out)?;
            } else {
                super::out::write_catalogue_files(&out, binary, &cat)?;
                note(is_stdout(&out), &format!("wrote {} ({} entries)", out.display(), cat.entries.len()))?;
            }
            note(
                is_stdout(&out),
                &format!("content SHA-256 {} ({:.1} s)", cat.content_sha256, start.elapsed().as_secs_f64()),
            )?;
        }
        CatalogCommand::Split { file, out } => {
            let cat = load(&file)?;
            print_split(&catalog::indexed::split(&cat, &out)?, &out)?;
        }
        CatalogCommand::Index { dir, check } => {
            let start = std::time::Instant::now();
            let im = if check { catalog::indexed::check(&dir)? } else { catalog::indexed::build(&dir)? };
            let folder = catalog::indexed::folder(&catalog::shards::open(&dir)?.dir);
            let bytes: u64 = im.tables.iter().map(|t| t.bytes).sum();
            let entries: u64 = im.tables.iter().map(|t| t.entries).sum();
            outln!(
                "{} {} ({} tables, {entries} entries, {bytes} bytes; content SHA-256 {}) in {:.1} s",
                if check { "checked: the shards give exactly" } else { "wrote" },
                folder.display(),
                im.tables.len(),
                im.content_sha256,
                start.elapsed().as_secs_f64()
            );
        }
        CatalogCommand::Install { src, to } => {
            let start = std::time::Instant::now();
            let dest = match to {
                Some(d) => d,
                None => catalog::locate::user_data_dir().map(|d| d.join(catalog::locate::DATA_FOLDER)).ok_or_else(|| {
                    Error::Input("no user data folder (neither XDG_DATA_HOME nor HOME is an absolute path); give --to DIR".into())
                })?,
            };
            let im = catalog::indexed::install(&src, &dest)?;
            let entries: u64 = im.tables.iter().map(|t| t.entries).sum();
            outln!(
                "installed {} ({entries} entries, content SHA-256 {}, with its index) in {:.1} s",
                dest.display(),
                im.content_sha256,
                start.elapsed().as_secs_f64()
            );
        }
        CatalogCommand::Summary { file, json } => {
            let (header, rows, v1) = if reebcat::catalog::lookup::is_split(&file) {
                let (h, rows) = split_summary(&file)?;
                (h, rows, false)
            } else {
                match catalog::load_any(&file)? {
                    catalog::json::Loaded::Current(cat) => (cat.header(), super::enumerate::summary_rows(&cat), false),
                    catalog::json::Loaded::V1(cat) => (cat.header(), super::enumerate::summary_rows(&cat), true),
                }
            };
            if json {
                let mut v = header_json(&file, &header);
                v["rows"] = serde_json::to_value(&rows).map_err(|e| Error::Internal(e.to_string()))?;
                outln!("{}", to_json_text(&v)?);
                return Ok(0);
            }
            print_header(&file, &header)?;
            if v1 {
                outln!("note: schema 1 predates the singular-node mark; its classes merge some of schema 2's (see catalog/v2/from-v1.json)");
            }
            super::enumerate::print_rows(&rows)?;
        }
        CatalogCommand::Convert { file, out } => {
            let cat = load(&file)?;
            if out.extension().is_some_and(|e| e == "bin") {
                catalog::codec::save(&out, &cat)?;
            } else {
                super::out::write_catalogue(&out, &cat)?;
            }
            note(is_stdout(&out), &format!("wrote {} ({} entries)", out.display(), cat.entries.len()))?;
        }
        CatalogCommand::Migrate { old, new, out } => {
            let name = old.display().to_string();
            let old = match catalog::load_any(&old)? {
                catalog::json::Loaded::V1(c) => c,
                catalog::json::Loaded::Current(_) => {
                    return Err(Error::Input(format!("{name} is not a schema-1 catalogue")))
                }
            };
            let new_cat = load(&new)?;
            let map = catalog::legacy::id_map(&old, &new_cat);
            let doc = catalog::legacy::MigrationFile::new(&old, &new_cat, map);
            let piped = is_stdout(&out);
            write_output(&out, doc.to_json().as_bytes())?;
            let vanished = doc.map.iter().filter(|m| m.ids.is_empty()).count();
            let mut table = format!("{:<20} {:<28} {:>10} {:>10}\n", "site", "Jacobi type", "v1 classes", "v2 classes");
            for ((site, jt), (a, b)) in catalog::legacy::class_counts(&old, &new_cat) {
                if a != b {
                    table += &format!("{:<20} {:<28} {a:>10} {b:>10}\n", site.to_string(), jt);
                }
            }
            table += "(sites and types not listed have the same classes in both)";
            report(piped, &table)?;
            note(piped, &format!("wrote {} ({} v1 ids; split into parts: {:?})", out.display(), doc.map.len(), doc.splits))?;
            if vanished > 0 {
                return Err(Error::Catalog(format!("{vanished} v1 classes have no counterpart in {}", new.display())));
            }
        }
        CatalogCommand::Verify {
            file,
            subset,
            max_vertex_degree,
            certificates,
            witnesses,
            json,
            quiet,
        } => {
            let cat = load(&file)?;
            let subset = subset.map(|s| match s {
                Subset::Vertex => Kind::Vertex,
                Subset::Edge => Kind::Edge,
                Subset::Crossing => Kind::Crossing,
                Subset::EdgeBoundary => Kind::EdgeBoundary,
                Subset::CrossingBoundary => Kind::CrossingBoundary,
                Subset::BoundaryEdge => Kind::BoundaryEdge,
                Subset::BoundaryCrossing => Kind::BoundaryCrossing,
                Subset::VertexBoundary => Kind::VertexBoundary,
                Subset::BoundaryVertex => Kind::BoundaryVertex,
            });
            let opts = VerifyOptions {
                subset,
                max_vertex_degree,
                certificates,
            };
            if !json {
                print_header(&file, &cat.header())?;
                outln!(
                    "re-running the enumeration{}{} and checking certificates and transitions (minutes for the published catalogue)",
                    subset.map(|k| format!(" of {} entries", k.as_str())).unwrap_or_default(),
                    max_vertex_degree.map(|n| format!(" up to vertex degree {n}")).unwrap_or_default()
                );
            }
            let bar = Progress::new("catalog verify", "work items", None, quiet);
            let r = verify_with_progress(&cat, &file.display().to_string(), &opts, &|d, t| bar.set(d, t));
            bar.finish();
            let r = r?;
            if json {
                let b = &r.bounds;
                let v = serde_json::json!({
                    "file": file.display().to_string(),
                    "verified": true,
                    "bounds": {"vertex_degree": b.vertex_degree, "edge_degree": b.edge_degree, "crossing_type": b.crossing_type},
                    "subset": r.subset.map(|k| k.as_str()),
                    "entries": r.entries,
                    "certificate_rows": r.certificates,
                    "transitions": r.transitions,
                    "certificate_file_rows": r.certificate_file_rows,
                });
                outln!("{}", to_json_text(&v)?);
            } else {
                outln!("{}: {}", file.display(), r.summary());
            }
            if let Some(dir) = witnesses {
                if !super::witness::verify_witnesses(cat, &dir, quiet)? {
                    return Ok(1);
                }
            }
        }
        CatalogCommand::Irreducible { file } => {
            let cat = load(&file)?;
            let irr = catalog::simplify::irreducible(&cat.entries);
            for e in &irr {
                outln!(
                    "{:<16} {:<9} {:<28} sheets {:?}",
                    e.id,
                    e.kind.as_str(),
                    e.name,
                    e.sheets
                );
            }
            outln!(
                "{} of {} entries are irreducible (no sheet removal is permitted)",
                irr.len(),
                cat.entries.len()
            );
        }
        CatalogCommand::Html { file, out } => {
            folder_output(&out, "catalog html")?;
            let cat = load(&file)?;
            let start = std::time::Instant::now();
            let files = catalog::html::write(&cat, &out)?;
            outln!(
                "wrote {} ({} entries, {} files) in {:.2} s",
                out.join("index.html").display(),
                cat.entries.len(),
                files,
                start.elapsed().as_secs_f64()
            );
        }
        CatalogCommand::Certificates { file, out } => {
            folder_output(&out, "catalog certificates")?;
            let cat = load(&file)?;
            catalog::certfiles::write(&cat, &out)?;
            outln!(
                "wrote {} in {}",
                catalog::certfiles::FILES.join(", "),
                out.display()
            );
        }
    }
    Ok(0)
}

fn print_entry(e: &Entry) -> Result<()> {
    outln!(
        "{}  {}  {} {}  sheets {:?}  {}  multiplicity {} orientable + {} non-orientable{}",
        e.id,
        e.name,
        e.kind.as_str(),
        catalog::html::degree_of(e),
        e.sheets,
        if e.orientable {
            "orientable"
        } else {
            "non-orientable only"
        },
        e.multiplicity.orientable,
        e.multiplicity.non_orientable,
        e.equivalent_to
            .as_ref()
            .map(|x| format!("  (equivalent to {x})"))
            .unwrap_or_default()
    );
    Ok(())
}

/// Runs `reebcat lookup`; exit code 1 when nothing matches.
pub fn run_lookup(a: LookupArgs) -> Result<i32> {
    // Of a split catalogue, an edge or vertex query reads one shard (its table of
    // the index); a signature query the shards of its family (`Index`).
    let (_, index) = load_index(a.catalog.as_deref(), false)?;
    let found = if let Some(t) = &a.signature {
        index.by_text(t)?
    } else if let Some(p) = &a.signature_json {
        let text = std::fs::read_to_string(p).map_err(|e| Error::io(p, e))?;
        let sig: reebcat::signature::RawSignature = serde_json::from_str(&text).map_err(|e| {
            Error::parse(
                p.display().to_string(),
                e.line(),
                format!("not a signature graph: {e}"),
            )
        })?;
        sig.validate()
            .map_err(|e| Error::Input(format!("{}: {e}", p.display())))?;
        index.by_signature(&sig)?
    } else if let Some(v) = &a.vertex {
        let (dtp, pairing) = (
            a.dtp.as_deref().unwrap_or(""),
            a.pairing.as_deref().unwrap_or(""),
        );
        index.by_vertex(v, dtp, pairing)?
    } else {
        let k = a.edge.unwrap_or(0);
        if 2 * k > index.bounds().edge_degree {
            return lookup_edge_by_theorem(&index, k, a.pairing.as_deref(), a.dot, a.json);
        }
        match a.pairing.as_deref() {
            Some(p) => index.by_edge(k, p)?,
            None => index.edge_type_entries(k)?,
        }
    };
    if a.json {
        outln!("{}", to_json_text(&found)?);
        return Ok(i32::from(found.is_empty()));
    }
    if found.is_empty() {
        outln!("not in the catalogue");
        return Ok(1);
    }
    for e in found {
        if a.dot {
            outln!("// {} {}", e.id, e.name);
            out!("{}", reebcat::export::signature_dot(&e.signature.graph));
        } else {
            print_entry(e)?;
        }
    }
    Ok(0)
}

/// `lookup --edge K` beyond the catalogue's edge degree: the class of the given
/// pairing, or every class of type `K`, from the edge-class theorem.
fn lookup_edge_by_theorem(index: &Index, k: u32, pairing: Option<&str>, dot: bool, json: bool) -> Result<i32> {
    let entries = index.edge_entries(k, pairing)?;
    if json {
        outln!("{}", to_json_text(&entries)?);
        return Ok(i32::from(entries.is_empty()));
    }
    outln!(
        "edge type {k} is beyond the catalogue's edge degree {}: answered by the edge-class theorem \
         (proofs/edge-classes.md); multiplicities are not counted",
        index.bounds().edge_degree
    );
    if entries.is_empty() {
        outln!("not an edge class (type {k} is regular or the pairing gives no Jacobi region)");
        return Ok(1);
    }
    for e in &entries {
        if dot {
            outln!("// {} {}", e.id, e.name);
            out!("{}", reebcat::export::signature_dot(&e.signature.graph));
        } else {
            let (a, b) = (e.sheets[0], e.sheets[2]);
            let realised = match reebcat::enumerate::edge_classes::realisable(k, a, b) {
                Some((true, true)) => "orientable and non-orientable pairings",
                Some((true, false)) => "orientable pairings only",
                _ => "non-orientable pairings only",
            };
            outln!("{}  {}  edge k={k}  sheets {:?}  {realised}  class {}", e.id, e.name, e.sheets, e.class);
            let pairs: Vec<String> = e.representative.pairing.iter().map(|[x, y]| format!("{x}-{y}")).collect();
            outln!("  representative pairing: {}", pairs.join(","));
        }
    }
    Ok(0)
}

fn entry_of<'a>(index: &'a Index, id: &str, path: &Path) -> Result<&'a Entry> {
    index.entry(id)?.ok_or_else(|| {
        let why = match reebcat::catalog::lookup::site_of_id(id) {
            None => " (an entry id is a kind and parameters, a dash and hex digits: E2-9c1df2e058, V9-b8ae6541b855e3ab)",
            Some(_) => "",
        };
        Error::Input(format!("no entry '{id}' in {}{why}", path.display()))
    })
}

/// What removing one sheet of an entry gives, for `reebcat simplify`.
struct Outcome<'a> {
    permitted: bool,
    /// The JSON `result`: "regular sheet", "entries", "not in the catalogue", …
    what: &'static str,
    /// The text after "minus R<i>.<x>: " (without the verdict).
    text: String,
    /// Sheets left when no Jacobi region is.
    sheets: Option<u32>,
    /// The resulting signature (marked text for a marked entry).
    graph: Option<String>,
    found: Vec<&'a Entry>,
}

/// [`Outcome`] of an entry of a closed kind (THEORY §5).
fn closed_outcome<'a>(index: &'a Index, removal: Removal) -> Result<Outcome<'a>> {
    let plain = |permitted, what, text: &str, sheets| Outcome {
        permitted,
        what,
        text: text.to_string(),
        sheets,
        graph: None,
        found: vec![],
    };
    Ok(match removal {
        Removal::Sheets(1) => plain(true, "regular sheet", "a regular sheet", Some(1)),
        Removal::Sheets(c) => plain(false, "sheets without a Jacobi region", &format!("{c} sheets and no Jacobi region"), Some(c)),
        Removal::NotLocal => plain(
            false,
            "a Jacobi region loses its singular point but stays singular",
            "a Jacobi region loses its singular point but stays singular",
            None,
        ),
        Removal::Graph(g) => {
            let found = index.by_canonical(&g)?;
            let what = if found.is_empty() { "not in the catalogue" } else { "entries" };
            let text = g.to_text();
            Outcome { permitted: !found.is_empty(), what, text: text.clone(), sheets: None, graph: Some(text), found }
        }
    })
}

/// [`Outcome`] of an entry of a marked kind (proofs/simplification.md): the
/// removal with marks, a result looked up with its marks.
fn marked_outcome<'a>(index: &'a Index, e: &Entry, i: usize, x: usize) -> Result<Outcome<'a>> {
    use catalog::simplify::MarkedRemoval;
    let mk = reebcat::signature::MarkedSignature::from_text(&e.signature.text)
        .map_err(|m| Error::Catalog(format!("entry {}: marked signature: {m}", e.id)))?;
    let removal = catalog::simplify::remove_sheets_marked(&mk, &[(i, x)])
        .ok_or_else(|| Error::Catalog(format!("entry {}: its marked signature is not a valid marked graph", e.id)))?;
    let plain = |permitted, what, text: String, sheets| Outcome { permitted, what, text, sheets, graph: None, found: vec![] };
    Ok(match removal {
        MarkedRemoval::Sheets { circles, arcs } if circles + arcs == 1 => {
            let kind = if arcs == 1 { "an arc sheet, its fibers ending on the boundary" } else { "a circle sheet" };
            plain(true, "regular sheet", format!("a regular sheet ({kind})"), Some(1))
        }
        MarkedRemoval::Sheets { circles, arcs } => plain(
            false,
            "sheets without a Jacobi region",
            format!("{} sheets ({circles} of circles, {arcs} of arcs) and no Jacobi region", circles + arcs),
            Some(circles + arcs),
        ),
        MarkedRemoval::LostSingular { region } => plain(
            false,
            "a Jacobi region loses its singular point but stays singular",
            format!("J{region} loses its singular point but stays singular"),
            None,
        ),
        MarkedRemoval::CutPassing { region } => plain(
            false,
            "a passing component keeps a sheet on one side only",
            format!("a component passing J{region} keeps a sheet on one side only (the sheet runs on through it: remove it whole)"),
            None,
        ),
        MarkedRemoval::Graph(g) => {
            let text = g.to_text();
            let mut found = index.by_marked_canonical(&text)?;
            if !g.has_arcs() {
                // No arc is left: the closed entries of that graph.
                found.extend(index.by_canonical(&g.graph.canonical())?);
            }
            let what = if found.is_empty() { "not in the catalogue" } else { "entries" };
            Outcome { permitted: !found.is_empty(), what, text: text.clone(), sheets: None, graph: Some(text), found }
        }
    })
}

/// Runs `reebcat simplify`.
pub fn run_simplify(a: SimplifyArgs) -> Result<i32> {
    let (path, index) = load_index(a.catalog.as_deref(), false)?;
    let e = entry_of(&index, &a.entry, &path)?;
    let (i, x) = parse_sheet(&a.sheet)?;
    let removal = remove_sheet(&e.signature.graph, i, x).ok_or_else(|| {
        Error::Input(format!(
            "entry {} has no sheet R{i}.{x} (its sheets: {}; `reebcat show {}` draws them)",
            e.id,
            catalog::show::sheet_names(&e.signature.graph).join(" "),
            e.id
        ))
    })?;
    let sheet = format!("R{i}.{x}");
    let o = if e.kind.is_marked() { marked_outcome(&index, e, i, x)? } else { closed_outcome(&index, removal)? };
    if a.json {
        let v = serde_json::json!({
            "entry": e.id,
            "sheet": sheet,
            "permitted": o.permitted,
            "result": o.what,
            "sheets": o.sheets,
            "signature": o.graph,
            "entries": o.found.iter().map(|f| f.id.as_str()).collect::<Vec<_>>(),
        });
        outln!("{}", to_json_text(&v)?);
        return Ok(0);
    }
    let verdict = if o.permitted { "(permitted)" } else { ": not permitted" };
    let what = if o.graph.is_some() && !o.permitted { format!("{} is not in the catalogue", o.text) } else { o.text.clone() };
    outln!("{} minus {sheet}: {what}{}{verdict}", e.id, if o.permitted { " " } else { "" });
    for f in o.found {
        print_entry(f)?;
    }
    Ok(0)
}

/// Runs `reebcat draw`.
pub fn run_draw(a: DrawArgs) -> Result<i32> {
    let (path, index) = load_index(a.catalog.as_deref(), false)?;
    let e = entry_of(&index, &a.entry, &path)?;
    write_output(&a.out, catalog::draw::entry_svg(e).as_bytes())?;
    note(is_stdout(&a.out), &format!("wrote {}", a.out.display()))?;
    Ok(0)
}

/// Runs `reebcat show`.
pub fn run_show(a: ShowArgs) -> Result<i32> {
    let (path, index) = load_index(a.catalog.as_deref(), false)?;
    let e = entry_of(&index, &a.entry, &path)?;
    if a.json {
        let mut v = serde_json::to_value(e).map_err(|e| Error::Internal(e.to_string()))?;
        v["sheet_names"] = serde_json::json!(catalog::show::sheet_names(&e.signature.graph));
        outln!("{}", to_json_text(&v)?);
        return Ok(0);
    }
    out!("{}", catalog::show::entry_text(e));
    Ok(0)
}
