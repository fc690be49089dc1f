//! A random-command fuzz of both renderers (issue #22): sequences of Graphics commands,
//! display-object setters, filters and BitmapData operations, with extreme, infinite and
//! NaN numbers mixed in, must render without a panic, an abort or unbounded work.
//!
//! The seed is fixed, so a run is reproducible; the case count comes from
//! `KINETICA_FUZZ_CASES` (default 48, so `cargo test --workspace` stays fast) for the CPU
//! backend, and a quarter of it for the GPU backend (lavapipe or llvmpipe in CI). A long
//! run, for a few minutes:
//!
//! ```text
//! KINETICA_FUZZ_CASES=20000 cargo test --release -p kinetica --test fuzz_render
//! ```
//!
//! `KINETICA_FUZZ_SEED` picks another seed. Every crash it finds becomes a named test in
//! `tests/hostile_render.rs`. Proptest's shrinking is kept short so a failure is reported
//! quickly with a small case.

use kinetica::bitmap::BitmapData;
use kinetica::filters::{
    BevelFilter, BitmapFilter, BitmapFilterType, BlurFilter, ColorMatrixFilter, ConvolutionFilter,
    DisplacementMapFilter, DisplacementMapMode, DropShadowFilter, GlowFilter, channel,
};
use kinetica::graphics::{GradientOptions, GradientType};
use kinetica::render::CpuRenderer;
use kinetica::{ColorTransform, Matrix, ObjectId, Rectangle, Stage};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use std::sync::Arc;

/// A number as a hostile caller might pass it: mostly ordinary, sometimes extreme.
fn num() -> impl Strategy<Value = f64> {
    prop_oneof![
        12 => -100.0..164.0f64,
        2 => -1e4..1e4f64,
        1 => prop::sample::select(vec![
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            -0.0,
            5e8,
            -7e8,
            2e9,
            1e12,
            -1e14,
            1e15,
            1e19,
            -1e19,
            1e300,
            1e-300,
            107_374_182.0,
            -107_374_183.0,
        ]),
    ]
}

fn color() -> impl Strategy<Value = u32> {
    any::<u32>()
}

#[derive(Debug, Clone)]
enum Filter {
    Blur(f64, f64, u32),
    Shadow(f64, f64, f64, u32, bool, bool),
    Glow(f64, u32, bool),
    Bevel(f64, f64, u8),
    ColorMatrix(Vec<f64>),
    Convolution(u32, u32, Vec<f64>),
    Displacement(f64, f64, u8),
}

impl Filter {
    fn build(&self) -> BitmapFilter {
        match self.clone() {
            Filter::Blur(x, y, q) => BlurFilter::new(x, y, q).into(),
            Filter::Shadow(distance, angle, blur, quality, inner, knockout) => DropShadowFilter {
                distance,
                angle,
                blur_x: blur,
                blur_y: blur,
                quality,
                inner,
                knockout,
                ..DropShadowFilter::default()
            }
            .into(),
            Filter::Glow(blur, quality, inner) => {
                GlowFilter { blur_x: blur, blur_y: blur, quality, inner, ..GlowFilter::default() }
                    .into()
            }
            Filter::Bevel(distance, blur, kind) => BevelFilter {
                distance,
                blur_x: blur,
                blur_y: blur,
                kind: [BitmapFilterType::Inner, BitmapFilterType::Outer, BitmapFilterType::Full]
                    [usize::from(kind % 3)],
                ..BevelFilter::default()
            }
            .into(),
            Filter::ColorMatrix(v) => {
                let mut m = [0.0; 20];
                for (d, s) in m.iter_mut().zip(v) {
                    *d = s;
                }
                ColorMatrixFilter::new(m).into()
            }
            Filter::Convolution(x, y, v) => ConvolutionFilter::new(x, y, v).into(),
            Filter::Displacement(sx, sy, mode) => DisplacementMapFilter {
                map_bitmap: BitmapData::new(8, 8, true, 0x80FF_00FF).ok().map(Arc::new),
                component_x: channel::RED,
                component_y: channel::BLUE,
                scale_x: sx,
                scale_y: sy,
                mode: [
                    DisplacementMapMode::Wrap,
                    DisplacementMapMode::Clamp,
                    DisplacementMapMode::Ignore,
                    DisplacementMapMode::Color,
                ][usize::from(mode % 4)],
                ..DisplacementMapFilter::default()
            }
            .into(),
        }
    }
}

