//! The GPU backend's own behaviour: the tessellation cache and its counter, batching,
//! MSAA by quality, host devices and views, 0×0 targets, device loss, bad input, and the
//! CPU fallback. Like the parity test, these fail loudly without an adapter unless
//! `KINETICA_SKIP_GPU` is set.
#![cfg(feature = "gpu")]

use kinetica::graphics::{GradientOptions, GradientType};
use kinetica::render::gpu::GpuError;
use kinetica::render::tiny_skia;
use kinetica::render::{Backend, CpuRenderer, GpuRenderer, RenderError, Renderer};
use kinetica::stage::StageQuality;
use kinetica::{Matrix, ObjectId, Stage};
use kinetica_test_support::{Tolerance, compare, gpu_or_skip};

fn gpu() -> Option<GpuRenderer> {
    gpu_or_skip("GPU backend test")
}

fn circle(stage: &mut Stage, x: f64, y: f64, color: u32) -> ObjectId {
    let root = stage.root();
    let s = stage.create_shape();
    stage.add_child(root, s).unwrap();
    let o = stage.get_mut(s).unwrap();
    o.set_position(x, y);
    let g = o.graphics_mut();
    g.begin_fill(color, 1.0);
    g.draw_circle(0.0, 0.0, 10.0);
    g.end_fill();
    s
}

#[test]
fn renderers_move_between_threads() {
    fn send<T: Send>() {}
    send::<GpuRenderer>();
    send::<Renderer>();
}

#[test]
fn only_changed_drawings_or_big_scale_changes_tessellate() {
    let Some(mut r) = gpu() else { return };
    let mut stage: Stage = Stage::new(100.0, 100.0);
    let a = circle(&mut stage, 20.0, 20.0, 0xFF0000);
    let b = circle(&mut stage, 60.0, 60.0, 0x0000FF);
    r.render(&stage.render_list()).unwrap();
    assert_eq!(r.tessellations_last_frame(), 1, "two equal circles share one mesh");
    let o = stage.get_mut(a).unwrap();
    o.set_position(30.0, 40.0);
    o.set_rotation(45.0);
    o.set_alpha(0.5);
    o.set_scale_x(1.5);
    r.render(&stage.render_list()).unwrap();
    assert_eq!(r.tessellations_last_frame(), 0, "move, turn, fade and 1.5× reuse meshes");
    stage.get_mut(a).unwrap().set_scale_x(3.0);
    r.render(&stage.render_list()).unwrap();
    assert_eq!(r.tessellations_last_frame(), 1, "3× leaves the ×2 band");
    stage.get_mut(b).unwrap().graphics_mut().draw_rect(0.0, 0.0, 5.0, 5.0);
    r.render(&stage.render_list()).unwrap();
    assert_eq!(r.tessellations_last_frame(), 1, "new commands re-tessellate that object only");
    r.set_tessellation_cache(false);
    r.render(&stage.render_list()).unwrap();
    assert_eq!(r.tessellations_last_frame(), 2);
}

#[test]
fn consecutive_solid_items_share_one_draw() {
    let Some(mut r) = gpu() else { return };
    let mut stage: Stage = Stage::new(200.0, 260.0);
    for i in 0..100 {
        circle(&mut stage, (i % 10) as f64 * 20.0, (i / 10) as f64 * 20.0, i * 0x020301);
    }
    r.render(&stage.render_list()).unwrap();
    assert_eq!(r.draw_calls_last_frame(), 1, "100 solid circles, one draw");
    // Gradients in the middle split the run: solid, gradients (one atlas, one draw), solid.
    let root = stage.root();
    let cpu = CpuRenderer::new().render(&stage.render_list()).unwrap();
    for (i, colour) in [0xFF0000u32, 0x00FF00, 0x0000FF].into_iter().enumerate() {
        let s = stage.create_shape();
        stage.add_child_at(root, s, 50 + i).unwrap();
        let o = stage.get_mut(s).unwrap();
        o.set_position(i as f64 * 60.0, 205.0);
        let g = o.graphics_mut();
        g.begin_gradient_fill(
            GradientType::Linear,
            &[0, colour],
            &[1.0, 1.0],
            &[0.0, 255.0],
            &GradientOptions::with_matrix(Matrix::gradient_box(50.0, 50.0, 0.0, 0.0, 0.0)),
        );
        g.draw_rect(0.0, 0.0, 50.0, 50.0);
    }
    let img = r.render(&stage.render_list()).unwrap();
    assert_eq!(r.draw_calls_last_frame(), 3);
    // Each gradient reads its own ramp row: the right ends are red, green, blue.
    assert_eq!(img.get_pixel(49, 230).0, [252, 0, 0, 255]);
    assert_eq!(img.get_pixel(109, 230).0, [0, 252, 0, 255]);
    assert_eq!(img.get_pixel(169, 230).0, [0, 0, 252, 255]);
    assert_ne!(cpu, img);
}

