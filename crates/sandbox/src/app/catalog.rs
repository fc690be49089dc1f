//! The catalog panel: 216 demos by chapter, variants under the demo whose code they run, and
//! a search box that opens, moves through and clears its matches from the keyboard.

use eframe::egui::{self, Key};
use kinetica_demos::{self as demos, DemoEntry};

/// The catalog's own state: the search and the highlighted match.
#[derive(Debug, Default)]
pub struct Catalog {
    /// The search text.
    pub search: String,
    /// Which match the arrow keys have highlighted (an index into the matches).
    pub highlighted: usize,
    /// Scroll the list to the open demo on the next frame (at start, after `--demo`, and
    /// after a search opened one).
    pub scroll_to_open: bool,
}

/// The search box's id, so a shortcut can give it the keyboard.
pub fn search_id() -> egui::Id {
    egui::Id::unique("catalog-search")
}

/// Whether `entry` matches a lower-case search `needle` (its id, name or description).
pub fn matches(entry: &DemoEntry, needle: &str) -> bool {
    let i = entry.info;
    needle.is_empty()
        || [i.id, i.name, i.description].iter().any(|s| s.to_lowercase().contains(needle))
}

/// The catalog's demos that match `search`, in book order.
pub fn matching(search: &str) -> Vec<&'static DemoEntry> {
    let needle = search.trim().to_lowercase();
    demos::catalog().iter().filter(|e| matches(e, &needle)).collect()
}

impl Catalog {
    /// Shows the panel and returns the demo the user chose, if any.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        open: &'static DemoEntry,
    ) -> Option<&'static DemoEntry> {
        ui.heading("Demos");
        let edit = ui.add(
            egui::TextEdit::singleline(&mut self.search)
                .id(search_id())
                .hint_text("search: Enter opens, Up/Down move, Esc clears")
                .desired_width(f32::INFINITY),
        );
        let found = matching(&self.search);
        let searching = !self.search.trim().is_empty();
        let mut chosen = None;
        if edit.has_focus() || edit.lost_focus() {
            let (enter, esc, up, down) = ui.input(|i| {
                (
                    i.key_pressed(Key::Enter),
                    i.key_pressed(Key::Escape),
                    i.key_pressed(Key::ArrowUp),
                    i.key_pressed(Key::ArrowDown),
                )
            });
            if esc {
                self.search.clear();
                self.highlighted = 0;
            }
            if down && !found.is_empty() {
                self.highlighted = (self.highlighted + 1).min(found.len() - 1);
            }
            if up {
                self.highlighted = self.highlighted.saturating_sub(1);
            }
            if enter && searching {
                chosen = found.get(self.highlighted.min(found.len().saturating_sub(1))).copied();
            }
            if up || down {
                edit.request_focus();
            }
        }
        if edit.changed() {
            self.highlighted = 0;
        }
        ui.separator();
        if searching && found.is_empty() {
            ui.weak(format!("no matches for \u{201c}{}\u{201d}", self.search.trim()));
            return chosen;
        }
        let highlighted = searching.then(|| found.get(self.highlighted).copied()).flatten();
        let scroll = std::mem::take(&mut self.scroll_to_open);
        egui::ScrollArea::vertical().auto_shrink([false, false]).show(ui, |ui| {
            let mut chapters: Vec<u8> = found.iter().map(|e| e.info.chapter).collect();
            chapters.dedup();
            for chapter in chapters {
                let in_chapter: Vec<_> =
                    found.iter().filter(|e| e.info.chapter == chapter).collect();
                let header = format!("Chapter {chapter} ({})", in_chapter.len());
                let holds_open = in_chapter.iter().any(|e| std::ptr::eq(**e, open));
                let mut h = egui::CollapsingHeader::new(header).id_salt(("chapter", chapter));
                if searching || (scroll && holds_open) {
                    h = h.open(Some(true));
                }
                h.show(ui, |ui| {
                    for &&entry in &in_chapter {
                        // A variant sits under its base when both are listed.
                        let nested = entry.variant_of.is_some_and(|base| {
                            in_chapter.iter().any(|e| std::ptr::eq(e.info, base))
                        });
                        if nested {
                            continue;
                        }
                        let mut row = |ui: &mut egui::Ui, e: &'static DemoEntry, indent: bool| {
                            let selected = std::ptr::eq(e, open);
                            let lit = highlighted.is_some_and(|h| std::ptr::eq(h, e));
                            let name = if indent {
                                format!("    {} (variant)", e.info.name)
                            } else {
                                e.info.name.to_string()
                            };
                            let text = if lit {
                                egui::RichText::new(name).underline()
                            } else {
                                name.into()
                            };
                            let r = ui
                                .selectable_label(selected, text)
                                .on_hover_text(format!("{} — {}", e.info.id, e.info.description));
                            if (selected && scroll) || lit {
                                r.scroll_to_me(None);
                            }
                            if r.clicked() {
                                chosen = Some(e);
                            }
                        };
                        row(ui, entry, false);
                        for &&v in &in_chapter {
                            if v.variant_of.is_some_and(|b| std::ptr::eq(b, entry.info)) {
                                row(ui, v, true);
                            }
                        }
                    }
                });
            }
        });
        if chosen.is_some() {
            self.scroll_to_open = true;
        }
        chosen
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn search_matches_ids_names_and_descriptions() {
        assert_eq!(matching("").len(), demos::catalog().len());
        let springs = matching("SPRING");
        assert!(!springs.is_empty() && springs.iter().all(|e| matches(e, "spring")));
        assert!(matching("ch07-throwing").iter().any(|e| e.info.id == "ch07-throwing"));
        assert!(matching("no such demo at all").is_empty());
    }
}
