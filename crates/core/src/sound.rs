//! Sound (chapter 19's `Sound.play()`): decoded mono samples kept in the stage's
//! [`SoundLibrary`], and a log of plays stamped with the virtual clock, so a host plays them
//! on a device and a headless run mixes them into a file, the same sounds at the same moments.

use std::fmt;

/// A decoded sound: mono samples in −1..1 at `sample_rate` Hz (Flash's `Sound` once loaded).
#[derive(Clone, PartialEq)]
pub struct Sound {
    samples: Vec<f32>,
    sample_rate: u32,
}

impl fmt::Debug for Sound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Sound")
            .field("samples", &self.samples.len())
            .field("sample_rate", &self.sample_rate)
            .finish()
    }
}

impl Sound {
    /// A sound from samples at `sample_rate` Hz. Samples are clamped into −1..1 and NaNs
    /// become silence; a zero sample rate is an `Err`.
    ///
    /// # Errors
    /// [`SoundError::BadSampleRate`].
    pub fn new(samples: Vec<f32>, sample_rate: u32) -> Result<Sound, SoundError> {
        if sample_rate == 0 {
            return Err(SoundError::BadSampleRate);
        }
        let samples = samples
            .into_iter()
            .map(|s| if s.is_nan() { 0.0 } else { s.clamp(-1.0, 1.0) })
            .collect();
        Ok(Sound { samples, sample_rate })
    }

    /// The samples.
    pub fn samples(&self) -> &[f32] {
        &self.samples
    }

    /// Samples per second.
    pub fn sample_rate(&self) -> u32 {
        self.sample_rate
    }

    /// Length in milliseconds (Flash `Sound.length`).
    pub fn length_ms(&self) -> f64 {
        self.samples.len() as f64 * 1000.0 / f64::from(self.sample_rate)
    }
}

/// Why a sound could not be made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum SoundError {
    /// A sample rate of 0.
    BadSampleRate,
    /// The sound id names nothing in this stage's library.
    UnknownSound,
}

impl fmt::Display for SoundError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SoundError::BadSampleRate => write!(f, "a sound's sample rate must be above 0"),
            SoundError::UnknownSound => write!(f, "no such sound in this stage's library"),
        }
    }
}

impl std::error::Error for SoundError {}

/// Names a sound in a [`SoundLibrary`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SoundId(usize);

/// One `sound.play()`: which sound, and the virtual-clock time it started at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoundPlay {
    /// The sound.
    pub sound: SoundId,
    /// `getTimer()` when it was played, in ms.
    pub at_ms: f64,
    /// The frame it was played in.
    pub frame: u64,
}

/// The stage's sounds and the plays not yet taken by the host.
#[derive(Debug, Clone, Default)]
pub struct SoundLibrary {
    sounds: Vec<Sound>,
    plays: Vec<SoundPlay>,
}

impl SoundLibrary {
    /// Stores a sound and returns its id.
    pub fn insert(&mut self, sound: Sound) -> SoundId {
        self.sounds.push(sound);
        SoundId(self.sounds.len() - 1)
    }

    /// The sound with this id.
    pub fn get(&self, id: SoundId) -> Option<&Sound> {
        self.sounds.get(id.0)
    }

    /// Records a play (the stage's [`play_sound`](crate::Stage::play_sound) calls this).
    ///
    /// # Errors
    /// [`SoundError::UnknownSound`].
    pub fn play(&mut self, id: SoundId, at_ms: f64, frame: u64) -> Result<(), SoundError> {
        if self.get(id).is_none() {
            return Err(SoundError::UnknownSound);
        }
        self.plays.push(SoundPlay { sound: id, at_ms, frame });
        Ok(())
    }

    /// Takes the plays recorded since the last call, oldest first.
    pub fn take_plays(&mut self) -> Vec<SoundPlay> {
        std::mem::take(&mut self.plays)
    }
}
