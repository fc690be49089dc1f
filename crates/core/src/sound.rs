//! Sound (chapter 19's `Sound.play()`): decoded mono samples kept in the stage's
//! [`SoundLibrary`], channels (`SoundChannel`: stop, `SoundTransform` volume and pan,
//! SOUND_COMPLETE) and a log of plays stamped with the virtual clock, so a host plays them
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

/// Flash's `SoundTransform`: a volume (0 = silent, 1 = as recorded) and a pan (−1 = left
/// only, 0 = centre, 1 = right only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoundTransform {
    /// Loudness factor, 0 or more.
    pub volume: f64,
    /// Left–right balance in −1..1.
    pub pan: f64,
}

impl Default for SoundTransform {
    /// Volume 1, centred.
    fn default() -> Self {
        SoundTransform { volume: 1.0, pan: 0.0 }
    }
}

impl SoundTransform {
    /// `new SoundTransform(volume, panning)`. A NaN or infinite value keeps the default, a
    /// negative volume is 0 and the pan is clamped into −1..1, as Flash clamps them.
    pub fn new(volume: f64, pan: f64) -> SoundTransform {
        let volume = if volume.is_finite() { volume.max(0.0) } else { 1.0 };
        let pan = if pan.is_finite() { pan.clamp(-1.0, 1.0) } else { 0.0 };
        SoundTransform { volume, pan }
    }

    /// The gains for the left and right output: full on the centre and on the panned-to
    /// side, fading linearly on the other.
    pub fn gains(&self) -> [f64; 2] {
        [self.volume * (1.0 - self.pan).min(1.0), self.volume * (1.0 + self.pan).min(1.0)]
    }
}

/// Names one playing of a sound (Flash's `SoundChannel`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ChannelId(usize);

/// One `sound.play(startTime, loops, transform)`: which sound, on which channel, when.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoundPlay {
    /// The sound.
    pub sound: SoundId,
    /// The channel it plays on.
    pub channel: ChannelId,
    /// `getTimer()` when it was played, in ms.
    pub at_ms: f64,
    /// The frame it was played in.
    pub frame: u64,
    /// Where in the sound it starts, ms (`startTime`).
    pub start_ms: f64,
    /// How many times it plays (`loops`; 0 and 1 both mean once).
    pub loops: u32,
}

/// A channel's state: its play, its transform changes and when it stopped.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// The play that opened it.
    pub play: SoundPlay,
    /// The transform from each time on (the first at the play's time), oldest first.
    pub transforms: Vec<(f64, SoundTransform)>,
    /// When `stop()` was called, if it was.
    pub stopped_at_ms: Option<f64>,
    /// Its playing length: `(length − start) · max(loops, 1)`, ms.
    pub duration_ms: f64,
    complete_sent: bool,
}

impl Channel {
    /// When it stops sounding: the end of its last loop, or its `stop()`.
    pub fn end_ms(&self) -> f64 {
        let natural = self.play.at_ms + self.duration_ms;
        self.stopped_at_ms.map_or(natural, |s| s.min(natural))
    }

    /// The transform in force at time `t_ms`.
    pub fn transform_at(&self, t_ms: f64) -> SoundTransform {
        self.transforms
            .iter()
            .rev()
            .find(|(at, _)| *at <= t_ms)
            .or(self.transforms.first())
            .map_or_else(SoundTransform::default, |(_, t)| *t)
    }
}

/// The stage's sounds, their channels, and the plays not yet taken by the host.
#[derive(Debug, Clone, Default)]
pub struct SoundLibrary {
    sounds: Vec<Sound>,
    channels: Vec<Channel>,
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

    /// Records a play (the stage's [`play_sound`](crate::Stage::play_sound) calls this) and
    /// opens its channel. `start_ms` outside the sound plays nothing (an empty channel).
    ///
    /// # Errors
    /// [`SoundError::UnknownSound`].
    pub fn play(
        &mut self,
        id: SoundId,
        at_ms: f64,
        frame: u64,
        start_ms: f64,
        loops: u32,
        transform: SoundTransform,
    ) -> Result<ChannelId, SoundError> {
        let sound = self.get(id).ok_or(SoundError::UnknownSound)?;
        let start_ms = if start_ms.is_finite() { start_ms.max(0.0) } else { 0.0 };
        let duration_ms = (sound.length_ms() - start_ms).max(0.0) * f64::from(loops.max(1));
        let channel = ChannelId(self.channels.len());
        let play = SoundPlay { sound: id, channel, at_ms, frame, start_ms, loops };
        self.channels.push(Channel {
            play,
            transforms: vec![(at_ms, transform)],
            stopped_at_ms: None,
            duration_ms,
            complete_sent: false,
        });
        self.plays.push(play);
        Ok(channel)
    }

    /// A channel.
    pub fn channel(&self, id: ChannelId) -> Option<&Channel> {
        self.channels.get(id.0)
    }

    /// `SoundChannel.stop()` at `at_ms`; a second stop is ignored, as in Flash. Returns
    /// whether the channel exists.
    pub fn stop(&mut self, id: ChannelId, at_ms: f64) -> bool {
        let Some(c) = self.channels.get_mut(id.0) else { return false };
        if c.stopped_at_ms.is_none() {
            c.stopped_at_ms = Some(at_ms);
        }
        true
    }

    /// `channel.soundTransform = transform` from `at_ms` on. Returns whether it exists.
    pub fn set_transform(&mut self, id: ChannelId, at_ms: f64, transform: SoundTransform) -> bool {
        let Some(c) = self.channels.get_mut(id.0) else { return false };
        c.transforms.push((at_ms, transform));
        true
    }

    /// The channels that finished playing by `now_ms` without being stopped and were not
    /// reported yet: each is reported once (for SOUND_COMPLETE).
    pub fn take_completed(&mut self, now_ms: f64) -> Vec<ChannelId> {
        let mut done = Vec::new();
        for (i, c) in self.channels.iter_mut().enumerate() {
            if !c.complete_sent
                && c.stopped_at_ms.is_none()
                && c.play.at_ms + c.duration_ms <= now_ms
            {
                c.complete_sent = true;
                done.push(ChannelId(i));
            }
        }
        done
    }

    /// Takes the plays recorded since the last call, oldest first.
    pub fn take_plays(&mut self) -> Vec<SoundPlay> {
        std::mem::take(&mut self.plays)
    }
}
