//! Issue 27, items 5 and 7: output files. A command writing two files checks both
//! before writing either, and a temporary file never writes through a symlink
//! planted at its path.

mod cli_support;

use std::path::PathBuf;

use cli_support::{reebcat, s, scratch};




const SMALL: [&str; 7] = ["enumerate", "--vertex-degree", "4", "--edge-degree", "4", "--crossing-type", "2"];

/// Item 5: `enumerate --binary --out x.json` with `x.bin` a directory was refused
/// only after `x.json` had been replaced.
#[test]
fn enumerate_binary_checks_both_targets_before_writing_either() {
    let d = scratch("targets", "enumerate");
    let json = d.join("x.json");
    std::fs::write(&json, "old").unwrap();
    std::fs::create_dir(d.join("x.bin")).unwrap();
    let (code, _, err) = reebcat(&[&SMALL[..], &["--binary", "-q", "--out", s(&json)]].concat());
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("x.bin") && err.contains("is a directory"), "{err}");
    assert_eq!(std::fs::read_to_string(&json).unwrap(), "old", "x.json must be left as it was");
}

/// Item 5, the same pair written by `catalog merge --binary`.
#[test]
fn merge_binary_checks_both_targets_before_writing_either() {
    let d = scratch("targets", "merge");
    let whole = d.join("whole.json");
    let (code, _, err) = reebcat(&[&SMALL[..], &["-q", "--out", s(&whole)]].concat());
    assert_eq!(code, 0, "{err}");
    let out = d.join("y.json");
    std::fs::write(&out, "old").unwrap();
    std::fs::create_dir(d.join("y.bin")).unwrap();
    let (code, _, err) = reebcat(&["catalog", "merge", s(&whole), "--binary", "--out", s(&out)]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is a directory"), "{err}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "old");
}

/// Item 7: a symlink planted at the temporary path `.x.json.<pid>.tmp` made the
/// write land in the link's target. The temporary file is now created
/// exclusively, never following a link, and the planted one is left alone.
#[test]
#[cfg(unix)]
fn a_symlink_planted_at_the_temporary_path_is_not_followed() {
    let d = scratch("targets", "symlink");
    let victim = d.join("victim.txt");
    std::fs::write(&victim, "precious").unwrap();
    let target = d.join("x.json");
    let planted = d.join(format!(".x.json.{}.tmp", std::process::id()));
    std::os::unix::fs::symlink(&victim, &planted).unwrap();
    reebcat::io::write_atomic(&target, b"new contents").unwrap();
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "new contents");
    assert!(!std::fs::symlink_metadata(&target).unwrap().file_type().is_symlink());
    assert!(std::fs::symlink_metadata(&planted).unwrap().file_type().is_symlink(), "not ours to remove");
    let left: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp") && !planted.ends_with(n))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
}

/// Item 7: a stale temporary file of a killed run with the same process id
/// (a regular file) is neither truncated nor in the way.
#[test]
fn a_stale_temporary_file_is_left_and_another_name_used() {
    let d = scratch("targets", "stale");
    let target = d.join("y.json");
    let stale = d.join(format!(".y.json.{}.tmp", std::process::id()));
    std::fs::write(&stale, "another run's").unwrap();
    reebcat::io::write_atomic(&target, b"fresh").unwrap();
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "fresh");
    assert_eq!(std::fs::read_to_string(&stale).unwrap(), "another run's");
}

/// A one-point grid (enough for a `.vtu` file).
fn point_grid(x: f64) -> reebcat::io::VtuGrid {
    reebcat::io::VtuGrid {
        points: vec![[x, 0.0, 0.0]],
        cells: vec![(1, vec![0])],
        point_data: Vec::new(),
        cell_data: Vec::new(),
        field_data: Vec::new(),
    }
}

/// Item 4: `classify --out D/census.vtu` when `census.jacobi.vtu` cannot be
/// written (a full disk; here every temporary name of it is taken) replaced
/// `census.vtu` alone, leaving the new run's mesh beside the old run's Jacobi set.
/// Both are now written in full before either replaces its target.
#[test]
fn a_census_pair_is_replaced_together_or_not_at_all() {
    use reebcat::export::census_vtu::{jacobi_path, write_census_vtu, CensusGrids};
    let d = scratch("targets", "pair");
    let out = d.join("census.vtu");
    std::fs::write(&out, "old mesh").unwrap();
    std::fs::write(jacobi_path(&out), "old jacobi").unwrap();
    let pid = std::process::id();
    let taken: Vec<PathBuf> = std::iter::once(d.join(format!(".census.jacobi.vtu.{pid}.tmp")))
        .chain((1..64).map(|i| d.join(format!(".census.jacobi.vtu.{pid}.{i}.tmp"))))
        .collect();
    for t in &taken {
        std::fs::write(t, "").unwrap();
    }
    let grids = CensusGrids { mesh: point_grid(1.0), jacobi: point_grid(2.0) };
    assert!(write_census_vtu(&out, &grids).is_err());
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "old mesh", "census.vtu replaced alone");
    assert_eq!(std::fs::read_to_string(jacobi_path(&out)).unwrap(), "old jacobi");
    for t in &taken {
        std::fs::remove_file(t).unwrap();
    }
    write_census_vtu(&out, &grids).unwrap();
    // Binary appended data: the files are read as bytes, each a grid that reads back.
    assert_eq!(reebcat::io::read_vtu_grid(&out).unwrap(), grids.mesh);
    assert_eq!(reebcat::io::read_vtu_grid(&jacobi_path(&out)).unwrap(), grids.jacobi);
    let left: Vec<_> = std::fs::read_dir(&d).unwrap().filter(|e| e.as_ref().unwrap().file_name().to_string_lossy().ends_with(".tmp")).collect();
    assert!(left.is_empty(), "{left:?}");
}
