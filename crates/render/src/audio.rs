//! Sound files for chapter 19's `Sound`: decoding PCM WAV into a [`Sound`], mixing a run's
//! [`SoundPlay`]s at their virtual-clock times (start offsets, loops, stops, volume and pan)
//! into stereo, and writing the mix as a WAV file, so a headless run is heard the way a
//! player would play it. Decoding is strict: a truncated
//! or unsupported file is an [`AudioError`], never a panic.

use kinetica_core::sound::{Sound, SoundLibrary, SoundPlay};
use std::fmt;

/// Most bytes a WAV file may have (a minute of 48 kHz 16-bit stereo is 11 MB).
pub const MAX_WAV_BYTES: usize = 64 * 1024 * 1024;

/// Why a sound file could not be decoded or a mix written.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum AudioError {
    /// Not a PCM WAV file this decoder reads, or a corrupt or truncated one.
    Decode {
        /// The file.
        name: String,
        /// What is wrong.
        message: String,
    },
    /// The file or the mix is larger than [`MAX_WAV_BYTES`].
    TooLarge {
        /// The file.
        name: String,
    },
}

impl fmt::Display for AudioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AudioError::Decode { name, message } => {
                write!(f, "cannot decode {name} as a WAV sound: {message}")
            }
            AudioError::TooLarge { name } => {
                write!(f, "{name} is larger than {MAX_WAV_BYTES} bytes of WAV")
            }
        }
    }
}

impl std::error::Error for AudioError {}

fn u16_at(b: &[u8], i: usize) -> Option<u16> {
    Some(u16::from_le_bytes(b.get(i..i + 2)?.try_into().ok()?))
}

fn u32_at(b: &[u8], i: usize) -> Option<u32> {
    Some(u32::from_le_bytes(b.get(i..i + 4)?.try_into().ok()?))
}

/// Decodes an uncompressed PCM WAV (8- or 16-bit, any channel count, mixed down to mono).
/// `name` is only used in errors.
///
/// # Errors
/// [`AudioError::Decode`] for anything else or a file cut short; [`AudioError::TooLarge`].
pub fn decode_wav(name: &str, bytes: &[u8]) -> Result<Sound, AudioError> {
    let fail =
        |message: &str| AudioError::Decode { name: name.to_string(), message: message.into() };
    if bytes.len() > MAX_WAV_BYTES {
        return Err(AudioError::TooLarge { name: name.to_string() });
    }
    if bytes.get(0..4) != Some(b"RIFF") || bytes.get(8..12) != Some(b"WAVE") {
        return Err(fail("no RIFF/WAVE header"));
    }
    let (mut format, mut data) = (None, None);
    let mut at = 12;
    while at + 8 <= bytes.len() {
        let id = &bytes[at..at + 4];
        let len = u32_at(bytes, at + 4).ok_or_else(|| fail("chunk header cut short"))? as usize;
        let body = bytes.get(at + 8..at + 8 + len).ok_or_else(|| fail("chunk cut short"))?;
        match id {
            b"fmt " => format = Some(body),
            b"data" => data = Some(body),
            _ => {}
        }
        at += 8 + len + len % 2;
    }
    let format = format.ok_or_else(|| fail("no fmt chunk"))?;
    let data = data.ok_or_else(|| fail("no data chunk"))?;
    let tag = u16_at(format, 0).ok_or_else(|| fail("fmt chunk cut short"))?;
    let channels = u16_at(format, 2).ok_or_else(|| fail("fmt chunk cut short"))?;
    let rate = u32_at(format, 4).ok_or_else(|| fail("fmt chunk cut short"))?;
    let bits = u16_at(format, 14).ok_or_else(|| fail("fmt chunk cut short"))?;
    if tag != 1 {
        return Err(fail("only uncompressed PCM is supported"));
    }
    if channels == 0 || rate == 0 {
        return Err(fail("zero channels or sample rate"));
    }
    let width = match bits {
        8 => 1,
        16 => 2,
        _ => return Err(fail("only 8- and 16-bit samples are supported")),
    };
    let frame = width * usize::from(channels);
    if data.len() % frame != 0 {
        return Err(fail("data ends inside a sample frame"));
    }
    let sample = |s: &[u8]| -> f32 {
        if width == 1 {
            (f32::from(s[0]) - 128.0) / 128.0
        } else {
            f32::from(i16::from_le_bytes([s[0], s[1]])) / 32768.0
        }
    };
    let mono = data
        .chunks_exact(frame)
        .map(|f| f.chunks_exact(width).map(sample).sum::<f32>() / f32::from(channels))
        .collect();
    Sound::new(mono, rate).map_err(|e| fail(&e.to_string()))
}

