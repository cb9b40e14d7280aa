//! Shared helpers of the CLI regression tests of issue 27 (`output_targets`,
//! `split_form_hardening`, `cli_answers`): running the binary and scratch folders.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// Runs the `reebcat` binary with `args` and the variables `env` added to its
/// environment: (exit code, standard output, standard error).
pub fn reebcat_env(args: &[&str], env: &[(&str, &Path)]) -> (i32, String, String) {
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_reebcat"));
    c.args(args).envs(env.iter().copied());
    let out = c.output().expect("the binary runs");
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    (out.status.code().unwrap_or(-1), text(&out.stdout), text(&out.stderr))
}

/// [`reebcat_env`] with the environment as it is.
pub fn reebcat(args: &[&str]) -> (i32, String, String) {
    reebcat_env(args, &[])
}

/// A fresh, empty scratch folder `reebcat-<test>-<name>-<pid>` in the system's
/// temporary folder.
pub fn scratch(test: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("reebcat-{test}-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A path as the `&str` an argument list takes.
pub fn s(p: &Path) -> &str {
    p.to_str().expect("scratch paths are UTF-8")
}

/// The published catalogue's folder (`catalog/v2/split`), with its index built:
/// the default catalogue of every command run without `--catalog`, which
/// answers from the index in milliseconds, but without it reads whole shards
/// (GBs for vertex degree 9) in every command. Built once if missing or stale
/// (about a minute; `.ci/run` builds it before the tests), as a user would with
/// `reebcat catalog index catalog/v2/split`.
pub fn published_with_index() -> PathBuf {
    static BUILT: std::sync::Mutex<bool> = std::sync::Mutex::new(false);
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("catalog/v2/split");
    let mut built = BUILT.lock().unwrap_or_else(|p| p.into_inner());
    if !*built {
        let indexed = reebcat::catalog::lookup::Index::load(&dir).is_ok_and(|i| i.note().is_none());
        if !indexed {
            let (code, _, err) = reebcat(&["catalog", "index", s(&dir)]);
            assert_eq!(code, 0, "building the index of {}: {err}", dir.display());
        }
        *built = true;
    }
    dir
}
