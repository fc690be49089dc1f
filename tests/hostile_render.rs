//! Hostile render lists (issue #22): huge finite coordinates, huge matrices, NaN, work bombs
//! and deep nesting. Each must render on both backends without a panic, an abort or
//! unbounded work, with the outcome the render limits document (see
//! `kinetica::render::limits`). The GPU half fails loudly without an adapter unless
//! `KINETICA_SKIP_GPU` is set, like the parity test.

use kinetica::filters::{BevelFilter, BitmapFilter, BitmapFilterType, DropShadowFilter};
use kinetica::render::CpuRenderer;
use kinetica::render::limits::{MAX_DEVICE_COORD, MAX_FILTER_DEPTH, MAX_PATH_SEGMENTS};
use kinetica::{Matrix, ObjectId, Stage};

/// A 64×64 stage with one shape on it, drawn by `draw`.
fn stage_with(draw: impl FnOnce(&mut kinetica::graphics::Graphics)) -> (Stage, ObjectId) {
    let mut stage: Stage = Stage::new(64.0, 64.0);
    let root = stage.root();
    let s = stage.create_shape();
    stage.add_child(root, s).unwrap();
    draw(stage.get_mut(s).unwrap().graphics_mut());
    (stage, s)
}

/// Renders on the CPU and, when there is an adapter, on the GPU; returns the CPU image.
fn render_both(stage: &Stage) -> image::RgbaImage {
    let list = stage.render_list();
    let cpu = CpuRenderer::new().render(&list).expect("CPU render");
    #[cfg(feature = "gpu")]
    if let Some(mut gpu) = kinetica_test_support::gpu_or_skip("hostile render list") {
        gpu.render(&list).expect("GPU render");
    }
    cpu
}

fn background_only(img: &image::RgbaImage) -> bool {
    img.pixels().all(|p| p.0 == [255, 255, 255, 255])
}

#[test]
fn a_stroke_reaching_past_the_coordinate_range_draws_nothing() {
    // Issue #22's abort: tiny-skia's alpha runs overflow on the far point.
    let (stage, _) = stage_with(|g| {
        g.line_style(2.0, 0, 1.0);
        g.move_to(1.0, 1.0);
        g.line_to(5.0, -7e8);
        g.line_to(40.0, 3.0);
    });
    assert!(background_only(&render_both(&stage)), "the whole stroke is culled");
    // Within the range it still draws.
    let (stage, _) = stage_with(|g| {
        g.line_style(2.0, 0, 1.0);
        g.move_to(1.0, 1.0);
        g.line_to(5.0, -MAX_DEVICE_COORD / 2.0);
        g.line_to(40.0, 3.0);
    });
    assert!(!background_only(&render_both(&stage)));
}

#[test]
fn huge_circles_fills_strokes_and_curves_do_not_panic() {
    type Draw = Box<dyn Fn(&mut kinetica::graphics::Graphics)>;
    let cases: Vec<Draw> = vec![
        Box::new(|g| {
            g.begin_fill(0xFF0000, 1.0);
            g.draw_circle(0.0, 0.0, 2e9);
        }),
        Box::new(|g| {
            // Issue #22: a 60-px stroke of a circle of radius 1e15 (a 4 GiB mesh on the GPU).
            g.line_style(60.0, 0, 1.0);
            g.draw_circle(0.0, 0.0, 1e15);
        }),
        Box::new(|g| {
            // Issue #22: a fill with a cubic ending at (−1e14, 8) (14 s and 2.8 GB in lyon).
            g.begin_fill(0x00FF00, 1.0);
            g.move_to(0.0, 0.0);
            g.cubic_curve_to(10.0, 0.0, 20.0, 30.0, -1e14, 8.0);
            g.end_fill();
        }),
        Box::new(|g| {
            // Hairline curves with control points ~1e12 away.
            g.line_style(0.0, 0, 1.0);
            g.move_to(0.0, 0.0);
            g.curve_to(1e12, -1e12, 30.0, 30.0);
            g.cubic_curve_to(-1e12, 1e12, 1e12, 1e12, 10.0, 50.0);
        }),
        Box::new(|g| {
            g.line_style(255.0, 0, 1.0);
            g.move_to(0.0, 0.0);
            g.line_to(1e8, 1.0);
            g.line_to(0.0, 2.0);
        }),
        Box::new(|g| {
            g.begin_gradient_fill(
                kinetica::graphics::GradientType::Radial,
                &[0xFF0000, 0x0000FF],
                &[1.0, 1.0],
                &[0.0, 255.0],
                &{
                    let mut o = kinetica::graphics::GradientOptions::default();
                    o.matrix = Matrix::new(1e30, 0.0, 0.0, 1e-30, 0.0, 0.0);
                    o
                },
            );
            g.draw_rect(-1e9, -1e9, 2e9, 2e9);
        }),
    ];
    for draw in cases {
        let (stage, _) = stage_with(draw);
        render_both(&stage);
    }
}

