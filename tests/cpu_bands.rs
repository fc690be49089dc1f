//! The CPU backend's banded drawing and raster cache: every golden scene (at 1×, and some
//! at 2×) and a set of demos (filters, bitmaps, text, gradients, many overlapping strokes)
//! drawn with 2, 3 and 7 threads must equal the 1-thread draw byte for byte; a warm raster
//! cache must give the bytes of a cold one; and the cache's layers must stay within
//! `MAX_LAYER_ERROR` of drawing straight onto the frame.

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

/// The largest per-channel difference between two images of one size, and the fraction
/// of pixels with some channel more than 2 levels off.
fn diff(a: &image::RgbaImage, b: &image::RgbaImage) -> (u8, f64) {
    let mut max = 0;
    let mut outliers = 0usize;
    for (p, q) in a.pixels().zip(b.pixels()) {
        let d = p.0.iter().zip(q.0).map(|(x, y)| x.abs_diff(y)).max().unwrap_or(0);
        max = max.max(d);
        outliers += usize::from(d > 2);
    }
    (max, outliers as f64 / f64::from(a.width() * a.height()).max(1.0))
}

/// Draws `list` with the raster cache off and on (cold, then warm): the warm frame must
/// equal the cold one byte for byte, and both stay within the cache's stated error.
fn assert_cache_within_error(what: &str, list: &RenderList<'_>) {
    use kinetica::render::cpu::{MAX_LAYER_ERROR, MAX_LAYER_OUTLIERS};
    let direct = CpuRenderer::with_threads(1);
    assert!(!direct.raster_cache(), "the cache is off by default");
    let want = CpuRenderer::with_threads(1).render(list).expect("renders");
    let mut cached = CpuRenderer::with_threads(2);
    cached.set_raster_cache(true);
    assert!(cached.raster_cache());
    let cold = cached.render(list).expect("renders");
    let warm = cached.render(list).expect("renders");
    assert!(cold.as_raw() == warm.as_raw(), "{what}: a warm cache changed the pixels");
    let (max, outliers) = diff(&cold, &want);
    assert!(max <= MAX_LAYER_ERROR, "{what}: cached layers differ by {max} levels");
    assert!(outliers <= MAX_LAYER_OUTLIERS, "{what}: {outliers} of the pixels differ past 2");
}

#[test]
fn raster_cache_stays_within_its_stated_error() {
    for scene in scenes::SCENES {
        let stage = (scene.build)();
        assert_cache_within_error(scene.name, &stage.render_list());
    }
    let script = InputScript::parse("").expect("an empty script parses");
    for (id, seed, frames) in
        [("ch08-spring1", 1, 5), ("ch12-node-garden", 5, 30), ("ch15-fireworks", 1, 40)]
    {
        let mut demo = kinetica_demos::find(id).expect("demo in the catalog").create(seed).unwrap();
        demo.run_script(&script, frames);
        assert_cache_within_error(id, &demo.render_list());
    }
}

#[test]
fn a_shape_moved_by_whole_pixels_reuses_its_layer_exactly() {
    use kinetica::Stage;
    // The same circle at x = 10.25 and at x = 30.25 (both exact in binary): the second
    // frame reuses the layer of the first, and must give what a fresh renderer gives.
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
    r.set_raster_cache(true);
    let first = r.render(&a.render_list()).expect("renders");
    let second = r.render(&b.render_list()).expect("renders");
    let mut fresh = CpuRenderer::with_threads(1);
    fresh.set_raster_cache(true);
    let fresh = fresh.render(&b.render_list()).expect("renders");
    assert!(second.as_raw() == fresh.as_raw());
    // The moved picture is the first one shifted by 20 pixels.
    for y in 0..32 {
        for x in 0..40 {
            assert_eq!(first.get_pixel(x, y), second.get_pixel(x + 20, y), "({x}, {y})");
        }
    }
}
