//! Per-frame cost of the book's 3D pipeline: rotate, project, cull, depth-sort and light.
//!
//! Each group has a baseline measured in the same run: rotating and projecting the same points
//! with nothing else, so the ratio shows what culling, sorting and shading add.

use criterion::{Criterion, criterion_group, criterion_main};
use kinetica_core::geom::Point;
use kinetica_core::three::models::{self, CylinderWinding, ExtrudedAPalette};
use kinetica_core::three::{
    FaceList, Light, Mesh, Perspective, RenderOptions, Vec3, depth_order, rotate_x, rotate_y,
};
use std::hint::black_box;

// The per-frame spin of a mouse 30 px right of and 20 px below the vanishing point.
const ANGLE_X: f64 = 0.02;
const ANGLE_Y: f64 = 0.03;

fn project_mesh(mesh: &mut Mesh, out: &mut Vec<Option<Point>>) {
    mesh.rotate_x(ANGLE_X);
    mesh.rotate_y(ANGLE_Y);
    out.clear();
    out.extend(mesh.points.iter().map(|p| p.screen()));
}

fn mesh_group(c: &mut Criterion, name: &str, mut mesh: Mesh) {
    mesh.set_vanishing_point(275.0, 200.0);
    let light = Light::default();
    let mut group = c.benchmark_group(name);
    let mut screen = Vec::new();
    let mut m = mesh.clone();
    group.bench_function("baseline_rotate_project", |b| {
        b.iter(|| {
            project_mesh(&mut m, &mut screen);
            black_box(&screen);
        })
    });
    let mut m = mesh.clone();
    let mut list = FaceList::new();
    let cull_only = RenderOptions::new().with_cull_back_faces(true).with_depth_sort(false);
    group.bench_function("rotate_project_cull", |b| {
        b.iter(|| {
            m.rotate_x(ANGLE_X);
            m.rotate_y(ANGLE_Y);
            m.render_into(None, cull_only, &mut list);
            black_box(list.faces());
        })
    });
    let mut m = mesh.clone();
    group.bench_function("rotate_project_cull_sort_light", |b| {
        b.iter(|| {
            m.rotate_x(ANGLE_X);
            m.rotate_y(ANGLE_Y);
            m.render_into(Some(&light), RenderOptions::default(), &mut list);
            black_box(list.faces());
        })
    });
    group.finish();
}

fn extruded_a(c: &mut Criterion) {
    mesh_group(c, "extruded_a_44_triangles", models::extruded_a(ExtrudedAPalette::Uniform));
}

fn mesh_10k(c: &mut Criterion) {
    // 5,000 quads of two triangles: 10,000 triangles on 10,000 shared vertices.
    let mesh = models::cylinder(5_000, CylinderWinding::Corrected).expect("5000 faces is valid");
    mesh_group(c, "cylinder_10k_triangles", mesh);
}

fn point_cloud(c: &mut Criterion) {
    // A deterministic cloud in the book's ±100 cube (a small LCG instead of a random crate).
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 200.0 - 100.0
    };
    let cloud: Vec<Vec3> = (0..1_000).map(|_| Vec3::new(next(), next(), next())).collect();
    let view = Perspective::new(250.0, Point::new(275.0, 200.0));
    let mut group = c.benchmark_group("point_cloud_1000");
    let mut pts = cloud.clone();
    let mut screen = Vec::with_capacity(pts.len());
    group.bench_function("baseline_rotate_project", |b| {
        b.iter(|| {
            screen.clear();
            for p in &mut pts {
                *p = rotate_y(rotate_x(*p, ANGLE_X), ANGLE_Y);
                screen.push(view.project(*p));
            }
            black_box(&screen);
        })
    });
    let mut pts = cloud.clone();
    let mut depths = Vec::with_capacity(pts.len());
    group.bench_function("rotate_project_sort", |b| {
        b.iter(|| {
            screen.clear();
            depths.clear();
            for p in &mut pts {
                *p = rotate_y(rotate_x(*p, ANGLE_X), ANGLE_Y);
                screen.push(view.project(*p));
                depths.push(p.z);
            }
            black_box((&screen, depth_order(&depths)));
        })
    });
    group.finish();
}

criterion_group!(benches, extruded_a, point_cloud, mesh_10k);
criterion_main!(benches);