fn filter() -> impl Strategy<Value = Filter> {
    prop_oneof![
        (num(), num(), 0u32..20).prop_map(|(x, y, q)| Filter::Blur(x, y, q)),
        (num(), num(), num(), 0u32..4, any::<bool>(), any::<bool>())
            .prop_map(|(d, a, b, q, i, k)| Filter::Shadow(d, a, b, q, i, k)),
        (num(), 0u32..4, any::<bool>()).prop_map(|(b, q, i)| Filter::Glow(b, q, i)),
        (num(), num(), any::<u8>()).prop_map(|(d, b, k)| Filter::Bevel(d, b, k)),
        prop::collection::vec(num(), 0..20).prop_map(Filter::ColorMatrix),
        (0u32..6, 0u32..6, prop::collection::vec(num(), 0..30))
            .prop_map(|(x, y, v)| Filter::Convolution(x, y, v)),
        (num(), num(), any::<u8>()).prop_map(|(x, y, m)| Filter::Displacement(x, y, m)),
    ]
}

#[derive(Debug, Clone)]
enum Op {
    LineStyle(f64, u32, f64),
    MoveTo(f64, f64),
    LineTo(f64, f64),
    CurveTo(f64, f64, f64, f64),
    CubicTo([f64; 6]),
    BeginFill(u32, f64),
    Gradient(bool, [f64; 6]),
    BitmapFill([f64; 6], bool, bool),
    EndFill,
    Circle(f64, f64, f64),
    Rect(f64, f64, f64, f64),
    Clear,
    Position(f64, f64),
    Scale(f64, f64),
    Rotation(f64),
    Alpha(f64),
    Matrix([f64; 6]),
    Tint([f64; 8]),
    Filters(Vec<Filter>),
    /// A new shape (false) or sprite (true), added to the current object when it is a
    /// sprite or else to the root; it becomes the current object.
    Child(bool),
    BitmapObject(u32, u32),
    PixelFill([f64; 4], u32),
    Noise(i64, u8, u8),
    Scroll(i32, i32),
}

