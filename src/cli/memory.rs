//! `--max-memory` and the memory note of `classify` and `reeb-space` (issue 27,
//! item 14): the census's [`Estimate`] against a bound, before the expensive
//! stage. With `--max-memory SIZE` a run estimated above it is refused (exit 2);
//! without, a run estimated above the memory the system has available
//! (`MemAvailable` of `/proc/meminfo`) gets a warning on standard error, and a
//! long one (over a minute) a note, both before it starts.

use reebcat::classify::Estimate;
use reebcat::{Error, Result};

/// Parses a size: bytes, or a number with `K`, `M`, `G` or `T` (powers of 1024,
/// an optional `B` or `iB` after), e.g. `4G`, `512M`, `1.5GiB`.
pub fn parse_size(text: &str) -> std::result::Result<u64, String> {
    let t = text.trim();
    let digits = t.find(|c: char| !(c.is_ascii_digit() || c == '.')).unwrap_or(t.len());
    let (num, unit) = t.split_at(digits);
    if num.is_empty() {
        return Err(format!("'{text}': expected a size such as 4G, 512M or 1000000"));
    }
    let scale: u64 = match unit.trim().to_ascii_uppercase().as_str() {
        "" | "B" => 1,
        "K" | "KB" | "KIB" => 1 << 10,
        "M" | "MB" | "MIB" => 1 << 20,
        "G" | "GB" | "GIB" => 1 << 30,
        "T" | "TB" | "TIB" => 1 << 40,
        u => return Err(format!("'{text}': unknown unit '{u}' (give bytes, or K, M, G, T)")),
    };
    let x: f64 = num.parse().map_err(|_| format!("'{text}': expected a size such as 4G, 512M or 1000000"))?;
    let bytes = x * scale as f64;
    if !bytes.is_finite() || bytes < 1.0 || bytes > u64::MAX as f64 {
        return Err(format!("'{text}': a size of at least one byte"));
    }
    Ok(bytes as u64)
}

/// A size for people: `1.5 GB`, `300 MB`, `12 kB` (powers of 1024).
pub fn human(bytes: u64) -> String {
    let b = bytes as f64;
    let (v, u) = match bytes {
        0..=1023 => return format!("{bytes} B"),
        1024..=1_048_575 => (b / 1024.0, "kB"),
        1_048_576..=1_073_741_823 => (b / 1_048_576.0, "MB"),
        _ => (b / 1_073_741_824.0, "GB"),
    };
    if v < 10.0 {
        format!("{v:.1} {u}")
    } else {
        format!("{v:.0} {u}")
    }
}

/// A duration for people: `40 s`, `12 min`, `3.2 h`.
fn duration(secs: f64) -> String {
    if secs < 90.0 {
        format!("{secs:.0} s")
    } else if secs < 5400.0 {
        format!("{:.0} min", secs / 60.0)
    } else {
        format!("{:.1} h", secs / 3600.0)
    }
}

/// A `/proc` value in kB (`MemAvailable:` of `/proc/meminfo`, `VmRSS:` of
/// `/proc/self/status`), in bytes; `None` where there is no `/proc`.
fn proc_kb(file: &str, key: &str) -> Option<u64> {
    let text = std::fs::read_to_string(file).ok()?;
    let line = text.lines().find(|l| l.starts_with(key))?;
    let kb: u64 = line[key.len()..].trim().trim_end_matches("kB").trim().parse().ok()?;
    Some(kb * 1024)
}

/// What the estimate says, as one sentence.
fn describe(what: &str, e: &Estimate, now: u64) -> String {
    format!(
        "{what}: the census needs about {} ({} now, and about {} items; {} crossings of Jacobi edge images, \
         {} of them walked, estimated from {} crossings among {} pairs tested) and about {} on {} threads",
        human(now + e.bytes),
        human(now),
        e.items,
        e.crossings,
        e.walked,
        e.sampled,
        e.pairs_tested,
        duration(e.seconds),
        rayon::current_num_threads()
    )
}

/// The check run on the census's estimate: refuses a run above `max` (bytes, the
/// process's present size included), warns of one above the memory available,
/// notes a long one unless `quiet`.
pub fn check(what: &str, e: &Estimate, max: Option<u64>, quiet: bool) -> Result<()> {
    let now = proc_kb("/proc/self/status", "VmRSS:").unwrap_or(0);
    let need = now + e.bytes;
    if let Some(max) = max {
        if need > max {
            return Err(Error::Input(format!(
                "{}, more than --max-memory {}: not started (a larger --max-memory runs it)",
                describe(what, e, now),
                human(max)
            )));
        }
    }
    match proc_kb("/proc/meminfo", "MemAvailable:") {
        Some(avail) if e.bytes > avail => {
            eprintln!(
                "warning: {}, more than the {} available: it may be killed for want of memory \
                 (--max-memory SIZE refuses such a run before it starts)",
                describe(what, e, now),
                human(avail)
            );
        }
        _ if e.seconds > 60.0 && !quiet => eprintln!("note: {}", describe(what, e, now)),
        _ => {}
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_with_units_and_refuse_nonsense() {
        assert_eq!(parse_size("4G"), Ok(4 << 30));
        assert_eq!(parse_size("512M"), Ok(512 << 20));
        assert_eq!(parse_size("1.5GiB"), Ok(3 << 29));
        assert_eq!(parse_size("1000"), Ok(1000));
        assert_eq!(parse_size("64 kB"), Ok(64 << 10));
        for bad in ["", "G", "4X", "-1G", "0", "1e400"] {
            assert!(parse_size(bad).is_err(), "{bad}");
        }
        assert_eq!(human(3 << 29), "1.5 GB");
        assert_eq!(human(300 << 20), "300 MB");
    }
}
