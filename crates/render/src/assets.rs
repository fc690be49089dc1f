//! Loading images into BitmapData: PNG, JPEG (and GIF) from a path or from bytes, the
//! book's `Loader` and `[Embed]` (`include_bytes!`).
//!
//! Decoding lives beside the renderer, which already links the `image` crate, so that
//! `kinetica-core` stays free of codecs. Every decode runs under [`image::Limits`] sized to
//! Flash's BitmapData limits, so a corrupt, truncated or absurdly large file is an
//! [`AssetError`] naming it, never a panic or an unbounded allocation.
//!
//! Decoders are lenient: given a truncated file they may fill the missing rows with grey and
//! report success. Before decoding, [`check_complete`] walks the file's structure (PNG
//! chunks to `IEND`, GIF blocks to the trailer, JPEG segments to the end-of-image marker,
//! with data enough for the blocks the header declares), so a truncated file is an `Err`,
//! as the README says. Files are read through a byte cap ([`MAX_FILE_BYTES`]) rather than
//! trusting the reported size, which is 0 for a pipe or `/dev/zero`.

use kinetica_core::ObjectId;
use kinetica_core::bitmap::{BitmapData, MAX_PIXELS, MAX_SIDE};
use kinetica_core::events::{Event, EventType};
use kinetica_core::stage::Stage;
use std::cell::RefCell;
use std::fmt;
use std::io::Cursor;
use std::path::Path;
use std::rc::Rc;

/// Largest file read from disk, in bytes: far above any image Flash's size limit admits
/// in a compressed format, and small enough that reading it is never a problem.
pub const MAX_FILE_BYTES: u64 = 256 * 1024 * 1024;

/// Flash's `IOErrorEvent.IO_ERROR`, "ioError": dispatched by a [`Loader`] whose file could
/// not be read or decoded.
pub const IO_ERROR: EventType = EventType::Custom("ioError");

/// Why an image could not be loaded. Every variant names the file (or the name given
/// with the bytes).
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum AssetError {
    /// Reading the file failed.
    Io {
        /// The file.
        name: String,
        /// What the OS said.
        message: String,
    },
    /// The bytes are not an image in a supported format, or are corrupt or truncated.
    Decode {
        /// The file.
        name: String,
        /// What the decoder said.
        message: String,
    },
    /// The image (or file) is larger than Flash's BitmapData limits or [`MAX_FILE_BYTES`].
    TooLarge {
        /// The file.
        name: String,
        /// What was too large.
        message: String,
    },
}

impl AssetError {
    /// The file or name the error is about.
    pub fn name(&self) -> &str {
        match self {
            AssetError::Io { name, .. }
            | AssetError::Decode { name, .. }
            | AssetError::TooLarge { name, .. } => name,
        }
    }
}

impl fmt::Display for AssetError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AssetError::Io { name, message } => write!(f, "cannot read {name}: {message}"),
            AssetError::Decode { name, message } => {
                write!(f, "cannot decode {name} as an image: {message}")
            }
            AssetError::TooLarge { name, message } => write!(f, "{name} is too large: {message}"),
        }
    }
}

impl std::error::Error for AssetError {}

fn limits() -> image::Limits {
    let mut l = image::Limits::default();
    l.max_image_width = Some(MAX_SIDE);
    l.max_image_height = Some(MAX_SIDE);
    // The decoded image (up to 16 bytes a pixel for 16-bit RGBA) plus decoder scratch.
    l.max_alloc = Some(MAX_PIXELS * 16 + 64 * 1024 * 1024);
    l
}