fn op() -> impl Strategy<Value = Op> {
    let six = || [num(), num(), num(), num(), num(), num()];
    let arms: Vec<(u32, BoxedStrategy<Op>)> = vec![
        (1, (num(), color(), num()).prop_map(|(t, c, a)| Op::LineStyle(t, c, a)).boxed()),
        (1, (num(), num()).prop_map(|(x, y)| Op::MoveTo(x, y)).boxed()),
        (4, (num(), num()).prop_map(|(x, y)| Op::LineTo(x, y)).boxed()),
        (2, (num(), num(), num(), num()).prop_map(|(a, b, c, d)| Op::CurveTo(a, b, c, d)).boxed()),
        (2, six().prop_map(Op::CubicTo).boxed()),
        (1, (color(), num()).prop_map(|(c, a)| Op::BeginFill(c, a)).boxed()),
        (1, (any::<bool>(), six()).prop_map(|(r, m)| Op::Gradient(r, m)).boxed()),
        (
            1,
            (six(), any::<bool>(), any::<bool>())
                .prop_map(|(m, r, s)| Op::BitmapFill(m, r, s))
                .boxed(),
        ),
        (1, Just(Op::EndFill).boxed()),
        (1, (num(), num(), num()).prop_map(|(x, y, r)| Op::Circle(x, y, r)).boxed()),
        (1, (num(), num(), num(), num()).prop_map(|(x, y, w, h)| Op::Rect(x, y, w, h)).boxed()),
        (1, Just(Op::Clear).boxed()),
        (1, (num(), num()).prop_map(|(x, y)| Op::Position(x, y)).boxed()),
        (1, (num(), num()).prop_map(|(x, y)| Op::Scale(x, y)).boxed()),
        (1, num().prop_map(Op::Rotation).boxed()),
        (1, num().prop_map(Op::Alpha).boxed()),
        (1, six().prop_map(Op::Matrix).boxed()),
        (1, [num(), num(), num(), num(), num(), num(), num(), num()].prop_map(Op::Tint).boxed()),
        (1, prop::collection::vec(filter(), 0..4).prop_map(Op::Filters).boxed()),
        (2, any::<bool>().prop_map(Op::Child).boxed()),
        (1, (0u32..80, 0u32..80).prop_map(|(w, h)| Op::BitmapObject(w, h)).boxed()),
        (1, ([num(), num(), num(), num()], color()).prop_map(|(r, c)| Op::PixelFill(r, c)).boxed()),
        (
            1,
            (any::<i64>(), any::<u8>(), any::<u8>())
                .prop_map(|(s, l, h)| Op::Noise(s, l, h))
                .boxed(),
        ),
        (1, (any::<i32>(), any::<i32>()).prop_map(|(x, y)| Op::Scroll(x, y)).boxed()),
    ];
    prop::strategy::Union::new_weighted(arms)
}

/// The stage the ops build, on a 64×64 stage with one bitmap in its library.
fn build(ops: &[Op]) -> Stage {
    let mut stage: Stage = Stage::new(64.0, 64.0);
    let root = stage.root();
    let pattern = stage.bitmaps_mut().insert(BitmapData::new(4, 4, true, 0x8000_FF00).unwrap());
    let mut current: ObjectId = stage.create_shape();
    stage.add_child(root, current).unwrap();
    let mut is_sprite = false;
    let m6 = |m: &[f64; 6]| Matrix::new(m[0], m[1], m[2], m[3], m[4], m[5]);
    for op in ops {
        match op {
            Op::Child(sprite) => {
                let c = if *sprite { stage.create_sprite() } else { stage.create_shape() };
                let parent = if is_sprite { current } else { root };
                if stage.add_child(parent, c).is_ok() {
                    (current, is_sprite) = (c, *sprite);
                }
            }
            Op::BitmapObject(w, h) => {
                if let Ok(data) = BitmapData::new(*w, *h, true, 0xC0FF_8000) {
                    let b = stage.create_bitmap_from(data);
                    let _ = stage.add_child(root, b);
                }
            }
            Op::PixelFill(r, c) => {
                if let Some(b) = stage.bitmaps_mut().get_mut(pattern) {
                    b.fill_rect(Rectangle::new(r[0], r[1], r[2], r[3]), *c);
                }
            }
            Op::Noise(seed, lo, hi) => {
                if let Some(b) = stage.bitmaps_mut().get_mut(pattern) {
                    b.noise(*seed, *lo, *hi, channel::RED | channel::ALPHA, false);
                }
            }
            Op::Scroll(x, y) => {
                if let Some(b) = stage.bitmaps_mut().get_mut(pattern) {
                    b.scroll(*x, *y);
                }
            }
            _ => {
                let Ok(o) = stage.get_mut(current) else { continue };
                match op {
                    Op::Position(x, y) => o.set_position(*x, *y),
                    Op::Scale(x, y) => {
                        o.set_scale_x(*x);
                        o.set_scale_y(*y);
                    }
                    Op::Rotation(r) => o.set_rotation(*r),
                    Op::Alpha(a) => o.set_alpha(*a),
                    Op::Matrix(m) => o.set_matrix(m6(m)),
                    Op::Tint(t) => o.set_color_transform(ColorTransform {
                        red_multiplier: t[0],
                        green_multiplier: t[1],
                        blue_multiplier: t[2],
                        alpha_multiplier: t[3],
                        red_offset: t[4],
                        green_offset: t[5],
                        blue_offset: t[6],
                        alpha_offset: t[7],
                    }),
                    Op::Filters(f) => o.set_filters(f.iter().map(Filter::build).collect()),
                    _ => {
                        let g = o.graphics_mut();
                        match op {
                            Op::LineStyle(t, c, a) => g.line_style(*t, *c, *a),
                            Op::MoveTo(x, y) => g.move_to(*x, *y),
                            Op::LineTo(x, y) => g.line_to(*x, *y),
                            Op::CurveTo(a, b, c, d) => g.curve_to(*a, *b, *c, *d),
                            Op::CubicTo(p) => g.cubic_curve_to(p[0], p[1], p[2], p[3], p[4], p[5]),
                            Op::BeginFill(c, a) => g.begin_fill(*c, *a),
                            Op::Gradient(radial, m) => {
                                let mut options = GradientOptions::default();
                                options.matrix = m6(m);
                                let kind = if *radial {
                                    GradientType::Radial
                                } else {
                                    GradientType::Linear
                                };
                                g.begin_gradient_fill(
                                    kind,
                                    &[0xFF0000, 0x0000FF],
                                    &[1.0, 0.5],
                                    &[0.0, 255.0],
                                    &options,
                                );
                            }
                            Op::BitmapFill(m, repeat, smooth) => {
                                g.begin_bitmap_fill(pattern, Some(m6(m)), *repeat, *smooth);
                            }
                            Op::EndFill => g.end_fill(),
                            Op::Circle(x, y, r) => g.draw_circle(*x, *y, *r),
                            Op::Rect(x, y, w, h) => g.draw_rect(*x, *y, *w, *h),
                            Op::Clear => g.clear(),
                            _ => {}
                        }
                    }
                }
            }
        }
    }
    stage
}

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name).ok().and_then(|v| v.trim().parse().ok())
}

