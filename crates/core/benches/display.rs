//! Display-list speed: a pointer move over 10,000 and 100,000 circle sprites (hit test +
//! dispatch), one
//! frame with 10,000 ENTER_FRAME listeners, and chapter 15's z-sort of 1,000 children by
//! `set_child_index`. Each group carries a plain-Vec baseline doing the same work.
// criterion's macros generate undocumented public items.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use kinetica_core::display::{ObjectId, PixelSnap};
use kinetica_core::events::EventType;
use kinetica_core::stage::{Pcg32, Stage};
use std::hint::black_box;

const N: usize = 10_000;
const R: f64 = 4.0;

/// Centre of circle `i` of `n` on a square grid (`side` columns), 10 px apart.
fn centre(i: usize, side: usize) -> (f64, f64) {
    (10.0 + (i % side) as f64 * 10.0, 10.0 + (i / side) as f64 * 10.0)
}

fn grid_side(n: usize) -> usize {
    (n as f64).sqrt().ceil() as usize
}

fn pointer_move(c: &mut Criterion) {
    let mut g = c.benchmark_group("pointer_move");
    for n in [N, 100_000] {
        pointer_move_at(&mut g, n);
    }
    g.finish();
}

fn pointer_move_at(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    n: usize,
) {
    let side = grid_side(n);
    let extent = 20.0 + side as f64 * 10.0;
    let mut stage: Stage<u64> = Stage::new(extent, extent);
    let root = stage.root();
    let container = stage.create_sprite();
    stage.add_child(root, container).unwrap();
    for i in 0..n {
        let s = stage.create_sprite();
        let o = stage.get_mut(s).unwrap();
        o.graphics_mut().begin_fill(0x3366FF, 1.0);
        o.graphics_mut().draw_circle(0.0, 0.0, R);
        o.graphics_mut().end_fill();
        let (x, y) = centre(i, side);
        o.set_position(x, y);
        stage.add_child(container, s).unwrap();
    }
    stage.add_event_listener(root, EventType::MouseMove, |n: &mut u64, _s, _e| {
        *n += 1;
        Ok(())
    });
    let mut count = 0u64;
    // Between circles (a miss), so every sprite is tested: the worst case.
    let mid = 5.0 + (side / 2) as f64 * 10.0;
    let points = [(mid, mid), (mid + 10.0, mid - 10.0)];
    let mut k = 0;
    g.bench_function(BenchmarkId::new("stage", n), |b| {
        b.iter(|| {
            let (x, y) = points[k & 1];
            k += 1;
            stage.pointer_move(x, y);
            stage.process_input(&mut count);
        })
    });
    // Baseline: the same circles in a Vec, hit-tested top-down, then one callback call.
    let circles: Vec<(f64, f64)> = (0..n).map(|i| centre(i, side)).collect();
    type Callback = Box<dyn FnMut(&mut u64, Option<usize>)>;
    let mut cb: Callback = Box::new(|n, _hit| *n += 1);
    g.bench_function(BenchmarkId::new("baseline_vec", n), |b| {
        b.iter(|| {
            let (x, y) = points[k & 1];
            k += 1;
            let hit = circles.iter().rposition(|&(cx, cy)| {
                let (dx, dy) = (x - cx, y - cy);
                dx * dx + dy * dy <= R * R
            });
            cb(&mut count, black_box(hit));
        })
    });
}

fn enter_frame(c: &mut Criterion) {
    let mut g = c.benchmark_group("advance_frame_10k_enter_frame");
    let mut stage: Stage<u64> = Stage::new(550.0, 400.0);
    stage.set_pixel_snap(PixelSnap::Exact);
    let root = stage.root();
    for _ in 0..N {
        let s = stage.create_sprite();
        stage.add_child(root, s).unwrap();
        stage.add_event_listener(s, EventType::EnterFrame, move |n: &mut u64, st, _e| {
            let o = st.get_mut(s)?;
            o.set_x(o.x() + 1.0);
            *n += 1;
            Ok(())
        });
    }
    let mut count = 0u64;
    g.bench_function("stage", |b| b.iter(|| stage.advance_frame(&mut count)));
    // Baseline: boxed closures over a Vec of positions.
    let mut xs = vec![0.0f64; N];
    type Step = Box<dyn FnMut(&mut u64, &mut [f64])>;
    let mut fs: Vec<Step> = (0..N)
        .map(|i| {
            Box::new(move |n: &mut u64, xs: &mut [f64]| {
                xs[i] += 1.0;
                *n += 1;
            }) as Step
        })
        .collect();
    g.bench_function("baseline_vec", |b| {
        b.iter(|| {
            for f in fs.iter_mut() {
                f(&mut count, &mut xs);
            }
        })
    });
    g.finish();
}

fn z_sort(c: &mut Criterion) {
    const M: usize = 1_000;
    let mut g = c.benchmark_group("z_sort_1000_set_child_index");
    let mut stage: Stage<()> = Stage::new(550.0, 400.0);
    let root = stage.root();
    let ids: Vec<ObjectId> = (0..M)
        .map(|_| {
            let s = stage.create_sprite();
            stage.add_child(root, s).unwrap();
            s
        })
        .collect();
    let mut rng = Pcg32::new(15);
    // Two depth sets, alternated, so every iteration really reorders.
    let depths: [Vec<f64>; 2] = [
        (0..M).map(|_| rng.next_f64() * 1000.0).collect(),
        (0..M).map(|_| rng.next_f64() * 1000.0).collect(),
    ];
    let mut k = 0;
    g.bench_function("stage", |b| {
        b.iter(|| {
            let z = &depths[k & 1];
            k += 1;
            let mut order: Vec<usize> = (0..M).collect();
            order.sort_by(|&a, &b| z[b].total_cmp(&z[a]));
            for (i, &j) in order.iter().enumerate() {
                stage.set_child_index(root, ids[j], i).unwrap();
            }
        })
    });
    // Baseline: the same sort and the same move-to-index on a plain Vec of ids.
    let mut children: Vec<usize> = (0..M).collect();
    g.bench_function("baseline_vec", |b| {
        b.iter(|| {
            let z = &depths[k & 1];
            k += 1;
            let mut order: Vec<usize> = (0..M).collect();
            order.sort_by(|&a, &b| z[b].total_cmp(&z[a]));
            for (i, &j) in order.iter().enumerate() {
                let from = children.iter().position(|&c| c == j).unwrap_or(i);
                if from > i {
                    children[i..=from].rotate_right(1);
                } else if from < i {
                    children[from..=i].rotate_left(1);
                }
            }
            black_box(&children);
        })
    });
    g.finish();
}

criterion_group!(benches, pointer_move, enter_frame, z_sort);
criterion_main!(benches);