/// Decodes PNG, JPEG or GIF `bytes` into a BitmapData. Images with an alpha channel give a
/// transparent BitmapData, others an opaque one. `name` is only used in errors.
///
/// # Errors
/// [`AssetError::Decode`] for unknown, corrupt or truncated data; [`AssetError::TooLarge`]
/// when the declared size passes Flash's limits (checked before any pixel is allocated).
pub fn decode_image(name: &str, bytes: &[u8]) -> Result<BitmapData, AssetError> {
    let decode_err = |message: String| AssetError::Decode { name: name.to_owned(), message };
    let too_large = |message: String| AssetError::TooLarge { name: name.to_owned(), message };
    let mut reader = image::ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| decode_err(e.to_string()))?;
    if reader.format().is_none() {
        return Err(decode_err("not a PNG, JPEG or GIF file".into()));
    }
    reader.limits(limits());
    // The header alone says the size: refuse past Flash's pixel count before decoding.
    let probe = image::ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| decode_err(e.to_string()))?;
    let (w, h) = probe.into_dimensions().map_err(|e| match e {
        image::ImageError::Limits(l) => too_large(l.to_string()),
        other => decode_err(other.to_string()),
    })?;
    if w > MAX_SIDE || h > MAX_SIDE || u64::from(w) * u64::from(h) > MAX_PIXELS {
        return Err(too_large(format!(
            "{w}×{h} pixels; a BitmapData holds at most {MAX_SIDE} a side and {MAX_PIXELS} in all"
        )));
    }
    check_complete(reader.format(), bytes).map_err(|why| decode_err(why.into()))?;
    if reader.format() == Some(image::ImageFormat::Jpeg) {
        // Huffman coding spends at least one bit on each 8×8 block's DC value, so a file
        // with fewer bytes than blocks / 8 cannot hold the image its header claims.
        let blocks = u64::from(w.div_ceil(8)) * u64::from(h.div_ceil(8));
        if (bytes.len() as u64) < blocks / 8 {
            return Err(decode_err(format!(
                "truncated: {} bytes cannot hold a {w}×{h} JPEG ({blocks} blocks)",
                bytes.len()
            )));
        }
    }
    // A decoder bug on hostile input must not take the program down with it.
    let decoded = std::panic::catch_unwind(move || reader.decode()).map_err(|panic| {
        // The panic's own message is the only cause there is; keep it.
        let why = panic
            .downcast_ref::<&str>()
            .map(|s| (*s).to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "no message".into());
        decode_err(format!("the decoder failed on malformed data: {why}"))
    })?;
    let img = decoded.map_err(|e| match e {
        image::ImageError::Limits(l) => too_large(l.to_string()),
        other => decode_err(other.to_string()),
    })?;
    let transparent = img.color().has_alpha();
    let rgba = img.to_rgba8();
    let (w, h) = rgba.dimensions();
    let pixels = rgba
        .pixels()
        .map(|p| {
            let [r, g, b, a] = p.0;
            u32::from_be_bytes([a, r, g, b])
        })
        .collect();
    BitmapData::from_argb(w, h, transparent, pixels).map_err(|e| too_large(e.to_string()))
}

/// Checks that `bytes` hold a whole file of `format`, up to its end marker.
///
/// # Errors
/// Why the file is truncated or malformed. Formats other than PNG, GIF and JPEG pass.
fn check_complete(format: Option<image::ImageFormat>, bytes: &[u8]) -> Result<(), &'static str> {
    match format {
        Some(image::ImageFormat::Png) => png_complete(bytes),
        Some(image::ImageFormat::Gif) => gif_complete(bytes),
        Some(image::ImageFormat::Jpeg) => jpeg_complete(bytes),
        _ => Ok(()),
    }
}

const TRUNCATED: &str = "truncated: the file ends before its end marker";

/// PNG: length-prefixed chunks after the 8-byte signature, up to a whole `IEND`.
fn png_complete(bytes: &[u8]) -> Result<(), &'static str> {
    let mut at = 8usize;
    loop {
        let head = bytes.get(at..at + 8).ok_or(TRUNCATED)?;
        let len = u32::from_be_bytes([head[0], head[1], head[2], head[3]]) as usize;
        // Data plus the 4-byte CRC.
        let end = (at + 8).checked_add(len).and_then(|e| e.checked_add(4)).ok_or(TRUNCATED)?;
        if end > bytes.len() {
            return Err(TRUNCATED);
        }
        if &head[4..8] == b"IEND" {
            return Ok(());
        }
        at = end;
    }
}

