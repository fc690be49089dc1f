//! The stage widget driven through egui without a window: input mapping, the clock, and
//! the GPU stage on a device like eframe's, against the CPU backend.

use eframe::egui::{self, Event, Pos2, Rect, pos2, vec2};
use eframe::egui_wgpu::RenderState;
use kinetica_core::Stage;
use kinetica_core::events::EventType;
use kinetica_host::{Game, StageResponse, StageView};

/// A 550×400 stage with a red ball that moves 2 px a frame, and a counter of frames.
fn ball_game() -> Game<u32> {
    let mut stage: Stage<u32> = Stage::new(550.0, 400.0);
    let ball = stage.create_sprite();
    let g = stage.graphics(ball).unwrap();
    g.begin_fill(0xFF0000, 1.0);
    g.draw_circle(0.0, 0.0, 40.0);
    stage.get_mut(ball).unwrap().set_position(100.0, 200.0);
    let root = stage.root();
    stage.add_child(root, ball).unwrap();
    stage.add_event_listener(ball, EventType::EnterFrame, move |n: &mut u32, s, _| {
        *n += 1;
        let b = s.get_mut(ball)?;
        b.set_x(b.x() + 2.0);
        Ok(())
    });
    Game::new(stage, 0)
}

/// One UI frame of 1100×400 points showing only the stage, `dt` seconds after the last.
fn frame(
    ctx: &egui::Context,
    view: &mut StageView,
    game: &mut Game<u32>,
    dt: f64,
    events: Vec<Event>,
) -> (StageResponse, Vec<egui::TextureId>) {
    frame_sized(ctx, view, game, dt, events, vec2(1100.0, 400.0))
}

fn frame_sized(
    ctx: &egui::Context,
    view: &mut StageView,
    game: &mut Game<u32>,
    dt: f64,
    events: Vec<Event>,
    size: egui::Vec2,
) -> (StageResponse, Vec<egui::TextureId>) {
    let input = egui::RawInput {
        screen_rect: Some(Rect::from_min_size(Pos2::ZERO, size)),
        events,
        focused: true,
        ..Default::default()
    };
    let mut shown = None;
    let mut out = ctx.run_ui(input, |ui| {
        let panel = egui::CentralPanel::default().frame(egui::Frame::NONE);
        shown = Some(panel.show(ui, |ui| view.show_dt(ui, game, dt)).inner);
    });
    // No painter here: the texture uploads are dropped on purpose.
    out.textures_delta.clear();
    let painted = out
        .shapes
        .iter()
        .filter_map(|c| match &c.shape {
            egui::Shape::Mesh(m) => Some(m.texture_id),
            _ => None,
        })
        .collect();
    (shown.expect("the panel ran"), painted)
}

#[test]
fn the_stage_fits_and_maps_the_pointer_to_stage_pixels() {
    let (ctx, mut view, mut game) = (egui::Context::default(), StageView::new(None), ball_game());
    let (shown, _) = frame(&ctx, &mut view, &mut game, 0.0, vec![]);
    // 550×400 in 1100×400 points: scale 1, centred horizontally.
    assert_eq!(shown.fit.scale, 1.0);
    assert_eq!(shown.fit.rect.min, pos2(275.0, 0.0));
    let p = pos2(275.0 + 137.5, 100.0);
    let press = Event::PointerButton {
        pos: p,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: Default::default(),
    };
    let (shown, _) = frame(&ctx, &mut view, &mut game, 0.0, vec![Event::PointerMoved(p), press]);
    use kinetica_core::stage::StageInput::{PointerDown, PointerMove};
    assert_eq!(
        shown.inputs,
        [PointerMove { x: 137.5, y: 100.0 }, PointerDown { x: 137.5, y: 100.0 }]
    );
    assert!(ctx.memory(|m| m.has_focus(view.id())), "a press on the stage takes the keyboard");
    let release = Event::PointerButton {
        pos: p,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: Default::default(),
    };
    let (shown, _) = frame(&ctx, &mut view, &mut game, 0.0, vec![release]);
    assert_eq!(shown.inputs, [kinetica_core::stage::StageInput::PointerUp { x: 137.5, y: 100.0 }]);
    assert!(ctx.memory(|m| m.has_focus(view.id())), "and keeps it");
}