/// Decodes a sound file: PCM WAV with [`decode_wav`], MP3 and Ogg Vorbis (and the WAV
/// flavours it does not read) through symphonia, mixed down to mono. `name` is only used in
/// errors, and as a format hint by its extension.
///
/// # Errors
/// [`AudioError::Decode`] for anything unreadable; [`AudioError::TooLarge`] past
/// [`MAX_WAV_BYTES`] of file or of decoded samples.
pub fn decode_sound(name: &str, bytes: &[u8]) -> Result<Sound, AudioError> {
    use rodio::Source;
    if bytes.len() > MAX_WAV_BYTES {
        return Err(AudioError::TooLarge { name: name.to_string() });
    }
    if bytes.starts_with(b"RIFF")
        && let Ok(sound) = decode_wav(name, bytes)
    {
        return Ok(sound);
    }
    let fail = |message: String| AudioError::Decode { name: name.to_string(), message };
    let mut builder = rodio::Decoder::builder().with_data(std::io::Cursor::new(bytes.to_vec()));
    if let Some(ext) = std::path::Path::new(name).extension().and_then(|e| e.to_str()) {
        builder = builder.with_hint(ext);
    }
    let decoder = builder.build().map_err(|e| fail(e.to_string()))?;
    let channels = usize::from(decoder.channels().get());
    let rate = decoder.sample_rate().get();
    let mut mono = Vec::new();
    let mut frame = Vec::with_capacity(channels);
    for s in decoder {
        frame.push(s);
        if frame.len() == channels {
            mono.push(frame.iter().sum::<f32>() / channels as f32);
            frame.clear();
        }
        if mono.len() > MAX_WAV_BYTES / 2 {
            return Err(AudioError::TooLarge { name: name.to_string() });
        }
    }
    Sound::new(mono, rate).map_err(|e| fail(e.to_string()))
}

/// Mixes `plays` (their sounds and channels in `library`) into `duration_ms` of stereo
/// frames `[left, right]` at `sample_rate`. Each play starts at its `at_ms`, from its
/// `start_ms` into the sound, repeats `loops` times, stops at its channel's `stop()`, and is
/// weighted by the channel's volume and pan in force at each moment; sounds are resampled by
/// nearest sample, overlapping ones add, and the sum is clamped to −1..1. Plays of unknown
/// sounds or channels are skipped.
pub fn mix(
    plays: &[SoundPlay],
    library: &SoundLibrary,
    sample_rate: u32,
    duration_ms: f64,
) -> Vec<[f32; 2]> {
    mix_window(plays, library, sample_rate, 0.0, duration_ms)
}

/// [`mix`] of the time window `from_ms .. to_ms` only (the first frame is at `from_ms`): a
/// player mixes one play as it starts, wherever it lies in a long run.
pub fn mix_window(
    plays: &[SoundPlay],
    library: &SoundLibrary,
    sample_rate: u32,
    from_ms: f64,
    to_ms: f64,
) -> Vec<[f32; 2]> {
    let rate = f64::from(sample_rate.max(1));
    let from_ms = if from_ms.is_finite() { from_ms.max(0.0) } else { 0.0 };
    let span = (to_ms - from_ms).max(0.0);
    let len = (span * rate / 1000.0).min(MAX_WAV_BYTES as f64 / 4.0) as usize;
    let offset = (from_ms * rate / 1000.0) as usize;
    let mut out = vec![[0.0f32; 2]; len];
    for play in plays {
        let (Some(sound), Some(channel)) = (library.get(play.sound), library.channel(play.channel))
        else {
            continue;
        };
        let samples = sound.samples();
        let source_rate = f64::from(sound.sample_rate());
        let first = (play.start_ms * source_rate / 1000.0) as usize;
        let per_loop = samples.len().saturating_sub(first);
        if per_loop == 0 {
            continue;
        }
        let total = per_loop * play.loops.max(1) as usize;
        let start = (play.at_ms.max(0.0) * rate / 1000.0) as usize;
        let end_ms = channel.end_ms();
        let step = source_rate / rate;
        for (j, slot) in out.iter_mut().enumerate().skip(start.saturating_sub(offset)) {
            let i = j + offset;
            let t_ms = i as f64 * 1000.0 / rate;
            let k = ((i - start) as f64 * step) as usize;
            if k >= total || t_ms >= end_ms {
                break;
            }
            let s = f64::from(samples[first + k % per_loop]);
            let [l, r] = channel.transform_at(t_ms).gains();
            slot[0] += (s * l) as f32;
            slot[1] += (s * r) as f32;
        }
    }
    for [l, r] in &mut out {
        *l = l.clamp(-1.0, 1.0);
        *r = r.clamp(-1.0, 1.0);
    }
    out
}

