//! Text: Flash's `TextField` content, laid out and rasterised from one embedded font.
//!
//! The font is Ubuntu Light (Ubuntu Font Licence 1.0), embedded by the
//! `epaint_default_fonts` crate, so no system font is needed and every machine draws the
//! same pixels. Glyphs are rasterised by `ab_glyph` into a coverage mask
//! ([`TextField::rasterize`]); every backend draws that mask, tinted, so all draw the same
//! text.
//!
//! Layout follows Flash's `TextField`: a 2-pixel gutter on every side, lines as tall as the
//! font's ascent + descent + line gap, `text_width`/`text_height` measuring the text alone,
//! and `auto_size` growing the box to `text_width + 4` by `text_height + 4`.
//!
//! Layout is lazy: a change marks it stale and the next read lays the text out once, so
//! 20,000 `append_text` calls cost one layout rather than 20,000 (a centre- or right-auto-sized
//! field without wrap is the exception: where its box moves depends on every intermediate
//! size, so it lays out at each change, as Flash does). Rasterising skips the lines and
//! glyphs outside the box, so a clipped field costs what it shows.

use ab_glyph::{Font, FontRef, GlyphId, PxScale, ScaleFont, point};
use std::sync::OnceLock;

/// Flash's gutter between a TextField's box and its text, in pixels.
pub const GUTTER: f64 = 2.0;
/// Largest font size honoured, in pixels (Flash's limit is 127 for device fonts; larger
/// labels are common in games, so 1,000 keeps masks bounded without getting in the way).
pub const MAX_FONT_SIZE: f64 = 1000.0;
/// Largest number of characters laid out; the rest of a longer text is ignored.
pub const MAX_CHARS: usize = 100_000;

fn font() -> &'static FontRef<'static> {
    static FONT: OnceLock<FontRef<'static>> = OnceLock::new();
    FONT.get_or_init(|| {
        // The bytes are a font shipped inside a pinned crate; a failure is a build problem.
        FontRef::try_from_slice(epaint_default_fonts::UBUNTU_LIGHT)
            .unwrap_or_else(|_| unreachable_font())
    })
}

#[cold]
fn unreachable_font() -> FontRef<'static> {
    // The embedded font parsed in every test; fall back to the monospace one rather than
    // panicking if a future crate version broke the first.
    FontRef::try_from_slice(epaint_default_fonts::HACK_REGULAR).expect("embedded fonts parse")
}

/// Horizontal alignment of lines in the box (Flash `TextFormatAlign`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TextAlign {
    /// Flush left (default).
    #[default]
    Left,
    /// Centred.
    Center,
    /// Flush right.
    Right,
}

/// How the box follows the text (Flash `TextFieldAutoSize`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AutoSize {
    /// The box keeps its size (default).
    #[default]
    None,
    /// The box fits the text, its left edge fixed.
    Left,
    /// The box fits the text, its centre fixed.
    Center,
    /// The box fits the text, its right edge fixed.
    Right,
}

/// The character format of a whole field (Flash `TextFormat`, one per field here).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TextFormat {
    /// Size in pixels (the em square); default 12.
    pub size: f64,
    /// `0xRRGGBB`; default black.
    pub color: u32,
    /// Emboldened (synthetically: each glyph is widened by about 1/24 of the size).
    pub bold: bool,
    /// Line alignment.
    pub align: TextAlign,
}

impl Default for TextFormat {
    fn default() -> Self {
        TextFormat { size: 12.0, color: 0x000000, bold: false, align: TextAlign::Left }
    }
}

/// One glyph placed in field coordinates (x of its origin, y of the baseline).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedGlyph {
    /// The font's glyph.
    pub id: u16,
    /// The character it shows.
    pub ch: char,
    /// Pen x in field pixels.
    pub x: f64,
    /// Baseline y in field pixels.
    pub y: f64,
}

/// A laid-out line.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Its glyphs.
    pub glyphs: Vec<PlacedGlyph>,
    /// Advance width of the line in pixels.
    pub width: f64,
}

