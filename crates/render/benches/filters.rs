//! Filters and BitmapData on the CPU backend, each group with a baseline from the same run:
//!
//! - `blur_400x400_8_8_3`: a frame with one 400×400 sprite, unfiltered and with
//!   `BlurFilter(8, 8, 3)`; and the blur alone on the filter's layer, by Kinetica's
//!   running-sum box passes and by a naive per-pixel window average (also at blur 32).
//! - `set_pixel32_10000`: 10,000 `set_pixel32` calls per frame (the SprayPaint pattern) on a
//!   550×400 BitmapData, against the same writes into a plain `Vec<u32>`, and followed by
//!   drawing the bitmap (the CPU backend's "upload": conversion to premultiplied pixels).
//! - with `--features gpu`, `gpu_blur_400x400_8_8_3` and `gpu_set_pixel32_10000`: the same on
//!   the GPU backend (blur as shader passes; only the changed region of the bitmap uploaded).

use criterion::{Criterion, criterion_group, criterion_main};
use kinetica_core::bitmap::BitmapData;
use kinetica_core::filters::{BitmapFilter, BlurFilter};
use kinetica_core::stage::Pcg32;
use kinetica_core::{Point, Stage};
use kinetica_render::CpuRenderer;
use kinetica_render::cpu::filters::{Layer, apply};
use std::hint::black_box;
use tiny_skia::Pixmap;

fn sprite_stage(filtered: bool) -> Stage {
    let mut stage: Stage = Stage::new(440.0, 440.0);
    let root = stage.root();
    let s = stage.create_sprite();
    stage.add_child(root, s).unwrap();
    let o = stage.get_mut(s).unwrap();
    o.set_position(20.0, 20.0);
    let g = o.graphics_mut();
    g.begin_fill(0x3366CC, 1.0);
    g.draw_rect(0.0, 0.0, 400.0, 400.0);
    g.begin_fill(0xFF9900, 1.0);
    g.draw_circle(200.0, 200.0, 150.0);
    g.end_fill();
    if filtered {
        o.set_filters(vec![BitmapFilter::Blur(BlurFilter::new(8.0, 8.0, 3))]);
    }
    stage
}

/// The naive blur: every output pixel averages its whole 8-wide window, per pass and axis.
fn naive_blur(px: &mut [[f32; 4]], w: usize, h: usize, size: usize, passes: usize) {
    let r = size / 2;
    let mut tmp = px.to_vec();
    for _ in 0..passes {
        for horizontal in [true, false] {
            for y in 0..h {
                for x in 0..w {
                    let mut acc = [0.0f32; 4];
                    for k in 0..size {
                        let (sx, sy) = if horizontal {
                            ((x + k).wrapping_sub(r), y)
                        } else {
                            (x, (y + k).wrapping_sub(r))
                        };
                        if sx < w && sy < h {
                            let p = px[sy * w + sx];
                            for c in 0..4 {
                                acc[c] += p[c];
                            }
                        }
                    }
                    tmp[y * w + x] = acc.map(|v| v / size as f32);
                }
            }
            px.copy_from_slice(&tmp);
        }
    }
}

fn blur(c: &mut Criterion) {
    let mut g = c.benchmark_group("blur_400x400_8_8_3");
    let mut pm = Pixmap::new(440, 440).unwrap();
    let mut r = CpuRenderer::new();
    let plain = sprite_stage(false);
    let blurred = sprite_stage(true);
    g.bench_function("frame_unfiltered", |b| {
        b.iter(|| r.draw(&plain.render_list(), &mut pm, &kinetica_core::Matrix::IDENTITY))
    });
    g.bench_function("frame_blur_8_8_3", |b| {
        b.iter(|| r.draw(&blurred.render_list(), &mut pm, &kinetica_core::Matrix::IDENTITY))
    });
    // The layer a 400×400 object with this blur is drawn into: 4 + 12 px each side.
    let mut layer = Layer::new(432, 432);
    for y in 16..416 {
        for x in 16..416 {
            layer.pixels[y * 432 + x] = [0.2, 0.4, 0.8, 1.0];
        }
    }
    let f = BitmapFilter::Blur(BlurFilter::new(8.0, 8.0, 3));
    g.bench_function("layer_running_sum_blur", |b| {
        b.iter(|| {
            let mut l = layer.clone();
            apply(&mut l, &f, Point::default(), 1.0);
            black_box(l)
        })
    });
    g.bench_function("layer_naive_window_blur", |b| {
        b.iter(|| {
            let mut l = layer.clone();
            naive_blur(&mut l.pixels, 432, 432, 8, 3);
            black_box(l)
        })
    });
    // At blur 32 the naive window costs four times as much; the sliding sums do not.
    let f32_ = BitmapFilter::Blur(BlurFilter::new(32.0, 32.0, 3));
    g.bench_function("layer_running_sum_blur_32", |b| {
        b.iter(|| {
            let mut l = layer.clone();
            apply(&mut l, &f32_, Point::default(), 1.0);
            black_box(l)
        })
    });
    g.bench_function("layer_naive_window_blur_32", |b| {
        b.iter(|| {
            let mut l = layer.clone();
            naive_blur(&mut l.pixels, 432, 432, 32, 3);
            black_box(l)
        })
    });
    g.finish();
}

