//! The CPU backend's banded drawing and raster cache: every golden scene (at 1×, and some
//! at 2×) and a set of demos (filters, bitmaps, text, gradients, many overlapping strokes)
//! drawn with 2, 3 and 7 threads must equal the 1-thread draw byte for byte, and frames
//! drawn with the raster cache (cold or warm) must equal frames drawn without it.

#[path = "golden/scenes.rs"]
#[allow(dead_code)]
mod scenes;

use kinetica::core::render_list::RenderList;
use kinetica::core::stage::InputScript;
use kinetica::render::CpuRenderer;

const THREADS: [usize; 3] = [2, 3, 7];

/// Renders `list` at `scale` with one thread and with each of [`THREADS`], and reports the
/// first band count whose bytes differ.
fn assert_same_bytes(what: &str, list: &RenderList<'_>, scale: f64) {
    let one = CpuRenderer::with_threads(1).render_scaled(list, scale).expect("renders");
    for n in THREADS {
        let mut r = CpuRenderer::with_threads(n);
        // Twice: the second frame reuses the band frames and cached layers of the first.
        for pass in 0..2 {
            let banded = r.render_scaled(list, scale).expect("renders");
            assert_eq!(banded.dimensions(), one.dimensions());
            if banded.as_raw() != one.as_raw() {
                let i = banded.as_raw().iter().zip(one.as_raw()).position(|(a, b)| a != b);
                let px = i.map(|i| i / 4);
                let w = one.width() as usize;
                panic!(
                    "{what} at {scale}×, {n} threads, pass {pass}: first difference at pixel {:?}",
                    px.map(|p| (p % w, p / w))
                );
            }
        }
    }
}

#[test]
fn golden_scenes_are_byte_identical_in_bands() {
    for (k, scene) in scenes::SCENES.iter().enumerate() {
        let stage = (scene.build)();
        let list = stage.render_list();
        assert_same_bytes(scene.name, &list, 1.0);
        // Taller frames give thinner bands' edges more items to cross (every fourth scene,
        // to keep the debug-build test short).
        if k % 4 == 0 {
            assert_same_bytes(scene.name, &list, 2.0);
        }
    }
}

#[test]
fn demos_are_byte_identical_in_bands() {
    let demos = [
        "ch02-test",
        "ch04-filters",
        "ch04-animated-filters",
        "ch04-spray-paint-blur",
        "ch04-bitmap-red-square",
        "ch04-embed-asset",
        "ch04-gradient-fill-radial",
        "ch04-transform-color",
        "ch08-ease-color",
        "ch12-node-garden-lines",
        "ch15-fireworks",
        "ch16-cube",
    ];
    let script = InputScript::parse("").expect("an empty script parses");
    for id in demos {
        let mut demo = kinetica_demos::find(id).expect("demo in the catalog").create(1).unwrap();
        demo.run_script(&script, 40);
        assert_same_bytes(id, &demo.render_list(), 1.0);
    }
}

#[test]
fn thread_counts_are_clamped_and_reported() {
    assert_eq!(CpuRenderer::with_threads(0).threads(), 1);
    assert_eq!(CpuRenderer::with_threads(3).threads(), 3);
    assert_eq!(CpuRenderer::with_threads(10_000).threads(), kinetica::render::cpu::MAX_THREADS);
    let mut r = CpuRenderer::with_threads(4);
    r.set_threads(2);
    assert_eq!(r.threads(), 2);
    assert!(CpuRenderer::new().threads() >= 1);
}

/// Draws `list` with the raster cache off and on (cold, then warm, on 1 and 2 threads): all
/// must be the same bytes.
fn assert_cache_exact(what: &str, list: &RenderList<'_>) {
    let mut direct = CpuRenderer::with_threads(1);
    direct.set_raster_cache(false);
    assert!(!direct.raster_cache());
    let want = direct.render(list).expect("renders");
    for threads in [1, 2] {
        let mut cached = CpuRenderer::with_threads(threads);
        assert!(cached.raster_cache(), "the cache is on by default");
        for pass in ["cold", "warm"] {
            let got = cached.render(list).expect("renders");
            assert!(got.as_raw() == want.as_raw(), "{what}: {pass} cache, {threads} threads");
        }
    }
}

