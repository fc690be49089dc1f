//! The `render` command: runs a demo without a window and writes a PNG of its last frame
//! and, on request, an animated GIF of the run.
//!
//! No run destroys a file it was not asked to write, or leaves one half-written: every output
//! path and format is checked before the first frame ([`check_outputs`]), each file is
//! written to a temporary file beside its target and renamed over it only once complete, and
//! an output that is also an input, or named twice, is refused.

use crate::error::CliError;
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};
use kinetica_core::stage::InputScript;
use kinetica_demos::{DemoEntry, RunningDemo};
use kinetica_render::{Backend, Renderer, audio};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Samples per second of `--audio` files.
pub const WAV_RATE: u32 = 22_050;

/// Most frames one GIF may hold; a longer run needs a larger `--every`.
pub const MAX_GIF_FRAMES: u64 = 1000;

/// Most frames one render may advance: about nine hours of a 30 fps demo, so a typo in
/// `--frames` ends with a message instead of a run that never finishes.
pub const MAX_FRAMES: u64 = 1_000_000;

/// Most bytes of an input script (`--input`): 128 MiB, about ten million lines, far more than
/// any recorded interaction; the file is read no further, so `--input /dev/zero` or an
/// endless pipe is refused instead of filling memory.
pub const MAX_SCRIPT_BYTES: u64 = 128 << 20;

/// Reads an input script, refusing one over [`MAX_SCRIPT_BYTES`] and one that is not text.
pub fn read_script(path: &Path) -> Result<InputScript, CliError> {
    use std::io::Read;
    let fail = |e: &dyn std::fmt::Display| {
        CliError::failure(format!("cannot read input script {}: {e}", path.display()))
    };
    let file = std::fs::File::open(path).map_err(|e| fail(&e))?;
    let mut bytes = Vec::new();
    file.take(MAX_SCRIPT_BYTES + 1).read_to_end(&mut bytes).map_err(|e| fail(&e))?;
    if bytes.len() as u64 > MAX_SCRIPT_BYTES {
        return Err(fail(&format!("larger than {} MiB", MAX_SCRIPT_BYTES >> 20)));
    }
    let text = String::from_utf8(bytes).map_err(|_| fail(&"not UTF-8 text"))?;
    InputScript::parse(&text).map_err(|e| CliError::failure(format!("{}: {e}", path.display())))
}

/// The files `job` writes: option name, path and the extension its format needs.
fn outputs(job: &RenderJob) -> Vec<(&'static str, &Path, &'static str)> {
    let named =
        [("--out", &job.out, "png"), ("--gif", &job.gif, "gif"), ("--audio", &job.audio, "wav")];
    named.into_iter().filter_map(|(flag, p, ext)| p.as_deref().map(|p| (flag, p, ext))).collect()
}

/// Where `path` really is: the canonical path of an existing file, or the canonical parent
/// plus the name for one not yet written (so `./x.png`, `x.png` and a symlink to it compare
/// equal). `None` when the parent directory does not exist.
fn identity(path: &Path) -> Option<PathBuf> {
    if let Ok(p) = path.canonicalize() {
        return Some(p);
    }
    let name = path.file_name()?;
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    Some(parent.canonicalize().ok()?.join(name))
}

