//! The book's drawing facts checked on CPU-rendered pixels (chapter 4), and the
//! renderer's documented answers to bad input.

#[path = "golden/scenes.rs"]
#[allow(dead_code)]
mod scenes;

use image::{Rgba, RgbaImage};
use kinetica::graphics::{GradientOptions, GradientType};
use kinetica::render::{CpuRenderer, RenderError};
use kinetica::{Matrix, Stage};
use scenes::{gfx, sprite};

fn render(stage: &Stage) -> RgbaImage {
    CpuRenderer::new().render(&stage.render_list()).expect("renders")
}

fn near(p: &Rgba<u8>, rgb: [u8; 3], tol: u8) -> bool {
    (0..3).all(|i| p.0[i].abs_diff(rgb[i]) <= tol)
}

#[test]
fn white_to_red_gradient_square() {
    // Chapter 4: a linear gradient, white on the left to red on the right.
    let img = render(&scenes::gradient_fill());
    assert!(near(img.get_pixel(0, 50), [255, 255, 255], 3), "{:?}", img.get_pixel(0, 50));
    assert!(near(img.get_pixel(99, 50), [255, 0, 0], 3), "{:?}", img.get_pixel(99, 50));
    assert!(near(img.get_pixel(50, 50), [255, 128, 128], 3), "{:?}", img.get_pixel(50, 50));
    assert!(near(img.get_pixel(150, 150), [255, 255, 255], 0), "background outside the square");
}

#[test]
fn gradient_box_away_from_the_shape_is_all_red() {
    // Chapter 4: a gradient box off the shape paints it all red; moved onto it, the blend shows.
    let img = render(&scenes::gradient_fill_all_red());
    for y in 100..200 {
        for x in 100..200 {
            assert_eq!(img.get_pixel(x, y).0, [255, 0, 0, 255], "({x}, {y})");
        }
    }
    let fixed = render(&scenes::gradient_fill_fixed());
    assert!(near(fixed.get_pixel(100, 150), [255, 255, 255], 3));
    assert!(near(fixed.get_pixel(199, 150), [255, 0, 0], 3));
}

#[test]
fn mismatched_gradient_arrays_draw_nothing() {
    // Chapter 4: mismatched gradient arrays draw nothing and raise no error.
    let mut st: Stage = Stage::new(100.0, 100.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.begin_gradient_fill(
        GradientType::Linear,
        &[0xFF0000, 0x00FF00, 0x0000FF],
        &[1.0, 1.0],
        &[0.0, 128.0, 255.0],
        &GradientOptions::with_matrix(Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0)),
    );
    g.draw_rect(0.0, 0.0, 100.0, 100.0);
    g.end_fill();
    assert!(render(&st).pixels().all(|p| p.0 == [255, 255, 255, 255]));
}

#[test]
fn three_stop_blend_and_vertical_gradients() {
    // Chapter 4: the middle of [white, blue, red] at [0, 128, 255] is blue.
    let img = render(&scenes::gradient_rotations());
    assert!(near(img.get_pixel(85, 160), [0, 0, 255], 4), "{:?}", img.get_pixel(85, 160));
    // Chapter 4: black fading to transparent over white.
    assert!(near(img.get_pixel(181, 160), [0, 0, 0], 4));
    assert!(near(img.get_pixel(328, 160), [255, 255, 255], 4));
    // Chapter 4: π/2 runs top (white) to bottom (red); −π/2 the other way; π right to left.
    assert!(near(img.get_pixel(125, 11), [255, 255, 255], 8));
    assert!(near(img.get_pixel(125, 78), [255, 0, 0], 8));
    assert!(near(img.get_pixel(205, 11), [255, 0, 0], 8));
    assert!(near(img.get_pixel(318, 45), [255, 255, 255], 8));
}

#[test]
fn radial_centre_is_the_first_colour() {
    // Chapter 4: centre is the first colour, the box's corner (past w/2) the last.
    let img = render(&scenes::gradient_radial_focal());
    assert!(near(img.get_pixel(60, 60), [255, 255, 0], 8), "{:?}", img.get_pixel(60, 60));
    assert!(near(img.get_pixel(11, 11), [0, 0, 128], 0));
}