fn spray(c: &mut Criterion) {
    let mut g = c.benchmark_group("set_pixel32_10000");
    let mut rng = Pcg32::new(3);
    let points: Vec<(f64, f64, u32)> = (0..10_000)
        .map(|_| {
            (rng.next_f64() * 550.0, rng.next_f64() * 400.0, 0xFF00_0000 | rng.next_u32() >> 8)
        })
        .collect();
    let mut raw = vec![0u32; 550 * 400];
    g.bench_function("raw_vec_writes", |b| {
        b.iter(|| {
            for &(x, y, c) in &points {
                raw[y as usize * 550 + x as usize] = c;
            }
            black_box(&raw);
        })
    });
    let mut bmp = BitmapData::new(550, 400, true, 0).unwrap();
    g.bench_function("set_pixel32", |b| {
        b.iter(|| {
            for &(x, y, c) in &points {
                bmp.set_pixel32(x, y, c);
            }
            black_box(&bmp);
        })
    });
    let mut stage: Stage = Stage::new(550.0, 400.0);
    let shown = stage.create_bitmap_from(BitmapData::new(550, 400, true, 0).unwrap());
    let root = stage.root();
    stage.add_child(root, shown).unwrap();
    let key = stage.get(shown).unwrap().bitmap().unwrap().id;
    let mut pm = Pixmap::new(550, 400).unwrap();
    let mut r = CpuRenderer::new();
    g.bench_function("set_pixel32_then_cpu_frame", |b| {
        b.iter(|| {
            let data = stage.bitmaps_mut().get_mut(key).unwrap();
            for &(x, y, c) in &points {
                data.set_pixel32(x, y, c);
            }
            r.draw(&stage.render_list(), &mut pm, &kinetica_core::Matrix::IDENTITY);
        })
    });
    g.bench_function("cpu_frame_only", |b| {
        b.iter(|| r.draw(&stage.render_list(), &mut pm, &kinetica_core::Matrix::IDENTITY))
    });
    g.finish();
}

/// With `--features gpu`: the same scenes on the GPU backend (headless, each frame read back
/// to an image, so the figures include the readback).
#[cfg(feature = "gpu")]
fn gpu(c: &mut Criterion) {
    use kinetica_render::GpuRenderer;
    let Ok(mut r) = GpuRenderer::new_headless() else {
        eprintln!("no GPU adapter: GPU benches skipped");
        return;
    };
    let mut g = c.benchmark_group("gpu_blur_400x400_8_8_3");
    let plain = sprite_stage(false);
    let blurred = sprite_stage(true);
    g.bench_function("frame_unfiltered", |b| b.iter(|| r.render(&plain.render_list()).unwrap()));
    g.bench_function("frame_blur_8_8_3_static", |b| {
        b.iter(|| r.render(&blurred.render_list()).unwrap())
    });
    // Moving the sprite each frame changes its layer, so every frame filters anew.
    let mut moving = sprite_stage(true);
    let sprite = moving.get(moving.root()).unwrap().children()[0];
    let mut x = 20.0;
    g.bench_function("frame_blur_8_8_3_moving", |b| {
        b.iter(|| {
            x = if x == 20.0 { 21.0 } else { 20.0 };
            moving.get_mut(sprite).unwrap().set_x(x);
            r.render(&moving.render_list()).unwrap()
        })
    });
    g.finish();

    let mut g = c.benchmark_group("gpu_set_pixel32_10000");
    let mut rng = Pcg32::new(3);
    let points: Vec<(f64, f64, u32)> = (0..10_000)
        .map(|_| {
            (rng.next_f64() * 550.0, rng.next_f64() * 400.0, 0xFF00_0000 | rng.next_u32() >> 8)
        })
        .collect();
    let mut stage: Stage = Stage::new(550.0, 400.0);
    let shown = stage.create_bitmap_from(BitmapData::new(550, 400, true, 0).unwrap());
    let root = stage.root();
    stage.add_child(root, shown).unwrap();
    let key = stage.get(shown).unwrap().bitmap().unwrap().id;
    g.bench_function("frame_unchanged_bitmap", |b| {
        b.iter(|| {
            stage.advance_frame(&mut ());
            r.render(&stage.render_list()).unwrap()
        })
    });
    g.bench_function("set_pixel32_then_frame", |b| {
        b.iter(|| {
            stage.advance_frame(&mut ());
            let data = stage.bitmaps_mut().get_mut(key).unwrap();
            for &(x, y, c) in &points {
                data.set_pixel32(x, y, c);
            }
            r.render(&stage.render_list()).unwrap()
        })
    });
    // 50 drops near one point (the book's SprayPaint frame): only their box is uploaded.
    let near: Vec<(f64, f64, u32)> =
        points.iter().take(50).map(|&(x, y, c)| (250.0 + x / 11.0, 180.0 + y / 8.0, c)).collect();
    g.bench_function("spray_50_then_frame", |b| {
        b.iter(|| {
            stage.advance_frame(&mut ());
            let data = stage.bitmaps_mut().get_mut(key).unwrap();
            for &(x, y, c) in &near {
                data.set_pixel32(x, y, c);
            }
            r.render(&stage.render_list()).unwrap()
        })
    });
    g.finish();
}

#[cfg(feature = "gpu")]
criterion_group!(benches, blur, spray, gpu);
#[cfg(not(feature = "gpu"))]
criterion_group!(benches, blur, spray);
criterion_main!(benches);