/// Checks every output of `job` before anything runs: each has its format's extension
/// (`.png`, `.gif`, `.wav`, any case), lies in an existing directory and is not a directory
/// itself, and no file is named twice or is also one of `inputs` (the script being read).
///
/// # Errors
/// A usage error (exit 2) naming the option: these are command-line mistakes, found before
/// any frame so a long run never ends in a refusal, and no file is touched.
pub fn check_outputs(job: &RenderJob, inputs: &[(&str, &Path)]) -> Result<(), CliError> {
    let mut seen: Vec<(&str, PathBuf)> = Vec::new();
    for (flag, path) in inputs {
        if let Some(id) = identity(path) {
            seen.push((flag, id));
        }
    }
    for (flag, path, ext) in outputs(job) {
        let shown = path.display();
        let has_ext = path.extension().is_some_and(|e| e.eq_ignore_ascii_case(ext));
        if !has_ext {
            return Err(CliError::usage(format!("{flag} must name a .{ext} file, got '{shown}'")));
        }
        if path.is_dir() {
            return Err(CliError::usage(format!("{flag} '{shown}' is a directory")));
        }
        let Some(id) = identity(path) else {
            return Err(CliError::usage(format!("{flag} '{shown}': its directory does not exist")));
        };
        if let Some((other, _)) = seen.iter().find(|(_, p)| *p == id) {
            return Err(CliError::usage(format!(
                "{flag} '{shown}' is the same file as {other}; name another file"
            )));
        }
        seen.push((flag, id));
    }
    Ok(())
}

/// Writes `bytes` to a temporary file beside `path`, then renames it over `path`, so a
/// failure leaves the old file (or none) rather than a truncated one.
fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let result = std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path));
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(write_error(path, &e));
    }
    Ok(())
}

/// Everything `render` needs, already parsed.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderJob {
    /// The demo id.
    pub id: String,
    /// Frames to advance before the PNG (0 renders the initial state).
    pub frames: u64,
    /// The PNG to write.
    pub out: Option<PathBuf>,
    /// The seed for the demo's random numbers.
    pub seed: u64,
    /// Input replayed into the stage, by frame.
    pub input: Option<InputScript>,
    /// The renderer. `Gpu` needs an adapter: without one, or in a build without the `gpu`
    /// feature, `render` fails with a one-line error instead of falling back, so a script
    /// asking for the GPU never silently gets the CPU.
    pub backend: Backend,
    /// Output pixels per stage pixel.
    pub scale: f64,
    /// The animated GIF to write.
    pub gif: Option<PathBuf>,
    /// A GIF frame every this many demo frames.
    pub every: u64,
    /// The WAV sound track to write (`--audio`).
    pub audio: Option<PathBuf>,
    /// Parameters set before the run, in order.
    pub params: Vec<(String, f64)>,
}

/// What a finished render wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderReport {
    /// The demo frame the PNG shows.
    pub frame: u64,
    /// The PNG's size in pixels, if one was written.
    pub png: Option<(PathBuf, u32, u32)>,
    /// The GIF and its frame count, if one was written.
    pub gif: Option<(PathBuf, u64)>,
    /// The WAV and the number of sound plays it holds, if one was written.
    pub audio: Option<(PathBuf, usize)>,
    /// The lines the demo traced during the run.
    pub trace: Vec<String>,
    /// The errors its listeners returned, as `frame N: message` (demo bugs; the CLI always
    /// prints them).
    pub errors: Vec<String>,
}

/// Looks a demo up by id; an unknown id gives a usage error naming the closest ids.
pub fn find_demo(id: &str) -> Result<&'static DemoEntry, CliError> {
    kinetica_demos::lookup(id)
        .map_err(|e| CliError::usage(format!("{e} (see `kinetica-sandbox list`)")))
}

/// Starts a demo, mapping a failing `init` (a demo bug) to a runtime error.
pub fn start_demo(entry: &DemoEntry, seed: u64) -> Result<Box<dyn RunningDemo>, CliError> {
    entry.create(seed).map_err(|e| CliError::failure(e.to_string()))
}

/// Applies `NAME=VALUE` settings in order; the demo checks each name and range.
pub fn apply_params(demo: &mut dyn RunningDemo, params: &[(String, f64)]) -> Result<(), CliError> {
    for (name, value) in params {
        demo.set_param(name, *value).map_err(|e| CliError::usage(e.to_string()))?;
    }
    Ok(())
}

