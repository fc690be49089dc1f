//! The Rust of each demo, embedded at build time, for readers who want to see how it is
//! done: the demo's type, its constants and its `BookDemo` (or `Variant`) impl, cut from the
//! chapter's source file.

/// Each chapter's source file, by chapter number.
const CHAPTERS: [(u8, &str); 18] = [
    (2, include_str!("chapters/ch02.rs")),
    (3, include_str!("chapters/ch03.rs")),
    (4, include_str!("chapters/ch04.rs")),
    (5, include_str!("chapters/ch05.rs")),
    (6, include_str!("chapters/ch06.rs")),
    (7, include_str!("chapters/ch07.rs")),
    (8, include_str!("chapters/ch08.rs")),
    (9, include_str!("chapters/ch09.rs")),
    (10, include_str!("chapters/ch10.rs")),
    (11, include_str!("chapters/ch11.rs")),
    (12, include_str!("chapters/ch12.rs")),
    (13, include_str!("chapters/ch13.rs")),
    (14, include_str!("chapters/ch14.rs")),
    (15, include_str!("chapters/ch15.rs")),
    (16, include_str!("chapters/ch16.rs")),
    (17, include_str!("chapters/ch17.rs")),
    (18, include_str!("chapters/ch18.rs")),
    (19, include_str!("chapters/ch19.rs")),
];

/// A demo's code as shown to a reader.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DemoSource {
    /// The Rust type that implements the demo.
    pub type_name: String,
    /// The source file it comes from, relative to the demos crate.
    pub file: String,
    /// The type's definition (with its doc comment), its parameter struct, and its impl,
    /// separated by blank lines.
    pub code: String,
}

/// The code of the demo with this id, or `None` for an id no chapter file declares.
pub fn source_of(id: &str) -> Option<DemoSource> {
    let needle = format!("\"{id}\"");
    let (chapter, text) = CHAPTERS.iter().find(|(_, t)| t.contains(&needle))?;
    let at = text.find(&needle)?;
    // The INFO constant sits inside the impl of the demo's type.
    let (impl_start, type_name) = last_impl_before(text, at)?;
    let impl_block = braced_item(text, impl_start)?;
    let mut parts = Vec::new();
    if let Some(def) = type_definition(text, &type_name) {
        parts.push(def);
    }
    if let Some(params) = params_type(impl_block).and_then(|p| params_block(text, &p)) {
        parts.insert(0, params);
    }
    parts.push(impl_block.to_string());
    Some(DemoSource {
        type_name,
        file: format!("src/chapters/ch{chapter:02}.rs"),
        code: parts.join("\n\n"),
    })
}

/// Where the last `impl BookDemo for T` or `impl Variant for T` before `at` starts, and `T`.
fn last_impl_before(text: &str, at: usize) -> Option<(usize, String)> {
    let head = &text[..at];
    let start = ["impl BookDemo for ", "impl Variant for "]
        .iter()
        .filter_map(|p| head.rfind(p).map(|i| (i, p.len())))
        .max()?;
    let name: String = text[start.0 + start.1..]
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect();
    (!name.is_empty()).then_some((start.0, name))
}

/// The item starting at `start` up to its matching closing brace (or its `;` for a unit
/// struct), ignoring braces in strings, chars and comments well enough for this crate's code.
fn braced_item(text: &str, start: usize) -> Option<&str> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut i = start;
    let mut in_str = false;
    while i < bytes.len() {
        let c = bytes[i];
        if in_str {
            if c == b'\\' {
                i += 1;
            } else if c == b'"' {
                in_str = false;
            }
        } else if c == b'"' {
            in_str = true;
        } else if c == b'/' && bytes.get(i + 1) == Some(&b'/') {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
        } else if c == b'\'' && bytes.get(i + 2) == Some(&b'\'') {
            i += 2;
        } else if c == b'{' {
            depth += 1;
        } else if c == b'}' {
            depth = depth.checked_sub(1)?;
            if depth == 0 {
                return text.get(start..=i);
            }
        } else if c == b';' && depth == 0 {
            return text.get(start..=i);
        }
        i += 1;
    }
    None
}

/// The start of the doc comment and attributes right above the line at `at`.
fn with_docs(text: &str, at: usize) -> usize {
    let mut start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    loop {
        let Some(prev_end) = start.checked_sub(1) else { return start };
        let prev_start = text[..prev_end].rfind('\n').map_or(0, |i| i + 1);
        let line = text[prev_start..prev_end].trim_start();
        if line.starts_with("///") || line.starts_with("#[") {
            start = prev_start;
        } else {
            return start;
        }
    }
}

/// `pub struct T …` with its doc comment and derives.
fn type_definition(text: &str, name: &str) -> Option<String> {
    let key = format!("pub struct {name}");
    let at = text
        .match_indices(&key)
        .map(|(i, _)| i)
        .find(|&i| text[i + key.len()..].starts_with(|c: char| !c.is_alphanumeric() && c != '_'))?;
    let start = with_docs(text, at);
    Some(braced_item(text, start)?.to_string())
}

/// The `type Params = P;` of an impl, unless it is `()`.
fn params_type(block: &str) -> Option<String> {
    let at = block.find("type Params = ")? + "type Params = ".len();
    let name: String =
        block[at..].chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
    (!name.is_empty()).then_some(name)
}

/// The `params!` invocation that declares `P` (or `None` for a struct declared otherwise).
fn params_block(text: &str, name: &str) -> Option<String> {
    let key = format!("pub struct {name} {{");
    let at = text.find(&key)?;
    let open = text[..at].rfind("params! {")?;
    let start = text[..open].rfind('\n').map_or(0, |i| i + 1);
    Some(braced_item(text, start)?.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_demo_has_its_code() {
        for entry in crate::catalog() {
            let src = source_of(entry.info.id).unwrap_or_else(|| panic!("{}", entry.info.id));
            let impl_line = if entry.variant_of.is_some() {
                format!("impl Variant for {}", src.type_name)
            } else {
                format!("impl BookDemo for {}", src.type_name)
            };
            assert!(src.code.contains(&impl_line), "{}: {}", entry.info.id, src.code);
            assert!(src.code.contains(&format!("\"{}\"", entry.info.id)));
            assert!(src.code.trim_end().ends_with('}'), "{}: cut short", entry.info.id);
            assert_eq!(src.file, format!("src/chapters/ch{:02}.rs", entry.info.chapter));
        }
    }

    #[test]
    fn a_demo_shows_its_type_constants_and_impl() {
        let src = source_of("ch07-throwing").unwrap();
        assert_eq!(src.type_name, "Throwing");
        let (params, def, imp) = (
            src.code.find("pub struct ThrowingParams").unwrap(),
            src.code.find("pub struct Throwing {").unwrap(),
            src.code.find("impl BookDemo for Throwing").unwrap(),
        );
        assert!(params < def && def < imp, "constants, then the type, then the impl");
        assert!(src.code.contains("pub gravity: f64 = 0.5"));
        assert!(src.code.contains("fn enter_frame"));
        assert!(!src.code.contains("impl BookDemo for DragAndMove"), "only this demo");
        assert_eq!(source_of("no-such-demo"), None);
    }
}
