//! [`Renderer`], the front door: one type that draws a render list with whichever backend
//! it was made with, and says which one that is.

use crate::cpu::CpuRenderer;
use crate::error::RenderError;
#[cfg(feature = "gpu")]
use crate::gpu::GpuRenderer;
use image::RgbaImage;
use kinetica_core::render_list::RenderList;
use kinetica_core::stage::StageQuality;
use std::fmt;
use std::str::FromStr;
use tiny_skia::Pixmap;

/// Which backend a [`Renderer`] draws with.
///
/// Displays as `"cpu"` or `"gpu"` and parses back from those words (any case), so a
/// command line can take it through clap's `value_parser!`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Backend {
    /// tiny-skia on the CPU: always available, and the reference the GPU is checked against.
    #[default]
    Cpu,
    /// wgpu on a GPU adapter (or a software one such as lavapipe).
    Gpu,
}

impl Backend {
    /// Both backends, CPU first.
    pub const ALL: [Backend; 2] = [Backend::Cpu, Backend::Gpu];

    /// `"cpu"` or `"gpu"`.
    pub const fn name(self) -> &'static str {
        match self {
            Backend::Cpu => "cpu",
            Backend::Gpu => "gpu",
        }
    }
}

impl fmt::Display for Backend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A backend name that is neither `cpu` nor `gpu`.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct UnknownBackend(pub String);

impl fmt::Display for UnknownBackend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown backend `{}` (expected `cpu` or `gpu`)", self.0)
    }
}

impl std::error::Error for UnknownBackend {}

impl FromStr for Backend {
    type Err = UnknownBackend;

    fn from_str(s: &str) -> Result<Backend, UnknownBackend> {
        Backend::ALL
            .into_iter()
            .find(|b| b.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| UnknownBackend(s.to_string()))
    }
}

/// Draws render lists with the CPU backend (tiny-skia) or the GPU backend (wgpu), behind
/// one set of calls; present in builds without the `gpu` feature too, where only the CPU
/// backend can be made.
///
/// ```
/// use kinetica_render::{Backend, Renderer};
/// let mut stage: kinetica_core::Stage = kinetica_core::Stage::new(40.0, 30.0);
/// let mut r = Renderer::gpu_or_cpu();
/// let image = r.render(&stage.render_list()).unwrap();
/// assert_eq!(image.dimensions(), (40, 30));
/// if r.backend() == Backend::Cpu {
///     println!("drawing on the CPU: {}", r.fallback_reason().unwrap_or("asked for"));
/// }
/// ```
///
/// Every call returns [`RenderError`]; a GPU failure is `RenderError::Gpu` and a bad size
/// or scale is the same variant on both backends. [`CpuRenderer`] and
/// `GpuRenderer` stay public for what only one backend offers (GPU
/// counters, the CPU's `draw_over`): reach them with [`as_cpu_mut`](Self::as_cpu_mut) and
/// `as_gpu_mut`.
#[derive(Debug)]
pub struct Renderer {
    inner: Inner,
    fallback: Option<String>,
}

#[derive(Debug)]
enum Inner {
    Cpu(CpuRenderer),
    #[cfg(feature = "gpu")]
    Gpu(Box<GpuRenderer>),
}

impl Renderer {
    /// The CPU backend, drawing on as many threads as the machine has cores (at most 8);
    /// see [`CpuRenderer`]'s threads section.
    #[must_use]
    pub fn cpu() -> Renderer {
        Renderer { inner: Inner::Cpu(CpuRenderer::new()), fallback: None }
    }

    /// The CPU backend drawing each frame in `threads` bands at once
    /// ([`CpuRenderer::with_threads`]: 0 counts as 1, the single-pass draw). The pixels are
    /// the same for every count.
    #[must_use]
    pub fn cpu_with_threads(threads: usize) -> Renderer {
        Renderer { inner: Inner::Cpu(CpuRenderer::with_threads(threads)), fallback: None }
    }

    /// The GPU backend on its own headless device (the adapter from `WGPU_BACKEND` when set,
    /// else the best one, else a software one).
    ///
    /// # Errors
    /// `RenderError::Gpu` when there is no adapter or it refuses a device, and
    /// [`RenderError::GpuNotBuilt`] in a build without the `gpu` feature. It never falls back
    /// to the CPU; [`gpu_or_cpu`](Self::gpu_or_cpu) does.
    pub fn gpu() -> Result<Renderer, RenderError> {
        #[cfg(feature = "gpu")]
        {
            let gpu = GpuRenderer::new_headless()?;
            Ok(Renderer { inner: Inner::Gpu(Box::new(gpu)), fallback: None })
        }
        #[cfg(not(feature = "gpu"))]
        {
            Err(RenderError::GpuNotBuilt)
        }
    }

