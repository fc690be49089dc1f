//! The sandbox's speakers: each sound a demo plays is mixed on its own (start offset, loops,
//! volume and pan, as `render --audio` mixes them) and played on the machine's default audio
//! device; a channel the demo stops is stopped. Without a device the sandbox says so once and
//! stays silent.

use kinetica_core::sound::{ChannelId, SoundLibrary, SoundPlay};
use kinetica_render::audio;
use std::num::NonZero;

/// Samples per second sent to the device.
const RATE: u32 = 44_100;

/// The audio device, if one opened, and the sounds playing on it.
pub struct Speakers {
    device: Option<rodio::MixerDeviceSink>,
    playing: Vec<(ChannelId, rodio::Player)>,
    /// What the status bar says about sound.
    pub status: String,
}

impl std::fmt::Debug for Speakers {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Speakers").field("status", &self.status).finish_non_exhaustive()
    }
}

impl Speakers {
    /// Opens the default output device.
    pub fn open() -> Speakers {
        match rodio::DeviceSinkBuilder::open_default_sink() {
            Ok(mut device) => {
                device.log_on_drop(false);
                Speakers { device: Some(device), playing: Vec::new(), status: "sound on".into() }
            }
            Err(e) => Speakers {
                device: None,
                playing: Vec::new(),
                status: format!(
                    "no audio device ({e}): sounds are silent; `render --audio` writes them"
                ),
            },
        }
    }

    /// Whether sounds reach a device.
    pub fn is_open(&self) -> bool {
        self.device.is_some()
    }

    /// Starts `plays` and stops the players of channels the demo stopped.
    pub fn update(&mut self, plays: &[SoundPlay], library: &SoundLibrary) {
        self.playing.retain(|(channel, player)| {
            let stopped = library.channel(*channel).is_none_or(|c| c.stopped_at_ms.is_some());
            if stopped {
                player.stop();
            }
            !stopped && !player.empty()
        });
        let Some(device) = &self.device else { return };
        for play in plays {
            let Some(channel) = library.channel(play.channel) else { continue };
            let frames = audio::mix_window(
                std::slice::from_ref(play),
                library,
                RATE,
                play.at_ms,
                play.at_ms + channel.duration_ms,
            );
            let data: Vec<f32> = frames.iter().flatten().copied().collect();
            if data.is_empty() {
                continue;
            }
            let (Some(two), Some(rate)) = (NonZero::new(2), NonZero::new(RATE)) else { continue };
            let player = rodio::Player::connect_new(device.mixer());
            player.append(rodio::buffer::SamplesBuffer::new(two, rate, data));
            self.playing.push((play.channel, player));
        }
    }
}
