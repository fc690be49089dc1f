//! Flash Player's own pixel rules, checked on both backends: pixel-centre ties at low
//! quality, twip stroke thicknesses, thin and skewed strokes, pixel hinting, gradients read
//! from the 256-entry table by Flash's ratio rule, and the focal-point clamp. Each test
//! draws a small scene and asserts the pixels Flash gives; the GPU half fails without an
//! adapter unless `KINETICA_SKIP_GPU` is set.

use image::RgbaImage;
use kinetica::graphics::{
    CapsStyle, Gradient, GradientOptions, GradientType, LineStyle, SpreadMethod,
};
use kinetica::render::CpuRenderer;
use kinetica::stage::StageQuality;
use kinetica::{Matrix, Point, Stage};

/// The scene drawn by the CPU backend and, where the build has it, the GPU backend.
fn renders(stage: &Stage) -> Vec<(&'static str, RgbaImage)> {
    let list = stage.render_list();
    let mut out = vec![("cpu", CpuRenderer::new().render(&list).expect("CPU renders"))];
    #[cfg(feature = "gpu")]
    if let Some(mut gpu) = kinetica_test_support::gpu_or_skip("Flash pixel rules") {
        out.push(("gpu", gpu.render(&list).expect("GPU renders")));
    }
    out
}

/// A new shape on the stage at (x, y); its id.
fn shape(stage: &mut Stage, x: f64, y: f64) -> kinetica::ObjectId {
    let root = stage.root();
    let s = stage.create_shape();
    stage.add_child(root, s).unwrap();
    stage.get_mut(s).unwrap().set_position(x, y);
    s
}

fn graphics(stage: &mut Stage, s: kinetica::ObjectId) -> &mut kinetica::graphics::Graphics {
    stage.get_mut(s).unwrap().graphics_mut()
}

/// How dark a pixel is, 0 (white) to 1 (black), from its red channel.
fn ink(img: &RgbaImage, x: u32, y: u32) -> f64 {
    f64::from(255 - img.get_pixel(x, y).0[0]) / 255.0
}

fn rgb(img: &RgbaImage, x: u32, y: u32) -> u32 {
    let [r, g, b, _] = img.get_pixel(x, y).0;
    u32::from(r) << 16 | u32::from(g) << 8 | u32::from(b)
}

#[test]
fn low_quality_ties_go_to_the_top_left() {
    let mut st: Stage = Stage::new(80.0, 60.0);
    st.set_quality(StageQuality::Low);
    let s = shape(&mut st, 0.0, 0.0);
    let g = graphics(&mut st, s);
    // A rect whose edges lie on pixel centres: columns and rows 10–14, not 11–15.
    g.begin_fill(0x000000, 1.0);
    g.draw_rect(10.5, 10.5, 5.0, 5.0);
    g.end_fill();
    // A 1-px line at x = 20 spans 19.5..20.5: column 19.
    g.line_style_with(LineStyle::new(1.0, 0, 1.0).with_caps(CapsStyle::None));
    g.move_to(20.0, 30.0);
    g.line_to(20.0, 40.0);
    g.clear_line_style();
    // Two triangles sharing the diagonal x + y = 81 through pixel centres: the centre of
    // (40, 40) is on the upper triangle's right/bottom edge (out) and the lower one's left
    // edge (in).
    g.begin_fill(0x000000, 1.0);
    g.move_to(30.5, 30.5);
    g.line_to(50.5, 30.5);
    g.line_to(30.5, 50.5);
    g.end_fill();
    g.begin_fill(0x0000FF, 1.0);
    g.move_to(50.5, 30.5);
    g.line_to(50.5, 50.5);
    g.line_to(30.5, 50.5);
    g.end_fill();
    for (backend, img) in renders(&st) {
        let filled: Vec<(u32, u32)> = (5..20)
            .flat_map(|y| (5..20).map(move |x| (x, y)))
            .filter(|&(x, y)| ink(&img, x, y) > 0.5)
            .collect();
        assert_eq!(filled.len(), 25, "{backend}: {filled:?}");
        assert!(filled.iter().all(|&(x, y)| (10..15).contains(&x) && (10..15).contains(&y)));
        let line: Vec<u32> = (15..25).filter(|&x| ink(&img, x, 35) > 0.5).collect();
        assert_eq!(line, vec![19], "{backend}");
        assert_eq!(rgb(&img, 40, 40), 0x0000FF, "{backend}: the left edge takes the tie");
        assert_eq!(rgb(&img, 39, 40), 0x000000, "{backend}");
        assert_eq!(rgb(&img, 40, 39), 0x000000, "{backend}");
        assert_eq!(rgb(&img, 41, 40), 0x0000FF, "{backend}");
    }
}

