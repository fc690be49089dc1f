//! The stage drawn by the GPU backend on eframe's own device: an offscreen texture the size
//! of the stage on screen (in physical pixels), drawn with its own MSAA by
//! [`Renderer::render_to_view`] and registered with egui as a native texture, so a frame
//! never leaves the GPU.

use eframe::egui::TextureId;
use eframe::egui_wgpu::RenderState;
use eframe::wgpu;
use kinetica_core::render_list::RenderList;
use kinetica_render::{GpuError, RenderError, Renderer};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// The format egui-wgpu samples native textures in; the stage's bytes then match the CPU
/// backend's (plain UNORM, premultiplied, opaque over the stage background).
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The offscreen stage target and the egui texture that shows it.
pub struct GpuStage {
    renderer: Renderer,
    state: RenderState,
    target: Option<Target>,
    id: Option<TextureId>,
    /// Set by the device's lost callback: work on a lost device is silently dropped (as
    /// WebGPU specifies), so the stage would freeze without this.
    lost: Arc<AtomicBool>,
}

struct Target {
    texture: wgpu::Texture,
    size: (u32, u32),
}

impl std::fmt::Debug for GpuStage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GpuStage")
            .field("size", &self.target.as_ref().map(|t| t.size))
            .field("id", &self.id)
            .finish_non_exhaustive()
    }
}

impl GpuStage {
    /// A GPU renderer on egui's device and queue.
    ///
    /// # Errors
    /// The validation error wgpu reported while building the renderer's pipelines on this
    /// device (the caller then keeps the CPU backend).
    pub fn new(state: &RenderState) -> Result<GpuStage, String> {
        let scope = state.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let renderer = Renderer::on_device(state.device.clone(), state.queue.clone(), FORMAT);
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(e.to_string());
        }
        // egui-wgpu and eframe leave the device's lost callback unset; the stage takes it.
        let lost = Arc::new(AtomicBool::new(false));
        let flag = lost.clone();
        state.device.set_device_lost_callback(move |_, _| flag.store(true, Ordering::SeqCst));
        Ok(GpuStage { renderer, state: state.clone(), target: None, id: None, lost })
    }

    /// MSAA samples per pixel the stage is drawn with at `quality`.
    pub fn samples(&self, quality: kinetica_core::stage::StageQuality) -> u32 {
        self.renderer.sample_count(quality)
    }

    /// Draws `list` into the offscreen texture at `size` physical pixels (reallocated when
    /// the size changes) and returns the egui texture showing it. A zero size (a collapsed
    /// panel) keeps the last image.
    ///
    /// # Errors
    /// What the GPU backend reports, and [`GpuError::DeviceLost`] once
    /// eframe's device is lost; the caller falls back to the CPU.
    pub fn draw(
        &mut self,
        list: &RenderList<'_>,
        size: (u32, u32),
    ) -> Result<Option<TextureId>, RenderError> {
        // A non-blocking poll runs the device's maintenance, which is where a loss is noticed
        // and the callback called; it waits for nothing.
        let _ = self.state.device.poll(wgpu::PollType::Poll);
        if self.lost.load(Ordering::SeqCst) {
            return Err(GpuError::DeviceLost.into());
        }
        let max = self.state.device.limits().max_texture_dimension_2d;
        let size = (size.0.min(max), size.1.min(max));
        if size.0 == 0 || size.1 == 0 {
            return Ok(self.id);
        }
        if self.target.as_ref().is_none_or(|t| t.size != size) {
            let texture = self.state.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("kinetica stage"),
                size: wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: FORMAT,
                // COPY_SRC lets tests read the stage back.
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::TEXTURE_BINDING
                    | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
            let mut egui = self.state.renderer.write();
            let filter = wgpu::FilterMode::Linear;
            match self.id {
                Some(id) => egui.update_egui_texture_from_wgpu_texture(
                    &self.state.device,
                    &view,
                    filter,
                    id,
                ),
                None => {
                    self.id = Some(egui.register_native_texture(&self.state.device, &view, filter))
                }
            }
            self.target = Some(Target { texture, size });
        }
        let Some(target) = &self.target else { return Ok(self.id) };
        let view = target.texture.create_view(&wgpu::TextureViewDescriptor::default());
        self.renderer.render_to_view(list, &view, size.0, size.1)?;
        Ok(self.id)
    }

    /// The offscreen texture, once drawn.
    pub fn texture(&self) -> Option<&wgpu::Texture> {
        self.target.as_ref().map(|t| &t.texture)
    }

    /// The renderer, for screenshots at the stage's own size.
    pub fn renderer(&mut self) -> &mut Renderer {
        &mut self.renderer
    }
}

impl Drop for GpuStage {
    fn drop(&mut self) {
        if let Some(id) = self.id.take() {
            self.state.renderer.write().free_texture(&id);
        }
    }
}