/// Runs the job: start the demo, set parameters, advance `frames` frames feeding the script,
/// and write the requested files.
pub fn render(job: &RenderJob) -> Result<RenderReport, CliError> {
    if job.out.is_none() && job.gif.is_none() && job.audio.is_none() {
        return Err(CliError::usage(
            "render needs --out FILE.png, --gif FILE.gif or --audio FILE.wav (or several)",
        ));
    }
    if !(job.scale.is_finite() && job.scale > 0.0) {
        return Err(CliError::usage(format!("--scale must be positive, got {}", job.scale)));
    }
    if job.frames > MAX_FRAMES {
        return Err(CliError::usage(format!("--frames must be at most {MAX_FRAMES}")));
    }
    if job.every == 0 {
        return Err(CliError::usage("--every must be at least 1"));
    }
    check_outputs(job, &[])?;
    let gif_frames = job.frames / job.every + 1;
    if job.gif.is_some() && gif_frames > MAX_GIF_FRAMES {
        return Err(CliError::usage(format!(
            "the GIF would hold {gif_frames} frames (at most {MAX_GIF_FRAMES}); raise --every"
        )));
    }
    let entry = find_demo(&job.id)?;
    let mut demo = start_demo(entry, job.seed)?;
    apply_params(demo.as_mut(), &job.params)?;
    check_scale(demo.as_ref(), job.scale)?;

    // After every cheap check, so a usage error never waits for a device.
    let mut renderer = open_renderer(job.backend)?;
    let mut trace = demo.take_trace();
    // The GIF is encoded into memory and written at the end (its path was checked above).
    let mut gif_bytes = Vec::new();
    let mut gif = match &job.gif {
        Some(path) => Some(GifSink::new(&mut gif_bytes, path, demo.frame_rate(), job.every)?),
        None => None,
    };
    if let Some(sink) = &mut gif {
        sink.push(draw(&mut renderer, demo.as_ref(), job.scale)?, 1)?;
    }
    let mut errors = Vec::new();
    let mut plays = demo.take_sound_plays();
    for f in 1..=job.frames {
        if let Some(script) = &job.input {
            for input in script.inputs_for(f) {
                demo.queue_input(input);
            }
        }
        // With a GIF frame per demo frame, the redraws a listener asked for
        // (`update_after_event`) become frames of their own, sharing the frame's time.
        let mut updates = Vec::new();
        if gif.is_some() && job.every == 1 {
            let frame = demo.frame() + 1;
            demo.advance_frame_with(&mut |list| {
                updates.push(draw_list(&mut renderer, &list, job.scale, frame));
            });
        } else {
            demo.advance_frame();
        }
        trace.extend(demo.take_trace());
        plays.extend(demo.take_sound_plays());
        errors.extend(demo.take_errors().into_iter().map(|e| format!("frame {f}: {e}")));
        if let Some(sink) = &mut gif
            && f % job.every == 0
        {
            let shown = updates.len() as u32 + 1;
            for img in updates {
                sink.push(img?, shown)?;
            }
            sink.push(draw(&mut renderer, demo.as_ref(), job.scale)?, shown)?;
        }
    }
    let gif_frames = gif.map(|sink| sink.frames);
    let gif = match (&job.gif, gif_frames) {
        (Some(path), Some(frames)) => {
            write_atomic(path, &gif_bytes)?;
            Some((path.clone(), frames))
        }
        _ => None,
    };

    let audio_track = match &job.audio {
        Some(path) => {
            // The run's length, plus the tail of the longest sound so the last one is whole.
            let tail = plays
                .iter()
                .filter_map(|p| demo.sounds().get(p.sound))
                .map(|s| s.length_ms())
                .fold(0.0, f64::max);
            let run_ms = job.frames as f64 * 1000.0 / demo.frame_rate().max(1e-3);
            let samples = audio::mix(&plays, demo.sounds(), WAV_RATE, run_ms + tail);
            write_atomic(path, &audio::encode_wav(&samples, WAV_RATE))?;
            Some((path.clone(), plays.len()))
        }
        None => None,
    };

    let png = match &job.out {
        Some(path) => {
            let img = draw(&mut renderer, demo.as_ref(), job.scale)?;
            let (w, h) = img.dimensions();
            let mut png = std::io::Cursor::new(Vec::new());
            img.write_to(&mut png, image::ImageFormat::Png).map_err(|e| write_error(path, &e))?;
            write_atomic(path, png.get_ref())?;
            Some((path.clone(), w, h))
        }
        None => None,
    };
    Ok(RenderReport { frame: demo.frame(), png, gif, audio: audio_track, trace, errors })
}