/// A slow frame brings the click that focuses the stage and the first arrow key together:
/// the arrow is the program's key, and egui must not move the focus on it to the button at
/// the stage's right (where Space would then press it).
#[test]
fn an_arrow_in_the_frame_of_the_focusing_click_stays_with_the_stage() {
    let (ctx, mut view, mut game) = (egui::Context::default(), StageView::new(None), ball_game());
    let id = view.id();
    let mut run = |events: Vec<Event>| {
        let input = egui::RawInput {
            screen_rect: Some(Rect::from_min_size(Pos2::ZERO, vec2(1100.0, 400.0))),
            events,
            focused: true,
            ..Default::default()
        };
        let mut shown = None;
        let mut out = ctx.run_ui(input, |ui| {
            egui::Panel::right("side").show(ui, |ui| {
                let _ = ui.button("a button at the stage's right");
            });
            let panel = egui::CentralPanel::default().frame(egui::Frame::NONE);
            shown = Some(panel.show(ui, |ui| view.show_dt(ui, &mut game, 0.0)).inner);
        });
        out.textures_delta.clear();
        shown.expect("the panel ran").inputs
    };
    let p = pos2(300.0, 100.0);
    let button = |pressed| Event::PointerButton {
        pos: p,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: Default::default(),
    };
    let arrow = |pressed| Event::Key {
        key: egui::Key::ArrowRight,
        physical_key: None,
        pressed,
        repeat: false,
        modifiers: Default::default(),
    };
    // egui hit-tests against the widgets of the frame before.
    run(vec![]);
    let inputs = run(vec![Event::PointerMoved(p), button(true), button(false), arrow(true)]);
    use kinetica_core::stage::StageInput::KeyDown;
    assert!(inputs.iter().any(|i| matches!(i, KeyDown { key_code: 39, .. })), "{inputs:?}");
    assert!(ctx.memory(|m| m.has_focus(id)), "the arrow did not take the focus away");
    let inputs = run(vec![arrow(false), arrow(true)]);
    assert_eq!(inputs.len(), 2, "{inputs:?}");
    assert!(ctx.memory(|m| m.has_focus(id)));
}

#[test]
fn frames_follow_the_clock_not_the_refresh_rate() {
    let (ctx, mut view, mut game) = (egui::Context::default(), StageView::new(None), ball_game());
    let mut frames = 0;
    for _ in 0..120 {
        frames += frame(&ctx, &mut view, &mut game, 1.0 / 120.0, vec![]).0.frames;
    }
    // One second at 30 fps, whatever the 120 Hz UI does.
    assert!((29..=30).contains(&game.state), "{}", game.state);
    assert_eq!(u64::from(frames), game.stage.frame());
    view.clock_mut().set_speed(2.0);
    let before = game.state;
    for _ in 0..30 {
        frame(&ctx, &mut view, &mut game, 1.0 / 30.0, vec![]);
    }
    assert!((59..=60).contains(&(game.state - before)), "{}", game.state - before);
    view.clock_mut().set_playing(false);
    let before = game.state;
    frame(&ctx, &mut view, &mut game, 1.0, vec![]);
    assert_eq!(game.state, before, "paused");
}

