//! CPU backend against direct tiny-skia: the same 800×600 frame of 1,000 gradient-filled
//! circles and 1,000 stroked curves, drawn (a) through the display list, the render list and
//! `CpuRenderer::draw`, and (b) by calling tiny-skia directly. Both reuse one pixmap and
//! rebuild their paths every frame, as a frame of an animation would. (c) draws the same
//! paths with `vello_cpu`, another CPU 2D renderer (single-threaded, u8 pipeline), into its
//! own reused pixmap.

use criterion::{Criterion, criterion_group, criterion_main};
use kinetica_core::graphics::{GradientOptions, GradientType};
use kinetica_core::stage::Pcg32;
use kinetica_core::{Matrix, Stage};
use kinetica_render::CpuRenderer;
use std::hint::black_box;
use tiny_skia::{
    Color, FillRule, GradientStop, Paint, PathBuilder, Pixmap, Point, RadialGradient, SpreadMode,
    Stroke, Transform,
};

const W: f64 = 800.0;
const H: f64 = 600.0;

struct Circle {
    x: f64,
    y: f64,
    r: f64,
    inner: u32,
    outer: u32,
}

struct Curve {
    pts: [f64; 6],
    color: u32,
}

fn scene() -> (Vec<Circle>, Vec<Curve>) {
    let mut rng = Pcg32::new(7);
    let mut f = |k: f64| rng.next_f64() * k;
    let circles = (0..1000)
        .map(|_| Circle {
            x: f(W),
            y: f(H),
            r: 5.0 + f(25.0),
            inner: f(16_777_215.0) as u32,
            outer: f(16_777_215.0) as u32,
        })
        .collect();
    let curves = (0..1000)
        .map(|_| Curve { pts: [f(W), f(H), f(W), f(H), f(W), f(H)], color: f(16_777_215.0) as u32 })
        .collect();
    (circles, curves)
}

fn kinetica_stage(circles: &[Circle], curves: &[Curve]) -> Stage {
    let mut stage: Stage = Stage::new(W, H);
    let root = stage.root();
    for c in circles {
        let s = stage.create_shape();
        stage.add_child(root, s).unwrap();
        let o = stage.get_mut(s).unwrap();
        o.set_position(c.x, c.y);
        let g = o.graphics_mut();
        let m = Matrix::gradient_box(2.0 * c.r, 2.0 * c.r, 0.0, -c.r, -c.r);
        g.begin_gradient_fill(
            GradientType::Radial,
            &[c.inner, c.outer],
            &[1.0, 1.0],
            &[0.0, 255.0],
            &GradientOptions::with_matrix(m),
        );
        g.draw_circle(0.0, 0.0, c.r);
        g.end_fill();
    }
    for c in curves {
        let s = stage.create_shape();
        stage.add_child(root, s).unwrap();
        let g = stage.get_mut(s).unwrap().graphics_mut();
        g.line_style(2.0, c.color, 1.0);
        g.move_to(c.pts[0], c.pts[1]);
        g.curve_to(c.pts[2], c.pts[3], c.pts[4], c.pts[5]);
    }
    stage
}

fn rgb(c: u32) -> Color {
    Color::from_rgba8((c >> 16) as u8, (c >> 8) as u8, c as u8, 255)
}

