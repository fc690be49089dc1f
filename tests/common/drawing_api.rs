//! Small stages for the drawing calls of issue #20 (draw_triangles with and without uv,
//! and the rest of Flash's drawing API), shared by the CPU pixel facts and the GPU parity
//! check so both backends are held to the same scenes.

use kinetica::Stage;
use kinetica::bitmap::{BitmapData, BitmapId};
use kinetica::graphics::TriangleCulling;

// The including test crate has the golden scenes' helpers at its root.
use super::scenes::{gfx, sprite};

/// Red, green, blue and yellow: the four quadrants of [`quadrants`].
pub const QUADRANT_COLOURS: [u32; 4] = [0xFF0000, 0x00FF00, 0x0000FF, 0xFFFF00];

/// A 4×4 opaque bitmap in 2×2 blocks: red top-left, green top-right, blue bottom-left,
/// yellow bottom-right.
pub fn quadrants(stage: &mut Stage) -> BitmapId {
    let pixels = (0..16u32)
        .map(|i| {
            let (x, y) = (i % 4, i / 4);
            0xFF00_0000 | QUADRANT_COLOURS[(usize::from(y >= 2) * 2) + usize::from(x >= 2)]
        })
        .collect();
    let data = BitmapData::from_argb(4, 4, false, pixels).expect("4×4");
    stage.bitmaps_mut().insert(data)
}