#[test]
fn real_time_keeps_the_program_clock_on_the_wall_clock_when_refreshes_are_slow() {
    let ctx = egui::Context::default();
    let (mut view, mut game) = (StageView::new(None), ball_game());
    view.clock_mut().set_timing(kinetica_host::clock::Timing::RealTime);
    frame(&ctx, &mut view, &mut game, 0.0, vec![]);
    let mut dropped = 0;
    for _ in 0..4 {
        let (shown, _) = frame(&ctx, &mut view, &mut game, 0.5, vec![]);
        dropped += shown.dropped;
    }
    // Two refreshes a second: one frame each, and getTimer() still covers the 2 s.
    assert_eq!((game.state, dropped), (4, 56));
    assert_eq!(game.stage.get_timer(), 2000);
    let rates = view.rates();
    assert!((rates.ui_fps - 2.0).abs() < 1e-9 && (rates.frames_per_s - 2.0).abs() < 1e-9);
    assert!((rates.dropped_per_s - 28.0).abs() < 1e-9, "{rates:?}");
    assert!(rates.behind(), "dropping frames is falling behind");

    // Every frame, the same refreshes run up to the cap and the program falls behind.
    let (mut view, mut game) = (StageView::new(None), ball_game());
    frame(&ctx, &mut view, &mut game, 0.0, vec![]);
    frame(&ctx, &mut view, &mut game, 0.5, vec![]);
    assert_eq!(game.state, 8, "capped at MAX_STEPS_PER_TICK");
    assert_eq!(game.stage.get_timer(), 266, "the clock counts frames run");
    for _ in 0..30 {
        frame(&ctx, &mut view, &mut game, 1.0 / 30.0, vec![]);
    }
    let rates = view.rates();
    assert!((rates.frames_per_s - 30.0).abs() < 1.01 && !rates.behind(), "{rates:?}");
}

#[test]
fn the_cpu_stage_is_uploaded_and_painted() {
    let (ctx, mut view, mut game) = (egui::Context::default(), StageView::new(None), ball_game());
    let (_, painted) = frame(&ctx, &mut view, &mut game, 0.1, vec![]);
    let id = view.cpu_texture().expect("uploaded");
    assert!(painted.contains(&id));
    assert!(!view.is_gpu());
}

/// A wgpu render state like eframe's, on a headless device with egui-wgpu's renderer;
/// `None` (skip) only when there is no adapter and `KINETICA_SKIP_GPU` is set.
fn render_state() -> Option<RenderState> {
    use eframe::{egui_wgpu, wgpu};
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
    let adapter = pollster::block_on(instance.request_adapter(&Default::default())).or_else(|_| {
        pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            force_fallback_adapter: true,
            ..Default::default()
        }))
    });
    let adapter = match adapter {
        Ok(a) => a,
        Err(e) if std::env::var_os("KINETICA_SKIP_GPU").is_some() => {
            eprintln!("SKIPPING the GPU stage test (KINETICA_SKIP_GPU set): {e}");
            return None;
        }
        Err(e) => {
            panic!("no wgpu adapter ({e}): install mesa-vulkan-drivers or set KINETICA_SKIP_GPU=1")
        }
    };
    let (device, queue) =
        pollster::block_on(adapter.request_device(&Default::default())).expect("device");
    let format = kinetica_host::gpu_stage::FORMAT;
    let renderer = egui_wgpu::Renderer::new(&device, format, Default::default());
    Some(RenderState {
        adapter,
        available_adapters: Vec::new(),
        instance,
        device,
        queue,
        target_format: format,
        renderer: std::sync::Arc::new(egui::mutex::RwLock::new(renderer)),
    })
}

/// Copies a texture of [`kinetica_host::gpu_stage::FORMAT`] back to an image.
fn read_back(rs: &RenderState, texture: &eframe::wgpu::Texture) -> image::RgbaImage {
    use eframe::wgpu;
    let (w, h) = (texture.width(), texture.height());
    let row = (w * 4).div_ceil(256) * 256;
    let buffer = rs.device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: u64::from(row * h),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = rs.device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: Some(h),
            },
        },
        texture.size(),
    );
    rs.queue.submit([encoder.finish()]);
    buffer.slice(..).map_async(wgpu::MapMode::Read, |r| r.expect("maps"));
    rs.device.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
    let data = buffer.slice(..).get_mapped_range().expect("mapped");
    let mut img = image::RgbaImage::new(w, h);
    for y in 0..h {
        let src = &data[(y * row) as usize..(y * row + w * 4) as usize];
        img.as_mut()[(y * w * 4) as usize..((y + 1) * w * 4) as usize].copy_from_slice(src);
    }
    img
}

