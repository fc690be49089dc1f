//! Uses Kinetica the way a game with its own wgpu and egui does: its egui `Ui` hosts
//! Kinetica's `StageView`, and its wgpu `Device` draws Kinetica's stage. It compiles only if
//! those are the very crates Kinetica uses, and it checks the pixels it gets.
use kinetica::host::{Game, StageView};
use kinetica::Renderer;
use kinetica::{Stage, events::EventType};

fn game() -> Game<u32> {
    let mut stage: Stage<u32> = Stage::new(64.0, 48.0);
    let (root, dot) = (stage.root(), stage.create_sprite());
    let g = stage.graphics(dot).expect("a new sprite");
    g.begin_fill(0xFF0000, 1.0);
    g.draw_rect(0.0, 0.0, 32.0, 48.0);
    stage.add_child(root, dot).expect("the root takes children");
    stage.add_event_listener(root, EventType::EnterFrame, |n: &mut u32, _, _| {
        *n += 1;
        Ok(())
    });
    Game::new(stage, 0)
}

fn main() {
    // The game's own egui, running Kinetica's widget.
    let ctx = egui::Context::default();
    let (mut view, mut game) = (StageView::new(None), game());
    for _ in 0..3 {
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui: &mut egui::Ui| {
            view.show_dt(ui, &mut game, 1.0 / 30.0);
        });
        out.textures_delta.clear();
    }
    assert_eq!(game.state, 3, "three frames at 30 fps");

    // The game's own wgpu device, drawing Kinetica's stage.
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
    let adapter = pollster::block_on(instance.request_adapter(&Default::default()))
        .expect("a wgpu adapter (lavapipe in CI)");
    let (device, queue): (wgpu::Device, wgpu::Queue) =
        pollster::block_on(adapter.request_device(&Default::default())).expect("a device");
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let mut renderer = Renderer::on_device(device, queue, format);
    let img = renderer.render(&game.stage.render_list()).expect("renders");
    let (left, right) = (img.get_pixel(8, 24).0, img.get_pixel(56, 24).0);
    assert_eq!((left, right), ([255, 0, 0, 255], [255, 255, 255, 255]));
    println!("outside-game: OK: egui widget ran 3 frames; {} drew the stage", adapter.get_info().name);
}
