//! Which of eframe's renderers draws a window: wgpu on a hardware GPU, OpenGL (glow) where
//! the only adapter is a software rasteriser (a VM, remote desktop, CI), because there the
//! wgpu path through Mesa's Vulkan rasteriser paints a 1280×760 window about 12 times a
//! second and the GL path 30 or more (`scripts/measure-sandbox-fps`).

use eframe::wgpu;

/// The renderer chosen for a window, and what it was chosen from.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct WindowRenderer {
    /// What eframe should draw with.
    pub renderer: eframe::Renderer,
    /// The adapter wgpu offered, in words (`"none"` without one).
    pub adapter: String,
    /// Whether that adapter is a software rasteriser (or there is none).
    pub software: bool,
    /// Why this renderer, for a status line.
    pub why: String,
}

/// Environment variable that forces a renderer: `wgpu` or `glow`.
pub const RENDERER_ENV: &str = "KINETICA_RENDERER";

/// Asks wgpu which adapter it would use (honouring `WGPU_BACKEND`) and picks the renderer:
/// wgpu on a hardware adapter, glow on a software one or none. [`RENDERER_ENV`] overrides.
pub fn choose_window_renderer() -> WindowRenderer {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
    let adapter = pollster::block_on(instance.request_adapter(&Default::default())).ok();
    let (name, software) = match &adapter {
        Some(a) => {
            let info = a.get_info();
            (
                format!("{:?} on {}", info.backend, info.name),
                info.device_type == wgpu::DeviceType::Cpu,
            )
        }
        None => ("none".to_string(), true),
    };
    decide(std::env::var(RENDERER_ENV).ok().as_deref(), name, software)
}

/// The choice itself, from the override and the adapter.
fn decide(forced: Option<&str>, adapter: String, software: bool) -> WindowRenderer {
    let (renderer, why) = match forced {
        Some("wgpu") => (eframe::Renderer::Wgpu, format!("{RENDERER_ENV}=wgpu")),
        Some("glow") => (eframe::Renderer::Glow, format!("{RENDERER_ENV}=glow")),
        _ if software => (
            eframe::Renderer::Glow,
            "OpenGL: the only adapter is a software rasteriser, where GL paints faster".into(),
        ),
        _ => (eframe::Renderer::Wgpu, "wgpu on the GPU".into()),
    };
    WindowRenderer { renderer, adapter, software, why }
}

/// Opens a native window drawn by [`choose_window_renderer`]'s pick and runs `make`'s app
/// in it until it closes. If OpenGL was picked and cannot start, wgpu is tried before
/// giving up. `make` gets the creation context and the renderer in use, and may fail with a
/// message (eframe then closes the window and returns it).
///
/// # Errors
/// eframe's error as text when no renderer could open the window.
pub fn open_window(
    title: &str,
    viewport: eframe::egui::ViewportBuilder,
    mut make: impl FnMut(
        &eframe::CreationContext<'_>,
        &WindowRenderer,
    ) -> Result<Box<dyn eframe::App>, String>,
) -> Result<(), String> {
    let first = choose_window_renderer();
    let mut tries = vec![first.clone()];
    if first.renderer == eframe::Renderer::Glow {
        let why = "wgpu: OpenGL could not open the window".to_string();
        tries.push(WindowRenderer { renderer: eframe::Renderer::Wgpu, why, ..first });
    }
    let mut last = String::new();
    for choice in tries {
        let mut started = false;
        let native = eframe::NativeOptions {
            viewport: viewport.clone(),
            renderer: choice.renderer,
            ..Default::default()
        };
        let result = eframe::run_native(
            title,
            native,
            Box::new(|cc| {
                started = true;
                make(cc, &choice).map_err(Into::into)
            }),
        );
        match result {
            Ok(()) => return Ok(()),
            // A failure after the app ran is the app's; only a renderer that never started
            // is worth another try.
            Err(e) if started => return Err(e.to_string()),
            Err(e) => last = e.to_string(),
        }
    }
    Err(last)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn software_adapters_get_gl_unless_told_otherwise() {
        let r = decide(None, "Vulkan on llvmpipe".into(), true);
        assert_eq!(r.renderer, eframe::Renderer::Glow);
        assert!(r.why.contains("software rasteriser"));
        assert_eq!(decide(None, "Vulkan on RTX".into(), false).renderer, eframe::Renderer::Wgpu);
        assert_eq!(decide(Some("wgpu"), "x".into(), true).renderer, eframe::Renderer::Wgpu);
        assert_eq!(decide(Some("glow"), "x".into(), false).renderer, eframe::Renderer::Glow);
        assert_eq!(decide(Some("bogus"), "x".into(), false).renderer, eframe::Renderer::Wgpu);
    }

    #[test]
    fn the_probe_picks_gl_exactly_when_the_adapter_is_software() {
        if std::env::var_os(RENDERER_ENV).is_some() {
            return; // forced: the choice is the override's, tested above
        }
        let r = choose_window_renderer();
        assert!(!r.adapter.is_empty());
        assert_eq!(r.renderer == eframe::Renderer::Glow, r.software, "{r:?}");
    }
}