#[test]
fn self_intersecting_fill_leaves_a_hole() {
    // Chapter 4: even-odd through lineTo leaves the pentagram's centre empty; non-zero fills it.
    let img = render(&scenes::fill_rules());
    assert_eq!(img.get_pixel(65, 68).0, [255, 255, 255, 255]);
    assert!(near(img.get_pixel(195, 68), [0xCC, 0x66, 0x33], 0));
    assert!(near(img.get_pixel(65, 22), [0x33, 0x66, 0xCC], 0), "a point of the star is filled");
}

#[test]
fn test_ellipse_of_chapter_two() {
    // Chapter 4: drawEllipse(100, 100, 100, 100) covers (150, 150), not (105, 105).
    let mut st: Stage = Stage::new(250.0, 250.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.begin_fill(0xFF0000, 1.0);
    g.draw_ellipse(100.0, 100.0, 100.0, 100.0);
    g.end_fill();
    let img = render(&st);
    assert_eq!(img.get_pixel(150, 150).0, [255, 0, 0, 255]);
    assert_eq!(img.get_pixel(105, 105).0, [255, 255, 255, 255]);
    assert_eq!(img.get_pixel(99, 150).0, [255, 255, 255, 255]);
}

#[test]
fn negative_image_and_nested_alpha() {
    // Chapter 4: 0x336699 becomes 0xCC9966.
    let img = render(&scenes::negative_image());
    assert_eq!(img.get_pixel(140, 110).0, [0xCC, 0x99, 0x66, 255]);
    assert_eq!(img.get_pixel(20, 110).0, [0, 255, 255, 255]);
    // Parent 0.5 × child 0.5: red at 25% over (blue at 50% over white).
    let img = render(&scenes::nested_alpha());
    let p = img.get_pixel(100, 80).0;
    let expect = [255.0 * 0.25 + 127.5 * 0.75, 127.5 * 0.75, 255.0 * 0.75];
    for i in 0..3 {
        assert!((p[i] as f64 - expect[i]).abs() <= 3.0, "{p:?} vs {expect:?}");
    }
}

#[test]
fn hairline_stays_one_pixel_at_ten_times() {
    // Chapter 4: a zero-width line is a hairline.
    let img = render(&scenes::hairline_scaled());
    // The hairline's left edge at x = 10 + 10·1 = 20: count red-ish pixels across row 100.
    let red: Vec<u32> = (0..220)
        .filter(|&x| {
            let p = img.get_pixel(x, 100).0;
            p[0] > 150 && p[1] < 150
        })
        .collect();
    assert!(!red.is_empty() && red.len() <= 4, "hairline columns {red:?}");
    // The 1-unit line scaled ×10 is about 10 px tall.
    let dark = (0..220).filter(|&y| img.get_pixel(100, y).0[0] < 100).count();
    assert!((9..=11).contains(&dark), "{dark}");
}

#[test]
fn twice_the_size_for_screenshots() {
    let st = scenes::gradient_fill();
    let img = CpuRenderer::new().render_scaled(&st.render_list(), 2.0).unwrap();
    assert_eq!(img.dimensions(), (400, 400));
    assert!(near(img.get_pixel(198, 100), [255, 0, 0], 3));
    assert!(near(img.get_pixel(1, 100), [255, 255, 255], 3));
}

#[test]
fn bad_input_is_an_error_or_nothing() {
    let st: Stage = Stage::new(100.0, 100.0);
    let mut r = CpuRenderer::new();
    // Too large: an Err above the documented limit, not an allocation.
    let mut list = st.render_list();
    list.width = 16384.0;
    list.height = 16384.0;
    let e = r.render(&list).unwrap_err();
    assert!(matches!(e, RenderError::InvalidSize { .. }));
    assert!(e.to_string().contains("8192"), "{e}");
    list.width = 0.0;
    assert!(r.render(&list).is_err());
    list.width = f64::NAN;
    assert!(r.render(&list).is_err());
    assert!(matches!(r.render_scaled(&st.render_list(), -1.0), Err(RenderError::InvalidScale(_))));
    assert!(r.render_scaled(&st.render_list(), f64::INFINITY).is_err());

    // NaN matrix, an empty path, a one-stop gradient: drawn sensibly, no panic.
    let mut st: Stage = Stage::new(60.0, 60.0);
    let a = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, a);
    g.begin_fill(0xFF0000, 1.0);
    g.draw_rect(0.0, 0.0, 10.0, 10.0);
    g.end_fill();
    st.get_mut(a).unwrap().set_matrix(Matrix::new(f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0));
    let b = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, b);
    g.begin_fill(0x00FF00, 1.0);
    g.move_to(5.0, 5.0);
    g.end_fill();
    g.begin_gradient_fill(
        GradientType::Radial,
        &[0x0000FF],
        &[1.0],
        &[0.0],
        &GradientOptions::with_matrix(Matrix::gradient_box(20.0, 20.0, 0.0, 30.0, 30.0)),
    );
    g.draw_rect(30.0, 30.0, 20.0, 20.0);
    g.end_fill();
    let c = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, c);
    g.begin_gradient_fill(
        GradientType::Linear,
        &[0xFF0000, 0x00FF00],
        &[1.0, 1.0],
        &[0.0, 255.0],
        &GradientOptions::with_matrix(Matrix::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)),
    );
    g.draw_rect(0.0, 40.0, 10.0, 10.0);
    g.end_fill();
    let img = render(&st);
    assert_eq!(
        img.get_pixel(5, 5).0,
        [255, 0, 0, 255],
        "the NaN matrix is ignored; the square stays"
    );
    assert_eq!(img.get_pixel(40, 40).0, [0, 0, 255, 255], "one stop paints its colour");
    assert_eq!(img.get_pixel(5, 45).0, [255, 255, 255, 255], "a collapsed gradient draws nothing");
}

