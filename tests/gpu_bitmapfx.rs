//! The GPU backend's bitmap, text and filter uploads: only what changed is re-uploaded, and
//! each frame still matches the CPU backend. Fails loudly without an adapter unless
//! `KINETICA_SKIP_GPU` is set, like the other GPU tests.
#![cfg(feature = "gpu")]

use kinetica::Stage;
use kinetica::bitmap::BitmapData;
use kinetica::filters::{BitmapFilter, BlurFilter};
use kinetica::render::{CpuRenderer, GpuRenderer};
use kinetica::text::AutoSize;
use kinetica_test_support::{Tolerance, compare, gpu_or_skip};

fn gpu() -> Option<GpuRenderer> {
    gpu_or_skip("GPU upload test")
}

fn same_as_cpu(stage: &Stage, gpu_image: &image::RgbaImage) {
    let cpu = CpuRenderer::new().render(&stage.render_list()).unwrap();
    let c = compare(&cpu, gpu_image, Tolerance::new(1, 0));
    assert!(c.passed, "GPU frame differs from the CPU one: {c}");
}

#[test]
fn spray_paint_uploads_only_the_sprayed_region() {
    let Some(mut r) = gpu() else { return };
    let mut stage: Stage = Stage::new(550.0, 400.0);
    stage.set_seed(4);
    let bmp = stage.create_bitmap_from(BitmapData::new(550, 400, true, 0).unwrap());
    let root = stage.root();
    stage.add_child(root, bmp).unwrap();
    let key = stage.get(bmp).unwrap().bitmap().unwrap().id;
    let first = r.render(&stage.render_list()).unwrap();
    assert_eq!(r.texels_uploaded_last_frame(), 550 * 400, "first frame uploads it whole");
    same_as_cpu(&stage, &first);
    // One SprayPaint frame: 50 drops within 50 px of (275, 200).
    for frame in 0..3 {
        stage.advance_frame(&mut ());
        for _ in 0..50 {
            let angle = stage.random() * std::f64::consts::TAU;
            let radius = stage.random() * 50.0;
            let color = (stage.random() * 16_777_215.0) as u32 | 0xFF00_0000;
            let (x, y) = (275.0 + angle.cos() * radius, 200.0 + angle.sin() * radius);
            stage.bitmaps_mut().get_mut(key).unwrap().set_pixel32(x, y, color);
        }
        let img = r.render(&stage.render_list()).unwrap();
        let uploaded = r.texels_uploaded_last_frame();
        assert!(uploaded <= 101 * 101, "frame {frame}: {uploaded} texels, at most the 101² box");
        assert!(uploaded > 0);
        same_as_cpu(&stage, &img);
    }
    stage.advance_frame(&mut ());
    r.render(&stage.render_list()).unwrap();
    assert_eq!(r.texels_uploaded_last_frame(), 0, "an unchanged bitmap uploads nothing");
}

#[test]
fn text_is_uploaded_once_and_again_when_it_changes() {
    let Some(mut r) = gpu() else { return };
    let mut stage: Stage = Stage::new(200.0, 40.0);
    let tf = stage.create_text_field();
    let root = stage.root();
    stage.add_child(root, tf).unwrap();
    let t = stage.get_mut(tf).unwrap().text_field_mut().unwrap();
    t.set_auto_size(AutoSize::Left);
    t.set_text("score 10");
    let img = r.render(&stage.render_list()).unwrap();
    assert!(r.texels_uploaded_last_frame() > 0);
    same_as_cpu(&stage, &img);
    // Moving it keeps the mask.
    stage.get_mut(tf).unwrap().set_position(30.0, 5.0);
    let img = r.render(&stage.render_list()).unwrap();
    assert_eq!(r.texels_uploaded_last_frame(), 0);
    same_as_cpu(&stage, &img);
    stage.get_mut(tf).unwrap().text_field_mut().unwrap().set_text("score 20");
    let img = r.render(&stage.render_list()).unwrap();
    assert!(r.texels_uploaded_last_frame() > 0, "new text, new mask");
    same_as_cpu(&stage, &img);
}

