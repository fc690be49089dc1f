//! GPU backend benchmarks, each against its baseline in the same run:
//! (a) 10,000 moving solid circles, only transforms changing: the CPU side of a frame
//!     ([`GpuRenderer::prepare`]) with the tessellation cache against re-tessellating
//!     every frame; the cached frames must tessellate nothing.
//! (b) 1,000 gradient circles and 1,000 stroked curves at 800×600: a full GPU frame with
//!     readback on this machine's adapter against the CPU backend.

use criterion::{Criterion, criterion_group, criterion_main};
use kinetica_core::graphics::{GradientOptions, GradientType};
use kinetica_core::{Matrix, ObjectId, Stage};
use kinetica_render::{CpuRenderer, GpuRenderer};
use std::hint::black_box;
use std::time::Duration;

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

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    targets = cache_vs_retessellation, gpu_vs_cpu_frame
}
criterion_main!(benches);
