//! The README's tour runs as written (issue 26, item 6), so the README cannot
//! drift from the binary: every line of a ```` ```sh ```` block of README.md that
//! starts with `reebcat ` is run by `sh` against the built binary, in order, in a
//! scratch folder that holds links to the repository's `catalog/v1`,
//! `catalog/v2`, `fixtures` and `proofs` (so paths read as in a clone, and
//! nothing is written into the clone). A command fails the test when it exits
//! non-zero or when a file it names as output (`--out`, `--dot`, `--svg`,
//! `--vtu`, `> FILE`) is not there afterwards.
//!
//! Long commands carry the marker the README's tour explains: a comment ending
//! in `[tour: OPTIONS]` — the test runs the command with each of those options in
//! place of the option of the same name, or added when the command has none
//! (`--subset vertex` for a `catalog verify`, a lower `--vertex-degree`), and a
//! word `FROM=>TO` in place of the argument `FROM` (a smaller folder). The
//! marker is in the README beside the command, so what is tested is what is read.

mod cli_support;

use std::path::{Path, PathBuf};
use std::time::Instant;

use cli_support::{published_with_index, scratch};

/// The options whose value names a file the command writes.
const OUTPUT_FLAGS: [&str; 4] = ["--out", "--dot", "--svg", "--vtu"];

/// One tour command: the README's line, its shell words, and the options of its
/// `[tour: …]` marker.
#[derive(Debug, PartialEq)]
struct TourCommand {
    line: String,
    words: Vec<String>,
    marker: Vec<String>,
}

/// Splits a shell line into words (single and double quotes, no escapes: what
/// the README uses) and the comment after an unquoted `#` that starts a word.
fn shell_words(line: &str) -> (Vec<String>, Option<String>) {
    let (mut words, mut cur, mut quote, mut in_word) = (Vec::new(), String::new(), None, false);
    let mut chars = line.char_indices();
    while let Some((i, c)) = chars.next() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => cur.push(c),
            (None, '\'' | '"') => {
                quote = Some(c);
                in_word = true;
            }
            (None, '#') if !in_word => return (words, Some(line[i + 1..].trim().to_string())),
            (None, c) if c.is_whitespace() => {
                if in_word {
                    words.push(std::mem::take(&mut cur));
                    in_word = false;
                }
            }
            (None, c) => {
                cur.push(c);
                in_word = true;
            }
        }
    }
    if in_word {
        words.push(cur);
    }
    (words, None)
}

/// The tour: every `reebcat …` line of the README's ```` ```sh ```` blocks, a
/// line ending in `\` continued on the next as the shell does.
fn tour(readme: &str) -> Vec<TourCommand> {
    let mut out = Vec::new();
    let mut in_sh = false;
    let mut pending = String::new();
    for line in readme.lines() {
        let t = line.trim();
        if t.starts_with("```") {
            in_sh = !in_sh && t == "```sh";
            pending.clear();
            continue;
        }
        if !in_sh {
            continue;
        }
        if let Some(head) = t.strip_suffix('\\') {
            pending.push_str(head.trim_end());
            pending.push(' ');
            continue;
        }
        let joined = std::mem::take(&mut pending) + t;
        let t = joined.as_str();
        if !t.starts_with("reebcat ") {
            continue;
        }
        let (words, comment) = shell_words(t);
        let marker = comment
            .as_deref()
            .and_then(|c| c.rsplit_once("[tour:"))
            .map(|(_, m)| shell_words(m.trim_end().trim_end_matches(']')).0)
            .unwrap_or_default();
        out.push(TourCommand { line: t.to_string(), words, marker });
    }
    out
}

/// The words the test runs: `words` with each option of `marker` (a flag and
/// the value that follows it, if any) in place of the same flag's value, or added
/// before a redirection when the command does not have that flag; a marker word
/// `FROM=>TO` puts `TO` in place of the word `FROM` (which must be there).
fn shortened(words: &[String], marker: &[String]) -> Vec<String> {
    let mut w = words.to_vec();
    let mut i = 0;
    while i < marker.len() {
        if let Some((from, to)) = marker[i].split_once("=>") {
            match w.iter_mut().find(|x| *x == from) {
                Some(x) => *x = to.to_string(),
                // A marker naming a word the command lacks: run it so, and fail.
                None => w.push(marker[i].clone()),
            }
            i += 1;
            continue;
        }
        let flag = &marker[i];
        let value = marker.get(i + 1).filter(|v| !v.starts_with("--"));
        i += 1 + usize::from(value.is_some());
        match w.iter().position(|x| x == flag) {
            Some(at) => {
                if let Some(v) = value {
                    w[at + 1] = v.clone();
                }
            }
            None => {
                let at = w.iter().position(|x| x == ">").unwrap_or(w.len());
                w.splice(at..at, std::iter::once(flag.clone()).chain(value.cloned()));
            }
        }
    }
    w
}

/// The files a command names as its outputs.
fn outputs(words: &[String]) -> Vec<String> {
    words
        .windows(2)
        .filter(|p| (OUTPUT_FLAGS.contains(&p[0].as_str()) || p[0] == ">") && p[1] != "-")
        .map(|p| p[1].clone())
        .collect()
}

/// The outputs of `names` that are not in `dir` (a file, or a folder for `DIR/`).
fn missing(dir: &Path, names: &[String]) -> Vec<String> {
    names.iter().filter(|n| !dir.join(n).exists()).cloned().collect()
}