#[test]
fn a_tenth_of_a_pixel_scaled_80_times_is_8_pixels() {
    // line_style(0.1) is 2 twips, not a hairline.
    let mut st: Stage = Stage::new(60.0, 60.0);
    let s = shape(&mut st, 0.0, 30.0);
    let o = st.get_mut(s).unwrap();
    o.set_scale_x(80.0);
    o.set_scale_y(80.0);
    let g = o.graphics_mut();
    g.line_style_with(LineStyle::new(0.1, 0, 1.0).with_caps(CapsStyle::None));
    g.move_to(0.1, 0.0);
    g.line_to(0.6, 0.0);
    for (backend, img) in renders(&st) {
        let width: f64 = (0..60).map(|y| ink(&img, 25, y)).sum();
        assert!((width - 8.0).abs() < 0.1, "{backend}: {width}");
    }
}

#[test]
fn strokes_thinner_than_a_pixel_are_solid_one_pixel_lines() {
    // 4 px scaled 1/16: black and 1 px wide, not a grey quarter-pixel.
    let mut st: Stage = Stage::new(60.0, 40.0);
    let s = shape(&mut st, 0.0, 20.5);
    let o = st.get_mut(s).unwrap();
    o.set_scale_x(0.0625);
    o.set_scale_y(0.0625);
    let g = o.graphics_mut();
    g.line_style(4.0, 0, 1.0);
    g.move_to(160.0, 0.0);
    g.line_to(800.0, 0.0);
    for (backend, img) in renders(&st) {
        let column: Vec<u8> = (0..40).map(|y| img.get_pixel(30, y).0[0]).collect();
        assert_eq!(column[20], 0, "{backend}: {column:?}");
        assert_eq!(column.iter().filter(|&&v| v < 255).count(), 1, "{backend}: {column:?}");
    }
}

#[test]
fn a_skewed_stroke_is_widened_by_the_quadratic_mean_of_the_axis_scales() {
    // Matrix [1 0; 1 1] (a 45° skew, area kept): √((1² + √2²) / 2) = √1.5, so a 2-px line is
    // 2.45 px wide in every direction, where a skewed pen gave 2 (horizontal) and 1.41
    // (slanted) — Flash's pen stays round.
    let mut st: Stage = Stage::new(120.0, 120.0);
    let s = shape(&mut st, 0.0, 0.0);
    st.get_mut(s).unwrap().set_matrix(Matrix::new(1.0, 0.0, 1.0, 1.0, 10.0, 10.0));
    let g = graphics(&mut st, s);
    g.line_style_with(LineStyle::new(2.0, 0, 1.0).with_caps(CapsStyle::None));
    g.move_to(0.0, 20.0);
    g.line_to(60.0, 20.0);
    g.move_to(10.0, 40.0);
    g.line_to(10.0, 100.0);
    let expected = 2.0 * 1.5f64.sqrt();
    for (backend, img) in renders(&st) {
        // The horizontal line: its vertical section is its width.
        let across: f64 = (0..60).map(|y| ink(&img, 40, y)).sum();
        assert!((across - expected).abs() < 0.15, "{backend}: horizontal {across}");
        // The slanted one runs at 45°: its horizontal section is √2 × its width.
        let y = 90;
        let slanted: f64 = (40..120).map(|x| ink(&img, x, y)).sum();
        assert!((slanted / 2f64.sqrt() - expected).abs() < 0.15, "{backend}: slanted {slanted}");
    }
}