fn direct(pixmap: &mut Pixmap, circles: &[Circle], curves: &[Curve]) {
    pixmap.fill(Color::WHITE);
    for c in circles {
        let Some(path) = PathBuilder::from_circle(c.x as f32, c.y as f32, c.r as f32) else {
            continue;
        };
        let centre = Point::from_xy(c.x as f32, c.y as f32);
        let stops =
            vec![GradientStop::new(0.0, rgb(c.inner)), GradientStop::new(1.0, rgb(c.outer))];
        let Some(shader) = RadialGradient::new(
            centre,
            0.0,
            centre,
            c.r as f32,
            stops,
            SpreadMode::Pad,
            Transform::identity(),
        ) else {
            continue;
        };
        let paint = Paint { shader, ..Paint::default() };
        pixmap.fill_path(&path, &paint, FillRule::EvenOdd, Transform::identity(), None);
    }
    let stroke = Stroke {
        width: 2.0,
        line_cap: tiny_skia::LineCap::Round,
        line_join: tiny_skia::LineJoin::Round,
        ..Stroke::default()
    };
    for c in curves {
        let mut pb = PathBuilder::new();
        pb.move_to(c.pts[0] as f32, c.pts[1] as f32);
        pb.quad_to(c.pts[2] as f32, c.pts[3] as f32, c.pts[4] as f32, c.pts[5] as f32);
        let Some(path) = pb.finish() else { continue };
        let mut paint = Paint::default();
        paint.set_color(rgb(c.color));
        pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
    }
}

fn vello_rgb(c: u32) -> vello_cpu::color::AlphaColor<vello_cpu::color::Srgb> {
    vello_cpu::color::AlphaColor::from_rgba8((c >> 16) as u8, (c >> 8) as u8, c as u8, 255)
}

fn vello(
    ctx: &mut vello_cpu::RenderContext,
    resources: &mut vello_cpu::Resources,
    target: &mut vello_cpu::Pixmap,
    circles: &[Circle],
    curves: &[Curve],
) {
    use vello_cpu::kurbo::{self, Shape};
    use vello_cpu::peniko::{ColorStop, ColorStops, Extend, Gradient, RadialGradientPosition};
    ctx.reset();
    ctx.set_paint(vello_rgb(0xFFFFFF));
    ctx.fill_rect(&kurbo::Rect::new(0.0, 0.0, W, H));
    for c in circles {
        let centre = kurbo::Point::new(c.x, c.y);
        let stops = [
            ColorStop::from((0.0, vello_rgb(c.inner))),
            ColorStop::from((1.0, vello_rgb(c.outer))),
        ];
        ctx.set_paint(Gradient {
            kind: RadialGradientPosition {
                start_center: centre,
                start_radius: 0.0,
                end_center: centre,
                end_radius: c.r as f32,
            }
            .into(),
            stops: ColorStops::from(stops.as_slice()),
            extend: Extend::Pad,
            ..Default::default()
        });
        ctx.fill_path(&kurbo::Circle::new(centre, c.r).to_path(0.1));
    }
    ctx.set_stroke(
        kurbo::Stroke::new(2.0).with_caps(kurbo::Cap::Round).with_join(kurbo::Join::Round),
    );
    for c in curves {
        let mut path = kurbo::BezPath::new();
        path.move_to((c.pts[0], c.pts[1]));
        path.quad_to((c.pts[2], c.pts[3]), (c.pts[4], c.pts[5]));
        ctx.set_paint(vello_rgb(c.color));
        ctx.stroke_path(&path);
    }
    ctx.flush();
    ctx.render(target, resources);
}

fn bench(c: &mut Criterion) {
    let (circles, curves) = scene();
    let stage = kinetica_stage(&circles, &curves);
    let mut renderer = CpuRenderer::new();
    let mut group = c.benchmark_group("cpu_1000_gradient_circles_1000_curves_800x600");
    let mut pixmap = Pixmap::new(W as u32, H as u32).unwrap();
    group.bench_function("tiny_skia_direct (baseline)", |b| {
        b.iter(|| direct(black_box(&mut pixmap), &circles, &curves))
    });
    group.bench_function("kinetica_display_list_cpu", |b| {
        b.iter(|| renderer.draw(&black_box(&stage).render_list(), &mut pixmap, &Matrix::IDENTITY))
    });
    let mut ctx = vello_cpu::RenderContext::new(W as u16, H as u16);
    let mut resources = vello_cpu::Resources::new();
    let mut target = vello_cpu::Pixmap::new(W as u16, H as u16);
    group.bench_function("vello_cpu (peer)", |b| {
        b.iter(|| vello(&mut ctx, &mut resources, black_box(&mut target), &circles, &curves))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
