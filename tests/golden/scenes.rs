//! The golden scenes: each builds a stage that shows one drawing feature (or several
//! combined); `tests/golden/README.md` says what each must show.

use kinetica::bitmap::{BitmapData, PerlinOptions};
use kinetica::filters::{
    BevelFilter, BitmapFilter, BitmapFilterType, BlurFilter, ColorMatrixFilter, ConvolutionFilter,
    DisplacementMapFilter, DisplacementMapMode, DropShadowFilter, FilterStop, GlowFilter,
    GradientBevelFilter, GradientGlowFilter, channel, stops_from_arrays,
};
use kinetica::graphics::{
    CapsStyle, FillRule, GradientOptions, GradientType, GraphicsPathCommand, InterpolationMethod,
    JointStyle, LineScaleMode, LineStyle, SpreadMethod,
};
use kinetica::stage::StageQuality;
use kinetica::text::{AutoSize, TextAlign, TextField, TextFormat};
use kinetica::{ColorTransform, Graphics, Matrix, ObjectId, Point, Stage};
use kinetica_test_support::Tolerance;
use std::sync::Arc;

/// One golden scene.
pub struct Scene {
    /// File stem of the expected PNG.
    pub name: &'static str,
    /// Builds the stage.
    pub build: fn() -> Stage,
    /// How closely the render must match.
    pub tolerance: Tolerance,
}

/// Every scene, in README order.
pub const SCENES: &[Scene] = &[
    Scene { name: "gradient_fill", build: gradient_fill, tolerance: Tolerance::new(1, 0) },
    Scene {
        name: "gradient_fill_all_red",
        build: gradient_fill_all_red,
        tolerance: Tolerance::new(1, 0),
    },
    Scene {
        name: "gradient_fill_fixed",
        build: gradient_fill_fixed,
        tolerance: Tolerance::new(1, 0),
    },
    Scene {
        name: "gradient_rotations",
        build: gradient_rotations,
        tolerance: Tolerance::new(1, 0),
    },
    Scene {
        name: "gradient_radial_focal",
        build: gradient_radial_focal,
        tolerance: Tolerance::new(1, 0),
    },
    Scene {
        name: "gradient_spread_interpolation",
        build: gradient_spread,
        tolerance: Tolerance::new(1, 0),
    },
    Scene {
        name: "curve_through_point",
        build: curve_through_point,
        tolerance: Tolerance::new(1, 0),
    },
    Scene { name: "multi_curves", build: multi_curves, tolerance: Tolerance::new(1, 0) },
    Scene { name: "fill_rules", build: fill_rules, tolerance: Tolerance::new(1, 0) },
    Scene {
        name: "strokes_caps_joints",
        build: strokes_caps_joints,
        tolerance: Tolerance::new(1, 0),
    },
    Scene {
        name: "stroke_scale_modes",
        build: stroke_scale_modes,
        tolerance: Tolerance::new(1, 0),
    },
    Scene { name: "hairline_scaled_10x", build: hairline_scaled, tolerance: Tolerance::new(1, 0) },
    Scene { name: "gradient_stroke", build: gradient_stroke, tolerance: Tolerance::new(1, 0) },
    Scene { name: "transforms", build: transforms, tolerance: Tolerance::new(1, 0) },
    Scene { name: "negative_image", build: negative_image, tolerance: Tolerance::new(1, 0) },
    Scene { name: "nested_alpha", build: nested_alpha, tolerance: Tolerance::new(1, 0) },
    Scene { name: "bitmaps", build: bitmaps, tolerance: Tolerance::new(1, 0) },
    Scene { name: "low_quality", build: low_quality, tolerance: Tolerance::new(0, 0) },
    Scene { name: "combined", build: combined, tolerance: Tolerance::new(1, 0) },
    Scene { name: "filter_blur", build: filter_blur, tolerance: Tolerance::new(1, 0) },
    Scene {
        name: "filter_drop_shadow",
        build: filter_drop_shadow,
        tolerance: Tolerance::new(1, 0),
    },
    Scene { name: "filter_glow", build: filter_glow, tolerance: Tolerance::new(1, 0) },
    Scene { name: "filter_bevel", build: filter_bevel, tolerance: Tolerance::new(1, 0) },
    Scene {
        name: "filter_gradient_glow",
        build: filter_gradient_glow,
        tolerance: Tolerance::new(1, 0),
    },
    Scene {
        name: "filter_gradient_bevel",
        build: filter_gradient_bevel,
        tolerance: Tolerance::new(1, 0),
    },
    Scene {
        name: "filter_color_matrix",
        build: filter_color_matrix,
        tolerance: Tolerance::new(1, 0),
    },
    Scene {
        name: "filter_convolution",
        build: filter_convolution,
        tolerance: Tolerance::new(1, 0),
    },
    Scene {
        name: "filter_displacement_map",
        build: filter_displacement_map,
        tolerance: Tolerance::new(1, 0),
    },
    Scene { name: "filter_unscaled", build: filter_unscaled, tolerance: Tolerance::new(1, 0) },
    Scene { name: "filter_containers", build: filter_containers, tolerance: Tolerance::new(1, 0) },
    Scene { name: "bitmap_data_ops", build: bitmap_data_ops, tolerance: Tolerance::new(1, 0) },
    Scene { name: "text_fields", build: text_fields, tolerance: Tolerance::new(1, 0) },
    Scene { name: "text_transformed", build: text_transformed, tolerance: Tolerance::new(1, 0) },
];

/// A new sprite at (x, y) on the stage's root.
pub fn sprite(stage: &mut Stage, x: f64, y: f64) -> ObjectId {
    sprite_in(stage, stage.root(), x, y)
}

/// A new sprite at (x, y) inside `parent`.
pub fn sprite_in(stage: &mut Stage, parent: ObjectId, x: f64, y: f64) -> ObjectId {
    let s = stage.create_sprite();
    stage.add_child(parent, s).expect("parent is a live container");
    stage.get_mut(s).expect("just made").set_position(x, y);
    s
}

