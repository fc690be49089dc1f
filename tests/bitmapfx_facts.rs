//! Filters, bitmaps and text checked on CPU-rendered pixels: the book's facts of chapter 4
//! and Flash's rules for Bitmap smoothing, snapping and filter scaling.

use image::RgbaImage;
use kinetica::bitmap::BitmapData;
use kinetica::display::PixelSnapping;
use kinetica::filters::{BitmapFilter, BlurFilter, DropShadowFilter};
use kinetica::render::{CpuRenderer, draw_into};
use kinetica::text::AutoSize;
use kinetica::{ObjectId, Stage};

fn render(stage: &Stage) -> RgbaImage {
    CpuRenderer::new().render(&stage.render_list()).expect("renders")
}

/// A 20×20 blue square sprite at (x, y) with a hard-edged shadow (blur 0).
fn square_with_shadow(stage: &mut Stage, x: f64, y: f64, distance: f64, angle: f64) -> ObjectId {
    let s = stage.create_sprite();
    let root = stage.root();
    stage.add_child(root, s).unwrap();
    let o = stage.get_mut(s).unwrap();
    o.set_position(x, y);
    let g = o.graphics_mut();
    g.begin_fill(0x0000FF, 1.0);
    g.draw_rect(0.0, 0.0, 20.0, 20.0);
    o.set_filters(vec![BitmapFilter::DropShadow(DropShadowFilter {
        distance,
        angle,
        blur_x: 0.0,
        blur_y: 0.0,
        ..DropShadowFilter::default()
    })]);
    s
}

#[test]
fn filters_are_assigned_as_a_whole() {
    // Chapter 4: a fresh object's filter list is empty.
    let mut stage: Stage = Stage::new(100.0, 60.0);
    let fresh = stage.create_sprite();
    assert!(stage.get(fresh).unwrap().filters().is_empty());
    let s = square_with_shadow(&mut stage, 40.0, 20.0, 10.0, 0.0);
    let before = render(&stage);
    // Chapter 4: changing a copy of the list (or a filter in it) changes nothing drawn.
    let mut copy = stage.get(s).unwrap().filters().to_vec();
    if let BitmapFilter::DropShadow(d) = &mut copy[0] {
        d.distance = -10.0;
    }
    copy.push(BitmapFilter::Blur(BlurFilter::new(10.0, 10.0, 3)));
    assert_eq!(render(&stage), before);
    // Assigning it does.
    stage.get_mut(s).unwrap().set_filters(copy);
    assert_ne!(render(&stage), before);
}

#[test]
fn animated_filters_shadow_is_opposite_the_mouse() {
    // Chapter 4: mouse (300,200) right of the sprite at (200,200) gives distance −10 at 0°, so
    // the shadow falls 10 px to the left.
    let mut stage: Stage = Stage::new(300.0, 300.0);
    square_with_shadow(&mut stage, 200.0, 200.0, -10.0, 0.0);
    let img = render(&stage);
    assert_eq!(img.get_pixel(195, 210).0, [0, 0, 0, 255], "shadow left of the square");
    assert_eq!(img.get_pixel(225, 210).0, [255, 255, 255, 255], "nothing right of it");
    // Mouse (200,300): angle 90°, distance −10: the shadow is 10 px above.
    let mut stage: Stage = Stage::new(300.0, 300.0);
    square_with_shadow(&mut stage, 200.0, 200.0, -10.0, 90.0);
    let img = render(&stage);
    assert_eq!(img.get_pixel(210, 195).0, [0, 0, 0, 255]);
    assert_eq!(img.get_pixel(210, 225).0, [255, 255, 255, 255]);
}

#[test]
fn filters_do_not_scale_with_the_object_but_do_with_the_view() {
    let mut stage: Stage = Stage::new(200.0, 200.0);
    let s = square_with_shadow(&mut stage, 20.0, 20.0, 6.0, 0.0);
    stage.get_mut(s).unwrap().set_scale_x(3.0);
    stage.get_mut(s).unwrap().set_scale_y(3.0);
    let img = render(&stage);
    // The square spans x 20..80; the shadow reaches 6 px past it, not 18.
    assert_eq!(img.get_pixel(83, 50).0, [0, 0, 0, 255]);
    assert_eq!(img.get_pixel(87, 50).0, [255, 255, 255, 255]);
    // A 2× screenshot doubles everything, the shadow's distance included.
    let big = CpuRenderer::new().render_scaled(&stage.render_list(), 2.0).unwrap();
    assert_eq!(big.get_pixel(166, 100).0, [0, 0, 0, 255]);
    assert_eq!(big.get_pixel(174, 100).0, [255, 255, 255, 255]);
}

#[test]
fn bitmap_data_shown_by_a_bitmap() {
    // Chapter 4: a BitmapData is shown through a Bitmap display object.
    let mut stage: Stage = Stage::new(120.0, 120.0);
    let bmp = stage.create_bitmap_from(BitmapData::new(100, 100, false, 0xFF0000).unwrap());
    let root = stage.root();
    stage.add_child(root, bmp).unwrap();
    let img = render(&stage);
    assert_eq!(img.get_pixel(0, 0).0, [255, 0, 0, 255]);
    assert_eq!(img.get_pixel(99, 99).0, [255, 0, 0, 255]);
    assert_eq!(img.get_pixel(100, 100).0, [255, 255, 255, 255]);
}