#[test]
fn huge_object_matrices_and_nan_do_not_panic() {
    for m in [
        Matrix::new(1e12, 0.0, 0.0, 1e12, 0.0, 0.0),
        Matrix::new(1e300, 1e300, -1e300, 1e300, 1e300, -1e300),
        Matrix::new(1.0, 0.0, 0.0, 1.0, 6e8, -6e8),
        Matrix::new(1e-300, 0.0, 0.0, 1e300, 0.0, 0.0),
        Matrix::new(f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0),
    ] {
        let (mut stage, s) = stage_with(|g| {
            g.begin_fill(0xFF0000, 1.0);
            g.draw_rect(0.0, 0.0, 10.0, 10.0);
            g.line_style(3.0, 0, 1.0);
            g.draw_circle(5.0, 5.0, 20.0);
        });
        stage.get_mut(s).unwrap().set_matrix(m);
        // A bitmap (and a bitmap fill) through the same matrix.
        let data = kinetica::bitmap::BitmapData::new(16, 16, true, 0xFF00_FF00).unwrap();
        let b = stage.create_bitmap_from(data);
        let root = stage.root();
        stage.add_child(root, b).unwrap();
        stage.get_mut(b).unwrap().set_matrix(m);
        let key = stage
            .bitmaps_mut()
            .insert(kinetica::bitmap::BitmapData::new(4, 4, false, 0xFF).unwrap());
        let g = stage.get_mut(s).unwrap().graphics_mut();
        g.begin_bitmap_fill(key, Some(m), true, true);
        g.draw_rect(0.0, 0.0, 30.0, 30.0);
        render_both(&stage);
        stage.get_mut(s).unwrap().set_filters(vec![DropShadowFilter::default().into()]);
        render_both(&stage);
    }
}

#[test]
fn a_path_past_the_segment_cap_draws_nothing() {
    let (stage, _) = stage_with(|g| {
        g.begin_fill(0xFF0000, 1.0);
        g.move_to(0.0, 0.0);
        for i in 0..=MAX_PATH_SEGMENTS {
            g.line_to(
                if i % 2 == 0 { 60.0 } else { 0.0 },
                60.0 * i as f64 / MAX_PATH_SEGMENTS as f64,
            );
        }
    });
    assert!(background_only(&render_both(&stage)), "past the cap the item is skipped");
    let (stage, _) = stage_with(|g| {
        g.begin_fill(0xFF0000, 1.0);
        g.move_to(0.0, 0.0);
        for i in 0..1000 {
            g.line_to(if i % 2 == 0 { 60.0 } else { 0.0 }, 60.0 * f64::from(i) / 1000.0);
        }
    });
    assert!(!background_only(&render_both(&stage)), "under it the item draws");
}