/// A coverage mask of rasterised text: `width × height` bytes, 255 fully covered.
#[derive(Debug, Clone, PartialEq)]
pub struct TextMask {
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Field coordinates of the mask's top-left, in mask pixels (field pixels × scale).
    pub left: i32,
    /// Field coordinates of the mask's top, in mask pixels.
    pub top: i32,
    /// Coverage, row by row.
    pub coverage: Vec<u8>,
}

/// Flash's `TextField`: a box of `width × height` pixels showing `text` in one format.
///
/// Setters re-lay the text at once, so `text_width`, `text_height` and an auto-sized box
/// are always current. Line breaks (`\n`, `\r`, `\r\n`) always break, as in a dynamic Flash
/// field; `multiline` only matters for typed input, which Kinetica's fields do not take.
#[derive(Debug, Clone)]
pub struct TextField {
    text: String,
    format: TextFormat,
    multiline: bool,
    word_wrap: bool,
    auto_size: AutoSize,
    /// The box and shift as of the last layout committed by a change (the layout starts
    /// from them: an auto-sized box moves relative to where it was).
    x_shift: f64,
    width: f64,
    height: f64,
    /// The layout of the current state, computed on first read after a change (a `OnceLock`
    /// so render lists holding fields can be drawn from several threads).
    laid: OnceLock<Laid>,
    version: u64,
}

/// A finished layout: the lines and the box they give.
#[derive(Debug, Clone, PartialEq)]
struct Laid {
    lines: Vec<Line>,
    text_width: f64,
    text_height: f64,
    width: f64,
    height: f64,
    x_shift: f64,
}

impl PartialEq for TextField {
    fn eq(&self, other: &Self) -> bool {
        (&self.text, self.format, self.multiline, self.word_wrap, self.auto_size, self.version)
            == (
                &other.text,
                other.format,
                other.multiline,
                other.word_wrap,
                other.auto_size,
                other.version,
            )
            && self.laid() == other.laid()
    }
}

impl Default for TextField {
    fn default() -> Self {
        TextField::new()
    }
}

impl TextField {
    /// An empty 100×100 field, black 12-px text, no wrap, no auto-size (Flash's defaults).
    pub fn new() -> Self {
        let mut t = TextField {
            text: String::new(),
            format: TextFormat::default(),
            multiline: false,
            word_wrap: false,
            auto_size: AutoSize::None,
            x_shift: 0.0,
            width: 100.0,
            height: 100.0,
            laid: OnceLock::new(),
            version: 0,
        };
        t.relayout();
        t
    }

