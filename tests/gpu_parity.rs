//! CPU/GPU parity: every golden scene drawn by the GPU backend on this machine's adapter
//! and compared with the CPU backend's render of the same stage.
//!
//! Two tolerances per scene, both must hold:
//! - `interior`: at most 3 levels per channel except on an outlier budget of anti-aliased
//!   edge pixels. Interiors are computed with the same arithmetic on both backends (colour
//!   transform, premultiplication, gradient ramp index per pixel centre), so a wrong ramp
//!   entry, interpolation or spread shows up over whole areas and exceeds the budget.
//! - `shape`: at most [`PARITY_SHAPE_CHANNEL`](kinetica_test_support::PARITY_SHAPE_CHANNEL) levels — what 4× MSAA's quarter steps of coverage
//!   can differ from tiny-skia's analytic coverage on a full-contrast edge — except a small
//!   budget. A missing cap, a wrong fill rule or a lost stroke changes whole pixels by far
//!   more than that and fails.
//!
//! Checked by breaking the backend on purpose (2026-12-13): swapping the fill rule fails
//! `fill_rules` (1067 shape outliers); dropping caps fails `strokes_caps_joints` (370),
//! `gradient_stroke`, `hairline_scaled_10x` and `combined`; reflect drawn as repeat fails
//! `gradient_spread_interpolation` (2200); a ramp built in rgb instead of linear-rgb fails
//! it too (1200, diff 73); dropping colour-transform offsets fails `negative_image`; a ramp
//! index one off fails the interior check of `gradient_spread_interpolation` (360).
//! `KINETICA_PARITY_SAVE=1` writes every pair of images to the target's tmp directory.
//!
//! Without an adapter the test fails loudly: CI installs Mesa's lavapipe
//! (`mesa-vulkan-drivers`) and llvmpipe; set `KINETICA_SKIP_GPU=1` to skip on purpose.
#![cfg(feature = "gpu")]

// The scenes' own tolerances are for CPU-versus-frozen-image checks; parity states its own.
#[allow(dead_code)]
#[path = "golden/scenes.rs"]
mod scenes;

use kinetica::render::{CpuRenderer, GpuRenderer};
use kinetica_test_support::{ParityRun, gpu_or_skip};
use std::path::PathBuf;

/// (interior budget, shape budget) in pixels per scene: the edge pixels counted on this
/// machine's adapter, with headroom.
fn budgets(name: &str) -> (usize, usize) {
    // Measured on llvmpipe/lavapipe 2026-12-13 (interior, shape): gradients, colour
    // transforms and alpha are exact (0, 0); the rest is edge anti-aliasing. Strokes of 1 px
    // and less differ most: both draw them as tiny-skia's hairlines (1 px along the minor
    // axis, the same chords), but coverage is analytic on one and 4 samples on the other.
    match name {
        "gradient_fill" | "gradient_fill_all_red" | "gradient_fill_fixed" => (0, 0),
        "gradient_rotations" | "gradient_radial_focal" | "gradient_spread_interpolation" => (20, 0),
        "negative_image" | "nested_alpha" => (0, 0),
        "curve_through_point" => (650, 40),  // 504, 23
        "multi_curves" => (4800, 90),        // 3841, 61
        "fill_rules" => (900, 10),           // 693, 0
        "strokes_caps_joints" => (3600, 20), // 2892, 0
        "stroke_scale_modes" => (100, 8),    // 50, 0
        "hairline_scaled_10x" => (40, 6),    // 15, 1
        "gradient_stroke" => (750, 20),      // 559, 8
        "transforms" => (1400, 12),          // 1116, 1
        "bitmaps" => (320, 20),              // 229, 7
        "low_quality" => (30, 10),           // 0, 0
        "combined" => (2000, 20),            // 1603, 5
        // Filters and text are exact: the GPU draws the CPU backend's filtered layers and
        // the shared glyph rasteriser's masks. text_fields' outliers are its 1-px outlines.
        "text_fields" => (2000, 10), // 1622, 0
        _ => (0, 0),
    }
}

fn out_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("gpu_parity")
}

fn renderer() -> Option<GpuRenderer> {
    gpu_or_skip("GPU parity")
}