/// A word quoted for `sh` (the redirection left bare).
fn quoted(w: &str) -> String {
    if w == ">" {
        w.to_string()
    } else {
        format!("'{}'", w.replace('\'', r"'\''"))
    }
}

/// Runs one command in `dir` with the binary first on the `PATH` and no user data
/// folder (so the catalogue is the clone's, through the links); `Err` says why it
/// failed.
fn run(dir: &Path, cmd: &TourCommand) -> Result<(), String> {
    let words = shortened(&cmd.words, &cmd.marker);
    let script: Vec<String> = words.iter().map(|w| quoted(w)).collect();
    let bin = PathBuf::from(env!("CARGO_BIN_EXE_reebcat"));
    let path = std::env::join_paths(
        std::iter::once(bin.parent().unwrap().to_path_buf()).chain(std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default())),
    )
    .unwrap();
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg(script.join(" "))
        .current_dir(dir)
        .env("PATH", path)
        .env("XDG_DATA_HOME", dir.join(".no-user-data"))
        .env_remove("REEBCAT_CATALOG")
        .output()
        .map_err(|e| format!("sh: {e}"))?;
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        let tail: Vec<&str> = err.lines().rev().take(5).collect::<Vec<_>>().into_iter().rev().collect();
        return Err(format!("exit {:?}: {}", out.status.code(), tail.join(" | ")));
    }
    let gone = missing(dir, &outputs(&words));
    if !gone.is_empty() {
        return Err(format!("named output not written: {}", gone.join(", ")));
    }
    Ok(())
}

/// A scratch folder laid out like a clone for the tour.
fn tour_dir() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let d = scratch("readme_tour", "run");
    std::fs::create_dir_all(d.join("catalog")).unwrap();
    std::fs::create_dir_all(d.join("docs")).unwrap();
    for link in ["catalog/v1", "catalog/v2", "fixtures", "proofs"] {
        std::os::unix::fs::symlink(root.join(link), d.join(link)).unwrap();
    }
    d
}

#[test]
fn every_command_of_the_readme_tour_runs_and_writes_what_it_names() {
    published_with_index();
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let cmds = tour(&readme);
    assert!(cmds.len() >= 30, "the tour has {} commands: is the README's ```sh block found?", cmds.len());
    let dir = tour_dir();
    let mut failures = Vec::new();
    for cmd in &cmds {
        let start = Instant::now();
        let r = run(&dir, cmd);
        eprintln!("{:>6.1} s  {}  {}", start.elapsed().as_secs_f64(), if r.is_ok() { "ok  " } else { "FAIL" }, cmd.line);
        if let Err(e) = r {
            failures.push(format!("{}\n    {e}", cmd.line));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(failures.is_empty(), "README tour commands that fail:\n{}", failures.join("\n"));
}

#[test]
fn the_tour_reader_splits_words_markers_and_outputs() {
    let readme = "text\n```sh\nreebcat a \"x;y z\" --out o.json   # note [tour: --n 2 --quick]\nreebcat b > e.svg # c\ncargo x\n```\n```python\nreebcat no\n```\n";
    let cmds = tour(readme);
    assert_eq!(cmds.len(), 2);
    assert_eq!(cmds[0].words, ["reebcat", "a", "x;y z", "--out", "o.json"]);
    assert_eq!(cmds[0].marker, ["--n", "2", "--quick"]);
    assert_eq!(shortened(&cmds[0].words, &cmds[0].marker), ["reebcat", "a", "x;y z", "--out", "o.json", "--n", "2", "--quick"]);
    assert_eq!(shortened(&["reebcat".into(), "--n".into(), "9".into(), ">".into(), "f".into()], &["--n".into(), "2".into(), "--q".into()]),
        ["reebcat", "--n", "2", "--q", ">", "f"]);
    assert_eq!(shortened(&["reebcat".into(), "dir".into()], &["dir=>small".into(), "--q".into()]), ["reebcat", "small", "--q"]);
    assert_eq!(shortened(&["reebcat".into()], &["dir=>small".into()]), ["reebcat", "dir=>small"]);
    assert_eq!(outputs(&cmds[0].words), ["o.json"]);
    assert_eq!(outputs(&cmds[1].words), ["e.svg"]);
    assert_eq!(outputs(&["reebcat".into(), "--out".into(), "-".into()]), Vec::<String>::new());
    // A continued line is one command.
    let cont = tour("```sh\nreebcat c --a 1 \\\n    --svg s.svg\n```\n");
    assert_eq!(cont.len(), 1);
    assert_eq!(cont[0].words, ["reebcat", "c", "--a", "1", "--svg", "s.svg"]);
}

#[test]
fn a_failing_command_or_a_missing_output_fails_the_tour() {
    let dir = scratch("readme_tour", "fail");
    let cmd = |line: &str| tour(&format!("```sh\n{line}\n```\n")).pop().unwrap();
    assert!(run(&dir, &cmd("reebcat spheres --vertices 6 --count > n.txt")).is_ok());
    let e = run(&dir, &cmd("reebcat spheres --vertices 6 --no-such-flag")).unwrap_err();
    assert!(e.starts_with("exit Some(2)"), "{e}");
    // The marker's options are what runs: a valid command made to fail by one.
    let e = run(&dir, &cmd("reebcat spheres --vertices 6 --count   # [tour: --vertices x]")).unwrap_err();
    assert!(e.starts_with("exit Some(2)"), "{e}");
    // What a command names and did not write is missing.
    assert_eq!(missing(&dir, &["n.txt".into(), "never.txt".into()]), ["never.txt"]);
    let _ = std::fs::remove_dir_all(&dir);
}
