//! The record button: the stage's frames, as the demo runs, written to an animated GIF when
//! recording stops (what `render --gif` writes headlessly).

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};
use std::path::PathBuf;
use std::time::Duration;

/// Most frames one recording keeps (about a minute at 30 fps); later ones are not added.
pub const MAX_FRAMES: usize = 1800;

/// A recording in progress: each picture with how many demo frames it stood for.
#[derive(Debug)]
pub struct Recording {
    path: PathBuf,
    fps: f64,
    frames: Vec<(RgbaImage, u32)>,
}

impl Recording {
    /// Starts a recording that will be written to `path`, for a demo at `fps`.
    pub fn new(path: PathBuf, fps: f64) -> Self {
        let fps = if fps.is_finite() && fps > 0.0 { fps } else { 30.0 };
        Recording { path, fps, frames: Vec::new() }
    }

    /// Pictures so far.
    pub fn len(&self) -> usize {
        self.frames.len()
    }

    /// Adds the stage as it is after `demo_frames` more demo frames (it is shown for that
    /// many frame intervals).
    pub fn push(&mut self, img: RgbaImage, demo_frames: u32) {
        if self.frames.len() < MAX_FRAMES && demo_frames > 0 {
            self.frames.push((img, demo_frames));
        }
    }

    /// Encodes the GIF and writes it; returns its path and frame count.
    ///
    /// # Errors
    /// A message naming the file when there is nothing to write or it cannot be written.
    pub fn finish(self) -> Result<(PathBuf, usize), String> {
        if self.frames.is_empty() {
            return Err("nothing recorded: no demo frame ran (paused?)".into());
        }
        let mut bytes = Vec::new();
        {
            let mut enc = GifEncoder::new_with_speed(&mut bytes, 20);
            let fail = |e: &dyn std::fmt::Display| format!("cannot encode the GIF: {e}");
            enc.set_repeat(Repeat::Infinite).map_err(|e| fail(&e))?;
            for (img, n) in &self.frames {
                let d = Duration::from_secs_f64(f64::from(*n) / self.fps);
                let frame =
                    Frame::from_parts(img.clone(), 0, 0, Delay::from_saturating_duration(d));
                enc.encode_frame(frame).map_err(|e| fail(&e))?;
            }
        }
        std::fs::write(&self.path, bytes)
            .map_err(|e| format!("cannot write {}: {e}", self.path.display()))?;
        Ok((self.path, self.frames.len()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_recording_becomes_a_gif_with_its_frames() {
        let path = std::env::temp_dir().join(format!("kinetica-rec-{}.gif", std::process::id()));
        let mut r = Recording::new(path.clone(), 30.0);
        assert_eq!(r.len(), 0);
        for i in 0..3u8 {
            r.push(RgbaImage::from_pixel(4, 3, image::Rgba([i * 80, 0, 0, 255])), 1);
        }
        r.push(RgbaImage::new(4, 3), 0);
        assert_eq!(r.len(), 3, "a picture no frame ran for is not added");
        let (written, n) = r.finish().unwrap();
        assert_eq!((written, n), (path.clone(), 3));
        let decoder = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(
            std::fs::File::open(&path).unwrap(),
        ))
        .unwrap();
        use image::AnimationDecoder;
        assert_eq!(decoder.into_frames().count(), 3);
        std::fs::remove_file(&path).unwrap();
        assert!(Recording::new(path, 30.0).finish().is_err());
    }
}
