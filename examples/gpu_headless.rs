//! Renders a small scene through the GPU backend to a PNG, falling back to the CPU backend
//! when the machine has no adapter.
//!
//! `cargo run --example gpu_headless -- out.png` (default `gpu_headless.png`). Pick an
//! adapter with `WGPU_BACKEND=vulkan` or `WGPU_BACKEND=gl`.

use kinetica::graphics::{GradientOptions, GradientType, LineStyle};
use kinetica::render::{Backend, Renderer};
use kinetica::{Matrix, Stage};

fn scene() -> Stage {
    let mut stage: Stage = Stage::new(320.0, 200.0);
    stage.set_background_color(0x202830);
    let root = stage.root();
    for i in 0..5 {
        let s = stage.create_sprite();
        stage.add_child(root, s).expect("root is a container");
        let o = stage.get_mut(s).expect("just made");
        o.set_position(50.0 + i as f64 * 55.0, 100.0);
        o.set_rotation(i as f64 * 18.0);
        let g = o.graphics_mut();
        g.begin_gradient_fill(
            GradientType::Radial,
            &[0xFFFFFF, 0xFF6600 + i * 0x10, 0x330066],
            &[1.0, 1.0, 1.0],
            &[0.0, 140.0, 255.0],
            &GradientOptions::with_matrix(Matrix::gradient_box(60.0, 60.0, 0.0, -30.0, -30.0)),
        );
        g.draw_circle(0.0, 0.0, 25.0);
        g.end_fill();
        g.line_style_with(LineStyle::new(3.0, 0xFFFFFF, 0.8));
        g.move_to(-25.0, 35.0);
        g.curve_to(0.0, 10.0, 25.0, 35.0);
    }
    stage
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).unwrap_or_else(|| "gpu_headless.png".into());
    let stage = scene();
    let mut renderer = Renderer::gpu_or_cpu();
    match renderer.fallback_reason() {
        Some(why) => println!("{why}; using the CPU backend"),
        None => println!("{} adapter: {}", renderer.backend(), renderer.adapter()),
    }
    debug_assert!(renderer.backend() == Backend::Gpu || renderer.fallback_reason().is_some());
    renderer.render(&stage.render_list())?.save(&path)?;
    println!("wrote {path}");
    Ok(())
}
