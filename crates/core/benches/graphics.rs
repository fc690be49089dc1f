//! Drawing-API costs on a 1,000-segment curved path: recording, bounds, and 10,000
//! point-in-shape queries, each beside a naive baseline measured in the same run.

use criterion::{Criterion, criterion_group, criterion_main};
use kinetica_core::Point;
use kinetica_core::graphics::{Graphics, PathItem, PathSegment};
use std::f64::consts::TAU;
use std::hint::black_box;

const SEGMENTS: usize = 1000;

/// Control and end points of a closed wavy flower of quadratics around the origin,
/// radius 100 ± 30, starting and ending at (100, 0).
fn flower() -> Vec<[f64; 4]> {
    (0..SEGMENTS)
        .map(|i| {
            let a0 = i as f64 / SEGMENTS as f64 * TAU;
            let a1 = (i + 1) as f64 / SEGMENTS as f64 * TAU;
            let am = (a0 + a1) / 2.0;
            let r = |a: f64| 100.0 + 30.0 * (a * 12.0).sin();
            let (rm, r1) = (r(am) * 1.01, r(a1));
            [rm * am.cos(), rm * am.sin(), r1 * a1.cos(), r1 * a1.sin()]
        })
        .collect()
}

/// Records the flower as one filled path.
fn record(curves: &[[f64; 4]]) -> Graphics {
    let mut g = Graphics::new();
    g.begin_fill(0xFF0000, 1.0);
    g.move_to(100.0, 0.0);
    for &[cx, cy, x, y] in curves {
        g.curve_to(cx, cy, x, y);
    }
    g.end_fill();
    g
}

/// Baseline recording: the same segments pushed into a plain vector, no rules, no bounds.
fn record_plain(curves: &[[f64; 4]]) -> Vec<PathSegment> {
    let mut v = Vec::new();
    for &[cx, cy, x, y] in curves {
        v.push(PathSegment::Quad { ctrl: Point::new(cx, cy), to: Point::new(x, y) });
    }
    v
}

fn queries() -> Vec<Point> {
    (0..10_000)
        .map(|i| Point::new((i % 100) as f64 * 2.6 - 130.0, (i / 100) as f64 * 2.6 - 130.0))
        .collect()
}

/// Baseline point-in-polygon: even-odd crossings over every edge of a pre-flattened outline.
fn polygon_contains(poly: &[Point], p: Point) -> bool {
    let mut inside = false;
    let mut j = poly.len() - 1;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[j]);
        if (a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x {
            inside = !inside;
        }
        j = i;
    }
    inside
}

/// Baseline bounds: sample each segment 16 times.
fn sampled_bounds(item: &PathItem) -> (f64, f64, f64, f64) {
    let mut b = (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for c in item.contours() {
        for (from, s) in c.segments_from() {
            for k in 0..=16 {
                let q = s.point_at(from, k as f64 / 16.0);
                b = (b.0.min(q.x), b.1.min(q.y), b.2.max(q.x), b.3.max(q.y));
            }
        }
    }
    b
}

fn bench(c: &mut Criterion) {
    let curves = flower();
    let g = record(&curves);
    let item = &g.paths()[0];
    let poly = item.flatten(0.05).remove(0);
    let qs = queries();
    let mut group = c.benchmark_group("graphics");
    group.bench_function("record_1000_quads", |b| b.iter(|| black_box(record(black_box(&curves)))));
    group.bench_function("baseline_record_plain_vec", |b| {
        b.iter(|| black_box(record_plain(black_box(&curves))))
    });
    group.bench_function("bounds_cached", |b| b.iter(|| black_box(black_box(&g).bounds())));
    group.bench_function("bounds_exact_extrema", |b| b.iter(|| black_box(item.geometry_bounds())));
    group.bench_function("baseline_bounds_sampled_16", |b| {
        b.iter(|| black_box(sampled_bounds(item)))
    });
    group.bench_function("hit_test_10000_exact", |b| {
        b.iter(|| qs.iter().filter(|&&q| g.hit_test(q)).count())
    });
    group.bench_function("baseline_hit_10000_flattened_polygon", |b| {
        b.iter(|| qs.iter().filter(|&&q| polygon_contains(&poly, q)).count())
    });
    group.finish();
    // Same answers away from the outline, so the comparison is like for like.
    let agree = qs.iter().filter(|&&q| g.hit_test(q) == polygon_contains(&poly, q)).count();
    eprintln!(
        "hit-test agreement with the flattened polygon ({} points): {agree}/10000",
        poly.len()
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
