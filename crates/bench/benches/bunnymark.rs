//! Bunnymark at 800×600, three sprite modes, on the CPU and GPU backends, against a plain
//! `Vec` + direct tiny-skia loop and the floor (a plain Rust loop blending the prerendered
//! 26×37 sprite at whole pixels) in the same group. One iteration is one whole frame: update
//! every sprite, then render (the GPU frame includes the readback a headless frame needs).
//!
//! Counts default to 1,000 / 10,000 / 100,000 / 200,000; `BUNNYMARK_COUNTS=1000,5000` overrides them,
//! `BUNNYMARK_MODES=circle,bitmap` picks modes. A frame the backend refuses is not sampled.
//! A variant whose single frame takes longer than `BUNNYMARK_MAX_FRAME_MS` (default 1500)
//! is not sampled at that count, so the suite stays bounded: its one timed frame is printed
//! and, when `BUNNYMARK_SINGLE_FRAMES` names a file, appended there as `id<TAB>nanoseconds`
//! for `bench-report`. Each GPU variant's draw calls and uploads per frame are printed and,
//! when `BENCH_GPU_STATS` names a file, appended there for `bench-report` too.
// criterion's macros generate undocumented public items.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, SamplingMode, criterion_group, criterion_main};
use kinetica_bench::bunnymark::{
    DirectBunnies, FloorBunnies, KineticaBunnies, Mode, kinetica_frame,
};
use kinetica_render::Renderer;
use std::time::{Duration, Instant};

#[path = "../../render/benches/support/stats.rs"]
mod stats;
use stats::note_stats;

fn counts() -> Vec<usize> {
    std::env::var("BUNNYMARK_COUNTS")
        .ok()
        .map(|s| s.split(',').filter_map(|n| n.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![1_000, 10_000, 100_000, 200_000])
}

fn max_frame() -> Duration {
    let ms = std::env::var("BUNNYMARK_MAX_FRAME_MS").ok().and_then(|s| s.parse().ok());
    Duration::from_millis(ms.unwrap_or(1500))
}

/// Why a variant is not sampled at a count.
enum Skip {
    /// One frame (after a warm-up frame, which fills the GPU caches) took this long.
    Slow(Duration),
    /// The backend refused the frame.
    Failed(String),
}

/// Times one frame after a warm-up frame; `None` when it is fast enough to sample.
fn check(mut frame: impl FnMut() -> Result<(), String>) -> Option<Skip> {
    if let Err(e) = frame() {
        return Some(Skip::Failed(e));
    }
    let t = Instant::now();
    if let Err(e) = frame() {
        return Some(Skip::Failed(e));
    }
    let d = t.elapsed();
    (d > max_frame()).then_some(Skip::Slow(d))
}

fn modes() -> Vec<Mode> {
    let wanted = std::env::var("BUNNYMARK_MODES").unwrap_or_default();
    Mode::ALL
        .into_iter()
        .filter(|m| wanted.is_empty() || wanted.split(',').any(|w| w.trim() == m.name()))
        .collect()
}

/// Records a variant that is not sampled: its one timed frame, or the backend's error.
fn note(id: &str, skip: &Skip) {
    let value = match skip {
        Skip::Slow(d) => {
            eprintln!("not sampled: {id}: one frame took {d:?}");
            d.as_nanos().to_string()
        }
        Skip::Failed(e) => {
            eprintln!("not run: {id}: the backend refused the frame: {e}");
            format!("error: {}", e.replace(['\t', '\n'], " "))
        }
    };
    if let Ok(path) = std::env::var("BUNNYMARK_SINGLE_FRAMES") {
        use std::io::Write;
        let file = std::fs::OpenOptions::new().create(true).append(true).open(&path);
        if let Ok(mut f) = file {
            let _ = writeln!(f, "{id}\t{value}");
        }
    }
}

/// The floor row: what blending every sprite costs with nothing else in the way.
fn floor_variant(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    mode: Mode,
    n: usize,
) {
    let mut floor = FloorBunnies::new(mode, n);
    let skip = check(|| {
        floor.frame();
        Ok(())
    });
    if let Some(skip) = skip {
        note(&format!("bunnymark_{}/plain_blend_floor (baseline)/{n}", mode.name()), &skip);
    } else {
        group.bench_function(BenchmarkId::new("plain_blend_floor (baseline)", n), |b| {
            b.iter(|| floor.frame())
        });
    }
}

fn bunnymark(c: &mut Criterion) {
    let mut backends = vec![Renderer::cpu()];
    match Renderer::gpu() {
        Ok(g) => {
            eprintln!("GPU adapter: {}", g.adapter());
            backends.push(g);
        }
        Err(e) => eprintln!("{e}: Bunnymark runs on the CPU backend only"),
    }
    for mode in modes() {
        let mut group = c.benchmark_group(format!("bunnymark_{}", mode.name()));
        group.sampling_mode(SamplingMode::Flat);
        for n in counts() {
            let mut direct = DirectBunnies::new(mode, n);
            let skip = check(|| {
                direct.frame();
                Ok(())
            });
            if let Some(skip) = skip {
                note(&format!("bunnymark_{}/tiny_skia_direct (baseline)/{n}", mode.name()), &skip);
            } else {
                group.bench_function(BenchmarkId::new("tiny_skia_direct (baseline)", n), |b| {
                    b.iter(|| direct.frame())
                });
            }
            floor_variant(&mut group, mode, n);
            for backend in &mut backends {
                let id = format!("kinetica_{}", backend.backend());
                let mut bunnies = KineticaBunnies::new(mode, n);
                let skip = check(|| kinetica_frame(&mut bunnies, backend));
                // A frame too slow to sample was still drawn: its draws and uploads count
                // like any other's (a refused one drew nothing).
                if !matches!(skip, Some(Skip::Failed(_)))
                    && let Some(stats) = backend.last_frame_stats()
                {
                    note_stats(&format!("bunnymark_{}/{id}/{n}", mode.name()), &stats);
                }
                if let Some(skip) = skip {
                    note(&format!("bunnymark_{}/{id}/{n}", mode.name()), &skip);
                    continue;
                }
                group.bench_function(BenchmarkId::new(&id, n), |b| {
                    b.iter(|| kinetica_frame(&mut bunnies, backend).expect("frame renders"))
                });
            }
        }
        group.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    targets = bunnymark
}
criterion_main!(benches);