    /// The GPU backend if [`gpu`](Self::gpu) succeeds, else the CPU backend, remembering why
    /// in [`fallback_reason`](Self::fallback_reason).
    #[must_use]
    pub fn gpu_or_cpu() -> Renderer {
        match Renderer::gpu() {
            Ok(r) => r,
            Err(e) => Renderer { fallback: Some(e.to_string()), ..Renderer::cpu() },
        }
    }

    /// The backend `backend` names: [`cpu`](Self::cpu) or [`gpu`](Self::gpu), never a
    /// fallback.
    ///
    /// # Errors
    /// As [`gpu`](Self::gpu).
    pub fn of(backend: Backend) -> Result<Renderer, RenderError> {
        match backend {
            Backend::Cpu => Ok(Renderer::cpu()),
            Backend::Gpu => Renderer::gpu(),
        }
    }

    /// The GPU backend on the host's device and queue (egui-wgpu's, a game's), drawing into
    /// views of `format` with [`render_to_view`](Self::render_to_view); see
    /// [`GpuRenderer::with_device`].
    #[cfg(feature = "gpu")]
    #[must_use]
    pub fn on_device(
        device: wgpu::Device,
        queue: wgpu::Queue,
        format: wgpu::TextureFormat,
    ) -> Renderer {
        GpuRenderer::with_device(device, queue, format).into()
    }

    /// Why [`gpu_or_cpu`](Self::gpu_or_cpu) fell back to the CPU (the GPU error's message);
    /// `None` when this is the backend that was asked for.
    pub fn fallback_reason(&self) -> Option<&str> {
        self.fallback.as_deref()
    }

    /// Which backend draws.
    pub fn backend(&self) -> Backend {
        match self.inner {
            Inner::Cpu(_) => Backend::Cpu,
            #[cfg(feature = "gpu")]
            Inner::Gpu(_) => Backend::Gpu,
        }
    }

    /// What draws: `"tiny-skia (CPU)"`, or the wgpu adapter's name and graphics API (e.g.
    /// `"llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)"`); `"host wgpu device"` on a device the
    /// host made, whose adapter the renderer was not told.
    pub fn adapter(&self) -> String {
        match &self.inner {
            Inner::Cpu(_) => "tiny-skia (CPU)".into(),
            #[cfg(feature = "gpu")]
            Inner::Gpu(g) => g.adapter_name().unwrap_or_else(|| "host wgpu device".into()),
        }
    }

    /// Whether the pixels come from a software rasteriser: always for the CPU backend, and
    /// for the GPU backend when the adapter is one (wgpu's `DeviceType::Cpu`, e.g.
    /// lavapipe), where the GPU backend is usually no faster than the CPU one.
    pub fn is_software(&self) -> bool {
        match &self.inner {
            Inner::Cpu(_) => true,
            #[cfg(feature = "gpu")]
            Inner::Gpu(g) => g.is_software(),
        }
    }

    /// Samples per pixel used for `quality`: MSAA samples on the GPU; 1 on the CPU, whose
    /// anti-aliasing is analytic coverage rather than samples.
    #[cfg_attr(not(feature = "gpu"), allow(unused_variables))]
    pub fn sample_count(&self, quality: StageQuality) -> u32 {
        match &self.inner {
            Inner::Cpu(_) => 1,
            #[cfg(feature = "gpu")]
            Inner::Gpu(g) => g.sample_count(quality),
        }
    }

    /// Renders `list` at the stage's size on its background colour.
    ///
    /// # Errors
    /// [`RenderError::InvalidSize`] for an empty stage or one larger than
    /// [`MAX_DIMENSION`](crate::MAX_DIMENSION) on a side; `RenderError::Gpu` when the GPU
    /// reports an error or its device was lost (a headless renderer makes a new device, so
    /// the next call works).
    pub fn render(&mut self, list: &RenderList<'_>) -> Result<RgbaImage, RenderError> {
        self.render_scaled(list, 1.0)
    }

