//! Flash's `flash.ui.Keyboard` key codes.

/// Key codes as Flash reports them in `key_code`: physical keys, independent of modifiers.
#[derive(Debug)]
pub struct Keyboard;

impl Keyboard {
    /// Backspace.
    pub const BACKSPACE: u32 = 8;
    /// Tab.
    pub const TAB: u32 = 9;
    /// Enter / Return.
    pub const ENTER: u32 = 13;
    /// Shift.
    pub const SHIFT: u32 = 16;
    /// Control.
    pub const CONTROL: u32 = 17;
    /// Alt.
    pub const ALTERNATE: u32 = 18;
    /// Caps Lock.
    pub const CAPS_LOCK: u32 = 20;
    /// Escape.
    pub const ESCAPE: u32 = 27;
    /// Space bar.
    pub const SPACE: u32 = 32;
    /// Page Up.
    pub const PAGE_UP: u32 = 33;
    /// Page Down.
    pub const PAGE_DOWN: u32 = 34;
    /// End.
    pub const END: u32 = 35;
    /// Home.
    pub const HOME: u32 = 36;
    /// Left arrow.
    pub const LEFT: u32 = 37;
    /// Up arrow.
    pub const UP: u32 = 38;
    /// Right arrow.
    pub const RIGHT: u32 = 39;
    /// Down arrow.
    pub const DOWN: u32 = 40;
    /// Insert.
    pub const INSERT: u32 = 45;
    /// Delete.
    pub const DELETE: u32 = 46;
    /// Letter A; B..Z follow (`A + n`).
    pub const A: u32 = 65;
    /// Letter Z.
    pub const Z: u32 = 90;
    /// Digit 0 on the main row; 1..9 follow.
    pub const NUMBER_0: u32 = 48;
    /// F1; F2..F12 follow.
    pub const F1: u32 = 112;

    /// The key code of a letter or digit, as Flash gives it (upper-case ASCII; 'a' → 65).
    pub fn code_for_char(c: char) -> Option<u32> {
        match c {
            'a'..='z' => Some(c.to_ascii_uppercase() as u32),
            'A'..='Z' | '0'..='9' => Some(c as u32),
            ' ' => Some(Self::SPACE),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn book_codes() {
        // Chapter 2: "a" is 65 with or without Shift; Shift is 16.
        assert_eq!(Keyboard::SHIFT, 16);
        assert_eq!(
            (Keyboard::LEFT, Keyboard::UP, Keyboard::RIGHT, Keyboard::DOWN),
            (37, 38, 39, 40)
        );
        assert_eq!(
            (Keyboard::ENTER, Keyboard::SPACE, Keyboard::CONTROL, Keyboard::ESCAPE),
            (13, 32, 17, 27)
        );
        assert_eq!(Keyboard::code_for_char('a'), Some(65));
        assert_eq!(Keyboard::code_for_char('A'), Some(65));
        assert_eq!(Keyboard::code_for_char('%'), None);
    }
}
