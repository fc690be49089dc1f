//! The app's keyboard shortcuts: which key does what, read once per frame, and the help
//! overlay that lists them.
//!
//! Each works whether or not the stage has the keyboard: the Ctrl form always (it is taken
//! out of the input before the stage sees it), the bare key when nothing has the keyboard.

use eframe::egui::{self, Key, KeyboardShortcut, Modifiers};

/// What a shortcut asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Command {
    /// Play or pause.
    TogglePlay,
    /// One frame (pausing first).
    Step,
    /// Restart the demo with its current parameters.
    Reset,
    /// Restart it with the book's parameters.
    RestoreDefaults,
    /// Presentation mode on or off.
    TogglePresentation,
    /// Fit the stage to the window.
    ZoomFit,
    /// One stage pixel per screen pixel.
    ZoomOne,
    /// Larger.
    ZoomIn,
    /// Smaller.
    ZoomOut,
    /// Show or hide the shortcuts.
    ToggleHelp,
    /// Save a screenshot.
    Screenshot,
    /// Start or stop recording a GIF.
    ToggleRecord,
    /// Show the demo's code, or its controls again.
    ToggleCode,
    /// Focus the catalog's search box.
    Search,
    /// Quit.
    Quit,
}

/// One shortcut: the bare key (when nothing has the keyboard), the chord (always), what it
/// runs and what the help overlay says of it.
#[derive(Debug, Clone, Copy)]
pub struct Shortcut {
    bare: Option<Key>,
    chord: Option<(Modifiers, Key)>,
    command: Command,
    what: &'static str,
}

const fn s(
    bare: Option<Key>,
    chord: Option<(Modifiers, Key)>,
    command: Command,
    what: &'static str,
) -> Shortcut {
    Shortcut { bare, chord, command, what }
}

/// Every shortcut, as the help overlay lists them.
pub const SHORTCUTS: [Shortcut; 15] = [
    s(
        Some(Key::Space),
        Some((Modifiers::COMMAND, Key::Space)),
        Command::TogglePlay,
        "play / pause",
    ),
    s(
        Some(Key::ArrowRight),
        Some((Modifiers::COMMAND, Key::ArrowRight)),
        Command::Step,
        "step one frame",
    ),
    s(
        Some(Key::R),
        Some((Modifiers::COMMAND, Key::R)),
        Command::Reset,
        "reset (keeps the parameters)",
    ),
    s(
        None,
        Some((Modifiers::COMMAND.plus(Modifiers::SHIFT), Key::R)),
        Command::RestoreDefaults,
        "restore the book's parameters",
    ),
    s(Some(Key::F11), None, Command::TogglePresentation, "presentation mode"),
    s(
        None,
        Some((Modifiers::COMMAND, Key::Num0)),
        Command::ZoomFit,
        "fit the stage (presentation)",
    ),
    s(None, Some((Modifiers::COMMAND, Key::Num1)), Command::ZoomOne, "stage at 1:1 (presentation)"),
    s(None, Some((Modifiers::COMMAND, Key::Equals)), Command::ZoomIn, "zoom in"),
    s(None, Some((Modifiers::COMMAND, Key::Minus)), Command::ZoomOut, "zoom out"),
    s(
        Some(Key::F1),
        Some((Modifiers::SHIFT, Key::Slash)),
        Command::ToggleHelp,
        "this help (also ?)",
    ),
    s(Some(Key::F12), Some((Modifiers::COMMAND, Key::S)), Command::Screenshot, "screenshot (PNG)"),
    s(
        Some(Key::F9),
        Some((Modifiers::COMMAND, Key::G)),
        Command::ToggleRecord,
        "record / stop (GIF)",
    ),
    s(
        Some(Key::F2),
        Some((Modifiers::COMMAND, Key::U)),
        Command::ToggleCode,
        "the demo's code / its controls",
    ),
    s(None, Some((Modifiers::COMMAND, Key::F)), Command::Search, "search the catalog"),
    s(None, Some((Modifiers::COMMAND, Key::Q)), Command::Quit, "quit"),
];

/// The shortcuts pressed this frame. `free` says nothing has the keyboard, so bare keys
/// count too. Matched keys are consumed: the stage does not also get them.
pub fn read(ctx: &egui::Context, free: bool) -> Vec<Command> {
    let mut out = Vec::new();
    ctx.input_mut(|i| {
        for Shortcut { bare, chord, command, .. } in SHORTCUTS {
            // `?` is Shift+/ on a US keyboard, and counts even when the stage has the keys
            // only through F1; Shift+/ is a character a demo may want.
            let chord_ok = match chord {
                Some((m, k)) if m == Modifiers::SHIFT => {
                    free && i.consume_shortcut(&KeyboardShortcut::new(m, k))
                }
                Some((m, k)) => i.consume_shortcut(&KeyboardShortcut::new(m, k)),
                None => false,
            };
            let bare_ok = bare.is_some_and(|k| {
                let always = matches!(k, Key::F1 | Key::F2 | Key::F9 | Key::F11 | Key::F12);
                (free || always) && i.consume_key(Modifiers::NONE, k)
            });
            if chord_ok || bare_ok {
                out.push(command);
            }
        }
    });
    out
}

/// The keys of a shortcut as the overlay writes them.
fn keys_text(bare: Option<Key>, chord: Option<(Modifiers, Key)>) -> String {
    let chord = chord.map(|(m, k)| {
        let mut s = String::new();
        if m.command || m.ctrl {
            s += "Ctrl+";
        }
        if m.shift {
            s += "Shift+";
        }
        s + k.name()
    });
    match (bare.map(|k| k.name().to_string()), chord) {
        (Some(b), Some(c)) => format!("{b} or {c}"),
        (Some(b), None) => b,
        (None, Some(c)) => c,
        (None, None) => String::new(),
    }
}

/// The help overlay: a window listing every shortcut. Returns false once closed.
pub fn show(ctx: &egui::Context) -> bool {
    let mut open = true;
    egui::Window::new("Keyboard shortcuts")
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
        .show(ctx, |ui| {
            ui.label("Bare keys work while nothing has the keyboard; Ctrl forms always.");
            ui.label("Click the stage to give it the keyboard; Esc hands it back.");
            ui.separator();
            egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
                for Shortcut { bare, chord, what, .. } in SHORTCUTS {
                    ui.monospace(keys_text(bare, chord));
                    ui.label(what);
                    ui.end_row();
                }
            });
        });
    open
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_command_has_a_key_and_keys_are_unique() {
        let mut seen = std::collections::HashSet::new();
        for Shortcut { bare, chord, what, .. } in SHORTCUTS {
            assert!(bare.is_some() || chord.is_some(), "{what}");
            assert!(!keys_text(bare, chord).is_empty());
            for k in [bare.map(|k| (Modifiers::NONE, k)), chord].into_iter().flatten() {
                assert!(seen.insert(format!("{k:?}")), "{k:?} used twice");
            }
        }
        assert_eq!(
            keys_text(Some(Key::Space), Some((Modifiers::COMMAND, Key::Space))),
            "Space or Ctrl+Space"
        );
    }
}