    /// Renders `list` with every length multiplied by `scale` (2 gives a crisp 2×
    /// screenshot).
    ///
    /// # Errors
    /// [`RenderError::InvalidScale`] for a scale that is not positive and finite, and the
    /// errors of [`render`](Self::render) after scaling.
    pub fn render_scaled(
        &mut self,
        list: &RenderList<'_>,
        scale: f64,
    ) -> Result<RgbaImage, RenderError> {
        match &mut self.inner {
            Inner::Cpu(c) => c.render_scaled(list, scale),
            #[cfg(feature = "gpu")]
            Inner::Gpu(g) => Ok(g.render_scaled(list, scale)?),
        }
    }

    /// Renders `list` stretched over `target` (its background first), into the caller's
    /// premultiplied pixmap: the CPU backend draws straight into it without allocating, the
    /// GPU backend reads its frame back into it. Reusing one pixmap frame after frame is the
    /// cheapest way to get pixels.
    ///
    /// # Errors
    /// [`RenderError::InvalidSize`] for an empty stage or a pixmap larger than
    /// [`MAX_DIMENSION`](crate::MAX_DIMENSION) on a side, and the GPU errors of
    /// [`render`](Self::render).
    pub fn render_into(
        &mut self,
        list: &RenderList<'_>,
        target: &mut Pixmap,
    ) -> Result<(), RenderError> {
        match &mut self.inner {
            Inner::Cpu(c) => {
                let (w, h) = (target.width(), target.height());
                crate::raster::check_size(f64::from(w), f64::from(h))?;
                let view = crate::raster::fill_view(list, (w, h))
                    .ok_or(RenderError::InvalidSize { width: list.width, height: list.height })?;
                c.draw(list, target, &view);
                Ok(())
            }
            #[cfg(feature = "gpu")]
            Inner::Gpu(g) => Ok(g.render_into(list, target)?),
        }
    }

    /// Draws `list` stretched over `target`, a view of a `width`×`height` texture in the
    /// renderer's format ([`on_device`](Self::on_device)'s `format`, or
    /// [`HEADLESS_FORMAT`](crate::gpu::HEADLESS_FORMAT) for [`gpu`](Self::gpu)); a 0×0 target
    /// draws nothing. See [`GpuRenderer::render_to_view`].
    ///
    /// # Errors
    /// [`RenderError::NeedsGpu`] on the CPU backend, which has no device to draw into a
    /// texture with; `RenderError::Gpu` as for [`render`](Self::render).
    #[cfg(feature = "gpu")]
    pub fn render_to_view(
        &mut self,
        list: &RenderList<'_>,
        target: &wgpu::TextureView,
        width: u32,
        height: u32,
    ) -> Result<(), RenderError> {
        match &mut self.inner {
            Inner::Cpu(_) => Err(RenderError::NeedsGpu("render_to_view")),
            Inner::Gpu(g) => Ok(g.render_to_view(list, target, width, height)?),
        }
    }

    /// Draw calls and uploads of the last frame on the GPU backend (`GpuRenderer`'s
    /// `last_frame_stats`); `None` on the CPU backend, which issues neither.
    pub fn last_frame_stats(&self) -> Option<crate::FrameStats> {
        match &self.inner {
            Inner::Cpu(_) => None,
            #[cfg(feature = "gpu")]
            Inner::Gpu(g) => Some(g.last_frame_stats()),
        }
    }

    /// The CPU backend, when that is what draws.
    pub fn as_cpu_mut(&mut self) -> Option<&mut CpuRenderer> {
        match &mut self.inner {
            Inner::Cpu(c) => Some(c),
            #[cfg(feature = "gpu")]
            Inner::Gpu(_) => None,
        }
    }

    /// The GPU backend, when that is what draws (for its counters and device).
    #[cfg(feature = "gpu")]
    pub fn as_gpu(&self) -> Option<&GpuRenderer> {
        match &self.inner {
            Inner::Gpu(g) => Some(g),
            Inner::Cpu(_) => None,
        }
    }

    /// The GPU backend, mutably, when that is what draws.
    #[cfg(feature = "gpu")]
    pub fn as_gpu_mut(&mut self) -> Option<&mut GpuRenderer> {
        match &mut self.inner {
            Inner::Gpu(g) => Some(g),
            Inner::Cpu(_) => None,
        }
    }
}

impl From<CpuRenderer> for Renderer {
    fn from(c: CpuRenderer) -> Renderer {
        Renderer { inner: Inner::Cpu(c), fallback: None }
    }
}