    /// The text.
    pub fn text(&self) -> &str {
        &self.text
    }
    /// Replaces the text (Flash `tf.text = …`).
    pub fn set_text(&mut self, text: impl Into<String>) {
        self.commit(false);
        self.text = text.into();
        self.relayout();
    }
    /// Appends to the text (Flash `appendText`).
    pub fn append_text(&mut self, text: &str) {
        self.commit(false);
        self.text.push_str(text);
        self.relayout();
    }
    /// The field's format.
    pub fn format(&self) -> TextFormat {
        self.format
    }
    /// Sets the whole field's format (Flash `defaultTextFormat` + `setTextFormat`). A size
    /// that is not finite is ignored; sizes are clamped to 1..=[`MAX_FONT_SIZE`].
    pub fn set_format(&mut self, format: TextFormat) {
        let mut f = format;
        f.size =
            if f.size.is_finite() { f.size.clamp(1.0, MAX_FONT_SIZE) } else { self.format.size };
        f.color &= 0xFF_FFFF;
        self.commit(false);
        self.format = f;
        self.relayout();
    }
    /// The text colour (Flash `textColor`).
    pub fn text_color(&self) -> u32 {
        self.format.color
    }
    /// Sets the text colour.
    pub fn set_text_color(&mut self, rgb: u32) {
        self.format.color = rgb & 0xFF_FFFF;
        self.bump();
    }
    /// Whether the field is multiline (kept for input; see the type's docs).
    pub fn multiline(&self) -> bool {
        self.multiline
    }
    /// Sets `multiline`.
    pub fn set_multiline(&mut self, v: bool) {
        self.commit(false);
        self.multiline = v;
        self.relayout();
    }
    /// Whether long lines wrap at the box's width.
    pub fn word_wrap(&self) -> bool {
        self.word_wrap
    }
    /// Sets `word_wrap`.
    pub fn set_word_wrap(&mut self, v: bool) {
        self.commit(true);
        self.word_wrap = v;
        self.relayout();
    }
    /// The auto-size mode.
    pub fn auto_size(&self) -> AutoSize {
        self.auto_size
    }
    /// Sets the auto-size mode; the box fits the text at once.
    pub fn set_auto_size(&mut self, v: AutoSize) {
        self.commit(true);
        self.auto_size = v;
        self.relayout();
    }
    /// Box width in pixels.
    pub fn width(&self) -> f64 {
        self.laid().width
    }
    /// Box height in pixels.
    pub fn height(&self) -> f64 {
        self.laid().height
    }
    /// Sets the box width (Flash `tf.width`, which resizes rather than scales); NaN,
    /// infinite and negative values are ignored.
    pub fn set_width(&mut self, w: f64) {
        if w.is_finite() && w >= 0.0 {
            self.commit(true);
            self.width = w;
            self.relayout();
        }
    }
    /// Sets the box height; NaN, infinite and negative values are ignored.
    pub fn set_height(&mut self, h: f64) {
        if h.is_finite() && h >= 0.0 {
            // The layout pending now comes first: its auto-size must not undo this height.
            self.laid();
            if let Some(l) = self.laid.get_mut() {
                l.height = h;
            }
            self.height = h;
            self.bump();
        }
    }
    /// Width of the widest line, in pixels (Flash `textWidth`).
    pub fn text_width(&self) -> f64 {
        self.laid().text_width
    }
    /// Height of all lines, in pixels (Flash `textHeight`).
    pub fn text_height(&self) -> f64 {
        self.laid().text_height
    }
    /// How far an auto-sized box has moved its left edge (centre and right auto-size grow
    /// leftwards); add it to the object's x to place the box.
    pub fn x_shift(&self) -> f64 {
        self.laid().x_shift
    }
    /// The laid-out lines.
    pub fn lines(&self) -> &[Line] {
        &self.laid().lines
    }
    /// Changed by every change that alters what is drawn, so backends can cache masks; new
    /// values come from one process-wide counter, so no two fields share one.
    pub fn version(&self) -> u64 {
        self.version
    }
    /// Number of lines (Flash `numLines`).
    pub fn num_lines(&self) -> usize {
        self.laid().lines.len()
    }

    fn scale(&self) -> PxScale {
        let f = font();
        let upem = f.units_per_em().unwrap_or(1000.0);
        PxScale::from((self.format.size as f32) * f.height_unscaled() / upem)
    }

    /// The pixel height of one line.
    pub fn line_height(&self) -> f64 {
        let sf = font().as_scaled(self.scale());
        f64::from(sf.ascent() - sf.descent() + sf.line_gap())
    }

    fn bold_extra(&self) -> f64 {
        if self.format.bold { (self.format.size / 24.0).max(1.0).round() } else { 0.0 }
    }

    /// Moves to a version no text field in the process has had, so (object, version) is a
    /// unique cache key even across stages whose object ids coincide.
    fn bump(&mut self) {
        static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
        self.version = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }

    /// The layout of the current state, computed now if a change made it stale.
    fn laid(&self) -> &Laid {
        self.laid.get_or_init(|| self.layout())
    }

    /// Commits the current layout's box before a change, since the next layout starts from
    /// it. A pending layout is computed first when `force` is set (a change of mode, which
    /// alters what the pending layout would give) or when the field is centre- or
    /// right-auto-sized without wrap, whose box moves by the difference of each size from
    /// the one before. Otherwise a pending layout's box does not depend on where it starts,
    /// so it is skipped: that is what makes a run of appends cost one layout.
    fn commit(&mut self, force: bool) {
        if force
            || (!self.word_wrap && matches!(self.auto_size, AutoSize::Center | AutoSize::Right))
        {
            self.laid();
        }
        if let Some(l) = self.laid.take() {
            self.width = l.width;
            self.height = l.height;
            self.x_shift = l.x_shift;
        }
    }