#[test]
fn pixel_hinted_odd_widths_at_whole_x_are_crisp() {
    let mut st: Stage = Stage::new(60.0, 40.0);
    let s = shape(&mut st, 0.0, 0.0);
    let g = graphics(&mut st, s);
    for (x, w) in [(20.0, 1.0), (40.0, 3.0)] {
        g.line_style_with(
            LineStyle::new(w, 0, 1.0).with_pixel_hinting(true).with_caps(CapsStyle::None),
        );
        g.move_to(x, 5.0);
        g.line_to(x, 35.0);
    }
    for (backend, img) in renders(&st) {
        let row: Vec<u8> = (0..60).map(|x| img.get_pixel(x, 20).0[0]).collect();
        let dark: Vec<usize> = (0..60).filter(|&x| row[x] < 255).collect();
        assert_eq!(dark, vec![20, 39, 40, 41], "{backend}: {row:?}");
        assert!(dark.iter().all(|&x| row[x] == 0), "{backend}: {row:?}");
    }
}

/// A 256-px-wide linear gradient over `0..256`, drawn on a 320-px-wide rect so the pad
/// regions show on both sides.
fn ramp_stage(colors: &[u32], ratios: &[f64]) -> (Stage, Gradient) {
    let mut st: Stage = Stage::new(320.0, 20.0);
    let s = shape(&mut st, 32.0, 0.0);
    let options = GradientOptions::with_matrix(Matrix::gradient_box(256.0, 20.0, 0.0, 0.0, 0.0));
    let alphas = vec![1.0; colors.len()];
    let gradient = Gradient::new(GradientType::Linear, colors, &alphas, ratios, &options).unwrap();
    let g = graphics(&mut st, s);
    g.begin_gradient_fill(GradientType::Linear, colors, &alphas, ratios, &options);
    g.draw_rect(-32.0, 0.0, 320.0, 20.0);
    g.end_fill();
    (st, gradient)
}

#[test]
fn repeated_ratios_keep_hard_bands_and_pad_with_the_first_colour_at_255() {
    let (st, _) = ramp_stage(&[0xFF0000, 0x00FF00, 0xFC4D4D, 0x00529B], &[0.0, 0.0, 255.0, 255.0]);
    for (backend, img) in renders(&st) {
        // Past the end Flash pads with 0xFC4D4D, the first stop at 255, not the last.
        assert_eq!(rgb(&img, 310, 10), 0xFC4D4D, "{backend}");
    }
    let (st, _) =
        ramp_stage(&[0x000000, 0xFFFFFF, 0x0000FF, 0xFF0000], &[0.0, 128.0, 128.0, 255.0]);
    for (backend, img) in renders(&st) {
        // A hard band at 128: near-white ends the first pair, near-blue starts the next.
        let (before, after) = (rgb(&img, 32 + 126, 10), rgb(&img, 32 + 131, 10));
        assert!([16, 8, 0].iter().all(|s| before >> s & 0xFF > 0xF0), "{backend}: {before:06x}");
        assert!(after >> 16 < 0x10 && after & 0xFF > 0xF0, "{backend}: {after:06x}");
    }
}

#[test]
fn decreasing_ratios_are_read_as_given() {
    // [0, 200, 100, 255]: from 201 on the colour comes from the pair (100 → 255), so it starts
    // two thirds of the way to red; collapsed ratios would start near blue.
    let (st, g) =
        ramp_stage(&[0x000000, 0x000000, 0x0000FF, 0xFF0000], &[0.0, 200.0, 100.0, 255.0]);
    assert_eq!(g.ramp()[201], 0xFFA60059);
    for (backend, img) in renders(&st) {
        let after = rgb(&img, 32 + 202, 10);
        assert!((0xA0..0xB0).contains(&(after >> 16)), "{backend}: {after:06x}");
        assert_eq!(rgb(&img, 32 + 150, 10), 0, "{backend}");
    }
}