#[test]
fn every_golden_scene_matches_the_cpu_backend() {
    let Some(mut gpu) = renderer() else { return };
    eprintln!("GPU parity on {}", gpu.adapter_name().unwrap_or_default());
    let mut cpu = CpuRenderer::new();
    let mut run = ParityRun::new(out_dir());
    for scene in scenes::SCENES {
        let stage = (scene.build)();
        let list = stage.render_list();
        let expected = cpu.render(&list).expect("CPU renders");
        let actual = gpu.render(&list).unwrap_or_else(|e| panic!("{}: {e}", scene.name));
        run.check(scene.name, &expected, &actual, budgets(scene.name));
    }
    // Beyond the goldens: a smoothed (bilinear), clamped bitmap fill, scaled and rotated, under
    // a colour transform with alpha.
    {
        let mut stage = kinetica::Stage::new(160.0, 120.0);
        let pixels =
            (0..16u32).map(|i| 0xFF000000 | (i * 0x0F1020) | ((i % 3) * 0x700000)).collect();
        let data = kinetica::bitmap::BitmapData::from_argb(4, 4, true, pixels).expect("4×4");
        let key = stage.bitmaps_mut().insert(data);
        let s = scenes::sprite(&mut stage, 80.0, 60.0);
        let o = stage.get_mut(s).expect("live");
        o.set_rotation(20.0);
        o.set_color_transform(kinetica::ColorTransform::new(
            0.9, 0.8, 1.0, 0.7, 10.0, 0.0, -20.0, 0.0,
        ));
        let g = o.graphics_mut();
        let m = kinetica::Matrix::scaling(12.0, 12.0);
        g.begin_bitmap_fill(key, Some(m), false, true);
        g.draw_rect(-70.0, -50.0, 140.0, 100.0);
        g.end_fill();
        let list = stage.render_list();
        let expected = cpu.render(&list).expect("CPU renders");
        let actual = gpu.render(&list).expect("GPU renders");
        run.check("smooth_bitmap", &expected, &actual, (450, 0));
    }
    // A 2× screenshot: hairlines become 2-px device strokes on both backends.
    for (name, shape_budget) in [("combined", 24), ("hairline_scaled_10x", 20)] {
        let scene = scenes::SCENES.iter().find(|s| s.name == name).expect("scene exists");
        let stage = (scene.build)();
        let list = stage.render_list();
        let expected = cpu.render_scaled(&list, 2.0).expect("CPU renders");
        let actual = gpu.render_scaled(&list, 2.0).expect("GPU renders");
        run.check_shape(&format!("{name} at 2×"), &expected, &actual, shape_budget);
    }
    run.finish();
}

#[path = "common/drawing_api.rs"]
mod drawing_api;

/// (interior budget, shape budget) per drawing-API scene: anti-aliased edge pixels
/// counted on this machine's adapter, with headroom.
fn drawing_api_budgets(name: &str) -> (usize, usize) {
    // Measured on llvmpipe/lavapipe 2026-12-17 (interior, shape). uv-mapped triangles are
    // one fill each, so their shared edges are anti-aliased twice on both backends; the
    // perspective triangle has 64 such pieces.
    match name {
        "triangles_overlap" => (120, 4),     // 80, 0
        "triangles_uv" => (120, 4),          // 80, 0
        "triangles_perspective" => (600, 4), // 432, 0
        "round_rect_complex" => (220, 8),    // 146, 3
        "line_bitmap_style" => (60, 4),      // 36, 0
        "graphics_data" => (900, 6),         // 647, 0
        _ => (0, 0),
    }
}

#[test]
fn drawing_api_scenes_match_the_cpu_backend() {
    let Some(mut gpu) = renderer() else { return };
    let mut cpu = CpuRenderer::new();
    let mut run = ParityRun::new(out_dir().join("drawing_api"));
    for (name, build) in drawing_api::SCENES {
        let stage = build();
        let list = stage.render_list();
        let expected = cpu.render(&list).expect("CPU renders");
        let actual = gpu.render(&list).unwrap_or_else(|e| panic!("{name}: {e}"));
        run.check(name, &expected, &actual, drawing_api_budgets(name));
    }
    run.finish();
}