    /// Marks the layout stale after a change made behind [`commit`](Self::commit).
    fn relayout(&mut self) {
        self.laid = OnceLock::new();
        self.bump();
    }

    fn layout(&self) -> Laid {
        #[cfg(test)]
        tests::LAYOUTS.with(|n| n.set(n.get() + 1));
        let (mut width, mut height, mut x_shift) = (self.width, self.height, self.x_shift);
        let f = font();
        let sf = f.as_scaled(self.scale());
        let extra = self.bold_extra();
        let advance = |id: GlyphId| f64::from(sf.h_advance(id)) + extra;
        let wrap_at = if self.word_wrap { Some((width - 2.0 * GUTTER).max(0.0)) } else { None };
        // Paragraphs, then words within them (spaces kept with the word before).
        let mut raw_lines: Vec<Vec<(char, GlyphId, f64)>> = Vec::new();
        let text: String = self.text.chars().take(MAX_CHARS).collect();
        let normalised = text.replace("\r\n", "\n").replace('\r', "\n");
        for para in normalised.split('\n') {
            let mut line: Vec<(char, GlyphId, f64)> = Vec::new();
            let mut line_w = 0.0;
            let mut word: Vec<(char, GlyphId, f64)> = Vec::new();
            let mut word_w = 0.0;
            let flush_word = |line: &mut Vec<_>,
                              line_w: &mut f64,
                              word: &mut Vec<(char, GlyphId, f64)>,
                              word_w: &mut f64,
                              lines: &mut Vec<Vec<_>>| {
                if let Some(limit) = wrap_at {
                    // Trailing spaces do not count against the width.
                    let visible: f64 =
                        word.iter().rev().skip_while(|g| g.0 == ' ').map(|g| g.2).sum();
                    if !line.is_empty() && *line_w + visible > limit {
                        lines.push(std::mem::take(line));
                        *line_w = 0.0;
                    }
                }
                *line_w += *word_w;
                line.append(word);
                *word_w = 0.0;
            };
            for ch in para.chars() {
                let id = sf.glyph_id(ch);
                let a = advance(id);
                word.push((ch, id, a));
                word_w += a;
                if ch == ' ' {
                    flush_word(&mut line, &mut line_w, &mut word, &mut word_w, &mut raw_lines);
                }
            }
            flush_word(&mut line, &mut line_w, &mut word, &mut word_w, &mut raw_lines);
            raw_lines.push(line);
        }
        let line_h = self.line_height();
        let ascent = f64::from(sf.ascent());
        let mut lines = Vec::with_capacity(raw_lines.len());
        let mut widest: f64 = 0.0;
        for (k, raw) in raw_lines.iter().enumerate() {
            let mut x = 0.0;
            let mut glyphs = Vec::with_capacity(raw.len());
            let mut prev: Option<GlyphId> = None;
            for &(ch, id, a) in raw {
                if let Some(p) = prev {
                    x += f64::from(sf.kern(p, id));
                }
                glyphs.push(PlacedGlyph {
                    id: id.0,
                    ch,
                    x,
                    y: GUTTER + k as f64 * line_h + ascent,
                });
                x += a;
                prev = Some(id);
            }
            // Flash measures a line without its trailing spaces.
            let trailing: f64 = raw.iter().rev().take_while(|g| g.0 == ' ').map(|g| g.2).sum();
            let width = (x - trailing).max(0.0);
            widest = widest.max(width);
            lines.push(Line { glyphs, width });
        }
        let text_width = widest;
        let text_height = if self.text.is_empty() { 0.0 } else { lines.len() as f64 * line_h };
        if self.auto_size != AutoSize::None {
            let new_h = text_height.max(line_h) + 2.0 * GUTTER;
            if !self.word_wrap {
                let new_w = text_width + 2.0 * GUTTER;
                x_shift = match self.auto_size {
                    AutoSize::Center => (width - new_w) / 2.0,
                    AutoSize::Right => width - new_w,
                    _ => 0.0,
                };
                width = new_w;
            }
            height = new_h;
        }
        let inner = (width - 2.0 * GUTTER).max(0.0);
        for line in &mut lines {
            let dx = GUTTER
                + match self.format.align {
                    TextAlign::Left => 0.0,
                    TextAlign::Center => ((inner - line.width) / 2.0).max(0.0),
                    TextAlign::Right => (inner - line.width).max(0.0),
                };
            for g in &mut line.glyphs {
                g.x += dx;
            }
        }
        Laid { lines, text_width, text_height, width, height, x_shift }
    }

