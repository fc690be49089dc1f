//! What the app remembers between runs: the demo last used. A plain `key value` text file
//! in the user's config directory; a missing or unreadable file is a first run.

use std::path::{Path, PathBuf};

/// Where the settings live: `$XDG_CONFIG_HOME/kinetica/sandbox.txt`, else
/// `$HOME/.config/kinetica/sandbox.txt`; `None` when neither is set.
pub fn default_path() -> Option<PathBuf> {
    let dir = std::env::var_os("XDG_CONFIG_HOME")
        .filter(|s| !s.is_empty())
        .map(PathBuf::from)
        .or_else(|| {
            std::env::var_os("HOME")
                .filter(|s| !s.is_empty())
                .map(|h| Path::new(&h).join(".config"))
        })?;
    Some(dir.join("kinetica").join("sandbox.txt"))
}

/// The demo id saved at `path`, if any.
pub fn last_demo(path: &Path) -> Option<String> {
    let text = std::fs::read_to_string(path).ok()?;
    text.lines().find_map(|l| l.strip_prefix("last_demo ")).map(|s| s.trim().to_string())
}

/// Saves `id` as the demo last used (best effort: an unwritable config is not an error the
/// user needs to see every time they switch demos).
pub fn save_last_demo(path: &Path, id: &str) {
    if let Some(dir) = path.parent() {
        let _ = std::fs::create_dir_all(dir);
    }
    let _ = std::fs::write(path, format!("last_demo {id}\n"));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_last_demo_round_trips() {
        let dir = std::env::temp_dir().join(format!("kinetica-settings-{}", std::process::id()));
        let path = dir.join("kinetica/sandbox.txt");
        assert_eq!(last_demo(&path), None, "first run");
        save_last_demo(&path, "ch07-throwing");
        assert_eq!(last_demo(&path).as_deref(), Some("ch07-throwing"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
