//! The module graph of `src/` (ARCHITECTURE.md): no module imports a module that
//! imports it back. Read from the source text: `crate::a::b` and `super::c` paths
//! outside comments and test modules, resolved to the longest module prefix.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

type Module = Vec<String>;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// `src/a/b.rs` → `[a, b]`, `src/a/mod.rs` → `[a]`, `src/lib.rs` → `[]`.
fn module_of(src: &Path, file: &Path) -> Module {
    let rel = file.strip_prefix(src).unwrap().with_extension("");
    let mut m: Module = rel.iter().map(|c| c.to_string_lossy().into_owned()).collect();
    if matches!(m.last().map(String::as_str), Some("mod" | "lib" | "main")) {
        m.pop();
    }
    m
}

/// The modules `file` refers to by path.
fn imports(src: &Path, file: &Path, modules: &BTreeSet<Module>) -> BTreeSet<Module> {
    let me = module_of(src, file);
    let text = std::fs::read_to_string(file).unwrap();
    let code = text.split("#[cfg(test)]").next().unwrap_or("");
    let mut out = BTreeSet::new();
    for line in code.lines().filter(|l| !l.trim_start().starts_with("//")) {
        for (at, base) in line.match_indices("crate::").map(|(i, _)| (i, "crate")).chain(line.match_indices("super::").map(|(i, _)| (i, "super"))) {
            if at > 0 && line.as_bytes()[at - 1].is_ascii_alphanumeric() {
                continue;
            }
            // `super` of `a::b` (file a/b.rs) and of `a` (a/mod.rs) alike: drop the last name.
            let mut path: Module = match base {
                "crate" => Vec::new(),
                _ => me[..me.len().saturating_sub(1)].to_vec(),
            };
            let rest = &line[at + base.len() + 2..];
            let mut best = None;
            for seg in rest.split("::") {
                let name: String = seg.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                if name.is_empty() {
                    break;
                }
                path.push(name);
                if modules.contains(&path) {
                    best = Some(path.clone());
                }
            }
            if let Some(b) = best.filter(|b| *b != me && !b.is_empty()) {
                out.insert(b);
            }
        }
    }
    out
}

#[test]
fn no_module_imports_one_that_imports_it_back() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let modules: BTreeSet<Module> = files.iter().map(|f| module_of(&src, f)).collect();
    let deps: BTreeMap<Module, BTreeSet<Module>> =
        files.iter().map(|f| (module_of(&src, f), imports(&src, f, &modules))).collect();
    assert!(deps.values().map(BTreeSet::len).sum::<usize>() > 100, "the scan found the imports");
    let mut cycles = Vec::new();
    for (a, ds) in &deps {
        for b in ds {
            if a < b && deps.get(b).is_some_and(|e| e.contains(a)) {
                cycles.push(format!("{} <-> {}", a.join("::"), b.join("::")));
            }
        }
    }
    assert!(cycles.is_empty(), "import cycles: {cycles:?}");
}