#[test]
fn quality_picks_msaa_samples() {
    let Some(r) = gpu() else { return };
    assert_eq!(r.sample_count(StageQuality::Low), 1);
    assert_eq!(r.sample_count(StageQuality::High), 4, "4× is Flash's default and guaranteed");
    assert!(r.sample_count(StageQuality::Medium) >= 2);
    assert!(r.sample_count(StageQuality::Best) >= 4);
    // Every quality renders without a wgpu error.
    let mut r = r;
    let mut stage: Stage = Stage::new(40.0, 40.0);
    circle(&mut stage, 20.0, 20.0, 0x336699);
    for q in [StageQuality::Low, StageQuality::Medium, StageQuality::High, StageQuality::Best] {
        stage.set_quality(q);
        let img = r.render(&stage.render_list()).unwrap();
        assert_eq!(img.get_pixel(20, 20).0, [0x33, 0x66, 0x99, 255], "{q:?}");
    }
}

fn target(device: &wgpu::Device, w: u32, h: u32, format: wgpu::TextureFormat) -> wgpu::TextureView {
    device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some("host texture"),
            size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        })
        .create_view(&Default::default())
}

#[test]
fn host_device_views_and_zero_sized_targets() {
    let Some(mut headless) = gpu() else { return };
    let mut stage: Stage = Stage::new(64.0, 48.0);
    circle(&mut stage, 30.0, 20.0, 0xCC3300);
    let list = stage.render_list();
    let (device, queue) = (headless.device().clone(), headless.queue().clone());
    for format in [wgpu::TextureFormat::Rgba8Unorm, wgpu::TextureFormat::Bgra8UnormSrgb] {
        let mut host = GpuRenderer::with_device(device.clone(), queue.clone(), format);
        assert_eq!(host.adapter_name(), None);
        // A minimised window: nothing to draw, not an error, and the next frame works.
        host.render_to_view(&list, &target(&device, 1, 1, format), 0, 0).unwrap();
        host.render_to_view(&list, &target(&device, 128, 96, format), 128, 96).unwrap();
        host.render_to_view(&list, &target(&device, 64, 48, format), 64, 48).unwrap();
        // Headless readback on the host's device matches the renderer's own device.
        let a = host.render(&list).unwrap();
        let b = headless.render(&list).unwrap();
        assert!(compare(&b, &a, Tolerance::EXACT).passed, "{format:?}");
    }
}

/// The raw texels of a `w`×`h` RGBA8 texture (either byte order, as stored).
fn read_texels(device: &wgpu::Device, queue: &wgpu::Queue, t: &wgpu::Texture) -> Vec<[u8; 4]> {
    let (w, h) = (t.width(), t.height());
    let row = (w * 4).div_ceil(256) * 256;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: u64::from(row * h),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut enc = device.create_command_encoder(&Default::default());
    enc.copy_texture_to_buffer(
        t.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: None,
            },
        },
        t.size(),
    );
    queue.submit([enc.finish()]);
    buffer.map_async(wgpu::MapMode::Read, .., |r| r.expect("maps"));
    device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
    let bytes = buffer.get_mapped_range(..).unwrap();
    (0..h as usize)
        .flat_map(|y| {
            let start = y * row as usize;
            bytes[start..start + w as usize * 4]
                .chunks_exact(4)
                .map(|c| [c[0], c[1], c[2], c[3]])
                .collect::<Vec<_>>()
        })
        .collect()
}

