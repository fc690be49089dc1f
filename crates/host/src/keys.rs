//! Translates egui keys into Flash's `keyCode` and `charCode`, so demos see what a Flash
//! player on a US keyboard would have reported.

use eframe::egui::{Key, Modifiers};
use kinetica_core::events::Keyboard;

/// The Flash `keyCode` of an egui key, or `None` for keys Flash has no code for.
pub fn key_code(key: Key) -> Option<u32> {
    use Key::*;
    let code = match key {
        ArrowLeft => Keyboard::LEFT,
        ArrowUp => Keyboard::UP,
        ArrowRight => Keyboard::RIGHT,
        ArrowDown => Keyboard::DOWN,
        Escape => Keyboard::ESCAPE,
        Tab => Keyboard::TAB,
        Backspace => Keyboard::BACKSPACE,
        Enter => Keyboard::ENTER,
        Space => Keyboard::SPACE,
        Insert => Keyboard::INSERT,
        Delete => Keyboard::DELETE,
        Home => Keyboard::HOME,
        End => Keyboard::END,
        PageUp => Keyboard::PAGE_UP,
        PageDown => Keyboard::PAGE_DOWN,
        // Flash's codes for the US layout's punctuation keys (the VK_OEM values).
        Semicolon | Colon => 186,
        Equals | Plus => 187,
        Comma => 188,
        Minus => 189,
        Period => 190,
        Slash | Questionmark => 191,
        Backtick => 192,
        OpenBracket | OpenCurlyBracket => 219,
        Backslash | Pipe => 220,
        CloseBracket | CloseCurlyBracket => 221,
        Quote => 222,
        _ => {
            let name = key.name();
            let mut chars = name.chars();
            match (chars.next(), chars.next()) {
                (Some(c), None) if c.is_ascii_alphanumeric() => Keyboard::code_for_char(c)?,
                // F1..F15 follow F1 = 112 in Flash.
                (Some('F'), Some(_)) => {
                    let n: u32 = name[1..].parse().ok()?;
                    if !(1..=15).contains(&n) {
                        return None;
                    }
                    Keyboard::F1 + n - 1
                }
                _ => return None,
            }
        }
    };
    Some(code)
}

/// The Flash `charCode` for a key with the given modifiers: the character it types, or 0.
pub fn char_code(key: Key, modifiers: Modifiers) -> u32 {
    let code = match key_code(key) {
        Some(c) => c,
        None => return 0,
    };
    match code {
        // Letters: lower case unless Shift is held.
        65..=90 if modifiers.shift => code,
        65..=90 => code + 32,
        48..=57 if !modifiers.shift => code,
        c if c == Keyboard::SPACE
            || c == Keyboard::ENTER
            || c == Keyboard::BACKSPACE
            || c == Keyboard::TAB
            || c == Keyboard::ESCAPE =>
        {
            c
        }
        _ => 0,
    }
}

/// The modifier keys that went down (`true`) or up (`false`) between two states, as Flash
/// key codes: Flash reports Shift, Control and Alt as keys of their own.
pub fn modifier_changes(before: Modifiers, after: Modifiers) -> Vec<(u32, bool)> {
    let mut out = Vec::new();
    for (code, was, is) in [
        (Keyboard::SHIFT, before.shift, after.shift),
        (Keyboard::CONTROL, before.ctrl, after.ctrl),
        (Keyboard::ALTERNATE, before.alt, after.alt),
    ] {
        if was != is {
            out.push((code, is));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn book_key_codes() {
        // Flash key codes (the book, chapter 2): arrows 37–40, Enter 13, Space 32, Escape 27;
        // letters are upper-case ASCII.
        assert_eq!(key_code(Key::ArrowLeft), Some(37));
        assert_eq!(key_code(Key::ArrowUp), Some(38));
        assert_eq!(key_code(Key::ArrowRight), Some(39));
        assert_eq!(key_code(Key::ArrowDown), Some(40));
        assert_eq!(key_code(Key::Enter), Some(13));
        assert_eq!(key_code(Key::Space), Some(32));
        assert_eq!(key_code(Key::Escape), Some(27));
        assert_eq!(key_code(Key::A), Some(65));
        assert_eq!(key_code(Key::Z), Some(90));
        assert_eq!(key_code(Key::Num0), Some(48));
        assert_eq!(key_code(Key::Num9), Some(57));
        assert_eq!(key_code(Key::F1), Some(112));
        assert_eq!(key_code(Key::F12), Some(123));
        assert_eq!(key_code(Key::F20), None);
        assert_eq!(key_code(Key::Copy), None);
    }

    #[test]
    fn char_codes_follow_shift() {
        let none = Modifiers::NONE;
        let shift = Modifiers::SHIFT;
        assert_eq!(char_code(Key::A, none), 97);
        assert_eq!(char_code(Key::A, shift), 65);
        assert_eq!(char_code(Key::Num5, none), 53);
        assert_eq!(char_code(Key::Num5, shift), 0);
        assert_eq!(char_code(Key::Space, none), 32);
        assert_eq!(char_code(Key::ArrowLeft, none), 0);
    }

    #[test]
    fn modifiers_become_keys() {
        let changes = modifier_changes(Modifiers::NONE, Modifiers::SHIFT | Modifiers::CTRL);
        assert_eq!(changes, vec![(16, true), (17, true)]);
        assert_eq!(modifier_changes(Modifiers::SHIFT, Modifiers::NONE), vec![(16, false)]);
        assert!(modifier_changes(Modifiers::ALT, Modifiers::ALT).is_empty());
    }
}
