//! Collision and gravity steps: the book's all-pairs loop against the grid broad phase.
//!
//! Sizes run from 100 to 20,000 balls (a growth curve); gravity from 500 to 5,000 particles.
//!
//! `broad_phase/*` only finds the overlapping pairs (all-pairs is the baseline).
//! `collision_step/all_pairs` is the baseline of a whole step: move, bounce off the walls,
//! find the overlapping pairs with the book's `j = i + 1` loop, resolve them with momentum
//! conservation (`Response::FAST`). `collision_step/grid` does the same with the uniform grid;
//! both produce identical bodies (checked before measuring). `grid_trig` resolves with the
//! book's atan2/sin/cos instead. `gravity/pair_distances` is the floor for mutual gravity: the
//! same pair loop computing only squared distances.

use criterion::{BatchSize, BenchmarkId, Criterion, criterion_group, criterion_main};
use kinetica_core::collision::billiard::{Response, collide_all, collide_pairs};
use kinetica_core::collision::pairs::{AllPairs, BroadPhase, Grid};
use kinetica_core::geom::Point;
use kinetica_core::motion::Body;
use kinetica_core::motion::attraction::gravitate_all;
use kinetica_core::motion::bounds::Bounds;
use std::hint::black_box;

fn rng(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `n` balls of radius 2–10 (mass = radius) spread over 800×600 with speeds up to 5.
fn scene(n: usize) -> Vec<Body> {
    let mut r = rng(0x5eed + n as u64);
    (0..n)
        .map(|_| {
            let radius = 2.0 + 8.0 * r();
            Body::new(r() * 800.0, r() * 600.0, radius)
                .with_velocity(r() * 10.0 - 5.0, r() * 10.0 - 5.0)
                .with_mass(radius)
        })
        .collect()
}

/// The growth curve's ball counts. The 800×600 stage stays the same, so the larger counts
/// are crowded (at 20,000 the balls cover the stage several times over).
const SIZES: [usize; 5] = [100, 1000, 5000, 10_000, 20_000];

const STAGE: Bounds = Bounds::stage(800.0, 600.0);

fn step<B: BroadPhase>(bodies: &mut [Body], broad: &mut B, response: Response) -> usize {
    for b in bodies.iter_mut() {
        b.advance();
        STAGE.bounce(&mut b.pos, &mut b.vel, Point::new(b.radius, b.radius), -1.0);
    }
    let pairs = broad.find_pairs(bodies.iter().map(|b| (b.pos, b.radius)));
    // The pair list borrows the broad phase, not the bodies.
    let pairs: &[(usize, usize)] = pairs;
    collide_pairs(bodies, pairs, response)
}

fn broad_phase(c: &mut Criterion) {
    let mut group = c.benchmark_group("broad_phase");
    for n in SIZES {
        let circles: Vec<(Point, f64)> = scene(n).iter().map(|b| (b.pos, b.radius)).collect();
        let mut all = AllPairs::default();
        let mut grid = Grid::default();
        assert_eq!(
            all.find_pairs(circles.iter().copied()).to_vec(),
            grid.find_pairs(circles.iter().copied())
        );
        group.bench_with_input(BenchmarkId::new("all_pairs", n), &circles, |bch, s| {
            bch.iter(|| black_box(all.find_pairs(s.iter().copied()).len()))
        });
        group.bench_with_input(BenchmarkId::new("grid", n), &circles, |bch, s| {
            bch.iter(|| black_box(grid.find_pairs(s.iter().copied()).len()))
        });
    }
    group.finish();
}

fn collision(c: &mut Criterion) {
    let mut group = c.benchmark_group("collision_step");
    for n in SIZES {
        let start = scene(n);
        for response in [Response::FAST, Response::default()] {
            let (mut a, mut g) = (start.clone(), start.clone());
            let na = step(&mut a, &mut AllPairs::default(), response);
            let ng = step(&mut g, &mut Grid::default(), response);
            assert_eq!((na, &a), (ng, &g), "grid and all-pairs steps must agree");
        }
        let mut all = AllPairs::default();
        group.bench_with_input(BenchmarkId::new("all_pairs", n), &start, |bch, s| {
            bch.iter_batched_ref(
                || s.clone(),
                |b| black_box(step(b, &mut all, Response::FAST)),
                BatchSize::SmallInput,
            )
        });
        let mut grid = Grid::default();
        group.bench_with_input(BenchmarkId::new("grid", n), &start, |bch, s| {
            bch.iter_batched_ref(
                || s.clone(),
                |b| black_box(step(b, &mut grid, Response::FAST)),
                BatchSize::SmallInput,
            )
        });
        // The same grid step resolving with atan2/sin/cos, as the book does.
        group.bench_with_input(BenchmarkId::new("grid_trig", n), &start, |bch, s| {
            bch.iter_batched_ref(
                || s.clone(),
                |b| black_box(step(b, &mut grid, Response::default())),
                BatchSize::SmallInput,
            )
        });
        if n <= 1000 {
            // The book's literal loop (test and resolve in one pass), for reference.
            group.bench_with_input(BenchmarkId::new("book_sequential", n), &start, |bch, s| {
                bch.iter_batched_ref(
                    || s.clone(),
                    |b| black_box(collide_all(b, Response::BOOK)),
                    BatchSize::SmallInput,
                )
            });
        }
    }
    group.finish();
}

fn gravity(c: &mut Criterion) {
    let mut group = c.benchmark_group("gravity");
    for n in [500usize, 1000, 2000, 5000] {
        let start = scene(n);
        group.bench_with_input(BenchmarkId::new("pair_distances", n), &start, |bch, s| {
            bch.iter(|| {
                let mut acc = 0.0;
                for i in 0..s.len() {
                    for j in i + 1..s.len() {
                        let dx = s[j].pos.x - s[i].pos.x;
                        let dy = s[j].pos.y - s[i].pos.y;
                        acc += dx * dx + dy * dy;
                    }
                }
                black_box(acc)
            })
        });
        group.bench_with_input(BenchmarkId::new("gravitate_all", n), &start, |bch, s| {
            bch.iter_batched_ref(
                || s.clone(),
                |b| black_box(gravitate_all(b)),
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, broad_phase, collision, gravity);
criterion_main!(benches);
