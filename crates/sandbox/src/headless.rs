//! The `render` command: runs a demo without a window and writes a PNG of its last frame
//! and, on request, an animated GIF of the run.

use crate::error::CliError;
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};
use kinetica_core::stage::InputScript;
use kinetica_demos::{DemoEntry, RunningDemo};
use kinetica_render::{Backend, Renderer, audio};
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Samples per second of `--audio` files.
pub const WAV_RATE: u32 = 22_050;

/// Most frames one GIF may hold; a longer run needs a larger `--every`.
pub const MAX_GIF_FRAMES: u64 = 1000;

/// Most frames one render may advance: about nine hours of a 30 fps demo, so a typo in
/// `--frames` ends with a message instead of a run that never finishes.
pub const MAX_FRAMES: u64 = 1_000_000;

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
    let gif_frames = job.frames / job.every + 1;
    if job.gif.is_some() && gif_frames > MAX_GIF_FRAMES {
        return Err(CliError::usage(format!(
            "the GIF would hold {gif_frames} frames (at most {MAX_GIF_FRAMES}); raise --every"
        )));
    }
    let entry = find_demo(&job.id)?;
    let mut demo = start_demo(entry, job.seed)?;
    apply_params(demo.as_mut(), &job.params)?;

    // After every cheap check, so a usage error never waits for a device.
    let mut renderer = open_renderer(job.backend)?;
    let mut trace = demo.take_trace();
    // The GIF is encoded into memory and written at the end; its file is created first so a
    // bad path fails before a long run rather than after.
    let mut gif_file = match &job.gif {
        Some(path) => Some((path, File::create(path).map_err(|e| write_error(path, &e))?)),
        None => None,
    };
    let mut gif_bytes = Vec::new();
    let mut gif = match &gif_file {
        Some((path, _)) => Some(GifSink::new(&mut gif_bytes, path, demo.frame_rate(), job.every)?),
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
    let gif = match (gif_file.as_mut(), gif_frames) {
        (Some((path, file)), Some(frames)) => {
            file.write_all(&gif_bytes).map_err(|e| write_error(path, &e))?;
            Some((path.to_path_buf(), frames))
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
            std::fs::write(path, audio::encode_wav(&samples, WAV_RATE))
                .map_err(|e| write_error(path, &e))?;
            Some((path.clone(), plays.len()))
        }
        None => None,
    };

    let png = match &job.out {
        Some(path) => {
            let img = draw(&mut renderer, demo.as_ref(), job.scale)?;
            let (w, h) = img.dimensions();
            img.save(path).map_err(|e| write_error(path, &e))?;
            Some((path.clone(), w, h))
        }
        None => None,
    };
    Ok(RenderReport { frame: demo.frame(), png, gif, audio: audio_track, trace, errors })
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