#[test]
fn filtered_sprites_match_the_cpu_backend() {
    let Some(mut r) = gpu() else { return };
    let mut stage: Stage = Stage::new(200.0, 120.0);
    let s = stage.create_sprite();
    let root = stage.root();
    stage.add_child(root, s).unwrap();
    let o = stage.get_mut(s).unwrap();
    o.set_position(40.0, 20.0);
    o.graphics_mut().begin_fill(0x3366CC, 1.0);
    o.graphics_mut().draw_rect(0.0, 0.0, 80.0, 80.0);
    o.set_filters(vec![BitmapFilter::Blur(BlurFilter::new(8.0, 8.0, 3))]);
    let img = r.render(&stage.render_list()).unwrap();
    assert_eq!(r.blur_passes_last_frame(), 6, "BlurFilter(8, 8, 3): 3 passes on each axis");
    same_as_cpu(&stage, &img);
    // Unchanged, the filtered layer is drawn again without filtering or uploading.
    let again = r.render(&stage.render_list()).unwrap();
    assert_eq!((r.blur_passes_last_frame(), r.texels_uploaded_last_frame()), (0, 0));
    assert_eq!(again, img);
    // Moved, it is filtered anew.
    stage.get_mut(s).unwrap().set_x(50.0);
    let moved = r.render(&stage.render_list()).unwrap();
    assert_eq!(r.blur_passes_last_frame(), 6);
    same_as_cpu(&stage, &moved);
    // A drop shadow: imprint, two box passes (blur 4×4, quality 1), compose.
    let shadow = kinetica::filters::DropShadowFilter::default();
    stage.get_mut(s).unwrap().set_filters(vec![BitmapFilter::DropShadow(shadow)]);
    let img = r.render(&stage.render_list()).unwrap();
    assert_eq!(r.blur_passes_last_frame(), 4);
    same_as_cpu(&stage, &img);
    // Inner, knocked out and hidden variants, on the GPU too.
    for (inner, knockout, hide_object) in
        [(true, false, false), (false, true, false), (false, false, true), (true, true, false)]
    {
        let f = kinetica::filters::DropShadowFilter {
            inner,
            knockout,
            hide_object,
            distance: 6.0,
            ..shadow
        };
        stage.get_mut(s).unwrap().set_filters(vec![BitmapFilter::DropShadow(f)]);
        let img = r.render(&stage.render_list()).unwrap();
        assert_eq!(r.blur_passes_last_frame(), 4);
        same_as_cpu(&stage, &img);
    }
    // A list mixing kinds runs on the CPU backend and arrives as a finished layer.
    stage.get_mut(s).unwrap().set_filters(vec![
        BitmapFilter::DropShadow(shadow),
        BitmapFilter::Blur(BlurFilter::default()),
    ]);
    let img = r.render(&stage.render_list()).unwrap();
    assert_eq!(r.blur_passes_last_frame(), 0);
    same_as_cpu(&stage, &img);
    // Blur at a 2× view: the passes double their width, as on the CPU.
    stage.get_mut(s).unwrap().set_filters(vec![BitmapFilter::Blur(BlurFilter::new(6.0, 2.0, 2))]);
    let gpu2 = r.render_scaled(&stage.render_list(), 2.0).unwrap();
    let cpu2 = CpuRenderer::new().render_scaled(&stage.render_list(), 2.0).unwrap();
    let c = compare(&cpu2, &gpu2, Tolerance::new(1, 0));
    assert!(c.passed, "2× blur differs: {c}");
}

#[test]
fn one_renderer_keeps_stages_apart() {
    // Two stages whose bitmap versions and object ids coincide.
    let Some(mut r) = gpu() else { return };
    let make = |color: u32, text: &str| {
        let mut stage: Stage = Stage::new(60.0, 40.0);
        let bmp = stage.create_bitmap_from(BitmapData::new(20, 20, false, color).unwrap());
        let root = stage.root();
        stage.add_child(root, bmp).unwrap();
        let tf = stage.create_text_field();
        stage.add_child(root, tf).unwrap();
        stage.get_mut(tf).unwrap().set_x(20.0);
        stage.get_mut(tf).unwrap().text_field_mut().unwrap().set_text(text);
        stage
    };
    let (a, b) = (make(0xFF0000, "A"), make(0x0000FF, "W"));
    for stage in [&a, &b, &a] {
        let img = r.render(&stage.render_list()).unwrap();
        same_as_cpu(stage, &img);
    }
}
