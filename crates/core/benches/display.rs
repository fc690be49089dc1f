//! Display-list speed: a pointer move over 10,000, 100,000 and 200,000 circle sprites (hit test +
//! dispatch) through the spatial index and, in the same run, with it turned off (the linear
//! walk); the index's rebuild and the every-sprite-moves case (move all, then one pointer move);
//! one frame with 10,000 ENTER_FRAME listeners, and chapter 15's z-sort of 1,000 children by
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
    for n in [N, 100_000, 200_000] {
        pointer_move_at(&mut g, n);
    }
    g.finish();
}

/// `n` circle sprites on a grid inside one container, a MOUSE_MOVE listener on the stage, and
/// the two pointer positions (between circles: a miss, the walk's worst case).
fn circle_stage(n: usize) -> (Stage<u64>, Vec<ObjectId>, [(f64, f64); 2]) {
    let side = grid_side(n);
    let extent = 20.0 + side as f64 * 10.0;
    let mut stage: Stage<u64> = Stage::new(extent, extent);
    let root = stage.root();
    let container = stage.create_sprite();
    stage.add_child(root, container).unwrap();
    let mut ids = Vec::with_capacity(n);
    for i in 0..n {
        let s = stage.create_sprite();
        let o = stage.get_mut(s).unwrap();
        o.graphics_mut().begin_fill(0x3366FF, 1.0);
        o.graphics_mut().draw_circle(0.0, 0.0, R);
        o.graphics_mut().end_fill();
        let (x, y) = centre(i, side);
        o.set_position(x, y);
        stage.add_child(container, s).unwrap();
        ids.push(s);
    }
    stage.add_event_listener(root, EventType::MouseMove, |n: &mut u64, _s, _e| {
        *n += 1;
        Ok(())
    });
    // Between circles (a miss), so the walk tests every sprite: its worst case.
    let mid = 5.0 + (side / 2) as f64 * 10.0;
    (stage, ids, [(mid, mid), (mid + 10.0, mid - 10.0)])
}

fn pointer_move_at(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    n: usize,
) {
    let side = grid_side(n);
    let (mut stage, _, points) = circle_stage(n);
    let mut count = 0u64;
    let mut k = 0;
    // The tree holds still, so after the first two moves every move answers from the index.
    g.bench_function(BenchmarkId::new("stage", n), |b| {
        b.iter(|| {
            let (x, y) = points[k & 1];
            k += 1;
            stage.pointer_move(x, y);
            stage.process_input(&mut count);
        })
    });
    // Same-run baseline: the same stage with the index off, every sprite tested.
    stage.display_mut().set_mouse_index_enabled(false);
    g.bench_function(BenchmarkId::new("stage_linear_walk", n), |b| {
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

/// What the index costs when it cannot be kept: its full rebuild over 100,000 sprites, and a
/// frame where every sprite moves and then the pointer moves once (indexed stage vs the same
/// stage with the index off).
fn pointer_index_costs(c: &mut Criterion) {
    const M: usize = 100_000;
    let mut g = c.benchmark_group("pointer_index");
    let (mut stage, ids, points) = circle_stage(M);
    g.bench_function(BenchmarkId::new("rebuild", M), |b| {
        b.iter(|| stage.display_mut().rebuild_mouse_index())
    });
    let mut count = 0u64;
    let mut k = 0usize;
    for (name, on) in
        [("move_all_then_pointer_move", true), ("move_all_then_pointer_move_linear_walk", false)]
    {
        stage.display_mut().set_mouse_index_enabled(on);
        g.bench_function(BenchmarkId::new(name, M), |b| {
            b.iter(|| {
                let (x, y) = points[k & 1];
                let dx = if k & 1 == 0 { 0.05 } else { -0.05 };
                k += 1;
                for &s in &ids {
                    let o = stage.get_mut(s).unwrap();
                    o.set_x(o.x() + dx);
                }
                stage.pointer_move(x, y);
                stage.process_input(&mut count);
            })
        });
    }
    // Moving the sprites alone, so the pointer's share of the two rows above can be read off.
    g.bench_function(BenchmarkId::new("move_all_only", M), |b| {
        b.iter(|| {
            let dx = if k & 1 == 0 { 0.05 } else { -0.05 };
            k += 1;
            for &s in &ids {
                let o = stage.get_mut(s).unwrap();
                o.set_x(o.x() + dx);
            }
        })
    });
    g.finish();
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

criterion_group!(benches, pointer_move, pointer_index_costs, enter_frame, z_sort);
criterion_main!(benches);
