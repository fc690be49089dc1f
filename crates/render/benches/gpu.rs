//! GPU backend benchmarks, each against its baseline in the same run:
//! (a) 10,000 moving solid circles, only transforms changing: the CPU side of a frame
//!     ([`GpuRenderer::prepare`]) with the tessellation cache against re-tessellating
//!     every frame; the cached frames must tessellate nothing.
//! (b) 1,000 gradient circles and 1,000 stroked curves at 800×600: a full GPU frame with
//!     readback on this machine's adapter against the CPU backend.
//! (c) one large path (a closed wavy ring of 10,000 cubic curves), filled and stroked: the
//!     CPU side of a frame with the cache off, which tessellates it every time, against
//!     building the same lyon path and calling lyon's tessellators directly.
//! (d) 100,000 moving bitmap sprites (one BitmapData) and 100,000 moving solid circles: the
//!     CPU side of a frame (move + render list + [`GpuRenderer::prepare`]) against the floor
//!     of moving and building the render list alone. The frame's draw calls and uploads are
//!     printed and, when `BENCH_GPU_STATS` names a file, appended there as
//!     `id<TAB>draw_calls<TAB>uploads<TAB>upload_bytes<TAB>records` for `bench-report`.

use criterion::{Criterion, criterion_group, criterion_main};
use kinetica_core::bitmap::BitmapData;
use kinetica_core::display::BitmapRef;
use kinetica_core::graphics::{GradientOptions, GradientType};
use kinetica_core::{Matrix, ObjectId, Stage};
use kinetica_render::{CpuRenderer, GpuRenderer};
use std::hint::black_box;
use std::time::Duration;

#[path = "support/stats.rs"]
mod stats;
use stats::note_stats;

/// A small deterministic generator so both variants draw the same scene.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn circles(n: usize) -> (Stage, Vec<ObjectId>) {
    let mut stage: Stage = Stage::new(800.0, 600.0);
    let root = stage.root();
    let mut rng = Lcg(7);
    let mut ids = Vec::with_capacity(n);
    for _ in 0..n {
        let s = stage.create_shape();
        stage.add_child(root, s).expect("root is a container");
        let o = stage.get_mut(s).expect("just made");
        o.set_position(rng.next() * 800.0, rng.next() * 600.0);
        let g = o.graphics_mut();
        g.begin_fill((rng.next() * 16_777_215.0) as u32, 1.0);
        g.draw_circle(0.0, 0.0, 4.0 + rng.next() * 6.0);
        g.end_fill();
        ids.push(s);
    }
    (stage, ids)
}

fn move_all(stage: &mut Stage, ids: &[ObjectId], frame: usize) {
    let dx = if frame.is_multiple_of(2) { 1.0 } else { -1.0 };
    for &id in ids {
        let o = stage.get_mut(id).expect("live");
        let (x, y) = (o.x(), o.y());
        o.set_position(x + dx, y + 0.5 * dx);
    }
}

fn cache_vs_retessellation(c: &mut Criterion) {
    let Ok(mut gpu) = GpuRenderer::new_headless() else {
        eprintln!("no GPU adapter: skipping the GPU benchmarks");
        return;
    };
    eprintln!("adapter: {}", gpu.adapter_name().unwrap_or_default());
    let (mut stage, ids) = circles(10_000);
    let mut group = c.benchmark_group("gpu_10k_moving_circles_cpu_frame");
    let mut frame = 0;
    gpu.prepare(&stage.render_list(), &Matrix::IDENTITY);
    move_all(&mut stage, &ids, 0);
    gpu.prepare(&stage.render_list(), &Matrix::IDENTITY);
    eprintln!(
        "cached frame: {} tessellations, {} draw calls for 10,000 circles",
        gpu.tessellations_last_frame(),
        gpu.draw_calls_last_frame()
    );
    assert_eq!(gpu.tessellations_last_frame(), 0, "moving circles must not re-tessellate");
    note_stats("gpu_10k_moving_circles_cpu_frame/cached", &gpu.last_frame_stats());
    group.bench_function("cached", |b| {
        b.iter(|| {
            frame += 1;
            move_all(&mut stage, &ids, frame);
            black_box(gpu.prepare(&stage.render_list(), &Matrix::IDENTITY))
        })
    });
    assert_eq!(gpu.tessellations_last_frame(), 0);
    gpu.set_tessellation_cache(false);
    group.bench_function("retessellate_every_frame_baseline", |b| {
        b.iter(|| {
            frame += 1;
            move_all(&mut stage, &ids, frame);
            black_box(gpu.prepare(&stage.render_list(), &Matrix::IDENTITY))
        })
    });
    eprintln!("baseline frame: {} tessellations", gpu.tessellations_last_frame());
    group.finish();
}