/// Refuses a `--scale` whose image would be empty or over
/// [`MAX_DIMENSION`](kinetica_render::MAX_DIMENSION) on a side, before any frame runs.
fn check_scale(demo: &dyn RunningDemo, scale: f64) -> Result<(), CliError> {
    let list = demo.render_list();
    let (w, h) = ((list.width * scale).ceil(), (list.height * scale).ceil());
    let max = f64::from(kinetica_render::MAX_DIMENSION);
    if !(w >= 1.0 && h >= 1.0 && w <= max && h <= max) {
        return Err(CliError::usage(format!(
            "--scale {scale} makes a {w}x{h} image of the {}x{} stage; each side must be 1 to {max} pixels",
            list.width, list.height
        )));
    }
    Ok(())
}

fn write_error(path: &Path, e: &dyn std::fmt::Display) -> CliError {
    CliError::failure(format!("cannot write {}: {e}", path.display()))
}

/// Opens the backend; the GPU one needs an adapter and reports its absence (never a silent
/// fallback to the CPU).
fn open_renderer(backend: Backend) -> Result<Renderer, CliError> {
    Renderer::of(backend).map_err(|e| CliError::failure(format!("--backend {backend}: {e}")))
}

/// Draws the demo's current frame.
fn draw(r: &mut Renderer, demo: &dyn RunningDemo, scale: f64) -> Result<RgbaImage, CliError> {
    draw_list(r, &demo.render_list(), scale, demo.frame())
}

/// Draws one render list of frame `frame`.
fn draw_list(
    r: &mut Renderer,
    list: &kinetica_core::RenderList<'_>,
    scale: f64,
    frame: u64,
) -> Result<RgbaImage, CliError> {
    let fail =
        |e: &dyn std::fmt::Display| CliError::failure(format!("cannot render frame {frame}: {e}"));
    r.render_scaled(list, scale).map_err(|e| fail(&e))
}

/// An animated GIF encoded frame by frame, so long runs do not hold every image.
struct GifSink<'a> {
    path: &'a Path,
    encoder: GifEncoder<&'a mut Vec<u8>>,
    delay: Delay,
    frames: u64,
}

impl<'a> GifSink<'a> {
    fn new(out: &'a mut Vec<u8>, path: &'a Path, fps: f64, every: u64) -> Result<Self, CliError> {
        // Speed 20 of 1..=30: a fraction of the slowest quantiser's time, still smooth colour.
        let mut encoder = GifEncoder::new_with_speed(out, 20);
        encoder.set_repeat(Repeat::Infinite).map_err(|e| write_error(path, &e))?;
        let fps = if fps.is_finite() && fps > 0.0 { fps } else { 30.0 };
        let delay = Delay::from_saturating_duration(Duration::from_secs_f64(every as f64 / fps));
        Ok(GifSink { path, encoder, delay, frames: 0 })
    }

    /// Adds an image shown for `1/share` of a frame's delay.
    fn push(&mut self, img: RgbaImage, share: u32) -> Result<(), CliError> {
        let (num, den) = self.delay.numer_denom_ms();
        let delay = Delay::from_numer_denom_ms(num, den.saturating_mul(share.max(1)));
        let frame = Frame::from_parts(img, 0, 0, delay);
        self.encoder.encode_frame(frame).map_err(|e| write_error(self.path, &e))?;
        self.frames += 1;
        Ok(())
    }
}
