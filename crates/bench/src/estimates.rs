//! Criterion's saved results: every `new/benchmark.json` + `new/estimates.json` pair under a
//! criterion output folder, indexed by the benchmark's full id (`group/function/value`).
//!
//! The two files are flat enough that a few string searches read them; that keeps the report
//! free of a JSON dependency.

use std::collections::BTreeMap;
use std::path::Path;

/// Median time in nanoseconds, keyed by criterion's full id.
pub type Medians = BTreeMap<String, f64>;

/// The string value of `"key":"…"` in `json`, unescaping `\"` and `\\`.
fn string_field(json: &str, key: &str) -> Option<String> {
    let pat = format!("\"{key}\":\"");
    let start = json.find(&pat)? + pat.len();
    let mut out = String::new();
    let mut chars = json[start..].chars();
    while let Some(c) = chars.next() {
        match c {
            '"' => return Some(out),
            '\\' => out.push(chars.next()?),
            c => out.push(c),
        }
    }
    None
}

/// The median's point estimate in an `estimates.json`.
pub fn median_of(estimates: &str) -> Option<f64> {
    let at = estimates.find("\"median\"")?;
    let rest = &estimates[at..];
    let pat = "\"point_estimate\":";
    let start = rest.find(pat)? + pat.len();
    let num: String = rest[start..]
        .chars()
        .skip_while(|c| c.is_whitespace())
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'))
        .collect();
    num.parse().ok().filter(|v: &f64| v.is_finite())
}

/// Reads every benchmark under `root` (criterion's output folder). A missing folder gives an
/// empty map; unreadable or malformed entries are skipped.
pub fn read_all(root: &Path) -> Medians {
    let mut out = Medians::new();
    visit(root, &mut out, 0);
    out
}

fn visit(dir: &Path, out: &mut Medians, depth: usize) {
    // Criterion nests group/function/value/new: a few levels are enough, and the bound keeps
    // a symlink loop from recursing forever.
    if depth > 6 {
        return;
    }
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let path = e.path();
        if !path.is_dir() {
            continue;
        }
        if path.file_name().is_some_and(|n| n == "new") {
            let bench = std::fs::read_to_string(path.join("benchmark.json"));
            let est = std::fs::read_to_string(path.join("estimates.json"));
            if let (Ok(b), Ok(e)) = (bench, est)
                && let (Some(id), Some(m)) = (string_field(&b, "full_id"), median_of(&e))
            {
                out.insert(id, m);
            }
        } else {
            visit(&path, out, depth + 1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_criterion_files() {
        let b = r#"{"group_id":"g","function_id":"f (baseline)","value_str":"10","throughput":null,"full_id":"g/f (baseline)/10","directory_name":"g/f (baseline)/10","title":"g/f (baseline)/10"}"#;
        assert_eq!(string_field(b, "full_id").as_deref(), Some("g/f (baseline)/10"));
        let e = r#"{"mean":{"confidence_interval":{"confidence_level":0.95,"lower_bound":1.0,"upper_bound":2.0},"point_estimate":1.5,"standard_error":0.1},"median":{"confidence_interval":{"confidence_level":0.95,"lower_bound":1.0,"upper_bound":2.0},"point_estimate":1234.5e1,"standard_error":0.2}}"#;
        assert_eq!(median_of(e), Some(12345.0));
        assert_eq!(median_of("{}"), None);
        assert_eq!(string_field(r#"{"full_id":"a\"b"}"#, "full_id").as_deref(), Some("a\"b"));
        assert_eq!(string_field(r#"{"full_id":"open"#, "full_id"), None);
    }

    #[test]
    fn missing_folder_is_empty() {
        assert!(read_all(Path::new("/nonexistent/criterion")).is_empty());
    }
}