/// GIF: header, screen descriptor and colour table, then extension and image blocks (each
/// a run of length-prefixed sub-blocks) up to the `;` trailer.
fn gif_complete(bytes: &[u8]) -> Result<(), &'static str> {
    let byte = |i: usize| bytes.get(i).copied().ok_or(TRUNCATED);
    let table = |flags: u8| if flags & 0x80 != 0 { 3usize << ((flags & 7) + 1) } else { 0 };
    // Skips the sub-blocks starting at `i`, returning the index after the terminator.
    let sub_blocks = |mut i: usize| -> Result<usize, &'static str> {
        loop {
            let n = usize::from(byte(i)?);
            i += 1 + n;
            if n == 0 {
                return Ok(i);
            }
        }
    };
    let mut at = 13 + table(byte(10)?);
    loop {
        match byte(at)? {
            0x3B => return Ok(()),
            0x21 => at = sub_blocks(at + 2)?,
            0x2C => {
                let flags = byte(at + 9)?;
                // Descriptor, local colour table, the LZW code size byte, then the data.
                at = sub_blocks(at + 10 + table(flags) + 1)?;
            }
            _ => return Err("malformed: an unknown block in the GIF stream"),
        }
    }
}

/// JPEG: marker segments from the start-of-image, then the scans, up to an end-of-image
/// marker (`FF D9`). Scan data cannot hold `FF D9` (a data `FF` is followed by `00`), and
/// segments such as EXIF, which may embed a thumbnail with its own markers, are skipped by
/// their length.
fn jpeg_complete(bytes: &[u8]) -> Result<(), &'static str> {
    let mut at = 2usize;
    loop {
        if *bytes.get(at).ok_or(TRUNCATED)? != 0xFF {
            return Err("malformed: JPEG segments do not follow each other");
        }
        while bytes.get(at + 1) == Some(&0xFF) {
            at += 1; // fill bytes
        }
        let marker = *bytes.get(at + 1).ok_or(TRUNCATED)?;
        match marker {
            0xD9 => return Ok(()),
            // Markers without a length: restart markers and TEM.
            0xD0..=0xD7 | 0x01 => at += 2,
            0xDA => {
                // The scans run to the end-of-image marker.
                let rest = &bytes[at + 2..];
                return if rest.windows(2).any(|w| w == [0xFF, 0xD9]) {
                    Ok(())
                } else {
                    Err(TRUNCATED)
                };
            }
            _ => {
                let len = bytes.get(at + 2..at + 4).ok_or(TRUNCATED)?;
                at += 2 + usize::from(u16::from_be_bytes([len[0], len[1]]));
            }
        }
    }
}

/// Reads and decodes the image file at `path` (at most [`MAX_FILE_BYTES`]).
///
/// # Errors
/// [`AssetError::Io`] when the file cannot be read, [`AssetError::TooLarge`] for a file
/// past the byte limit, and the errors of [`decode_image`].
pub fn load_image(path: impl AsRef<Path>) -> Result<BitmapData, AssetError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let io = |e: std::io::Error| AssetError::Io { name: name.clone(), message: e.to_string() };
    // The reported size is 0 for a pipe or `/dev/zero`: cap the bytes actually read instead.
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut std::io::Read::take(file, MAX_FILE_BYTES + 1), &mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(AssetError::TooLarge {
            name,
            message: format!("more than {MAX_FILE_BYTES} bytes, the limit"),
        });
    }
    decode_image(&name, &bytes)
}

#[derive(Debug, Default)]
struct LoaderState {
    content: Option<ObjectId>,
    error: Option<AssetError>,
    bytes_loaded: usize,
}