#[test]
fn colour_transform_clamps_gradients_per_pixel() {
    // Clamping does not commute with blending: black→white under red offset +200 must give
    // red 255 from the middle on (128 + 200 clamps), not the blend of clamped stops (227).
    let mut st: Stage = Stage::new(100.0, 20.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.begin_gradient_fill(
        GradientType::Linear,
        &[0x000000, 0xFFFFFF],
        &[1.0, 1.0],
        &[0.0, 255.0],
        &GradientOptions::with_matrix(Matrix::gradient_box(100.0, 20.0, 0.0, 0.0, 0.0)),
    );
    g.draw_rect(0.0, 0.0, 100.0, 20.0);
    g.end_fill();
    let mut ct = kinetica::ColorTransform::IDENTITY;
    ct.red_offset = 200.0;
    st.get_mut(s).unwrap().set_color_transform(ct);
    let img = render(&st);
    let mid = img.get_pixel(50, 10).0;
    assert_eq!(mid[0], 255, "{mid:?}");
    assert!((mid[1] as i32 - 128).abs() <= 2, "{mid:?}");
    let left = img.get_pixel(0, 10).0;
    assert!((left[0] as i32 - 201).abs() <= 2, "{left:?}");
}

#[test]
fn one_bitmap_shown_by_many_objects_keeps_each_colour_transform() {
    // The CPU backend converts a bitmap once per draw for untinted objects; tinted ones get
    // their own copy. Three objects share one BitmapData here.
    let mut st: Stage = Stage::new(30.0, 10.0);
    let key = st
        .bitmaps_mut()
        .insert(kinetica::bitmap::BitmapData::new(10, 10, false, 0x336699).unwrap());
    let root = st.root();
    for i in 0..3 {
        let b = st.create_bitmap(kinetica::display::BitmapRef::new(key, 10, 10));
        st.add_child(root, b).unwrap();
        let o = st.get_mut(b).unwrap();
        o.set_x(10.0 * i as f64);
        if i == 1 {
            o.set_color_transform(kinetica::ColorTransform::new(
                -1.0, -1.0, -1.0, 1.0, 255.0, 255.0, 255.0, 0.0,
            ));
        }
    }
    let img = render(&st);
    assert_eq!(img.get_pixel(5, 5).0, [0x33, 0x66, 0x99, 255]);
    assert_eq!(img.get_pixel(15, 5).0, [0xCC, 0x99, 0x66, 255]);
    assert_eq!(img.get_pixel(25, 5).0, [0x33, 0x66, 0x99, 255]);
}

#[path = "common/drawing_api.rs"]
#[allow(dead_code)]
mod drawing_api;

#[test]
fn overlapping_triangles_fill_solid_and_stop_at_a_bad_index() {
    // Two triangles wound opposite ways over one square: the overlap (the top-right half)
    // stays red; the bottom-left half belongs to the triangle after the bad index, not drawn.
    let img = render(&drawing_api::triangles_overlap());
    assert_eq!(img.get_pixel(70, 30).0, [255, 0, 0, 255], "overlap filled, no hole");
    assert_eq!(img.get_pixel(30, 70).0, [255, 255, 255, 255], "nothing from the bad index on");
}

#[test]
fn uv_triangles_map_the_bitmap_affinely() {
    // uv (0,0) at the top-right corner, u running down, v running left: the bitmap's
    // red (top-left) quadrant lands top-right, green (top-right) bottom-right, blue
    // (bottom-left) top-left and yellow bottom-left.
    let img = render(&drawing_api::triangles_uv());
    let [red, green, blue, yellow] = drawing_api::QUADRANT_COLOURS;
    for ((x, y), rgb) in [((80, 40), red), ((80, 80), green), ((40, 40), blue), ((40, 80), yellow)]
    {
        let p = img.get_pixel(x, y).0;
        let want = [(rgb >> 16) as u8, (rgb >> 8) as u8, rgb as u8, 255];
        assert_eq!(p, want, "({x}, {y})");
    }
    assert_eq!(img.get_pixel(10, 10).0, [255, 255, 255, 255], "outside the square");
}

#[test]
fn uvt_triangles_are_drawn_in_perspective() {
    // Along the top edge at x = 60 the affine map would show u = 0.625 (blue); with the
    // right corner at t = 0.25, u = 0.625·0.25 / (0.375 + 0.625·0.25) ≈ 0.29: red.
    let img = render(&drawing_api::triangles_perspective());
    assert_eq!(img.get_pixel(60, 2).0, [255, 0, 0, 255]);
    // Past u = 0.5 (x above 76.8 on screen) it turns blue.
    assert_eq!(img.get_pixel(86, 2).0, [0, 0, 255, 255]);
}

#[test]
fn round_rect_complex_corners_take_their_own_radii() {
    let img = render(&drawing_api::round_rect_complex());
    let green = [0, 255, 0, 255];
    let white = [255, 255, 255, 255];
    // Top left square (radius 0): filled right up to the outline.
    assert_eq!(img.get_pixel(13, 23).0, green);
    // Top right radius 10: the tip of the box is outside the curve.
    assert_eq!(img.get_pixel(109, 20).0, white);
    assert_eq!(img.get_pixel(104, 28).0, green);
    // Bottom right radius 40 clamped to 30 (half the height): centre (80, 50).
    assert_eq!(img.get_pixel(104, 74).0, white);
    assert_eq!(img.get_pixel(95, 65).0, green);
    // Bottom left radius 20, centre (30, 60).
    assert_eq!(img.get_pixel(14, 76).0, white);
    assert_eq!(img.get_pixel(20, 70).0, green);
    // The blue outline runs along the straight top edge.
    assert_eq!(img.get_pixel(60, 20).0, [0, 0, 255, 255]);
}

#[test]
fn line_bitmap_style_paints_the_stroke_with_the_bitmap() {
    // The bitmap ×8 covers 0..32 on both axes and clamps past its edge: the line at y = 12
    // shows the top row (red, then green from x = 16), the one at y = 26 the bottom row.
    let img = render(&drawing_api::line_bitmap_style());
    assert_eq!(img.get_pixel(8, 12).0, [255, 0, 0, 255]);
    assert_eq!(img.get_pixel(24, 12).0, [0, 255, 0, 255]);
    assert_eq!(img.get_pixel(60, 12).0, [0, 255, 0, 255], "clamped: the edge column");
    assert_eq!(img.get_pixel(8, 26).0, [0, 0, 255, 255]);
    assert_eq!(img.get_pixel(24, 26).0, [255, 255, 0, 255]);
    assert_eq!(img.get_pixel(50, 50).0, [255, 255, 255, 255], "outside the lines");
}

#[test]
fn read_graphics_data_round_trips_to_the_same_pixels() {
    let drawn = render(&drawing_api::graphics_data(false));
    let again = render(&drawing_api::graphics_data(true));
    assert!(drawn.pixels().any(|p| p.0 != [255, 255, 255, 255]), "something is drawn");
    let differing = drawn.pixels().zip(again.pixels()).filter(|(a, b)| a != b).count();
    assert_eq!(differing, 0, "read → draw gives the same pixels");
}