fn gradient_scene() -> Stage {
    let mut stage: Stage = Stage::new(800.0, 600.0);
    let root = stage.root();
    let mut rng = Lcg(11);
    for _ in 0..1000 {
        let s = stage.create_shape();
        stage.add_child(root, s).expect("root is a container");
        let o = stage.get_mut(s).expect("just made");
        o.set_position(rng.next() * 800.0, rng.next() * 600.0);
        let r = 8.0 + rng.next() * 24.0;
        let g = o.graphics_mut();
        g.begin_gradient_fill(
            GradientType::Radial,
            &[0xFFFFFF, (rng.next() * 16_777_215.0) as u32],
            &[1.0, 1.0],
            &[0.0, 255.0],
            &GradientOptions::with_matrix(Matrix::gradient_box(2.0 * r, 2.0 * r, 0.0, -r, -r)),
        );
        g.draw_circle(0.0, 0.0, r);
        g.end_fill();
    }
    for _ in 0..1000 {
        let s = stage.create_shape();
        stage.add_child(root, s).expect("root is a container");
        let g = stage.get_mut(s).expect("just made").graphics_mut();
        g.line_style(2.0, (rng.next() * 16_777_215.0) as u32, 1.0);
        let p = |rng: &mut Lcg| (rng.next() * 800.0, rng.next() * 600.0);
        let (a, b, c, d) = (p(&mut rng), p(&mut rng), p(&mut rng), p(&mut rng));
        g.move_to(a.0, a.1);
        g.cubic_curve_to(b.0, b.1, c.0, c.1, d.0, d.1);
    }
    stage
}

fn gpu_vs_cpu_frame(c: &mut Criterion) {
    let Ok(mut gpu) = GpuRenderer::new_headless() else { return };
    let stage = gradient_scene();
    let list = stage.render_list();
    let mut cpu = CpuRenderer::new();
    let mut group = c.benchmark_group("frame_1000_gradient_circles_1000_curves_800x600");
    group.bench_function("gpu_render_with_readback", |b| {
        b.iter(|| black_box(gpu.render(&list).expect("GPU renders")))
    });
    group.bench_function("cpu_render_baseline", |b| {
        b.iter(|| black_box(cpu.render(&list).expect("CPU renders")))
    });
    group.finish();
}

/// Centre, mean radius, wave depth and count, and number of cubic curves of the large path.
const RING: (f64, f64, f64, f64, usize) = (400.0, 250.0, 40.0, 37.0, 10_000);

/// The `i`-th point of the ring at parameter `t` (in curves).
fn ring_point(t: f64) -> (f64, f64) {
    let (c, r0, depth, waves, n) = RING;
    let a = t / n as f64 * std::f64::consts::TAU;
    let r = r0 + depth * (waves * a).sin();
    (c + r * a.cos(), 300.0 + r * a.sin())
}

/// A point as (x, y).
type Xy = (f64, f64);

/// The ring as (start, [(ctrl1, ctrl2, to)]).
fn ring() -> (Xy, Vec<[Xy; 3]>) {
    let n = RING.4;
    let curves = (0..n)
        .map(|i| {
            let t = i as f64;
            [ring_point(t + 1.0 / 3.0), ring_point(t + 2.0 / 3.0), ring_point(t + 1.0)]
        })
        .collect();
    (ring_point(0.0), curves)
}

fn large_path_stage(stroke: bool) -> Stage {
    let mut stage: Stage = Stage::new(800.0, 600.0);
    let root = stage.root();
    let s = stage.create_shape();
    stage.add_child(root, s).expect("root is a container");
    let g = stage.get_mut(s).expect("just made").graphics_mut();
    let (start, curves) = ring();
    if stroke {
        g.line_style(2.0, 0x223344, 1.0);
    } else {
        g.begin_fill(0x3366FF, 1.0);
    }
    g.move_to(start.0, start.1);
    for [c1, c2, to] in curves {
        g.cubic_curve_to(c1.0, c1.1, c2.0, c2.1, to.0, to.1);
    }
    if !stroke {
        g.end_fill();
    }
    stage
}

fn lyon_path() -> lyon::path::Path {
    use lyon::math::point;
    let (start, curves) = ring();
    let p = |q: (f64, f64)| point(q.0 as f32, q.1 as f32);
    let mut b = lyon::path::Path::builder();
    b.begin(p(start));
    for [c1, c2, to] in curves {
        b.cubic_bezier_to(p(c1), p(c2), p(to));
    }
    b.end(true);
    b.build()
}