#[cfg(feature = "gpu")]
impl From<GpuRenderer> for Renderer {
    fn from(g: GpuRenderer) -> Renderer {
        Renderer { inner: Inner::Gpu(Box::new(g)), fallback: None }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetica_core::stage::Stage;

    fn ball() -> Stage {
        let mut stage: Stage = Stage::new(60.0, 40.0);
        let root = stage.root();
        let s = stage.create_shape();
        stage.add_child(root, s).unwrap();
        let g = stage.get_mut(s).unwrap().graphics_mut();
        g.begin_fill(0x3366CC, 0.8);
        g.draw_circle(25.0, 20.0, 12.0);
        g.end_fill();
        stage
    }

    #[test]
    fn the_cpu_renderer_draws_like_the_cpu_backend_and_says_so() {
        let stage = ball();
        let list = stage.render_list();
        let mut r = Renderer::cpu();
        assert_eq!(r.backend(), Backend::Cpu);
        assert_eq!(r.adapter(), "tiny-skia (CPU)");
        assert!(r.is_software());
        assert_eq!(r.fallback_reason(), None);
        assert_eq!(r.sample_count(StageQuality::Best), 1);
        assert!(r.as_cpu_mut().is_some());
        assert_eq!(r.last_frame_stats(), None, "the CPU backend counts no GPU commands");
        let mut cpu = CpuRenderer::new();
        assert_eq!(r.render(&list).unwrap(), cpu.render(&list).unwrap());
        assert_eq!(r.render_scaled(&list, 2.0).unwrap(), cpu.render_scaled(&list, 2.0).unwrap());
        assert!(matches!(r.render_scaled(&list, -1.0), Err(RenderError::InvalidScale(_))));
        let from: Renderer = CpuRenderer::new().into();
        assert_eq!(from.backend(), Backend::Cpu);
    }

    #[test]
    fn render_into_a_pixmap_equals_render_and_stretches_to_its_size() {
        let stage = ball();
        let list = stage.render_list();
        let mut r = Renderer::cpu();
        let mut pixmap = Pixmap::new(60, 40).unwrap();
        // Dirty first: the background must replace whatever the pixmap held.
        pixmap.fill(tiny_skia::Color::from_rgba8(9, 9, 9, 9));
        r.render_into(&list, &mut pixmap).unwrap();
        assert_eq!(crate::raster::to_image(pixmap.clone()), r.render(&list).unwrap());
        let mut double = Pixmap::new(120, 80).unwrap();
        r.render_into(&list, &mut double).unwrap();
        assert_eq!(crate::raster::to_image(double), r.render_scaled(&list, 2.0).unwrap());
        let mut empty = stage.render_list();
        empty.width = 0.0;
        let e = r.render_into(&empty, &mut pixmap).unwrap_err();
        assert!(matches!(e, RenderError::InvalidSize { .. }), "{e}");
    }

    #[test]
    fn backends_parse_from_their_names_only() {
        for b in Backend::ALL {
            assert_eq!(b.to_string().parse::<Backend>(), Ok(b));
        }
        assert_eq!(" GPU ".parse::<Backend>(), Ok(Backend::Gpu));
        assert_eq!(Backend::default(), Backend::Cpu);
        let e = "vulkan".parse::<Backend>().unwrap_err();
        assert_eq!(e, UnknownBackend("vulkan".into()));
        assert_eq!(e.to_string(), "unknown backend `vulkan` (expected `cpu` or `gpu`)");
        assert!("".parse::<Backend>().is_err());
    }

    #[test]
    fn of_gives_the_named_backend() {
        assert_eq!(Renderer::of(Backend::Cpu).unwrap().backend(), Backend::Cpu);
        // The GPU one is either the GPU or an error, never a silent CPU.
        if let Ok(r) = Renderer::of(Backend::Gpu) {
            assert_eq!(r.backend(), Backend::Gpu);
        }
    }

    #[cfg(not(feature = "gpu"))]
    #[test]
    fn without_the_gpu_feature_the_gpu_is_a_clear_error_and_the_fallback_says_why() {
        let e = Renderer::gpu().unwrap_err();
        assert!(matches!(e, RenderError::GpuNotBuilt));
        assert_eq!(
            e.to_string(),
            "this build has no GPU backend (built without the `gpu` feature)"
        );
        let r = Renderer::gpu_or_cpu();
        assert_eq!(r.backend(), Backend::Cpu);
        assert_eq!(r.fallback_reason(), Some(e.to_string().as_str()));
    }
}