fn runner(cases: u32) -> TestRunner {
    TestRunner::new(Config {
        cases,
        rng_seed: RngSeed::Fixed(env_u64("KINETICA_FUZZ_SEED").unwrap_or(22)),
        failure_persistence: None,
        max_shrink_iters: 256,
        ..Config::default()
    })
}

fn cases() -> u32 {
    env_u64("KINETICA_FUZZ_CASES").map_or(48, |n| n.clamp(1, u64::from(u32::MAX)) as u32)
}

fn ops() -> impl Strategy<Value = Vec<Op>> {
    prop::collection::vec(op(), 1..40)
}

#[test]
fn random_commands_render_on_the_cpu_backend() {
    let cpu = std::cell::RefCell::new(CpuRenderer::new());
    runner(cases())
        .run(&ops(), |ops| {
            let stage = build(&ops);
            let list = stage.render_list();
            let mut cpu = cpu.borrow_mut();
            cpu.render(&list).map_err(|e| TestCaseError::fail(e.to_string()))?;
            cpu.render_scaled(&list, 2.0).map_err(|e| TestCaseError::fail(e.to_string()))?;
            Ok(())
        })
        .unwrap();
}

#[cfg(feature = "gpu")]
#[test]
fn random_commands_render_on_the_gpu_backend() {
    let Some(gpu) = kinetica_test_support::gpu_or_skip("GPU fuzz") else { return };
    let gpu = std::cell::RefCell::new(gpu);
    runner(cases().div_ceil(4))
        .run(&ops(), |ops| {
            let stage = build(&ops);
            let list = stage.render_list();
            // A frame may report a wgpu error (an oversized mesh) as an `Err`; only a panic
            // is a failure here.
            let _ = gpu.borrow_mut().render(&list);
            Ok(())
        })
        .unwrap();
}