    /// Rasterises the text at `scale` mask pixels per field pixel, clipped to the box (as
    /// Flash clips a field's text). `None` when nothing would be drawn, or the scale is not
    /// positive and finite, or the mask would exceed 16,777,215 pixels.
    pub fn rasterize(&self, scale: f64) -> Option<TextMask> {
        if !(scale.is_finite() && scale > 0.0) || self.text.is_empty() {
            return None;
        }
        let f = font();
        let px = self.scale();
        let s = scale as f32;
        let glyph_scale = PxScale { x: px.x * s, y: px.y * s };
        let w = (self.width() * scale).ceil();
        let h = (self.height() * scale).ceil();
        if w < 1.0 || h < 1.0 || w * h > 16_777_215.0 {
            return None;
        }
        let (w, h) = (w as u32, h as u32);
        let mut coverage = vec![0u8; (w * h) as usize];
        let extra = (self.bold_extra() * scale).round().max(0.0) as i64;
        let sf = f.as_scaled(px);
        let (ascent, descent) = (f64::from(sf.ascent()), f64::from(-sf.descent()));
        // How far a glyph's ink may reach left of its origin or right of its advance
        // (bearings, kerning, bold): one em is generous for any glyph of this font.
        let reach = self.format.size + self.bold_extra();
        let (wf, hf) = (f64::from(w), f64::from(h));
        for line in self.lines() {
            let Some(first) = line.glyphs.first() else { continue };
            // Lines go down the box: once one starts below it, so do the rest.
            if (first.y - ascent - reach) * scale >= hf {
                break;
            }
            if (first.y + descent + reach) * scale <= 0.0 {
                continue;
            }
            for g in &line.glyphs {
                // Glyphs go rightwards: once one starts past the box, so do the rest.
                if (g.x - reach) * scale >= wf {
                    break;
                }
                if (g.x + 2.0 * reach) * scale <= 0.0 {
                    continue;
                }
                let glyph = GlyphId(g.id).with_scale_and_position(
                    glyph_scale,
                    point((g.x * scale) as f32, (g.y * scale) as f32),
                );
                let Some(outlined) = f.outline_glyph(glyph) else { continue };
                let b = outlined.px_bounds();
                // Bold repeats the glyph up to `extra` pixels to the right.
                if f64::from(b.max.x) + extra as f64 <= 0.0
                    || f64::from(b.max.y) <= 0.0
                    || f64::from(b.min.x) >= wf
                    || f64::from(b.min.y) >= hf
                {
                    continue;
                }
                #[cfg(test)]
                tests::DRAWN.with(|n| n.set(n.get() + 1));
                let (gx, gy) = (b.min.x as i64, b.min.y as i64);
                outlined.draw(|x, y, c| {
                    let v = (c.clamp(0.0, 1.0) * 255.0).round() as u8;
                    for dx in 0..=extra {
                        let (px, py) = (gx + i64::from(x) + dx, gy + i64::from(y));
                        if px >= 0 && py >= 0 && px < i64::from(w) && py < i64::from(h) {
                            let i = (py as u32 * w + px as u32) as usize;
                            coverage[i] = coverage[i].max(v);
                        }
                    }
                });
            }
        }
        coverage.iter().any(|&c| c > 0).then_some(TextMask {
            width: w,
            height: h,
            left: 0,
            top: 0,
            coverage,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    thread_local! {
        /// Layouts computed on this thread (each test runs on its own).
        pub(super) static LAYOUTS: Cell<usize> = const { Cell::new(0) };
        /// Glyphs rasterised on this thread.
        pub(super) static DRAWN: Cell<usize> = const { Cell::new(0) };
    }

    #[test]
    fn clipped_glyphs_are_not_rasterised() {
        let mut t = TextField::new();
        t.set_format(TextFormat { size: MAX_FONT_SIZE, ..TextFormat::default() });
        // 100 lines of 100 glyphs, each an em wide, in Flash's default 100×100 box.
        let row = "W".repeat(100);
        t.set_text(vec![row; 100].join("\n"));
        assert_eq!(t.lines().iter().map(|l| l.glyphs.len()).sum::<usize>(), 10_000);
        DRAWN.with(|n| n.set(0));
        t.rasterize(1.0);
        let drawn = DRAWN.with(Cell::get);
        assert!(drawn <= 2, "only the glyphs reaching into the box: {drawn}");
        // The same at 100k characters, the most laid out.
        t.set_text("W".repeat(MAX_CHARS * 2));
        DRAWN.with(|n| n.set(0));
        t.rasterize(1.0);
        assert!(DRAWN.with(Cell::get) <= 2);
    }

    #[test]
    fn appends_lay_out_once_when_read() {
        let mut t = TextField::new();
        t.set_word_wrap(true);
        t.set_auto_size(AutoSize::Left);
        LAYOUTS.with(|n| n.set(0));
        for k in 0..20_000 {
            t.append_text(if k % 10 == 9 { "word\n" } else { "word " });
        }
        let h = t.text_height();
        assert_eq!(LAYOUTS.with(Cell::get), 1, "one layout for 20,000 appends");
        let mut eager = TextField::new();
        eager.set_word_wrap(true);
        eager.set_auto_size(AutoSize::Left);
        eager.set_text(t.text());
        assert_eq!(
            (h, t.width(), t.height()),
            (eager.text_height(), eager.width(), eager.height())
        );
        assert_eq!(t.lines(), eager.lines());
    }

    #[test]
    fn a_centred_box_moves_by_each_change_as_before() {
        // The shift is relative to the box before each change, so every change lays out.
        let mut t = TextField::new();
        t.set_auto_size(AutoSize::Center);
        t.set_text("a much longer piece of text");
        let first = t.width();
        t.set_text("short");
        assert!((t.x_shift() - (first - t.width()) / 2.0).abs() < 1e-9);
        t.set_height(50.0);
        assert_eq!(t.height(), 50.0, "an explicit height stands until the next change");
    }

    fn field(text: &str) -> TextField {
        let mut t = TextField::new();
        t.set_text(text);
        t
    }

    #[test]
    fn flash_defaults() {
        let t = TextField::new();
        assert_eq!((t.width(), t.height()), (100.0, 100.0));
        assert_eq!(
            t.format(),
            TextFormat { size: 12.0, color: 0, bold: false, align: TextAlign::Left }
        );
        assert_eq!((t.text_width(), t.text_height(), t.num_lines()), (0.0, 0.0, 1));
        assert!(!t.word_wrap() && !t.multiline());
    }

    #[test]
    fn metrics_grow_with_text_and_size() {
        let a = field("Hi");
        let b = field("Hi there");
        assert!(a.text_width() > 5.0 && a.text_width() < 20.0, "{}", a.text_width());
        assert!(b.text_width() > a.text_width());
        // Line height of a 12-px font is about 1.15 em for Ubuntu.
        assert!((a.text_height() - a.line_height()).abs() < 1e-9);
        assert!(a.line_height() > 12.0 && a.line_height() < 17.0, "{}", a.line_height());
        let mut big = field("Hi");
        big.set_format(TextFormat { size: 24.0, ..TextFormat::default() });
        assert!((big.text_width() - 2.0 * a.text_width()).abs() < 0.5, "width scales with size");
        assert!((big.text_height() - 2.0 * a.text_height()).abs() < 0.01);
        let mut bold = field("Hi");
        bold.set_format(TextFormat { bold: true, ..TextFormat::default() });
        assert!((bold.text_width() - a.text_width() - 2.0).abs() < 1e-9, "1 px per glyph wider");
        // Trailing spaces are not measured.
        assert_eq!(field("Hi  ").text_width(), a.text_width());
    }

    #[test]
    fn line_breaks_and_word_wrap() {
        let t = field("one\ntwo\r\nthree\rfour");
        assert_eq!(t.num_lines(), 4);
        assert!((t.text_height() - 4.0 * t.line_height()).abs() < 1e-9);
        let mut w = field("the quick brown fox jumps over the lazy dog");
        let one_line = w.text_width();
        w.set_word_wrap(true);
        assert!(w.num_lines() >= 3, "{} lines", w.num_lines());
        assert!(w.text_width() <= 96.0 && w.text_width() < one_line);
        // A single word longer than the box stays on its line.
        let mut long = field("aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa b");
        long.set_word_wrap(true);
        assert_eq!(long.num_lines(), 2);
    }

    #[test]
    fn auto_size_fits_the_box_to_the_text() {
        let mut t = field("Score: 100");
        t.set_auto_size(AutoSize::Left);
        assert!((t.width() - (t.text_width() + 4.0)).abs() < 1e-9);
        assert!((t.height() - (t.text_height() + 4.0)).abs() < 1e-9);
        assert_eq!(t.x_shift(), 0.0);
        let mut c = field("Score: 100");
        c.set_auto_size(AutoSize::Center);
        assert!((c.x_shift() - (100.0 - c.width()) / 2.0).abs() < 1e-9);
        let mut r = field("Score: 100");
        r.set_auto_size(AutoSize::Right);
        assert!((r.x_shift() - (100.0 - r.width())).abs() < 1e-9);
    }

    #[test]
    fn alignment_moves_lines() {
        let mut t = field("ab");
        let left = t.lines()[0].glyphs[0].x;
        assert_eq!(left, GUTTER);
        t.set_format(TextFormat { align: TextAlign::Right, ..TextFormat::default() });
        let right = t.lines()[0].glyphs[0].x;
        assert!((right - (100.0 - GUTTER - t.text_width())).abs() < 1e-9);
        t.set_format(TextFormat { align: TextAlign::Center, ..TextFormat::default() });
        assert!((t.lines()[0].glyphs[0].x - (50.0 - t.text_width() / 2.0)).abs() < 1e-9);
    }

    #[test]
    fn bad_values_are_ignored_or_clamped() {
        let mut t = field("x");
        t.set_width(f64::NAN);
        t.set_width(-5.0);
        t.set_height(f64::INFINITY);
        assert_eq!((t.width(), t.height()), (100.0, 100.0));
        t.set_format(TextFormat { size: f64::NAN, ..TextFormat::default() });
        assert_eq!(t.format().size, 12.0);
        t.set_format(TextFormat { size: 1e9, color: 0xFF123456, ..TextFormat::default() });
        assert_eq!((t.format().size, t.format().color), (MAX_FONT_SIZE, 0x123456));
        assert!(t.rasterize(f64::NAN).is_none());
        assert!(t.rasterize(1e6).is_none(), "mask too large");
        assert!(TextField::new().rasterize(1.0).is_none(), "nothing to draw");
    }

    #[test]
    fn rasterized_ink_lies_in_the_text_box() {
        let t = field("Hello");
        let m = t.rasterize(1.0).unwrap();
        assert_eq!((m.width, m.height), (100, 100));
        let ink: Vec<(u32, u32)> = (0..m.height)
            .flat_map(|y| (0..m.width).map(move |x| (x, y)))
            .filter(|&(x, y)| m.coverage[(y * m.width + x) as usize] > 128)
            .collect();
        let max_x = ink.iter().map(|p| p.0).max().unwrap();
        let min_x = ink.iter().map(|p| p.0).min().unwrap();
        let max_y = ink.iter().map(|p| p.1).max().unwrap();
        assert!(min_x >= 2 && f64::from(max_x) <= 2.0 + t.text_width() + 1.0);
        assert!(f64::from(max_y) <= 2.0 + t.line_height());
        let m2 = t.rasterize(2.0).unwrap();
        assert_eq!(m2.width, 200);
    }
}