#[test]
fn extreme_filter_distances_and_counts_are_bounded() {
    let big_shadow = DropShadowFilter { distance: 1e19, ..DropShadowFilter::default() };
    let big_bevel =
        BevelFilter { distance: 1e19, kind: BitmapFilterType::Full, ..BevelFilter::default() };
    let far_bevel =
        BevelFilter { distance: -1e6, kind: BitmapFilterType::Outer, ..BevelFilter::default() };
    let displace = kinetica::filters::DisplacementMapFilter {
        map_bitmap: Some(std::sync::Arc::new(
            kinetica::bitmap::BitmapData::new(8, 8, false, 0xFF00FF).unwrap(),
        )),
        component_x: kinetica::filters::channel::RED,
        component_y: kinetica::filters::channel::BLUE,
        scale_x: 1e19,
        scale_y: -1e300,
        ..Default::default()
    };
    let lists: Vec<Vec<BitmapFilter>> = vec![
        vec![big_shadow.into()],
        vec![big_bevel.into()],
        vec![far_bevel.into()],
        vec![displace.into()],
        vec![DropShadowFilter::default().into(); 70_000],
    ];
    for filters in lists {
        let (mut stage, s) = stage_with(|g| {
            g.begin_fill(0xFF0000, 1.0);
            g.draw_rect(10.0, 10.0, 20.0, 20.0);
        });
        stage.get_mut(s).unwrap().set_filters(filters);
        render_both(&stage);
    }
}

#[test]
fn deeply_nested_filtered_containers_do_not_overflow_the_stack() {
    // On a 2 MiB stack (a spawned thread's default), as a game's render thread may have.
    let pixel = std::thread::Builder::new()
        .stack_size(2 << 20)
        .spawn(|| {
            let mut stage: Stage = Stage::new(64.0, 64.0);
            let mut parent = stage.root();
            for _ in 0..10_000 {
                let c = stage.create_sprite();
                stage.add_child(parent, c).unwrap();
                stage.get_mut(c).unwrap().set_filters(vec![DropShadowFilter::default().into()]);
                parent = c;
            }
            let s = stage.create_shape();
            stage.add_child(parent, s).unwrap();
            let g = stage.get_mut(s).unwrap().graphics_mut();
            g.begin_fill(0xFF0000, 1.0);
            g.draw_rect(10.0, 10.0, 20.0, 20.0);
            render_both(&stage).get_pixel(20, 20).0
        })
        .unwrap()
        .join()
        .expect("no stack overflow");
    // Past MAX_FILTER_DEPTH the inner branches draw unfiltered; the shape still shows.
    const { assert!(MAX_FILTER_DEPTH < 10_000) };
    assert_eq!(pixel, [255, 0, 0, 255], "the shape is drawn");
}

#[test]
fn filter_work_past_the_limit_draws_the_object_unfiltered_on_both_backends() {
    use kinetica::render::limits::{MAX_FILTER_WORK, MAX_FILTERS, filter_cost};
    // 64 quality-15 bevels over a 1024² layer: minutes of filtering, past MAX_FILTER_WORK.
    let bevels = vec![
        BitmapFilter::Bevel(BevelFilter { quality: 15, ..BevelFilter::default() });
        MAX_FILTERS
    ];
    assert!(1024 * 1024 * filter_cost(&bevels) > MAX_FILTER_WORK);
    let mut stage: Stage = Stage::new(1024.0, 1024.0);
    let root = stage.root();
    let s = stage.create_shape();
    stage.add_child(root, s).unwrap();
    let o = stage.get_mut(s).unwrap();
    o.set_filters(bevels);
    let g = o.graphics_mut();
    g.begin_fill(0xFF0000, 1.0);
    g.draw_rect(0.0, 0.0, 1024.0, 1024.0);
    let list = stage.render_list();
    let cpu = CpuRenderer::new().render(&list).unwrap();
    assert_eq!(cpu.get_pixel(0, 0).0, [255, 0, 0, 255], "no bevel highlight: unfiltered");
    #[cfg(feature = "gpu")]
    if let Some(mut gpu) = kinetica_test_support::gpu_or_skip("filter work limit") {
        let img = gpu.render(&list).unwrap();
        assert_eq!(img.get_pixel(0, 0).0, [255, 0, 0, 255], "the GPU draws it unfiltered too");
    }
}