/// Two opposite-wound red triangles over one square (10..90) and a third after an index
/// past the vertex list, which Flash does not draw.
pub fn triangles_overlap() -> Stage {
    let mut st = Stage::new(100.0, 100.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.begin_fill(0xFF0000, 1.0);
    let v = [10.0, 10.0, 90.0, 10.0, 90.0, 90.0, 10.0, 90.0];
    g.draw_triangles(&v, Some(&[0, 1, 2, 0, 2, 1, 0, 7, 3, 0, 2, 3]), None, TriangleCulling::None)
        .expect("well formed");
    g.end_fill();
    st
}

/// [`quadrants`] mapped by uv onto the square 20..100 as two triangles, turned a quarter:
/// the bitmap's top edge (u along it) runs down the square's right side.
pub fn triangles_uv() -> Stage {
    let mut st = Stage::new(120.0, 120.0);
    let bmp = quadrants(&mut st);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.begin_bitmap_fill(bmp, None, false, false);
    let v = [100.0, 20.0, 100.0, 100.0, 20.0, 100.0, 20.0, 20.0];
    let uv = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
    g.draw_triangles(&v, Some(&[0, 1, 2, 0, 2, 3]), Some(&uv), TriangleCulling::None)
        .expect("well formed");
    g.end_fill();
    st
}

/// A 2×1 bitmap (red left, blue right) on one triangle whose right corner is four times
/// as far away (t = 0.25): perspective keeps red well past the screen midpoint.
pub fn triangles_perspective() -> Stage {
    let mut st = Stage::new(100.0, 100.0);
    let data = BitmapData::from_argb(2, 1, false, vec![0xFFFF_0000, 0xFF00_00FF]).expect("2×1");
    let bmp = st.bitmaps_mut().insert(data);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.begin_bitmap_fill(bmp, None, false, false);
    let v = [0.0, 0.0, 96.0, 0.0, 0.0, 96.0];
    let uvt = [0.0, 0.0, 1.0, 1.0, 0.0, 0.25, 0.0, 1.0, 1.0];
    g.draw_triangles(&v, None, Some(&uvt), TriangleCulling::None).expect("well formed");
    g.end_fill();
    st
}

/// A green 100×60 rectangle at (10, 20) with corner radii 0 (top left), 10, 20 and 40
/// (bottom right, clamped to 30), outlined 2 px blue.
pub fn round_rect_complex() -> Stage {
    let mut st = Stage::new(120.0, 100.0);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.line_style(2.0, 0x0000FF, 1.0);
    g.begin_fill(0x00FF00, 1.0);
    g.draw_round_rect_complex(10.0, 20.0, 100.0, 60.0, 0.0, 10.0, 20.0, 40.0);
    g.end_fill();
    st
}

/// A 16-px line across the stage painted with [`quadrants`] scaled ×8 from the origin
/// (so the bitmap covers 0..32), not repeated: red then green along the top, blue then
/// yellow below.
pub fn line_bitmap_style() -> Stage {
    let mut st = Stage::new(100.0, 60.0);
    let bmp = quadrants(&mut st);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    g.line_style(16.0, 0x000000, 1.0);
    g.line_bitmap_style(bmp, Some(kinetica::Matrix::scaling(8.0, 8.0)), false, false);
    g.move_to(4.0, 12.0);
    g.line_to(90.0, 12.0);
    g.move_to(4.0, 26.0);
    g.line_to(90.0, 26.0);
    st
}

/// A drawing with curves, a gradient line, a bitmap line, a non-zero path and triangles
/// with and without uv: the source of the read/draw round trip.
pub fn graphics_data_source(st: &mut Stage) -> kinetica::Graphics {
    use kinetica::graphics::{FillRule, GradientOptions, GradientType};
    let bmp = quadrants(st);
    let mut g = kinetica::Graphics::new();
    g.line_style(3.0, 0x112233, 0.5);
    g.begin_fill(0xFF0000, 0.75);
    g.draw_circle(50.0, 50.0, 20.0);
    g.move_to(5.0, 5.0);
    g.line_to(30.0, 5.0);
    g.line_to(30.0, 30.0);
    g.end_fill();
    g.line_gradient_style(
        GradientType::Linear,
        &[0x0000FF, 0x00FF00],
        &[1.0, 0.5],
        &[0.0, 255.0],
        &GradientOptions::with_matrix(kinetica::Matrix::gradient_box(60.0, 60.0, 0.3, 0.0, 0.0)),
    );
    g.cubic_curve_to(5.0, 90.0, 60.0, 90.0, 90.0, 10.0);
    g.line_bitmap_style(bmp, Some(kinetica::Matrix::scaling(4.0, 4.0)), true, false);
    g.draw_round_rect_complex(60.0, 60.0, 30.0, 20.0, 2.0, 4.0, 6.0, 8.0);
    g.clear_line_style();
    g.begin_bitmap_fill(bmp, Some(kinetica::Matrix::scaling(3.0, 3.0)), true, false);
    let v = [5.0, 60.0, 35.0, 60.0, 35.0, 90.0, 5.0, 90.0];
    g.draw_triangles(&v, Some(&[0, 1, 2, 0, 2, 3]), None, TriangleCulling::None).expect("ok");
    let uv = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
    g.draw_triangles(&v, Some(&[0, 2, 3]), Some(&uv), TriangleCulling::None).expect("ok");
    g.begin_fill(0x00FF00, 0.5);
    g.draw_path_codes(
        &[1, 2, 2, 2, 2],
        &[60.0, 5.0, 95.0, 5.0, 60.0, 40.0, 95.0, 40.0, 60.0, 5.0],
        FillRule::NonZero,
    );
    g.end_fill();
    g
}

/// [`graphics_data_source`] shown as drawn (`false`) or read back as data and drawn into
/// a fresh drawing (`true`).
pub fn graphics_data(round_trip: bool) -> Stage {
    let mut st = Stage::new(100.0, 100.0);
    let source = graphics_data_source(&mut st);
    let s = sprite(&mut st, 0.0, 0.0);
    let g = gfx(&mut st, s);
    if round_trip {
        g.draw_graphics_data(&source.read_graphics_data()).expect("its own data draws");
    } else {
        g.copy_from(&source);
    }
    st
}

/// A named scene builder.
pub type Scene = (&'static str, fn() -> Stage);

/// Every scene here, by name.
pub const SCENES: &[Scene] = &[
    ("triangles_overlap", triangles_overlap),
    ("triangles_uv", triangles_uv),
    ("triangles_perspective", triangles_perspective),
    ("round_rect_complex", round_rect_complex),
    ("line_bitmap_style", line_bitmap_style),
    ("graphics_data", || graphics_data(true)),
];