/// Every interior pixel of a gradient-filled rect is one entry of the gradient's ramp: the
/// entry at its centre's position rounded to 1/255 (±1 entry: both backends compute common
/// cases in `f32`), never a blend between entries.
fn assert_pixels_are_ramp_entries(kind: GradientType, focal: f64, spread: SpreadMethod) {
    let mut st: Stage = Stage::new(120.0, 120.0);
    let s = shape(&mut st, 0.0, 0.0);
    let options = GradientOptions::with_matrix(Matrix::gradient_box(60.0, 60.0, 0.4, 20.0, 30.0))
        .with_spread(spread)
        .with_focal_point_ratio(focal);
    let colors = [0xFF0000, 0x10E040, 0x2040FF, 0xFFFF00];
    let (alphas, ratios) = ([1.0; 4], [0.0, 90.0, 160.0, 255.0]);
    let gradient = Gradient::new(kind, &colors, &alphas, &ratios, &options).unwrap();
    let ramp = gradient.ramp();
    let g = graphics(&mut st, s);
    g.begin_gradient_fill(kind, &colors, &alphas, &ratios, &options);
    g.draw_rect(0.0, 0.0, 120.0, 120.0);
    g.end_fill();
    for (backend, img) in renders(&st) {
        let slack: i64 = 1;
        for y in (2..118).step_by(3) {
            for x in (2..118).step_by(3) {
                let p = Point::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
                let t = gradient.position_at(p).unwrap();
                let at = (t * 255.0).round() as i64;
                let got = rgb(&img, x, y);
                let ok = (at - slack..=at + slack)
                    .filter(|i| (0..256).contains(i))
                    .any(|i| ramp[i as usize] & 0xFF_FFFF == got);
                assert!(ok, "{backend} {kind:?} {spread:?} focal {focal}: ({x}, {y}) {got:06x}");
            }
        }
    }
}

#[test]
fn every_gradient_mode_reads_the_256_entry_table_without_blending() {
    for spread in [SpreadMethod::Pad, SpreadMethod::Reflect, SpreadMethod::Repeat] {
        assert_pixels_are_ramp_entries(GradientType::Linear, 0.0, spread);
        assert_pixels_are_ramp_entries(GradientType::Radial, 0.0, spread);
        assert_pixels_are_ramp_entries(GradientType::Radial, -0.6, spread);
    }
}

#[test]
fn focal_ratios_past_the_clamp_draw_alike() {
    let draw = |focal: f64| {
        let mut st: Stage = Stage::new(100.0, 100.0);
        let s = shape(&mut st, 0.0, 0.0);
        let options =
            GradientOptions::with_matrix(Matrix::gradient_box(80.0, 80.0, 0.0, 10.0, 10.0))
                .with_focal_point_ratio(focal);
        let g = graphics(&mut st, s);
        g.begin_gradient_fill(
            GradientType::Radial,
            &[0xFFFFFF, 0x3060C0, 0x000000],
            &[1.0; 3],
            &[0.0, 128.0, 255.0],
            &options,
        );
        g.draw_rect(0.0, 0.0, 100.0, 100.0);
        g.end_fill();
        renders(&st)
    };
    let (a, b, c, d) = (draw(0.985), draw(0.99), draw(0.995), draw(0.9));
    for i in 0..a.len() {
        let backend = a[i].0;
        assert!(a[i].1 == b[i].1 && b[i].1 == c[i].1, "{backend}: 0.985, 0.99, 0.995 differ");
        assert!(a[i].1 != d[i].1, "{backend}: 0.9 draws like the clamp");
    }
}