fn large_path(c: &mut Criterion) {
    use lyon::tessellation::{
        BuffersBuilder, FillOptions, FillRule, FillTessellator, FillVertex, LineCap, LineJoin,
        StrokeOptions, StrokeTessellator, StrokeVertex, VertexBuffers,
    };
    let Ok(mut gpu) = GpuRenderer::new_headless() else { return };
    gpu.set_tessellation_cache(false);
    let mut group = c.benchmark_group("tessellate_large_path_10k_cubics");
    let fill = large_path_stage(false);
    let fill_list = fill.render_list();
    group.bench_function("kinetica_fill", |b| {
        b.iter(|| black_box(gpu.prepare(&fill_list, &Matrix::IDENTITY)))
    });
    // One frame outside criterion: a filtered run skips the bench above.
    black_box(gpu.prepare(&fill_list, &Matrix::IDENTITY));
    assert_eq!(gpu.tessellations_last_frame(), 1, "the cache is off: one tessellation a frame");
    // Baseline: what the backend asks of lyon, called directly (same tolerance, 0.1 px).
    group.bench_function("lyon_fill (baseline)", |b| {
        let mut tess = FillTessellator::new();
        b.iter(|| {
            let path = lyon_path();
            let mut out: VertexBuffers<[f32; 2], u32> = VertexBuffers::new();
            let options = FillOptions::tolerance(0.1).with_fill_rule(FillRule::EvenOdd);
            tess.tessellate_path(
                &path,
                &options,
                &mut BuffersBuilder::new(&mut out, |v: FillVertex| v.position().to_array()),
            )
            .expect("lyon fills the ring");
            black_box(out)
        })
    });
    let stroke = large_path_stage(true);
    let stroke_list = stroke.render_list();
    group.bench_function("kinetica_stroke", |b| {
        b.iter(|| black_box(gpu.prepare(&stroke_list, &Matrix::IDENTITY)))
    });
    group.bench_function("lyon_stroke (baseline)", |b| {
        let mut tess = StrokeTessellator::new();
        b.iter(|| {
            let path = lyon_path();
            let mut out: VertexBuffers<[f32; 2], u32> = VertexBuffers::new();
            let options = StrokeOptions::tolerance(0.1)
                .with_line_width(2.0)
                .with_line_cap(LineCap::Round)
                .with_line_join(LineJoin::Round);
            tess.tessellate_path(
                &path,
                &options,
                &mut BuffersBuilder::new(&mut out, |v: StrokeVertex| v.position().to_array()),
            )
            .expect("lyon strokes the ring");
            black_box(out)
        })
    });
    group.finish();
}

/// Makes a stage of `n` objects and their ids.
type Scene = fn(usize) -> (Stage, Vec<ObjectId>);

/// `n` 26×37 bitmap sprites of one BitmapData at random places on 800×600.
fn sprites(n: usize) -> (Stage, Vec<ObjectId>) {
    let mut stage: Stage = Stage::new(800.0, 600.0);
    let root = stage.root();
    let bunny = BitmapData::new(26, 37, true, 0xFFE0_A040).expect("26×37 is a valid size");
    let key = stage.bitmaps_mut().insert(bunny);
    let mut rng = Lcg(5);
    let mut ids = Vec::with_capacity(n);
    for _ in 0..n {
        let s = stage.display_mut().create_bitmap(BitmapRef::new(key, 26, 37));
        stage.add_child(root, s).expect("root is a container");
        stage.get_mut(s).expect("just made").set_position(rng.next() * 800.0, rng.next() * 600.0);
        ids.push(s);
    }
    (stage, ids)
}

fn cpu_side_100k(c: &mut Criterion) {
    let Ok(mut gpu) = GpuRenderer::new_headless() else { return };
    let scenes: [(&str, Scene); 2] = [
        ("gpu_100k_moving_bitmaps_cpu_frame", sprites),
        ("gpu_100k_moving_circles_cpu_frame", circles),
    ];
    for (name, make) in scenes {
        let (mut stage, ids) = make(100_000);
        let mut group = c.benchmark_group(name);
        let mut frame = 0;
        // Two frames fill the caches: meshes, batch buffers, the bitmap texture.
        gpu.prepare(&stage.render_list(), &Matrix::IDENTITY);
        move_all(&mut stage, &ids, 0);
        gpu.prepare(&stage.render_list(), &Matrix::IDENTITY);
        note_stats(&format!("{name}/prepare"), &gpu.last_frame_stats());
        assert_eq!(gpu.tessellations_last_frame(), 0, "moving must not re-tessellate");
        group.bench_function("prepare", |b| {
            b.iter(|| {
                frame += 1;
                move_all(&mut stage, &ids, frame);
                black_box(gpu.prepare(&stage.render_list(), &Matrix::IDENTITY))
            })
        });
        group.bench_function("render_list_only (floor)", |b| {
            b.iter(|| {
                frame += 1;
                move_all(&mut stage, &ids, frame);
                black_box(stage.render_list().items.len())
            })
        });
        group.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    targets = cache_vs_retessellation, cpu_side_100k, gpu_vs_cpu_frame, large_path
}
criterion_main!(benches);