#[test]
fn srgb_host_views_store_the_cpu_backend_bytes() {
    let Some(headless) = gpu() else { return };
    let mut stage: Stage = Stage::new(40.0, 30.0);
    stage.set_background_color(0x336699);
    circle(&mut stage, 20.0, 15.0, 0xCC8844);
    let list = stage.render_list();
    let expected = CpuRenderer::new().render(&list).unwrap();
    let (device, queue) = (headless.device().clone(), headless.queue().clone());
    for format in [wgpu::TextureFormat::Rgba8UnormSrgb, wgpu::TextureFormat::Bgra8Unorm] {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: None,
            size: wgpu::Extent3d { width: 40, height: 30, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let mut host = GpuRenderer::with_device(device.clone(), queue.clone(), format);
        host.render_to_view(&list, &texture.create_view(&Default::default()), 40, 30).unwrap();
        let texels = read_texels(&device, &queue, &texture);
        let rgba = |x: u32, y: u32| {
            let t = texels[(y * 40 + x) as usize];
            if format == wgpu::TextureFormat::Bgra8Unorm { [t[2], t[1], t[0], t[3]] } else { t }
        };
        for (x, y) in [(20, 15), (2, 2)] {
            let want = expected.get_pixel(x, y).0;
            let got = rgba(x, y);
            let close = want.iter().zip(&got).all(|(a, b)| a.abs_diff(*b) <= 1);
            assert!(close, "{format:?} at ({x}, {y}): CPU {want:?}, GPU {got:?}");
        }
    }
}

#[test]
fn a_lost_device_is_reported_then_replaced() {
    let Some(mut r) = gpu() else { return };
    let mut stage: Stage = Stage::new(32.0, 32.0);
    circle(&mut stage, 16.0, 16.0, 0x00FF00);
    let list = stage.render_list();
    let before = r.render(&list).unwrap();
    r.device().destroy();
    // The loss surfaces as an error, never a panic or a garbage image...
    assert!(matches!(r.render(&list), Err(GpuError::DeviceLost)));
    // ...and the headless renderer draws again on a fresh device.
    let after = r.render(&list).expect("renders on a new device");
    assert!(compare(&before, &after, Tolerance::EXACT).passed);
}

#[test]
fn bad_sizes_and_degenerate_items_are_errors_or_skipped() {
    let Some(mut r) = gpu() else { return };
    let stage: Stage = Stage::new(10.0, 10.0);
    let mut empty = stage.render_list();
    empty.width = 0.0;
    assert!(matches!(r.render(&empty), Err(GpuError::Render(RenderError::InvalidSize { .. }))));
    let mut stage: Stage = Stage::new(20.0, 20.0);
    assert!(matches!(
        r.render_scaled(&stage.render_list(), f64::NAN),
        Err(GpuError::Render(RenderError::InvalidScale(_)))
    ));
    let flat = circle(&mut stage, 10.0, 10.0, 0xFF0000);
    stage.get_mut(flat).unwrap().set_scale_x(0.0);
    let img = r.render(&stage.render_list()).unwrap();
    assert_eq!(img.get_pixel(10, 10).0, [255, 255, 255, 255], "a collapsed shape draws nothing");
    let big = r.render_scaled(&stage.render_list(), 2.0).unwrap();
    assert_eq!(big.dimensions(), (40, 40));
}

#[test]
fn hairlines_stay_one_pixel_at_any_scale() {
    let Some(mut r) = gpu() else { return };
    for scale in [1.0, 10.0, 0.1] {
        let mut stage: Stage = Stage::new(100.0, 40.0);
        let root = stage.root();
        let s = stage.create_sprite();
        stage.add_child(root, s).unwrap();
        let o = stage.get_mut(s).unwrap();
        o.set_position(0.0, 20.5);
        o.set_scale_x(scale);
        o.set_scale_y(scale);
        let g = o.graphics_mut();
        g.line_style(0.0, 0x000000, 1.0);
        g.move_to(10.0 / scale, 0.0);
        g.line_to(90.0 / scale, 0.0);
        let img = r.render(&stage.render_list()).unwrap();
        let dark: Vec<u32> = (0..40).filter(|&y| img.get_pixel(50, y).0[0] < 128).collect();
        assert_eq!(dark, vec![20], "scale {scale}");
    }
}

#[test]
fn the_fallback_renderer_draws_like_the_cpu_backend() {
    let mut stage: Stage = Stage::new(50.0, 50.0);
    circle(&mut stage, 25.0, 25.0, 0x3366CC);
    let list = stage.render_list();
    let mut auto = Renderer::gpu_or_cpu();
    if std::env::var_os("KINETICA_SKIP_GPU").is_none() {
        assert_eq!(auto.backend(), Backend::Gpu, "this machine has an adapter");
    }
    let expected = CpuRenderer::new().render(&list).unwrap();
    let actual = auto.render(&list).unwrap();
    // Same interior; edges within MSAA's coverage steps.
    assert!(compare(&expected, &actual, Tolerance::new(72, 0)).passed);
    assert_eq!(actual.get_pixel(25, 25).0, [0x33, 0x66, 0xCC, 255]);
}

#[test]
fn no_adapter_is_a_clear_error_and_the_fallback_is_the_cpu() {
    const NAME: &str = "no_adapter_is_a_clear_error_and_the_fallback_is_the_cpu";
    if std::env::var_os("KINETICA_NO_ADAPTER_CHILD").is_some() {
        let e = GpuRenderer::new_headless().expect_err("no adapter for the Metal backend here");
        assert!(matches!(e, GpuError::NoAdapter(_)), "{e}");
        assert!(e.to_string().starts_with("no GPU adapter: backends"), "{e}");
        let fallback = Renderer::gpu_or_cpu();
        assert_eq!(fallback.backend(), Backend::Cpu);
        assert!(fallback.fallback_reason().is_some_and(|r| r.starts_with("no GPU adapter")));
        let e = Renderer::gpu().expect_err("no adapter");
        assert!(matches!(&e, RenderError::Gpu(g) if matches!(**g, GpuError::NoAdapter(_))), "{e}");
        return;
    }
    if cfg!(target_os = "macos") {
        return; // Metal exists there; the child below would find an adapter.
    }
    // Backend choice is read from the environment, so ask for one this OS lacks in a child.
    let out = std::process::Command::new(std::env::current_exe().expect("test binary"))
        .args(["--exact", NAME, "--nocapture", "--test-threads=1"])
        .env("KINETICA_NO_ADAPTER_CHILD", "1")
        .env("WGPU_BACKEND", "metal")
        .output()
        .expect("runs the child");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains("1 passed"),
        "child failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn the_ramp_atlas_grows_and_reuses_rows() {
    let Some(mut r) = gpu() else { return };
    let mut stage: Stage = Stage::new(200.0, 200.0);
    let root = stage.root();
    let colour = |i: u32| (i * 2) << 16 | (255 - i * 2);
    let mut ids = Vec::new();
    for i in 0..100u32 {
        let s = stage.create_shape();
        stage.add_child(root, s).unwrap();
        let o = stage.get_mut(s).unwrap();
        o.set_position(f64::from(i % 10) * 20.0, f64::from(i / 10) * 20.0);
        o.graphics_mut().begin_gradient_fill(
            GradientType::Linear,
            &[colour(i), colour(i)],
            &[1.0, 1.0],
            &[0.0, 255.0],
            &GradientOptions::with_matrix(Matrix::gradient_box(20.0, 20.0, 0.0, 0.0, 0.0)),
        );
        o.graphics_mut().draw_rect(0.0, 0.0, 20.0, 20.0);
        ids.push(s);
    }
    let check = |img: &image::RgbaImage, colour: &dyn Fn(u32) -> u32| {
        for i in 0..100u32 {
            let (x, y) = ((i % 10) * 20 + 10, (i / 10) * 20 + 10);
            let c = colour(i);
            let want = [(c >> 16) as u8, (c >> 8) as u8, c as u8, 255];
            assert_eq!(img.get_pixel(x, y).0, want, "square {i}");
        }
    };
    check(&r.render(&stage.render_list()).unwrap(), &colour);
    assert_eq!(r.draw_calls_last_frame(), 1, "100 gradients, one draw");
    // Redraw every other square with new colours: their rows are freed and reused.
    let recolour = |i: u32| if i.is_multiple_of(2) { 0x00FF00 | i } else { colour(i) };
    for (i, &id) in ids.iter().enumerate().step_by(2) {
        let g = stage.get_mut(id).unwrap().graphics_mut();
        g.clear();
        g.begin_gradient_fill(
            GradientType::Linear,
            &[recolour(i as u32); 2],
            &[1.0, 1.0],
            &[0.0, 255.0],
            &GradientOptions::with_matrix(Matrix::gradient_box(20.0, 20.0, 0.0, 0.0, 0.0)),
        );
        g.draw_rect(0.0, 0.0, 20.0, 20.0);
    }
    check(&r.render(&stage.render_list()).unwrap(), &recolour);
}

/// `Renderer::gpu()`, or `None` where `gpu_or_skip` would skip.
fn gpu_front_door() -> Option<Renderer> {
    match Renderer::gpu() {
        Ok(r) => Some(r),
        Err(e) => {
            assert!(std::env::var_os(kinetica_test_support::SKIP_GPU_VAR).is_some(), "{e}");
            None
        }
    }
}

#[test]
fn the_gpu_renderer_draws_like_the_cpu_and_says_what_it_runs_on() {
    let Some(mut r) = gpu_front_door() else { return };
    let Some(own) = gpu() else { return };
    assert_eq!(r.backend(), Backend::Gpu);
    assert_eq!(r.fallback_reason(), None);
    assert_eq!(Some(r.adapter()), own.adapter_name());
    let info = own.adapter_info().expect("a headless renderer chose its adapter");
    assert_eq!(r.is_software(), info.device_type == wgpu::DeviceType::Cpu);
    assert_eq!(r.sample_count(StageQuality::High), 4);
    assert_eq!(r.sample_count(StageQuality::Low), 1);
    assert!(r.as_gpu().is_some() && r.as_cpu_mut().is_none());
    let mut stage: Stage = Stage::new(50.0, 40.0);
    circle(&mut stage, 25.0, 20.0, 0x3366CC);
    let list = stage.render_list();
    let mut cpu = Renderer::cpu();
    // The parity tolerances of tests/gpu_parity.rs: one circle's anti-aliased edge.
    let check = kinetica_test_support::parity(
        &cpu.render(&list).unwrap(),
        &r.render(&list).unwrap(),
        80,
        0,
    );
    assert!(check.passed(), "{check}");
    let scaled = r.render_scaled(&list, 2.0).unwrap();
    assert_eq!(scaled.dimensions(), (100, 80));
    // Into a pixmap: the same frame, read back into the caller's premultiplied pixels.
    let mut pixmap = tiny_skia::Pixmap::new(50, 40).unwrap();
    r.render_into(&list, &mut pixmap).unwrap();
    let into = image::RgbaImage::from_raw(50, 40, pixmap.clone().take_demultiplied()).unwrap();
    assert!(compare(&r.render(&list).unwrap(), &into, Tolerance::new(1, 0)).passed);
    let mut double = tiny_skia::Pixmap::new(100, 80).unwrap();
    r.render_into(&list, &mut double).unwrap();
    let into = image::RgbaImage::from_raw(100, 80, double.take_demultiplied()).unwrap();
    assert!(compare(&scaled, &into, Tolerance::new(1, 0)).passed, "stretched over the pixmap");
    // Errors arrive as RenderError: a bad size is the same variant as on the CPU.
    let mut empty = stage.render_list();
    empty.width = 0.0;
    assert!(matches!(r.render(&empty), Err(RenderError::InvalidSize { .. })));
    assert!(matches!(r.render_into(&empty, &mut pixmap), Err(RenderError::InvalidSize { .. })));
    assert!(matches!(r.render_scaled(&list, f64::NAN), Err(RenderError::InvalidScale(_))));
}

#[test]
fn the_renderer_on_a_host_device_draws_into_its_views() {
    let Some(headless) = gpu() else { return };
    let (device, queue) = (headless.device().clone(), headless.queue().clone());
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let mut r = Renderer::on_device(device.clone(), queue, format);
    assert_eq!(r.backend(), Backend::Gpu);
    assert_eq!(r.adapter(), "host wgpu device");
    assert!(!r.is_software(), "a host's adapter is not known");
    let mut stage: Stage = Stage::new(64.0, 48.0);
    circle(&mut stage, 30.0, 20.0, 0xCC3300);
    let list = stage.render_list();
    r.render_to_view(&list, &target(&device, 64, 48, format), 64, 48).unwrap();
    r.render_to_view(&list, &target(&device, 1, 1, format), 0, 0).unwrap();
    assert!(compare(&headless_render(&list), &r.render(&list).unwrap(), Tolerance::EXACT).passed);
    // The CPU backend has no device to draw into a texture with: an error, not a no-op.
    let e = Renderer::cpu().render_to_view(&list, &target(&device, 64, 48, format), 64, 48);
    assert!(matches!(e, Err(RenderError::NeedsGpu("render_to_view"))), "{e:?}");
}

fn headless_render(list: &kinetica::RenderList<'_>) -> image::RgbaImage {
    GpuRenderer::new_headless().expect("an adapter").render(list).expect("renders")
}

#[test]
fn gpu_errors_keep_their_message_and_cause() {
    let e = RenderError::from(GpuError::Render(RenderError::InvalidScale(0.0)));
    assert!(matches!(e, RenderError::InvalidScale(_)), "a size or scale error is unwrapped");
    let e = RenderError::from(GpuError::NoAdapter("backends METAL".into()));
    assert!(e.to_string().starts_with("no GPU adapter: backends METAL"), "{e}");
    assert!(matches!(&e, RenderError::Gpu(g) if matches!(**g, GpuError::NoAdapter(_))));
    assert!(std::error::Error::source(&e).is_none(), "transparent: the GpuError's own source");
}

/// 20,000 2×2 objects in a 400×200 grid, one per cell, each its own display object:
/// `kind` 0 solid squares, 1 gradient squares (one ramp, 20,000 drawings), 2 bitmap sprites
/// of one BitmapData.
fn grid_of_20k(kind: u32) -> Stage {
    let mut stage: Stage = Stage::new(400.0, 200.0);
    stage.set_quality(StageQuality::Low);
    let root = stage.root();
    let mut bunny = kinetica::bitmap::BitmapData::new(2, 2, true, 0xFF30_A0F0).unwrap();
    bunny.set_pixel32(1.0, 0.0, 0x80FF_2000);
    let key = stage.bitmaps_mut().insert(bunny);
    for i in 0..20_000_u32 {
        let id = if kind == 2 {
            stage.display_mut().create_bitmap(kinetica::display::BitmapRef::new(key, 2, 2))
        } else {
            let s = stage.create_shape();
            let g = stage.get_mut(s).unwrap().graphics_mut();
            if kind == 0 {
                g.begin_fill(i.wrapping_mul(2_654_435_761) & 0xFF_FFFF, 1.0);
            } else {
                g.begin_gradient_fill(
                    GradientType::Linear,
                    &[0xFF0000, 0x0000FF],
                    &[1.0, 1.0],
                    &[0.0, 255.0],
                    &GradientOptions::with_matrix(Matrix::gradient_box(2.0, 2.0, 0.0, 0.0, 0.0)),
                );
            }
            g.draw_rect(0.0, 0.0, 2.0, 2.0);
            g.end_fill();
            s
        };
        stage.add_child(root, id).unwrap();
        let o = stage.get_mut(id).unwrap();
        o.set_position(f64::from(i % 200) * 2.0, f64::from(i / 200) * 2.0);
    }
    stage
}

#[test]
fn frames_past_the_old_path_cap_draw_every_object() {
    let Some(mut r) = gpu() else { return };
    for kind in [0, 1, 2] {
        let stage = grid_of_20k(kind);
        let list = stage.render_list();
        let expected = CpuRenderer::new().render(&list).unwrap();
        let actual = r.render(&list).unwrap();
        let c = compare(&expected, &actual, Tolerance::new(2, 0));
        assert!(c.passed, "kind {kind}: {c:?}");
        // The last object drawn is there: the bottom-right cell is not the background.
        assert_ne!(actual.get_pixel(399, 199).0, [255, 255, 255, 255], "kind {kind}");
        let stats = r.last_frame_stats();
        assert_eq!(stats.records, 20_000, "kind {kind}");
        assert_eq!(stats.draw_calls, 1, "kind {kind}: one paint, one draw: {stats:?}");
    }
}

/// `n` solid circles in a 40-wide grid, each its own Shape and colour, circle `i` of radius
/// `radius(i)` (equal radii give equal commands), on a low-quality stage so the CPU and GPU
/// pixels agree exactly.
fn same_circles(n: u32, radius: impl Fn(u32) -> f64) -> Stage {
    let mut stage: Stage = Stage::new(400.0, 200.0);
    stage.set_quality(StageQuality::Low);
    let root = stage.root();
    for i in 0..n {
        let s = stage.create_shape();
        stage.add_child(root, s).unwrap();
        let o = stage.get_mut(s).unwrap();
        // Neighbours overlap, so paint order shows.
        o.set_position(f64::from(i % 40) * 9.5 + 8.0, f64::from(i / 40) * 9.0 + 8.0);
        let g = o.graphics_mut();
        g.begin_fill(i.wrapping_mul(2_654_435_761) & 0xFF_FFFF, 1.0);
        g.draw_circle(0.0, 0.0, radius(i));
        g.end_fill();
    }
    stage
}

#[test]
fn identical_drawings_share_one_mesh_and_draw_instanced() {
    let Some(mut r) = gpu() else { return };
    let stage = same_circles(800, |_| 6.0);
    let list = stage.render_list();
    let expected = CpuRenderer::new().render(&list).unwrap();
    let actual = r.render(&list).unwrap();
    let c = compare(&expected, &actual, Tolerance::new(2, 0));
    assert!(c.passed, "{c:?}");
    assert_eq!(r.tessellations_last_frame(), 1, "800 equal circles, one tessellation");
    let first = r.last_frame_stats();
    assert_eq!((first.draw_calls, first.records), (1, 800), "one instanced draw: {first:?}");
    // The upload is one circle's vertices and indices, not 800 copies: besides them only
    // the records (4 rows of 256 records of 96 bytes) and the globals (16 bytes).
    let mesh_bytes = first.upload_bytes.checked_sub(4 * 256 * 96 + 16);
    assert!(mesh_bytes.is_some_and(|b| b < 4096), "{first:?}");
    // Moving them uploads records only: the instanced batch's buffers are kept.
    let mut stage = stage;
    let ids: Vec<ObjectId> = stage.get(stage.root()).unwrap().children().to_vec();
    for &id in &ids {
        let o = stage.get_mut(id).unwrap();
        let x = o.x();
        o.set_x(x + 1.0);
    }
    let list = stage.render_list();
    let actual = r.render(&list).unwrap();
    assert_eq!(r.tessellations_last_frame(), 0);
    let moved = r.last_frame_stats();
    assert_eq!(moved.uploads, 2, "records and globals: {moved:?}");
    let c = compare(&CpuRenderer::new().render(&list).unwrap(), &actual, Tolerance::new(2, 0));
    assert!(c.passed, "{c:?}");
}

#[test]
fn a_different_mesh_breaks_an_instanced_run_and_keeps_paint_order() {
    let Some(mut r) = gpu() else { return };
    // 300 equal circles, a bigger one over its neighbours, 299 equal ones again: an
    // instanced draw, the odd circle, another instanced draw.
    let stage = same_circles(600, |i| if i == 300 { 9.0 } else { 6.0 });
    let list = stage.render_list();
    let expected = CpuRenderer::new().render(&list).unwrap();
    let actual = r.render(&list).unwrap();
    let c = compare(&expected, &actual, Tolerance::new(2, 0));
    assert!(c.passed, "paint order as on the CPU: {c:?}");
    assert_eq!(r.tessellations_last_frame(), 2);
    assert_eq!(r.last_frame_stats().draw_calls, 3, "{:?}", r.last_frame_stats());
    // Short stretches of one mesh stay in one concatenated batch: 40 equal circles with
    // every fifth one bigger is still one draw.
    let stage = same_circles(40, |i| if i % 5 == 0 { 9.0 } else { 6.0 });
    let list = stage.render_list();
    let actual = r.render(&list).unwrap();
    assert_eq!(r.last_frame_stats().draw_calls, 1, "{:?}", r.last_frame_stats());
    let c = compare(&CpuRenderer::new().render(&list).unwrap(), &actual, Tolerance::new(2, 0));
    assert!(c.passed, "{c:?}");
}