/// Flash's `Loader`: a display object that loads an image and shows it at its (0, 0) at
/// natural size.
///
/// The decode runs when [`load`](Self::load) is called, but, as Flash's loading is
/// asynchronous, the result arrives on the **next frame**: the Bitmap is added as the
/// loader's child and `Event.COMPLETE` is dispatched to the loader object (Flash sends it
/// to `contentLoaderInfo`), or [`IO_ERROR`] is dispatched and [`error`](Self::error) says
/// why. Listen with `stage.add_event_listener(loader.object(), EventType::Complete, …)`.
#[derive(Debug, Clone)]
pub struct Loader {
    object: ObjectId,
    state: Rc<RefCell<LoaderState>>,
}

impl Loader {
    /// A new, detached loader (a Sprite); add [`object`](Self::object) to show it.
    pub fn new<S: 'static>(stage: &mut Stage<S>) -> Loader {
        Loader { object: stage.create_sprite(), state: Rc::default() }
    }

    /// The loader's display object.
    pub fn object(&self) -> ObjectId {
        self.object
    }

    /// The loaded Bitmap, once COMPLETE has been dispatched.
    pub fn content(&self) -> Option<ObjectId> {
        self.state.borrow().content
    }

    /// Why the last load failed, once IO_ERROR has been dispatched.
    pub fn error(&self) -> Option<AssetError> {
        self.state.borrow().error.clone()
    }

    /// Bytes of the last successful load (Flash `bytesLoaded`).
    pub fn bytes_loaded(&self) -> usize {
        self.state.borrow().bytes_loaded
    }

    /// Loads the image file at `path` (Flash `loader.load(new URLRequest(path))`).
    pub fn load<S: 'static>(&self, stage: &mut Stage<S>, path: impl AsRef<Path>) {
        let path = path.as_ref();
        let size = std::fs::metadata(path).map_or(0, |m| m.len() as usize);
        self.finish_next_frame(stage, load_image(path), size);
    }

    /// Loads an image from bytes (Flash `loadBytes`; with `include_bytes!` this is the
    /// book's `[Embed]`). `name` labels errors.
    pub fn load_bytes<S: 'static>(&self, stage: &mut Stage<S>, name: &str, bytes: &[u8]) {
        self.finish_next_frame(stage, decode_image(name, bytes), bytes.len());
    }

    fn finish_next_frame<S: 'static>(
        &self,
        stage: &mut Stage<S>,
        result: Result<BitmapData, AssetError>,
        size: usize,
    ) {
        let state = Rc::clone(&self.state);
        let loader = self.object;
        let mut result = Some(result);
        stage.add_event_listener(loader, EventType::EnterFrame, move |s, st, _| {
            // One-shot: unregister first, so a listener that loads again schedules anew.
            if let Some(me) = st.current_listener() {
                st.remove_event_listener(loader, EventType::EnterFrame, me, false);
            }
            let Some(result) = result.take() else { return Ok(()) };
            match result {
                Ok(data) => {
                    let old = state.borrow_mut().content.take();
                    if let Some(old) = old {
                        st.dispose(old).ok();
                    }
                    let bitmap = st.create_bitmap_from(data);
                    st.add_child(loader, bitmap)?;
                    {
                        let mut s = state.borrow_mut();
                        s.content = Some(bitmap);
                        s.error = None;
                        s.bytes_loaded = size;
                    }
                    st.dispatch_event(s, loader, Event::of(EventType::Complete));
                }
                Err(e) => {
                    state.borrow_mut().error = Some(e);
                    st.dispatch_event(s, loader, Event::of(IO_ERROR));
                }
            }
            Ok(())
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn png(w: u32, h: u32) -> Vec<u8> {
        let img = image::RgbaImage::from_fn(w, h, |x, y| {
            image::Rgba([(x as u8).wrapping_mul(40), (y as u8).wrapping_mul(40), 200, 128])
        });
        let mut out = Cursor::new(Vec::new());
        img.write_to(&mut out, image::ImageFormat::Png).unwrap();
        out.into_inner()
    }

    fn crc32(data: &[u8]) -> u32 {
        let mut c = 0xFFFF_FFFFu32;
        for &b in data {
            c ^= u32::from(b);
            for _ in 0..8 {
                c = if c & 1 != 0 { 0xEDB8_8320 ^ (c >> 1) } else { c >> 1 };
            }
        }
        !c
    }

    /// A PNG whose header declares `w × h` but holds no pixel data worth the name.
    fn png_declaring(w: u32, h: u32) -> Vec<u8> {
        let mut v = b"\x89PNG\r\n\x1a\n".to_vec();
        let mut ihdr = b"IHDR".to_vec();
        ihdr.extend_from_slice(&w.to_be_bytes());
        ihdr.extend_from_slice(&h.to_be_bytes());
        ihdr.extend_from_slice(&[8, 6, 0, 0, 0]);
        v.extend_from_slice(&13u32.to_be_bytes());
        v.extend_from_slice(&ihdr);
        v.extend_from_slice(&crc32(&ihdr).to_be_bytes());
        let idat = b"IDAT\x78\x9c\x03\x00\x00\x00\x00\x01";
        v.extend_from_slice(&((idat.len() - 4) as u32).to_be_bytes());
        v.extend_from_slice(idat);
        v.extend_from_slice(&crc32(idat).to_be_bytes());
        v
    }

    #[test]
    fn decodes_png_and_jpeg() {
        let b = decode_image("a.png", &png(3, 2)).unwrap();
        assert_eq!((b.width(), b.height(), b.transparent()), (3, 2, true));
        assert_eq!(b.get_pixel32(2.0, 1.0), 0x8050_28C8);
        let img = image::RgbImage::from_pixel(8, 8, image::Rgb([255, 0, 0]));
        let mut jpg = Cursor::new(Vec::new());
        img.write_to(&mut jpg, image::ImageFormat::Jpeg).unwrap();
        let j = decode_image("b.jpg", jpg.get_ref()).unwrap();
        assert!(!j.transparent());
        let (a, r, g, bl) = kinetica_core::geom::color::extract32(j.get_pixel32(4.0, 4.0));
        assert_eq!(a, 255);
        assert!(r > 240 && g < 16 && bl < 16, "about red: {r} {g} {bl}");
    }

    #[test]
    fn bad_input_is_an_error_naming_the_file() {
        let mut truncated = png(16, 16);
        truncated.truncate(truncated.len() / 2);
        let e = decode_image("half.png", &truncated).unwrap_err();
        assert!(matches!(e, AssetError::Decode { .. }), "{e}");
        assert!(e.to_string().contains("half.png"));
        let e = decode_image("noise.bin", b"this is not an image at all").unwrap_err();
        assert_eq!(e.name(), "noise.bin");
        assert!(decode_image("empty", &[]).is_err());
        // 100,000 × 100,000 declared: refused by the limits before any allocation.
        let e = decode_image("huge.png", &png_declaring(100_000, 100_000)).unwrap_err();
        assert!(matches!(e, AssetError::TooLarge { .. }), "{e}");
        assert!(e.to_string().contains("huge.png"));
        // Within the side limit but past the pixel limit: refused from the header.
        let e = decode_image("wide.png", &png_declaring(8191, 8191)).unwrap_err();
        assert!(matches!(e, AssetError::TooLarge { .. }), "{e}");
        assert!(e.to_string().contains("wide.png"), "{e}");
        let e = load_image("/nonexistent/dir/picture.jpg").unwrap_err();
        assert!(matches!(e, AssetError::Io { .. }) && e.to_string().contains("picture.jpg"));
    }

    fn jpeg(w: u32, h: u32) -> Vec<u8> {
        let img = image::RgbImage::from_fn(w, h, |x, y| image::Rgb([x as u8, y as u8, 90]));
        let mut out = Cursor::new(Vec::new());
        img.write_to(&mut out, image::ImageFormat::Jpeg).unwrap();
        out.into_inner()
    }

    fn gif(w: u32, h: u32) -> Vec<u8> {
        let mut out = Vec::new();
        {
            let mut enc = image::codecs::gif::GifEncoder::new(&mut out);
            for k in 0..2u8 {
                let img = image::RgbaImage::from_pixel(w, h, image::Rgba([k * 100, 50, 9, 255]));
                enc.encode_frame(image::Frame::new(img)).unwrap();
            }
        }
        out
    }

    #[test]
    fn every_truncation_of_a_png_jpeg_or_gif_is_an_error() {
        for (name, whole) in
            [("a.png", png(20, 12)), ("a.jpg", jpeg(20, 12)), ("a.gif", gif(20, 12))]
        {
            assert!(decode_image(name, &whole).is_ok(), "{name} whole");
            // Every cut that keeps the signature, so the format is still recognised.
            for cut in 8..whole.len() {
                let r = decode_image(name, &whole[..cut]);
                assert!(
                    matches!(r, Err(AssetError::Decode { .. })),
                    "{name} cut to {cut} of {} bytes: {r:?}",
                    whole.len()
                );
            }
        }
    }

    #[test]
    fn a_jpeg_header_claiming_more_than_its_data_holds_is_an_error() {
        let mut j = jpeg(16, 16);
        // Patch the baseline frame header (FF C0, length, precision, height, width).
        let sof = j.windows(2).position(|w| w == [0xFF, 0xC0]).unwrap();
        j[sof + 5..sof + 7].copy_from_slice(&2048u16.to_be_bytes());
        j[sof + 7..sof + 9].copy_from_slice(&8191u16.to_be_bytes());
        assert!(j.len() < 1000, "{}", j.len());
        let e = decode_image("liar.jpg", &j).unwrap_err();
        assert!(
            matches!(e, AssetError::Decode { .. }) && e.to_string().contains("truncated"),
            "{e}"
        );
    }

    #[test]
    fn endless_files_stop_at_the_byte_cap() {
        let e = load_image("/dev/zero").unwrap_err();
        assert!(matches!(e, AssetError::TooLarge { .. }), "{e}");
        assert!(e.to_string().contains(&MAX_FILE_BYTES.to_string()), "{e}");
    }

    #[test]
    fn loads_from_a_path() {
        let dir = std::env::temp_dir().join(format!("kinetica-assets-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("pic.png");
        std::fs::write(&path, png(4, 4)).unwrap();
        assert_eq!(load_image(&path).unwrap().width(), 4);
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn loader_completes_on_the_next_frame() {
        let mut stage: Stage<Vec<&'static str>> = Stage::new(100.0, 100.0);
        let mut log = Vec::new();
        let loader = Loader::new(&mut stage);
        let root = stage.root();
        stage.add_child(root, loader.object()).unwrap();
        stage.add_event_listener(loader.object(), EventType::Complete, |log: &mut Vec<_>, _, _| {
            log.push("complete");
            Ok(())
        });
        stage.add_event_listener(loader.object(), IO_ERROR, |log: &mut Vec<_>, _, _| {
            log.push("error");
            Ok(())
        });
        loader.load_bytes(&mut stage, "embedded.png", &png(5, 7));
        assert!(loader.content().is_none() && log.is_empty(), "nothing before the next frame");
        stage.advance_frame(&mut log);
        assert_eq!(log, vec!["complete"]);
        let bm = loader.content().unwrap();
        assert_eq!(stage.get(bm).unwrap().parent(), Some(loader.object()));
        assert_eq!(stage.get(bm).unwrap().bitmap().unwrap().width, 5);
        assert_eq!(loader.bytes_loaded(), png(5, 7).len());
        stage.advance_frame(&mut log);
        assert_eq!(log.len(), 1, "dispatched once");
        loader.load_bytes(&mut stage, "broken.png", b"\x89PNG garbage");
        stage.advance_frame(&mut log);
        assert_eq!(log, vec!["complete", "error"]);
        assert_eq!(loader.error().unwrap().name(), "broken.png");
        loader.load(&mut stage, "/nonexistent/x.png");
        stage.advance_frame(&mut log);
        assert_eq!(log.last(), Some(&"error"));
    }
}