/// The drawing API of `id`.
pub fn gfx(stage: &mut Stage, id: ObjectId) -> &mut Graphics {
    stage.get_mut(id).expect("live object").graphics_mut()
}

fn stage(w: f64, h: f64) -> Stage {
    Stage::new(w, h)
}

fn white_red(g: &mut Graphics, m: Matrix) {
    g.begin_gradient_fill(
        GradientType::Linear,
        &[0xFFFFFFFF, 0xFF0000],
        &[1.0, 1.0],
        &[0.0, 255.0],
        &GradientOptions::with_matrix(m),
    );
}

/// The book's GradientFill: a 100×100 white-to-red square at the origin.
pub fn gradient_fill() -> Stage {
    let mut st = stage(200.0, 200.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    white_red(g, Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0));
    g.draw_rect(0.0, 0.0, 100.0, 100.0);
    g.end_fill();
    st
}

/// GradientFill2's mistake: the square at (100, 100) but the box at the origin — all red.
pub fn gradient_fill_all_red() -> Stage {
    let mut st = stage(250.0, 250.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    white_red(g, Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0));
    g.draw_rect(100.0, 100.0, 100.0, 100.0);
    g.end_fill();
    st
}

/// GradientFill2 fixed: the box moved to the square's corner.
pub fn gradient_fill_fixed() -> Stage {
    let mut st = stage(250.0, 250.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    white_red(g, Matrix::gradient_box(100.0, 100.0, 0.0, 100.0, 100.0));
    g.draw_rect(100.0, 100.0, 100.0, 100.0);
    g.end_fill();
    st
}

/// Linear gradients at 45°, 90°, −90° and 180°, and a three-colour blend with alphas.
pub fn gradient_rotations() -> Stage {
    let mut st = stage(340.0, 230.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    let angles = [
        std::f64::consts::FRAC_PI_4,
        std::f64::consts::FRAC_PI_2,
        -std::f64::consts::FRAC_PI_2,
        std::f64::consts::PI,
    ];
    for (i, r) in angles.into_iter().enumerate() {
        let x = 10.0 + i as f64 * 80.0;
        white_red(g, Matrix::gradient_box(70.0, 70.0, r, x, 10.0));
        g.draw_rect(x, 10.0, 70.0, 70.0);
        g.end_fill();
    }
    g.begin_gradient_fill(
        GradientType::Linear,
        &[0xFFFFFF, 0x0000FF, 0xFF0000],
        &[1.0, 1.0, 1.0],
        &[0.0, 128.0, 255.0],
        &GradientOptions::with_matrix(Matrix::gradient_box(150.0, 100.0, 0.0, 10.0, 110.0)),
    );
    g.draw_rect(10.0, 110.0, 150.0, 100.0);
    g.end_fill();
    g.begin_gradient_fill(
        GradientType::Linear,
        &[0x000000, 0x000000],
        &[1.0, 0.0],
        &[0.0, 255.0],
        &GradientOptions::with_matrix(Matrix::gradient_box(150.0, 100.0, 0.0, 180.0, 110.0)),
    );
    g.draw_rect(180.0, 110.0, 150.0, 100.0);
    g.end_fill();
    st
}

/// Radial gradients: plain, a focal point at 0.75, and an oval box.
pub fn gradient_radial_focal() -> Stage {
    let mut st = stage(330.0, 120.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    for (i, (focal, w)) in [(0.0, 100.0), (0.75, 100.0), (0.0, 100.0)].into_iter().enumerate() {
        let x = 10.0 + i as f64 * 110.0;
        let h = if i == 2 { 50.0 } else { w };
        let mut o = GradientOptions::with_matrix(Matrix::gradient_box(w, h, 0.0, x, 10.0));
        o.focal_point_ratio = focal;
        g.begin_gradient_fill(
            GradientType::Radial,
            &[0xFFFF00, 0x008000, 0x000080],
            &[1.0, 1.0, 1.0],
            &[0.0, 128.0, 255.0],
            &o,
        );
        g.draw_rect(x, 10.0, 100.0, 100.0);
        g.end_fill();
    }
    st
}

/// Pad, reflect and repeat on a narrow box, then rgb against linear-rgb blending.
pub fn gradient_spread() -> Stage {
    let mut st = stage(320.0, 150.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    for (i, spread) in
        [SpreadMethod::Pad, SpreadMethod::Reflect, SpreadMethod::Repeat].into_iter().enumerate()
    {
        let y = 10.0 + i as f64 * 30.0;
        let mut o = GradientOptions::with_matrix(Matrix::gradient_box(60.0, 20.0, 0.0, 40.0, y));
        o.spread = spread;
        g.begin_gradient_fill(
            GradientType::Linear,
            &[0x0000FF, 0xFFFF00],
            &[1.0, 1.0],
            &[0.0, 255.0],
            &o,
        );
        g.draw_rect(10.0, y, 300.0, 20.0);
        g.end_fill();
    }
    for (i, interpolation) in
        [InterpolationMethod::Rgb, InterpolationMethod::LinearRgb].into_iter().enumerate()
    {
        let y = 100.0 + i as f64 * 22.0;
        let mut o = GradientOptions::with_matrix(Matrix::gradient_box(300.0, 20.0, 0.0, 10.0, y));
        o.interpolation = interpolation;
        g.begin_gradient_fill(
            GradientType::Linear,
            &[0xFF0000, 0x00FF00],
            &[1.0, 1.0],
            &[0.0, 255.0],
            &o,
        );
        g.draw_rect(10.0, y, 300.0, 20.0);
        g.end_fill();
    }
    st
}

/// The book's curve through a point: the curve passes through the red dot.
pub fn curve_through_point() -> Stage {
    let mut st = stage(400.0, 250.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.line_style(1.0, 0, 1.0);
    g.move_to(100.0, 200.0);
    g.curve_through(200.0, 100.0, 300.0, 200.0);
    g.line_style(0.0, 0xFF0000, 1.0);
    g.begin_fill(0xFF0000, 1.0);
    g.draw_circle(200.0, 100.0, 3.0);
    g.end_fill();
    st
}

fn nine_points() -> Vec<Point> {
    [
        (20.0, 150.0),
        (60.0, 30.0),
        (110.0, 160.0),
        (150.0, 60.0),
        (190.0, 140.0),
        (230.0, 20.0),
        (270.0, 170.0),
        (320.0, 70.0),
        (360.0, 150.0),
    ]
    .into_iter()
    .map(Point::from)
    .collect()
}

/// MultiCurves 1–3 on the same nine points: naive (spiky), smooth, closed and filled.
pub fn multi_curves() -> Stage {
    let mut st = stage(380.0, 560.0);
    let pts = nine_points();
    for (row, kind) in [0, 1, 2].into_iter().enumerate() {
        let s = sprite(&mut st, 0.0, row as f64 * 185.0);
        let g = gfx(&mut st, s);
        g.line_style(2.0, [0x000000, 0x0000CC, 0x006600][row], 1.0);
        match kind {
            0 => g.multi_curve_naive(&pts),
            1 => g.multi_curve_smooth(&pts),
            _ => {
                g.begin_fill(0x99CC99, 1.0);
                g.multi_curve_closed(&pts);
                g.end_fill();
            }
        }
        g.line_style(0.0, 0xFF0000, 1.0);
        for p in &pts {
            g.draw_circle(p.x, p.y, 2.0);
        }
    }
    st
}

fn star(cx: f64, cy: f64, r: f64) -> Vec<f64> {
    (0..5)
        .flat_map(|i| {
            let a = -std::f64::consts::FRAC_PI_2 + i as f64 * 4.0 * std::f64::consts::PI / 5.0;
            [cx + r * a.cos(), cy + r * a.sin()]
        })
        .collect()
}

/// A pentagram through lineTo (even-odd: hollow centre) and through draw_path with
/// non-zero winding (solid).
pub fn fill_rules() -> Stage {
    let mut st = stage(260.0, 130.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    let pts = star(65.0, 68.0, 55.0);
    g.begin_fill(0x3366CC, 1.0);
    g.move_to(pts[0], pts[1]);
    for p in pts[2..].chunks(2).chain(std::iter::once(&pts[0..2])) {
        g.line_to(p[0], p[1]);
    }
    g.end_fill();
    let pts = star(195.0, 68.0, 55.0);
    let mut cmds = vec![GraphicsPathCommand::MoveTo];
    cmds.extend([GraphicsPathCommand::LineTo; 5]);
    let mut data = pts.clone();
    data.extend_from_slice(&pts[0..2]);
    g.begin_fill(0xCC6633, 1.0);
    g.draw_path(&cmds, &data, FillRule::NonZero);
    g.end_fill();
    st
}

/// Thick open polylines with each cap and each joint, and a low miter limit.
pub fn strokes_caps_joints() -> Stage {
    let mut st = stage(330.0, 200.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    let styles = [
        (CapsStyle::Round, JointStyle::Round, 3.0),
        (CapsStyle::None, JointStyle::Bevel, 3.0),
        (CapsStyle::Square, JointStyle::Miter, 3.0),
        (CapsStyle::None, JointStyle::Miter, 1.0),
    ];
    for (i, (caps, joints, miter)) in styles.into_iter().enumerate() {
        let x = 25.0 + i as f64 * 78.0;
        g.line_style_with(
            LineStyle::new(14.0, 0x336699, 1.0)
                .with_caps(caps)
                .with_joints(joints)
                .with_miter_limit(miter),
        );
        g.move_to(x, 170.0);
        g.line_to(x + 20.0, 30.0);
        g.line_to(x + 45.0, 170.0);
        g.line_style(0.0, 0xFF0000, 1.0);
        g.move_to(x, 170.0);
        g.line_to(x + 20.0, 30.0);
        g.line_to(x + 45.0, 170.0);
    }
    st
}

/// The same 4-px square outline in sprites scaled ×3 horizontally, for each scale mode:
/// normal, none, vertical, horizontal.
pub fn stroke_scale_modes() -> Stage {
    let mut st = stage(300.0, 260.0);
    let modes = [
        LineScaleMode::Normal,
        LineScaleMode::None,
        LineScaleMode::Vertical,
        LineScaleMode::Horizontal,
    ];
    for (i, mode) in modes.into_iter().enumerate() {
        let s = sprite(&mut st, 30.0, 20.0 + i as f64 * 60.0);
        st.get_mut(s).unwrap().set_scale_x(3.0);
        let g = gfx(&mut st, s);
        g.line_style_with(LineStyle::new(4.0, 0x000000, 1.0).with_scale_mode(mode));
        g.draw_rect(0.0, 0.0, 80.0, 40.0);
    }
    st
}

/// A hairline (lineStyle(0)) inside a sprite scaled ×10 stays 1 px wide, beside a 1-px line
/// in the same sprite that becomes 10 px.
pub fn hairline_scaled() -> Stage {
    let mut st = stage(220.0, 220.0);
    let s = sprite(&mut st, 10.0, 10.0);
    {
        let o = st.get_mut(s).unwrap();
        o.set_scale_x(10.0);
        o.set_scale_y(10.0);
    }
    let g = gfx(&mut st, s);
    g.line_style(0.0, 0xCC0000, 1.0);
    g.draw_rect(1.0, 1.0, 18.0, 18.0);
    g.line_style(1.0, 0x000000, 1.0);
    g.move_to(5.0, 10.0);
    g.line_to(15.0, 10.0);
    st
}

/// A thick curve stroked with a linear gradient (line_gradient_style), round caps.
pub fn gradient_stroke() -> Stage {
    let mut st = stage(300.0, 150.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.line_style(16.0, 0, 1.0);
    g.line_gradient_style(
        GradientType::Linear,
        &[0xFF0000, 0x00CC00, 0x0000FF],
        &[1.0, 1.0, 1.0],
        &[0.0, 128.0, 255.0],
        &GradientOptions::with_matrix(Matrix::gradient_box(240.0, 100.0, 0.0, 30.0, 20.0)),
    );
    g.move_to(30.0, 120.0);
    g.curve_to(150.0, -40.0, 270.0, 120.0);
    st
}

/// Rotation, non-uniform scale and skew on filled shapes with outlines.
pub fn transforms() -> Stage {
    let mut st = stage(330.0, 130.0);
    let draw = |g: &mut Graphics| {
        g.line_style(2.0, 0x000000, 1.0);
        g.begin_fill(0xFFCC00, 1.0);
        g.draw_rect(-30.0, -20.0, 60.0, 40.0);
        g.end_fill();
    };
    let a = sprite(&mut st, 60.0, 65.0);
    st.get_mut(a).unwrap().set_rotation(30.0);
    draw(gfx(&mut st, a));
    let b = sprite(&mut st, 165.0, 65.0);
    st.get_mut(b).unwrap().set_scale_x(1.5);
    st.get_mut(b).unwrap().set_scale_y(0.6);
    st.get_mut(b).unwrap().set_rotation(-20.0);
    draw(gfx(&mut st, b));
    let c = sprite(&mut st, 270.0, 65.0);
    st.get_mut(c).unwrap().set_matrix(Matrix::new(1.0, 0.3, 0.5, 1.0, 270.0, 65.0));
    draw(gfx(&mut st, c));
    st
}

fn colour_bars(g: &mut Graphics, w: f64) {
    for (i, c) in
        [0xFF0000, 0x00FF00, 0x0000FF, 0x336699, 0xFFFFFF, 0x000000].into_iter().enumerate()
    {
        g.begin_fill(c, 1.0);
        g.draw_rect(i as f64 * w, 0.0, w, 60.0);
        g.end_fill();
    }
}

/// The same colour bars plain and through the negative-image ColorTransform.
pub fn negative_image() -> Stage {
    let mut st = stage(260.0, 150.0);
    st.set_background_color(0x808080);
    let a = sprite(&mut st, 10.0, 10.0);
    colour_bars(gfx(&mut st, a), 40.0);
    let b = sprite(&mut st, 10.0, 80.0);
    colour_bars(gfx(&mut st, b), 40.0);
    st.get_mut(b)
        .unwrap()
        .set_color_transform(ColorTransform::new(-1.0, -1.0, -1.0, 1.0, 255.0, 255.0, 255.0, 0.0));
    st
}

/// A half-transparent parent with a half-transparent child: the child shows at 25%.
pub fn nested_alpha() -> Stage {
    let mut st = stage(200.0, 140.0);
    let p = sprite(&mut st, 20.0, 20.0);
    st.get_mut(p).unwrap().set_alpha(0.5);
    let g = gfx(&mut st, p);
    g.begin_fill(0x0000FF, 1.0);
    g.draw_rect(0.0, 0.0, 100.0, 100.0);
    g.end_fill();
    let c = sprite_in(&mut st, p, 50.0, 30.0);
    st.get_mut(c).unwrap().set_alpha(0.5);
    let g = gfx(&mut st, c);
    g.begin_fill(0xFF0000, 1.0);
    g.draw_rect(0.0, 0.0, 100.0, 80.0);
    g.end_fill();
    st
}

fn checker() -> BitmapData {
    let pixels =
        (0..64).map(|i| if (i % 8 < 4) ^ (i / 8 < 4) { 0xFFCC3333 } else { 0x80FFFFFF }).collect();
    BitmapData::from_argb(8, 8, true, pixels).expect("8×8 is valid")
}

/// A Bitmap object scaled ×8 and rotated, and a circle with a repeating bitmap fill.
pub fn bitmaps() -> Stage {
    let mut st = stage(260.0, 140.0);
    let bmp = st.create_bitmap_from(checker());
    let root = st.root();
    st.add_child(root, bmp).unwrap();
    st.get_mut(bmp).unwrap().set_position(20.0, 40.0);
    st.get_mut(bmp).unwrap().set_scale_x(8.0);
    st.get_mut(bmp).unwrap().set_scale_y(8.0);
    st.get_mut(bmp).unwrap().set_rotation(-15.0);
    let key = st.bitmaps_mut().insert(checker());
    let s = sprite(&mut st, 190.0, 70.0);
    let g = gfx(&mut st, s);
    g.begin_bitmap_fill(key, Some(Matrix::scaling(2.0, 2.0)), true, false);
    g.draw_circle(0.0, 0.0, 55.0);
    g.end_fill();
    st
}

/// StageQuality::Low: a circle and a diagonal line without anti-aliasing.
pub fn low_quality() -> Stage {
    let mut st = stage(120.0, 120.0);
    st.set_quality(StageQuality::Low);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.begin_fill(0x009900, 1.0);
    g.draw_circle(60.0, 60.0, 45.0);
    g.end_fill();
    g.line_style(3.0, 0x000000, 1.0);
    g.move_to(10.0, 110.0);
    g.line_to(110.0, 10.0);
    st
}

/// Several features at once: a rotated container with a gradient ellipse, a round rect,
/// a stroked cubic, a tinted child and an alpha child over the test ellipse of chapter 2.
pub fn combined() -> Stage {
    let mut st = stage(300.0, 240.0);
    let base = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, base);
    g.begin_fill(0xFF0000, 1.0);
    g.draw_ellipse(100.0, 100.0, 100.0, 100.0);
    g.end_fill();
    let c = sprite(&mut st, 150.0, 120.0);
    st.get_mut(c).unwrap().set_rotation(20.0);
    let g = gfx(&mut st, c);
    let mut o = GradientOptions::with_matrix(Matrix::gradient_box(160.0, 80.0, 0.0, -80.0, -40.0));
    o.spread = SpreadMethod::Reflect;
    g.begin_gradient_fill(
        GradientType::Radial,
        &[0xFFFFFF, 0x3399FF],
        &[0.9, 0.6],
        &[0.0, 200.0],
        &o,
    );
    g.draw_ellipse(-80.0, -40.0, 160.0, 80.0);
    g.end_fill();
    g.line_style(3.0, 0x333333, 1.0);
    g.draw_round_rect(-60.0, -25.0, 120.0, 50.0, 20.0, None);
    g.line_style(5.0, 0xAA00AA, 0.8);
    g.move_to(-100.0, 60.0);
    g.cubic_curve_to(-50.0, -120.0, 50.0, 160.0, 100.0, -60.0);
    let t = sprite_in(&mut st, c, 60.0, 30.0);
    let mut tint = ColorTransform::IDENTITY;
    tint.set_color(0x00AA00);
    st.get_mut(t).unwrap().set_color_transform(tint);
    let g = gfx(&mut st, t);
    g.begin_fill(0x000000, 1.0);
    g.draw_circle(0.0, 0.0, 20.0);
    g.end_fill();
    st
}

/// A row of `n` sprites 100 px apart, each with a drawing from `draw` and the filters `fs[i]`.
fn filter_row(w: f64, h: f64, fs: Vec<Vec<BitmapFilter>>, draw: fn(&mut Graphics)) -> Stage {
    let mut st = stage(w, h);
    for (i, list) in fs.into_iter().enumerate() {
        let s = sprite(&mut st, 60.0 + 100.0 * i as f64, h / 2.0);
        draw(gfx(&mut st, s));
        st.get_mut(s).unwrap().set_filters(list);
    }
    st
}

fn orange_ball(g: &mut Graphics) {
    g.begin_fill(0xFF9900, 1.0);
    g.draw_circle(0.0, 0.0, 30.0);
    g.end_fill();
}

fn blue_square(g: &mut Graphics) {
    g.begin_fill(0x3366CC, 1.0);
    g.draw_rect(-30.0, -30.0, 60.0, 60.0);
    g.end_fill();
}

/// BlurFilter: default (4, 4, 1), the book's (5, 5, 3) and a horizontal streak (20, 0, 2).
pub fn filter_blur() -> Stage {
    filter_row(
        320.0,
        100.0,
        vec![
            vec![BitmapFilter::Blur(BlurFilter::default())],
            vec![BitmapFilter::Blur(BlurFilter::new(5.0, 5.0, 3))],
            vec![BitmapFilter::Blur(BlurFilter::new(20.0, 0.0, 2))],
        ],
        orange_ball,
    )
}

/// DropShadowFilter: default; the book's (0, 0, black, 1, 20, 20, 0.3); inner; knockout;
/// hide_object.
pub fn filter_drop_shadow() -> Stage {
    let d = DropShadowFilter::default;
    filter_row(
        520.0,
        110.0,
        vec![
            vec![BitmapFilter::DropShadow(d())],
            vec![BitmapFilter::DropShadow(DropShadowFilter {
                distance: 0.0,
                angle: 0.0,
                blur_x: 20.0,
                blur_y: 20.0,
                strength: 0.3,
                ..d()
            })],
            vec![BitmapFilter::DropShadow(DropShadowFilter { inner: true, distance: 6.0, ..d() })],
            vec![BitmapFilter::DropShadow(DropShadowFilter {
                knockout: true,
                distance: 8.0,
                ..d()
            })],
            vec![BitmapFilter::DropShadow(DropShadowFilter {
                hide_object: true,
                distance: 8.0,
                color: 0x660066,
                ..d()
            })],
        ],
        blue_square,
    )
}

/// GlowFilter: default red outer glow; inner green glow; knocked-out yellow glow.
pub fn filter_glow() -> Stage {
    let g = GlowFilter::default;
    filter_row(
        320.0,
        110.0,
        vec![
            vec![BitmapFilter::Glow(g())],
            vec![BitmapFilter::Glow(GlowFilter {
                inner: true,
                color: 0x00CC00,
                blur_x: 12.0,
                blur_y: 12.0,
                ..g()
            })],
            vec![BitmapFilter::Glow(GlowFilter {
                knockout: true,
                color: 0xFFCC00,
                blur_x: 10.0,
                blur_y: 10.0,
                ..g()
            })],
        ],
        blue_square,
    )
}

/// BevelFilter on grey: default inner bevel (blur 8); outer; full with knockout.
pub fn filter_bevel() -> Stage {
    let b = BevelFilter::default;
    grey(filter_row(
        320.0,
        110.0,
        vec![
            vec![BitmapFilter::Bevel(BevelFilter { blur_x: 8.0, blur_y: 8.0, ..b() })],
            vec![BitmapFilter::Bevel(BevelFilter {
                kind: BitmapFilterType::Outer,
                blur_x: 8.0,
                blur_y: 8.0,
                ..b()
            })],
            vec![BitmapFilter::Bevel(BevelFilter {
                kind: BitmapFilterType::Full,
                knockout: true,
                distance: 5.0,
                blur_x: 6.0,
                blur_y: 6.0,
                ..b()
            })],
        ],
        orange_ball,
    ))
}

/// On a mid-grey background, so white highlights show.
fn grey(mut st: Stage) -> Stage {
    st.set_background_color(0x999999);
    st
}

fn fire_stops() -> Vec<FilterStop> {
    stops_from_arrays(&[0xFF0000, 0xFF6600, 0xFFFF00], &[0.0, 0.8, 1.0], &[0.0, 128.0, 255.0])
}

/// GradientGlowFilter: an outer fire glow (transparent red edge to yellow core); the same,
/// full; an inner one.
pub fn filter_gradient_glow() -> Stage {
    let g = || GradientGlowFilter {
        stops: fire_stops(),
        distance: 0.0,
        blur_x: 16.0,
        blur_y: 16.0,
        strength: 1.5,
        quality: 2,
        ..GradientGlowFilter::default()
    };
    filter_row(
        320.0,
        120.0,
        vec![
            vec![BitmapFilter::GradientGlow(GradientGlowFilter {
                kind: BitmapFilterType::Outer,
                ..g()
            })],
            vec![BitmapFilter::GradientGlow(GradientGlowFilter {
                kind: BitmapFilterType::Full,
                ..g()
            })],
            vec![BitmapFilter::GradientGlow(g())],
        ],
        blue_square,
    )
}

/// GradientBevelFilter on grey: black shadow side, clear face (ratio 128), white highlight; inner,
/// outer and full.
pub fn filter_gradient_bevel() -> Stage {
    let stops = || {
        stops_from_arrays(&[0x000000, 0x888888, 0xFFFFFF], &[1.0, 0.0, 1.0], &[0.0, 128.0, 255.0])
    };
    let g = |kind| GradientBevelFilter {
        stops: stops(),
        blur_x: 8.0,
        blur_y: 8.0,
        kind,
        ..GradientBevelFilter::default()
    };
    grey(filter_row(
        320.0,
        110.0,
        vec![
            vec![BitmapFilter::GradientBevel(g(BitmapFilterType::Inner))],
            vec![BitmapFilter::GradientBevel(g(BitmapFilterType::Outer))],
            vec![BitmapFilter::GradientBevel(g(BitmapFilterType::Full))],
        ],
        orange_ball,
    ))
}

fn bars(g: &mut Graphics) {
    for (i, c) in [0xFF0000, 0x00FF00, 0x0000FF, 0x336699].iter().enumerate() {
        g.begin_fill(*c, 1.0);
        g.draw_rect(-40.0 + 20.0 * i as f64, -30.0, 20.0, 60.0);
        g.end_fill();
    }
}

/// ColorMatrixFilter: identity; luminance greyscale; the negative (chapter 4's 0x336699 →
/// 0xCC9966 as the last bar).
pub fn filter_color_matrix() -> Stage {
    let (r, g, b) = (0.299, 0.587, 0.114);
    let grey = [r, g, b, 0.0, 0.0, r, g, b, 0.0, 0.0, r, g, b, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];
    let neg = [
        -1.0, 0.0, 0.0, 0.0, 255.0, 0.0, -1.0, 0.0, 0.0, 255.0, 0.0, 0.0, -1.0, 0.0, 255.0, 0.0,
        0.0, 0.0, 1.0, 0.0,
    ];
    filter_row(
        320.0,
        100.0,
        vec![
            vec![ColorMatrixFilter::default().into()],
            vec![ColorMatrixFilter::new(grey).into()],
            vec![ColorMatrixFilter::new(neg).into()],
        ],
        bars,
    )
}

fn rings(g: &mut Graphics) {
    g.begin_fill(0x222222, 1.0);
    g.draw_rect(-40.0, -40.0, 80.0, 80.0);
    g.end_fill();
    g.begin_fill(0xFFCC00, 1.0);
    g.draw_circle(0.0, 0.0, 30.0);
    g.draw_circle(0.0, 0.0, 15.0);
    g.end_fill();
}

/// ConvolutionFilter: a 3×3 box blur (divisor 9); edge detection; emboss with bias 128.
pub fn filter_convolution() -> Stage {
    let k = |m: Vec<f64>, divisor: f64, bias: f64| {
        BitmapFilter::Convolution(ConvolutionFilter {
            divisor,
            bias,
            ..ConvolutionFilter::new(3, 3, m)
        })
    };
    filter_row(
        320.0,
        110.0,
        vec![
            vec![k(vec![1.0; 9], 9.0, 0.0)],
            vec![k(vec![-1.0, -1.0, -1.0, -1.0, 8.0, -1.0, -1.0, -1.0, -1.0], 1.0, 0.0)],
            vec![k(vec![-2.0, -1.0, 0.0, -1.0, 1.0, 1.0, 0.0, 1.0, 2.0], 1.0, 128.0)],
        ],
        rings,
    )
}

fn stripes(g: &mut Graphics) {
    for i in 0..8 {
        g.begin_fill(if i % 2 == 0 { 0x3366CC } else { 0xFFFFFF }, 1.0);
        g.draw_rect(-40.0 + 10.0 * i as f64, -40.0, 10.0, 80.0);
        g.end_fill();
    }
}

/// DisplacementMapFilter: vertical stripes bent by a horizontal red-channel sine map
/// (scale 20, wrap); by Perlin noise in red and green (scale 16, clamp); and with colour
/// mode filling what moves in from outside with translucent red.
pub fn filter_displacement_map() -> Stage {
    let mut wave = BitmapData::new(80, 80, false, 0).expect("valid");
    for y in 0..80 {
        let v = (128.0 + 127.0 * (y as f64 / 80.0 * std::f64::consts::TAU).sin()) as u32;
        wave.fill_rect(kinetica::Rectangle::new(0.0, y as f64, 80.0, 1.0), v << 16);
    }
    let mut noise = BitmapData::new(80, 80, false, 0).expect("valid");
    noise.perlin_noise(
        &PerlinOptions::new(30.0, 30.0, 2)
            .with_seed(5)
            .with_channels(channel::RED | channel::GREEN),
    );
    let at = Point::new(-40.0, -40.0);
    let m = |map: &BitmapData, sx, sy, mode| {
        BitmapFilter::DisplacementMap(DisplacementMapFilter {
            map_bitmap: Some(Arc::new(map.clone())),
            map_point: at,
            component_x: channel::RED,
            component_y: channel::GREEN,
            scale_x: sx,
            scale_y: sy,
            mode,
            color: 0xFF0000,
            alpha: 0.5,
        })
    };
    filter_row(
        320.0,
        100.0,
        vec![
            vec![m(&wave, 20.0, 0.0, DisplacementMapMode::Wrap)],
            vec![m(&noise, 16.0, 16.0, DisplacementMapMode::Clamp)],
            vec![m(&wave, 30.0, 0.0, DisplacementMapMode::Color)],
        ],
        stripes,
    )
}

/// Filters do not scale with the object: the same drop shadow (distance 8, blur 4) and glow
/// on a square at scale 1 and the same square at scale 0.5 and 2 — offsets and blur widths
/// are equal in stage pixels.
pub fn filter_unscaled() -> Stage {
    let mut st = stage(340.0, 140.0);
    for (i, (x, s)) in [(40.0, 1.0), (130.0, 0.5), (230.0, 2.0)].into_iter().enumerate() {
        let sp = sprite(&mut st, x, 70.0 - 20.0 * s);
        let g = gfx(&mut st, sp);
        g.begin_fill(0x3366CC, 1.0);
        g.draw_rect(0.0, 0.0, 40.0, 40.0);
        g.end_fill();
        let o = st.get_mut(sp).unwrap();
        o.set_scale_x(s);
        o.set_scale_y(s);
        let _ = i;
        o.set_filters(vec![
            BitmapFilter::DropShadow(DropShadowFilter {
                distance: 8.0,
                ..DropShadowFilter::default()
            }),
            BitmapFilter::Glow(GlowFilter {
                color: 0x00CC00,
                blur_x: 4.0,
                blur_y: 4.0,
                ..GlowFilter::default()
            }),
        ]);
    }
    st
}

/// A TextField at (x, y) on the root with `text` and `format`; `boxed` draws its box in grey
/// beneath (a sprite under the field), to show auto-size and alignment.
fn label(
    st: &mut Stage,
    x: f64,
    y: f64,
    text: &str,
    format: TextFormat,
    setup: fn(&mut TextField),
) -> ObjectId {
    let tf = st.create_text_field();
    let root = st.root();
    st.add_child(root, tf).unwrap();
    let o = st.get_mut(tf).unwrap();
    o.set_position(x, y);
    let t = o.text_field_mut().expect("a text field");
    t.set_format(format);
    setup(t);
    t.set_text(text);
    tf
}

fn outline_box(st: &mut Stage, tf: ObjectId) {
    let t = st.get(tf).unwrap().text_field().unwrap().clone();
    let (x, y) = (st.get(tf).unwrap().x(), st.get(tf).unwrap().y());
    let s = sprite(st, x, y);
    let root = st.root();
    st.add_child_at(root, s, 0).unwrap();
    let g = gfx(st, s);
    g.line_style(1.0, 0xBBBBBB, 1.0);
    g.draw_rect(t.x_shift(), 0.0, t.width(), t.height());
}

/// TextFields: the default 12-px black label; 24-px bold red; a 200-px box with centred and
/// right-aligned lines; a word-wrapped paragraph in a 150-px box; an auto-sized score line
/// (grey outlines show each field's box).
pub fn text_fields() -> Stage {
    let mut st = stage(420.0, 220.0);
    let f = TextFormat::default();
    let a = label(&mut st, 10.0, 10.0, "distance: 123.45", f, |_| {});
    outline_box(&mut st, a);
    let b = label(
        &mut st,
        10.0,
        40.0,
        "Bold 24",
        TextFormat { size: 24.0, color: 0xCC0000, bold: true, ..f },
        |t| t.set_auto_size(AutoSize::Left),
    );
    outline_box(&mut st, b);
    let c = label(
        &mut st,
        200.0,
        10.0,
        "centred",
        TextFormat { size: 16.0, align: TextAlign::Center, ..f },
        |t| {
            t.set_width(200.0);
            t.set_height(24.0);
        },
    );
    outline_box(&mut st, c);
    let d = label(
        &mut st,
        200.0,
        40.0,
        "right aligned",
        TextFormat { size: 16.0, align: TextAlign::Right, color: 0x0033AA, ..f },
        |t| {
            t.set_width(200.0);
            t.set_height(24.0);
        },
    );
    outline_box(&mut st, d);
    let e = label(
        &mut st,
        10.0,
        90.0,
        "Word wrap breaks this sentence at spaces to fit the box.\nA new paragraph.",
        TextFormat { size: 14.0, ..f },
        |t| {
            t.set_width(150.0);
            t.set_multiline(true);
            t.set_word_wrap(true);
            t.set_auto_size(AutoSize::Left);
        },
    );
    outline_box(&mut st, e);
    let s = label(
        &mut st,
        300.0,
        120.0,
        "SCORE 004200",
        TextFormat { size: 20.0, color: 0x008800, ..f },
        |t| t.set_auto_size(AutoSize::Center),
    );
    outline_box(&mut st, s);
    st
}

/// Text in a sprite scaled ×2 and rotated 20° stays crisp (glyphs are rasterised at the
/// device scale); a label with a black drop shadow and one with a yellow glow.
pub fn text_transformed() -> Stage {
    let mut st = stage(320.0, 160.0);
    let f = TextFormat::default();
    let tf = label(
        &mut st,
        20.0,
        20.0,
        "Scaled",
        TextFormat { size: 14.0, color: 0x663399, ..f },
        |t| t.set_auto_size(AutoSize::Left),
    );
    let o = st.get_mut(tf).unwrap();
    o.set_scale_x(2.0);
    o.set_scale_y(2.0);
    o.set_rotation(20.0);
    let sh = label(
        &mut st,
        170.0,
        30.0,
        "Shadow",
        TextFormat { size: 22.0, color: 0xFFFFFF, bold: true, ..f },
        |t| t.set_auto_size(AutoSize::Left),
    );
    st.get_mut(sh).unwrap().set_filters(vec![BitmapFilter::DropShadow(DropShadowFilter {
        distance: 2.0,
        blur_x: 3.0,
        blur_y: 3.0,
        ..DropShadowFilter::default()
    })]);
    let gl =
        label(&mut st, 170.0, 90.0, "Glow", TextFormat { size: 22.0, color: 0x000000, ..f }, |t| {
            t.set_auto_size(AutoSize::Left)
        });
    st.get_mut(gl).unwrap().set_filters(vec![BitmapFilter::Glow(GlowFilter {
        color: 0xFFCC00,
        blur_x: 6.0,
        blur_y: 6.0,
        strength: 3.0,
        ..GlowFilter::default()
    })]);
    st
}

/// Filters on containers act on the whole branch, as Flash: a drop shadow on a sprite
/// holding two overlapping children (one shadow of the union, no shadow of one child on the
/// other); a glow around a sprite with a text child; a shadowed sprite whose child is
/// itself blurred (the shadow is of the blurred child).
pub fn filter_containers() -> Stage {
    let mut st = stage(360.0, 130.0);
    let a = sprite(&mut st, 70.0, 65.0);
    for (dx, c) in [(-15.0, 0x3366CC), (15.0, 0xFF9900)] {
        let ch = sprite_in(&mut st, a, dx, 0.0);
        let g = gfx(&mut st, ch);
        g.begin_fill(c, 1.0);
        g.draw_circle(0.0, 0.0, 28.0);
        g.end_fill();
    }
    st.get_mut(a).unwrap().set_filters(vec![BitmapFilter::DropShadow(DropShadowFilter {
        distance: 8.0,
        blur_x: 6.0,
        blur_y: 6.0,
        ..DropShadowFilter::default()
    })]);
    let b = sprite(&mut st, 150.0, 45.0);
    let g = gfx(&mut st, b);
    g.begin_fill(0xEEEEEE, 1.0);
    g.draw_rect(0.0, 0.0, 90.0, 40.0);
    g.end_fill();
    let tf = st.create_text_field();
    st.add_child(b, tf).unwrap();
    let t = st.get_mut(tf).unwrap().text_field_mut().unwrap();
    t.set_format(TextFormat { size: 18.0, color: 0x333333, ..TextFormat::default() });
    t.set_auto_size(AutoSize::Left);
    t.set_text("Button");
    st.get_mut(tf).unwrap().set_position(14.0, 8.0);
    st.get_mut(b).unwrap().set_filters(vec![BitmapFilter::Glow(GlowFilter {
        color: 0x00AAFF,
        blur_x: 10.0,
        blur_y: 10.0,
        ..GlowFilter::default()
    })]);
    let c = sprite(&mut st, 300.0, 65.0);
    let inner = sprite_in(&mut st, c, 0.0, 0.0);
    let g = gfx(&mut st, inner);
    g.begin_fill(0xCC0000, 1.0);
    g.draw_rect(-25.0, -25.0, 50.0, 50.0);
    g.end_fill();
    st.get_mut(inner)
        .unwrap()
        .set_filters(vec![BitmapFilter::Blur(BlurFilter::new(10.0, 10.0, 2))]);
    st.get_mut(c).unwrap().set_filters(vec![BitmapFilter::DropShadow(DropShadowFilter {
        distance: 12.0,
        color: 0x000066,
        ..DropShadowFilter::default()
    })]);
    st
}

/// BitmapData operations, each shown by a Bitmap 100 px wide: Perlin noise (fractal,
/// colour, seed 7); grey noise; a threshold of the Perlin image (red ≥ 0x80 painted
/// yellow, the rest copied); copy_pixels of the Perlin image's centre merged over a
/// half-transparent blue square; a sprite drawn into a bitmap at half size and rotated
/// (`BitmapData.draw`), then blurred by `apply_filter`; a PNG decoded by a Loader.
pub fn bitmap_data_ops() -> Stage {
    use kinetica::bitmap::ThresholdOp;
    use kinetica::render::assets::Loader;
    use kinetica::render::{apply_filter, draw_into};
    let mut st = stage(640.0, 120.0);
    let mut perlin = BitmapData::new(100, 100, false, 0).expect("valid");
    perlin.perlin_noise(&PerlinOptions::new(40.0, 40.0, 3).with_seed(7));
    let mut grey = BitmapData::new(100, 100, false, 0).expect("valid");
    grey.noise(3, 0, 255, channel::RED | channel::GREEN | channel::BLUE, true);
    let mut thr = BitmapData::new(100, 100, false, 0).expect("valid");
    thr.threshold(
        &perlin,
        perlin.rect(),
        Point::new(0.0, 0.0),
        ThresholdOp::GreaterOrEqual,
        0x0080_0000,
        0xFFFF_CC00,
        0x00FF_0000,
        true,
    );
    let mut merged = BitmapData::new(100, 100, true, 0x800000FF).expect("valid");
    merged.copy_pixels(
        &perlin,
        kinetica::Rectangle::new(25.0, 25.0, 50.0, 50.0),
        Point::new(25.0, 25.0),
        true,
    );
    for (i, data) in [perlin, grey, thr, merged].into_iter().enumerate() {
        let b = st.create_bitmap_from(data);
        let root = st.root();
        st.add_child(root, b).unwrap();
        st.get_mut(b).unwrap().set_position(10.0 + 105.0 * i as f64, 10.0);
    }
    // BitmapData.draw of a (detached) sprite, then applyFilter.
    let src = st.create_sprite();
    let g = gfx(&mut st, src);
    g.begin_fill(0x009900, 1.0);
    g.draw_rect(0.0, 0.0, 120.0, 120.0);
    g.begin_fill(0xFFFFFF, 1.0);
    g.draw_circle(60.0, 60.0, 40.0);
    g.end_fill();
    let key = st.bitmaps_mut().insert(BitmapData::new(100, 100, true, 0).expect("valid"));
    let m = Matrix::scaling(0.5, 0.5)
        .then(&Matrix::rotation(0.3))
        .then(&Matrix::translation(40.0, 10.0));
    draw_into(&mut st, key, src, Some(m), None).expect("draws");
    let drawn = st.bitmaps().get(key).expect("stored").clone();
    let mut blurred = drawn.clone();
    apply_filter(
        &mut blurred,
        &drawn,
        drawn.rect(),
        Point::new(0.0, 0.0),
        &BitmapFilter::Blur(BlurFilter::new(4.0, 4.0, 2)),
    );
    let b = st.create_bitmap_from(blurred);
    let root = st.root();
    st.add_child(root, b).unwrap();
    st.get_mut(b).unwrap().set_position(430.0, 10.0);
    // A PNG (an orange-to-purple ramp made here) loaded by a Loader on the next frame.
    let img = image::RgbaImage::from_fn(90, 90, |x, y| {
        image::Rgba([255 - (x * 2) as u8, 120, (y * 2) as u8, 255])
    });
    let mut png = std::io::Cursor::new(Vec::new());
    img.write_to(&mut png, image::ImageFormat::Png).expect("encodes");
    let loader = Loader::new(&mut st);
    let root = st.root();
    st.add_child(root, loader.object()).unwrap();
    st.get_mut(loader.object()).unwrap().set_position(540.0, 15.0);
    loader.load_bytes(&mut st, "ramp.png", png.get_ref());
    st.advance_frame(&mut ());
    st
}