#[test]
fn raster_cache_is_byte_exact_on_goldens_and_demos() {
    for scene in scenes::SCENES {
        let stage = (scene.build)();
        assert_cache_exact(scene.name, &stage.render_list());
    }
    let script = InputScript::parse("").expect("an empty script parses");
    for (id, seed, frames) in [
        ("ch08-spring1", 1, 5),
        ("ch12-node-garden", 5, 30),
        ("ch15-fireworks", 1, 40),
        ("ch02-test", 1, 10),
    ] {
        let mut demo = kinetica_demos::find(id).expect("demo in the catalog").create(seed).unwrap();
        demo.run_script(&script, frames);
        assert_cache_exact(id, &demo.render_list());
    }
}

/// Uniform in `[lo, hi)`.
fn range(rng: &mut kinetica::core::stage::Pcg32, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.next_f64()
}

#[test]
fn moving_shapes_are_byte_identical_with_the_cache_on_and_off() {
    use kinetica::Stage;
    use kinetica::core::ColorTransform;
    // The project's seeded generator, so the scene is the same on every run.
    let mut rng = kinetica::core::stage::Pcg32::new(0xC0FF_EE11);
    let mut stage: Stage = Stage::new(320.0, 240.0);
    let root = stage.root();
    let mut ids = Vec::new();
    for k in 0..300u32 {
        let s = stage.create_shape();
        stage.add_child(root, s).unwrap();
        let (color, alpha) =
            (rng.next_u32() & 0xFF_FFFF, [1.0, 0.5, range(&mut rng, 0.0, 1.0)][k as usize % 3]);
        let size = range(&mut rng, 2.0, 40.0);
        let o = stage.get_mut(s).unwrap();
        let g = o.graphics_mut();
        g.begin_fill(color, alpha);
        match k % 5 {
            0 => g.draw_circle(size / 2.0, size / 2.0, size / 2.0),
            1 => g.draw_rect(0.0, 0.0, size, size * 0.6),
            2 => g.draw_ellipse(0.0, 0.0, size, size * 0.5),
            3 => g.draw_round_rect(0.0, 0.0, size, size, size / 3.0, Some(size / 4.0)),
            _ => {
                g.move_to(0.0, 0.0);
                g.line_to(size, size * 0.3);
                g.curve_to(size, size, size * 0.2, size);
                g.line_to(0.0, 0.0);
            }
        }
        g.end_fill();
        if k % 7 == 0 {
            o.set_rotation(range(&mut rng, 0.0, 360.0));
        }
        if k % 11 == 0 {
            o.set_scale_x(range(&mut rng, 0.5, 2.0));
        }
        if k % 13 == 0 {
            o.set_color_transform(ColorTransform::new(0.5, 1.0, 0.8, 0.7, 30.0, 0.0, -20.0, 0.0));
        }
        ids.push(s);
    }
    let mut direct = CpuRenderer::with_threads(1);
    direct.set_raster_cache(false);
    let mut cached = CpuRenderer::with_threads(2);
    for frame in 0..12 {
        for &id in &ids {
            // Positions across the frame and past its edges (snapped to twips).
            let (x, y) = (range(&mut rng, -30.0, 330.0), range(&mut rng, -30.0, 250.0));
            stage.get_mut(id).unwrap().set_position(x, y);
        }
        let list = stage.render_list();
        let want = direct.render(&list).expect("renders");
        let got = cached.render(&list).expect("renders");
        assert!(got.as_raw() == want.as_raw(), "frame {frame}");
    }
}

#[test]
fn a_shape_moved_by_whole_pixels_reuses_its_coverage_exactly() {
    use kinetica::Stage;
    // The same circle at x = 10.25 and at x = 30.25 (both exact in binary): the second
    // frame reuses the coverage of the first, and must give what the direct draw gives.
    let frame = |x: f64| {
        let mut stage: Stage = Stage::new(64.0, 32.0);
        let s = stage.create_shape();
        stage.add_child(stage.root(), s).unwrap();
        let o = stage.get_mut(s).unwrap();
        o.set_position(x, 6.25);
        let g = o.graphics_mut();
        g.begin_fill(0x3366FF, 0.7);
        g.draw_circle(8.0, 8.0, 7.5);
        g.end_fill();
        stage
    };
    let (a, b) = (frame(10.25), frame(30.25));
    let mut r = CpuRenderer::with_threads(1);
    let first = r.render(&a.render_list()).expect("renders");
    let second = r.render(&b.render_list()).expect("renders");
    let mut fresh = CpuRenderer::with_threads(1);
    fresh.set_raster_cache(false);
    let fresh = fresh.render(&b.render_list()).expect("renders");
    assert!(second.as_raw() == fresh.as_raw());
    // The moved picture is the first one shifted by 20 pixels.
    for y in 0..32 {
        for x in 0..40 {
            assert_eq!(first.get_pixel(x, y), second.get_pixel(x + 20, y), "({x}, {y})");
        }
    }
}