fn two_pixel_bitmap(stage: &mut Stage, smoothing: bool) -> ObjectId {
    let data = BitmapData::from_argb(2, 1, false, vec![0xFF000000, 0xFFFFFFFF]).unwrap();
    let bmp = stage.create_bitmap_from(data);
    let root = stage.root();
    stage.add_child(root, bmp).unwrap();
    let o = stage.get_mut(bmp).unwrap();
    o.set_scale_x(20.0);
    o.set_scale_y(20.0);
    o.set_smoothing(smoothing);
    bmp
}

#[test]
fn smoothing_blends_scaled_pixels() {
    let mut stage: Stage = Stage::new(40.0, 20.0);
    two_pixel_bitmap(&mut stage, false);
    let hard = render(&stage);
    assert_eq!(hard.get_pixel(18, 10).0, [0, 0, 0, 255]);
    assert_eq!(hard.get_pixel(21, 10).0, [255, 255, 255, 255]);
    let mut stage: Stage = Stage::new(40.0, 20.0);
    two_pixel_bitmap(&mut stage, true);
    let soft = render(&stage);
    let mid = soft.get_pixel(20, 10).0[0];
    assert!((100..=160).contains(&mid), "a blend at the seam: {mid}");
}

#[test]
fn pixel_snapping_puts_unscaled_bitmaps_on_whole_pixels() {
    // Alternate black and white columns, smoothed, at x = 5.4: snapped to x = 5, every
    // column keeps its colour.
    let draw = |snap: PixelSnapping| {
        let mut stage: Stage = Stage::new(20.0, 4.0);
        stage.set_pixel_snap(kinetica::display::PixelSnap::Exact);
        let cols = (0..32).map(|i| if i % 2 == 0 { 0xFF000000 } else { 0xFFFFFFFF }).collect();
        let bmp = stage.create_bitmap_from(BitmapData::from_argb(8, 4, false, cols).unwrap());
        let root = stage.root();
        stage.add_child(root, bmp).unwrap();
        let o = stage.get_mut(bmp).unwrap();
        o.set_x(5.4);
        o.set_smoothing(true);
        o.set_pixel_snapping(snap);
        render(&stage)
    };
    for snap in [PixelSnapping::Auto, PixelSnapping::Always] {
        let img = draw(snap);
        assert_eq!(img.get_pixel(5, 1).0, [0, 0, 0, 255], "{snap:?}");
        assert_eq!(img.get_pixel(6, 1).0, [255, 255, 255, 255], "{snap:?}");
    }
    // (Unsnapped, tiny-skia samples a translated pixmap at the nearest pixel, which looks
    // the same here; the matrices themselves are checked in the CPU backend's unit tests.)
}

#[test]
fn spray_paint_one_frame() {
    // Chapter 4: the book's SprayPaint writes up to 50 random drops within 50 px of the
    // mouse each frame, with opaque colours; near an edge the misses are ignored.
    let mut stage: Stage = Stage::new(550.0, 400.0);
    stage.set_seed(92);
    let bmp = stage.create_bitmap_from(BitmapData::new(550, 400, true, 0).unwrap());
    let key = stage.get(bmp).unwrap().bitmap().unwrap().id;
    let spray = |stage: &mut Stage, mx: f64, my: f64| {
        for _ in 0..50 {
            let angle = stage.random() * std::f64::consts::TAU;
            let radius = stage.random() * 50.0;
            let color = (stage.random() * 0xFFFFFF as f64) as u32 | 0xFF00_0000;
            let (x, y) = (mx + angle.cos() * radius, my + angle.sin() * radius);
            stage.bitmaps_mut().get_mut(key).unwrap().set_pixel32(x, y, color);
        }
    };
    spray(&mut stage, 275.0, 200.0);
    let data = stage.bitmaps().get(key).unwrap();
    let painted: Vec<(usize, u32)> =
        data.pixels().iter().copied().enumerate().filter(|&(_, p)| p != 0).collect();
    assert!(!painted.is_empty() && painted.len() <= 50);
    for &(i, p) in &painted {
        let (x, y) = ((i % 550) as f64, (i / 550) as f64);
        assert!((x - 275.0).hypot(y - 200.0) <= 51.0 * std::f64::consts::SQRT_2);
        assert_eq!(p >> 24, 0xFF);
    }
    for (mx, my) in [(0.0, 0.0), (549.0, 399.0), (-30.0, 420.0)] {
        spray(&mut stage, mx, my);
    }
}

#[test]
fn draw_renders_text_into_a_bitmap() {
    let mut stage: Stage = Stage::new(100.0, 40.0);
    let tf = stage.create_text_field();
    let t = stage.get_mut(tf).unwrap().text_field_mut().unwrap();
    t.set_auto_size(AutoSize::Left);
    t.set_text("Kinetica");
    let key = stage.bitmaps_mut().insert(BitmapData::new(100, 40, true, 0).unwrap());
    draw_into(&mut stage, key, tf, None, None).unwrap();
    let data = stage.bitmaps().get(key).unwrap();
    let ink = data.pixels().iter().filter(|&&p| p >> 24 > 64).count();
    assert!(ink > 30, "{ink} inked pixels");
    let width = stage.get(tf).unwrap().text_field().unwrap().width();
    let right_of_text = (0..40).all(|y| data.get_pixel32(width + 1.0, f64::from(y)) == 0);
    assert!(right_of_text, "no ink beyond the auto-sized box");
}
