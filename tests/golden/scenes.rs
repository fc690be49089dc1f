//! The golden scenes: each builds a stage that shows one drawing feature (or several
//! combined); `tests/golden/README.md` says what each must show.

use kinetica::bitmap::BitmapData;
use kinetica::graphics::{
    BitmapId, CapsStyle, FillRule, GradientOptions, GradientType, GraphicsPathCommand,
    InterpolationMethod, JointStyle, LineScaleMode, LineStyle, SpreadMethod,
};
use kinetica::render::Tolerance;
use kinetica::stage::StageQuality;
use kinetica::{ColorTransform, Graphics, Matrix, ObjectId, Point, Stage};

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
    g.begin_bitmap_fill(BitmapId(key), Some(Matrix::scaling(2.0, 2.0)), true, false);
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