#[test]
fn strokes_and_solid_fills_are_byte_identical_with_frame_coverage_on_and_off() {
    use kinetica::Stage;
    use kinetica::core::ColorTransform;
    use kinetica::core::graphics::{CapsStyle, JointStyle, LineScaleMode, LineStyle};
    // Strokes of every cap, joint, width and alpha (hairlines and sub-pixel widths among
    // them, which stay on tiny-skia), quadratic and cubic curves crossing the frame and its
    // edges, large and cubic solid fills the cache does not hold, under rotations, scales
    // and colour transforms: drawn with the per-frame coverage (1, 2 and 3 threads) and
    // without it, the bytes must be the same.
    let mut rng = kinetica::core::stage::Pcg32::new(0x5712_0CE5);
    let (w, h) = (400.0, 300.0);
    let mut stage: Stage = Stage::new(w, h);
    let root = stage.root();
    for k in 0..400u32 {
        let s = stage.create_shape();
        stage.add_child(root, s).unwrap();
        let o = stage.get_mut(s).unwrap();
        let g = o.graphics_mut();
        let color = rng.next_u32() & 0xFF_FFFF;
        let alpha = [1.0, 0.6, range(&mut rng, 0.0, 1.0)][k as usize % 3];
        // A third of the shapes stay well inside the frame, where the exact scan converter
        // (not tiny-skia) draws them; the rest cross the edges as well.
        let m = if k % 3 == 1 { 30.0 } else { -40.0 };
        let mut p = || (range(&mut rng, m, w - m), range(&mut rng, m, h - m));
        if k % 4 == 3 {
            g.begin_fill(color, alpha);
            let (a, b, c, d) = (p(), p(), p(), p());
            g.move_to(a.0, a.1);
            g.cubic_curve_to(b.0, b.1, c.0, c.1, d.0, d.1);
            g.curve_to(a.0, d.1, b.0, a.1);
            g.end_fill();
        } else {
            let thickness = [2.0, 0.0, 0.5, 1.0, 3.5, 9.0][k as usize % 6];
            let style = LineStyle::new(thickness, color, alpha)
                .with_caps([CapsStyle::Round, CapsStyle::None, CapsStyle::Square][k as usize % 3])
                .with_joints(
                    [JointStyle::Round, JointStyle::Bevel, JointStyle::Miter][k as usize % 3],
                )
                .with_scale_mode(if k % 5 == 0 {
                    LineScaleMode::None
                } else {
                    LineScaleMode::Normal
                })
                .with_pixel_hinting(k % 7 == 0);
            g.line_style_with(style);
            let (a, b, c, d) = (p(), p(), p(), p());
            g.move_to(a.0, a.1);
            g.curve_to(b.0, b.1, c.0, c.1);
            if k % 2 == 0 {
                g.cubic_curve_to(d.0, d.1, a.0, c.1, b.0, d.1);
            } else {
                g.line_to(d.0, d.1);
            }
        }
        if k % 9 == 0 {
            o.set_rotation(range(&mut rng, 0.0, 360.0));
        }
        if k % 10 == 0 {
            o.set_scale_x(range(&mut rng, 0.3, 1.7));
            o.set_scale_y(range(&mut rng, 0.3, 1.7));
        }
        if k % 13 == 0 {
            o.set_color_transform(ColorTransform::new(0.5, 1.0, 0.8, 0.7, 30.0, 0.0, -20.0, 0.0));
        }
    }
    let list = stage.render_list();
    let mut direct = CpuRenderer::with_threads(1);
    direct.set_raster_cache(false);
    let want = direct.render(&list).expect("renders");
    for threads in [1, 2, 3] {
        let mut r = CpuRenderer::with_threads(threads);
        for pass in 0..2 {
            let got = r.render(&list).expect("renders");
            assert!(got.as_raw() == want.as_raw(), "{threads} threads, pass {pass}");
        }
    }
}