/// 16-bit stereo PCM WAV bytes of `frames` (`[left, right]` in −1..1) at `sample_rate`.
pub fn encode_wav(frames: &[[f32; 2]], sample_rate: u32) -> Vec<u8> {
    let data_len = (frames.len() * 4) as u32;
    let mut b = Vec::with_capacity(44 + frames.len() * 4);
    b.extend_from_slice(b"RIFF");
    b.extend_from_slice(&(36 + data_len).to_le_bytes());
    b.extend_from_slice(b"WAVEfmt ");
    b.extend_from_slice(&16u32.to_le_bytes());
    b.extend_from_slice(&1u16.to_le_bytes());
    b.extend_from_slice(&2u16.to_le_bytes());
    b.extend_from_slice(&sample_rate.to_le_bytes());
    b.extend_from_slice(&(sample_rate * 4).to_le_bytes());
    b.extend_from_slice(&4u16.to_le_bytes());
    b.extend_from_slice(&16u16.to_le_bytes());
    b.extend_from_slice(b"data");
    b.extend_from_slice(&data_len.to_le_bytes());
    for frame in frames {
        for s in frame {
            b.extend_from_slice(&((s.clamp(-1.0, 1.0) * 32767.0).round() as i16).to_le_bytes());
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetica_core::sound::{SoundLibrary, SoundTransform};

    fn tone() -> Sound {
        let samples: Vec<f32> = (0..800).map(|i| (i as f32 * 0.1).sin() * 0.5).collect();
        Sound::new(samples, 8000).unwrap()
    }

    fn loud(out: &[[f32; 2]], side: usize, from: usize, to: usize) -> bool {
        out[from..to].iter().any(|f| f[side] != 0.0)
    }

    #[test]
    fn round_trip_and_mix() {
        let mono: Vec<[f32; 2]> = tone().samples().iter().map(|&s| [s, s]).collect();
        let back = decode_wav("t.wav", &encode_wav(&mono, 8000)).unwrap();
        assert_eq!((back.samples().len(), back.sample_rate()), (800, 8000));
        assert!((back.samples()[10] - tone().samples()[10]).abs() < 1e-4);
        assert!((back.length_ms() - 100.0).abs() < 1e-9);
        let mut lib = SoundLibrary::default();
        let id = lib.insert(back);
        lib.play(id, 50.0, 2, 0.0, 1, SoundTransform::default()).unwrap();
        lib.play(id, 60.0, 2, 0.0, 1, SoundTransform::default()).unwrap();
        let out = mix(&lib.take_plays(), &lib, 8000, 200.0);
        assert_eq!(out.len(), 1600);
        assert!(!loud(&out, 0, 0, 400), "silent before 50 ms");
        assert!(loud(&out, 0, 400, 1280) && loud(&out, 1, 400, 1280));
        assert!(!loud(&out, 0, 1300, 1600), "done after 160 ms");
    }

    #[test]
    fn loops_start_stop_volume_and_pan() {
        let mut lib = SoundLibrary::default();
        let id = lib.insert(tone());
        // Twice from 50 ms into the 100 ms tone: 100 ms of sound.
        let looped = lib.play(id, 0.0, 1, 50.0, 2, SoundTransform::new(1.0, -1.0)).unwrap();
        let out = mix(&lib.take_plays(), &lib, 8000, 300.0);
        assert!(loud(&out, 0, 0, 800) && !loud(&out, 0, 800, 2400), "100 ms of sound");
        assert!(!loud(&out, 1, 0, 2400), "panned hard left");
        assert_eq!(lib.channel(looped).unwrap().duration_ms, 100.0);
        // Stopped at 30 ms; quieter from 10 ms on.
        let stopped = lib.play(id, 0.0, 1, 0.0, 1, SoundTransform::default()).unwrap();
        lib.stop(stopped, 30.0);
        lib.set_transform(stopped, 10.0, SoundTransform::new(0.5, 0.0));
        let plays = lib.take_plays();
        let out = mix(&plays[..], &lib, 8000, 200.0);
        assert!(loud(&out, 0, 0, 240) && !loud(&out, 0, 240, 1600), "silent from 30 ms");
        let mut plain = SoundLibrary::default();
        let i = plain.insert(tone());
        plain.play(i, 0.0, 1, 0.0, 1, SoundTransform::default()).unwrap();
        let full = mix(&plain.take_plays(), &plain, 8000, 200.0);
        assert!((out[100][0] - full[100][0] * 0.5).abs() < 1e-6, "half volume after 10 ms");
        assert!((out[40][0] - full[40][0]).abs() < 1e-6, "full volume before");
        assert_eq!(SoundTransform::new(f64::NAN, 7.0), SoundTransform::new(1.0, 1.0));
    }

    #[test]
    fn bad_files_are_errors() {
        let wav = encode_wav(&[[0.1, 0.1], [0.2, 0.2], [0.3, 0.3]], 8000);
        assert!(decode_wav("x", &wav[..wav.len() - 1]).is_err(), "truncated");
        assert!(decode_wav("x", b"RIFF....WAVE").is_err());
        assert!(decode_wav("x", b"not a wav").unwrap_err().to_string().contains("x"));
        let mut compressed = wav.clone();
        compressed[20] = 85; // format tag: not PCM
        assert!(decode_wav("x", &compressed).is_err());
        assert!(mix(&[], &SoundLibrary::default(), 8000, f64::NAN).is_empty());
        // Not a sound at all, as MP3 or Ogg: an Err naming the file.
        let e = decode_sound("noise.mp3", &[0x55; 4096]).unwrap_err();
        assert!(e.to_string().contains("noise.mp3"), "{e}");
        assert!(decode_sound("empty.ogg", b"").is_err());
        // A 24-bit WAV, which decode_wav refuses, decodes through symphonia.
        let mut b = Vec::new();
        let samples: Vec<i32> =
            (0..200).map(|i| if i % 2 == 0 { 4_000_000 } else { -4_000_000 }).collect();
        b.extend_from_slice(b"RIFF");
        b.extend_from_slice(&(36 + 600u32).to_le_bytes());
        b.extend_from_slice(b"WAVEfmt ");
        b.extend_from_slice(&16u32.to_le_bytes());
        b.extend_from_slice(&1u16.to_le_bytes());
        b.extend_from_slice(&1u16.to_le_bytes());
        b.extend_from_slice(&8000u32.to_le_bytes());
        b.extend_from_slice(&24000u32.to_le_bytes());
        b.extend_from_slice(&3u16.to_le_bytes());
        b.extend_from_slice(&24u16.to_le_bytes());
        b.extend_from_slice(b"data");
        b.extend_from_slice(&600u32.to_le_bytes());
        for v in &samples {
            b.extend_from_slice(&v.to_le_bytes()[..3]);
        }
        assert!(decode_wav("deep.wav", &b).is_err(), "24-bit is not decode_wav's");
        let deep = decode_sound("deep.wav", &b).unwrap();
        assert_eq!((deep.samples().len(), deep.sample_rate()), (200, 8000));
        assert!((deep.samples()[0] - 4_000_000.0 / 8_388_608.0).abs() < 1e-3);
        // A WAV goes through the strict decoder.
        let wav = encode_wav(&[[0.25, 0.25]; 100], 8000);
        assert_eq!(decode_sound("a.wav", &wav).unwrap().samples().len(), 100);
    }
}