#[test]
fn the_gpu_stage_is_an_offscreen_native_texture_matching_the_cpu() {
    use kinetica_render::CpuRenderer;
    use kinetica_test_support::{Tolerance, compare};
    let Some(rs) = render_state() else { return };
    let (ctx, mut game) = (egui::Context::default(), ball_game());
    let mut view = StageView::new(Some(&rs));
    assert!(view.is_gpu(), "{}", view.backend_line());
    assert!(view.backend_line().contains("GPU backend (4× MSAA"), "{}", view.backend_line());
    frame(&ctx, &mut view, &mut game, 0.0, vec![]);
    let (_, painted) = frame(&ctx, &mut view, &mut game, 0.5, vec![]);
    let id = view.gpu_texture().expect("the GPU stage drew");
    assert!(matches!(id, egui::TextureId::User(_)), "a native texture: {id:?}");
    assert!(rs.renderer.read().texture(&id).is_some(), "registered with egui-wgpu");
    assert!(painted.contains(&id), "and painted as the stage image");
    assert!(view.cpu_texture().is_none(), "nothing went through the CPU upload path");
    let t = view.gpu_stage().unwrap().texture().unwrap();
    assert_eq!((t.width(), t.height()), (550, 400), "the size on screen (1 px a point)");

    // At the stage's own size it is the CPU image within the parity tolerances of
    // tests/gpu_parity.rs: 3 levels but on anti-aliased edge pixels, 72 levels but on a few.
    let list = game.stage.render_list();
    let g = view.gpu_stage().unwrap();
    g.draw(&list, (550, 400)).expect("draws");
    let gpu = read_back(&rs, g.texture().unwrap());
    let cpu = CpuRenderer::new().render(&list).unwrap();
    let interior = compare(&cpu, &gpu, Tolerance::new(3, 260));
    let shape = compare(&cpu, &gpu, Tolerance::new(72, 14));
    eprintln!("GPU stage: interior {} shape {}", interior.outliers, shape.outliers);
    assert!(interior.passed && shape.passed, "{interior}\n{shape}");

    // Paused, an unchanged stage is not redrawn; a new size on screen is.
    view.clock_mut().set_playing(false);
    let (shown, _) = frame(&ctx, &mut view, &mut game, 0.0, vec![]);
    assert_eq!(shown.render_ms, 0.0, "unchanged: not redrawn");
    frame_sized(&ctx, &mut view, &mut game, 0.0, vec![], vec2(300.0, 200.0));
    let t = view.gpu_stage().unwrap().texture().unwrap();
    assert_eq!((t.width(), t.height()), (275, 200), "redrawn at the new size");
    assert_eq!(view.gpu_texture(), Some(id), "the same egui id, updated in place");
}

#[test]
fn a_failing_gpu_stage_falls_back_to_the_cpu_and_says_so() {
    let Some(rs) = render_state() else { return };
    let (ctx, mut game) = (egui::Context::default(), ball_game());
    let mut view = StageView::new(Some(&rs));
    frame(&ctx, &mut view, &mut game, 0.1, vec![]);
    assert!(view.gpu_texture().is_some());
    // Device loss (a driver reset; here on purpose) must not freeze the stage: work on a
    // lost device is silently dropped, so the stage notices the loss and moves to the CPU.
    rs.device.destroy();
    // wgpu reports the loss once the queue has drained; eframe's frames poll, as here.
    let _ = rs.device.poll(eframe::wgpu::PollType::wait_indefinitely());
    let (_, painted) = frame(&ctx, &mut view, &mut game, 0.5, vec![]);
    assert!(view.backend_line().contains("the GPU stage failed"), "{}", view.backend_line());
    assert!(view.gpu_texture().is_none() && !view.is_gpu());
    let id = view.cpu_texture().expect("the CPU texture");
    assert!(painted.contains(&id));
    assert!(view.last_error().unwrap().contains("switched to the CPU backend"));
}
