//! The GPU backend (cargo feature `gpu`): draws a render list with wgpu.
//!
//! Paths are tessellated by lyon and cached per Graphics (while the scale stays within
//! [`SCALE_BAND`] of the one they were made for), so a frame where only transforms and
//! colour transforms change tessellates nothing. Each path becomes a mesh plus
//! a small record (matrix, colour transform, paint) in a float texture, in as many pages of
//! the device's tallest texture as the frame needs, so no frame is too large; the WGSL programs in
//! `crates/render/shaders/` apply the matrix, colour transform and paint per pixel, with the
//! CPU backend's arithmetic (gradients sampled at pixel centres through Flash's 256-entry
//! ramp, premultiplied blending on encoded values). Consecutive solid paths share one draw,
//! so do consecutive gradient paths (their ramps are rows of one atlas texture, one row per
//! distinct ramp), and so do consecutive bitmaps of one BitmapData; paint order is kept.
//! Drawings with equal commands share one cached mesh, and a run of items using one mesh
//! (sprites, Bunnymark's circles) is one instanced draw: the mesh's buffers once, one record
//! per instance, so no vertex is copied per object.
//! [`GpuRenderer::last_frame_stats`] counts the draws and uploads.
//! Anti-aliasing is MSAA, chosen by the list's [`StageQuality`].
//!
//! Without any adapter [`GpuRenderer::new_headless`] returns [`GpuError::NoAdapter`];
//! [`Renderer::gpu_or_cpu`](crate::Renderer::gpu_or_cpu) falls back to the
//! [`CpuRenderer`](crate::CpuRenderer) then.

mod blur;
mod cache;
mod context;
mod error;
mod filter_key;
mod frame;
mod pipelines;
mod ramps;
mod resources;
mod tessellate;

pub use cache::SCALE_BAND;
pub use error::GpuError;

use crate::FrameStats;
use context::Gpu;
use frame::{Element, FrameBuilder, PaintSource};
use image::RgbaImage;
use kinetica_core::Matrix;
use kinetica_core::bitmap::BitmapId;
use kinetica_core::render_list::RenderList;
use kinetica_core::stage::StageQuality;
use pipelines::{PaintKind, Pipelines};
use ramps::RampAtlas;
use resources::{
    Attachment, GroupBuffers, PaintTexture, Records, attachment, bind_texture, build_group,
    paint_texture, read_texture, read_texture_rows,
};
use std::collections::HashMap;

/// The format of the headless target: plain UNORM, so blending works on encoded values as
/// it does on the CPU.
pub const HEADLESS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// One batch of the frame: a run of elements sharing a pipeline, paint texture and record
/// page.
struct Draw {
    kind: PaintKind,
    group: u64,
    paint: Option<PaintKey>,
    /// The record page the run's records are on.
    page: usize,
    /// The run's first record, counted within its page.
    first_record: u32,
    /// 1 for a batch of concatenated meshes (each vertex carries its element's place in
    /// the run); for an instanced run of one mesh, the number of instances (one record
    /// each, from `first_record` on).
    instances: u32,
}

/// The fewest consecutive items of one mesh drawn as an instanced run of their own inside a
/// longer run of one paint; shorter stretches stay in the concatenated batch around them,
/// so a mixed run still costs one draw, and only long stretches (where copying vertices
/// every time the batch changes would matter) add one.
const MIN_INSTANCES: usize = 256;

/// A batch's key: its meshes' ids mixed in order (FxHash's multiply-rotate). The stored ids
/// are compared too: a collision with an older frame's batch costs a rebuild, one within
/// the frame moves the later run to the next key.
fn signature_hash(run: &[Element]) -> u64 {
    run.iter().fold(run.len() as u64, |h, e| {
        (h.rotate_left(5) ^ e.mesh.id).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95)
    })
}

#[derive(Clone, Copy, PartialEq, Eq, Hash)]
enum PaintKey {
    /// A page of the gradient ramp atlas.
    Ramps(u32),
    Bitmap(BitmapId),
    /// A texture the frame builder made (text, filtered layers).
    Layer(u64),
}

/// Draws render lists with wgpu, headlessly (readback to an image) or into a texture view
/// the host owns (an egui texture, a game's surface), on the host's device if it has one.
pub struct GpuRenderer {
    gpu: Gpu,
    owns_device: bool,
    format: wgpu::TextureFormat,
    pipelines: Pipelines,
    /// The GPU filter passes; `None` where the device cannot render to their float work
    /// textures (`Rgba32Float` on OpenGL ES / WebGL2), and then every filter runs on the CPU
    /// backend's code, which draws the same pixels.
    blur: Option<blur::BlurPipelines>,
    globals: wgpu::Buffer,
    records: Records,
    /// The most rows one record page has: the device's tallest texture (smaller in tests,
    /// to exercise pages).
    record_page_rows: u32,
    frames: FrameBuilder,
    frame: u64,
    groups: HashMap<u64, GroupBuffers>,
    textures: HashMap<PaintKey, PaintTexture>,
    ramps: RampAtlas,
    msaa: Option<Attachment>,
    resolve: Option<Attachment>,
    stats: FrameStats,
    /// The memory of the last frame's element list (always empty between frames).
    spare: Vec<Element>,
    /// The memory of the last frame's records.
    spare_records: Vec<frame::Record>,
    texels_last_frame: usize,
    blur_passes_last_frame: usize,
}

impl std::fmt::Debug for GpuRenderer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GpuRenderer")
            .field("adapter", &self.adapter_name())
            .field("format", &self.format)
            .finish_non_exhaustive()
    }
}

impl GpuRenderer {
    /// A renderer on its own device, for headless rendering with [`render`](Self::render).
    /// The adapter comes from `WGPU_BACKEND` (e.g. `vulkan`, `gl`) when set, else the best
    /// of all backends, else a software fallback adapter.
    ///
    /// # Errors
    /// [`GpuError::NoAdapter`] when no adapter exists, [`GpuError::RequestDevice`] when the
    /// adapter cannot open a device.
    pub fn new_headless() -> Result<GpuRenderer, GpuError> {
        let gpu = Gpu::headless(HEADLESS_FORMAT)?;
        Ok(GpuRenderer::from_gpu(gpu, HEADLESS_FORMAT, true))
    }

    /// A renderer on the host's device and queue (e.g. egui-wgpu's), drawing into views of
    /// `format` with [`render_to_view`](Self::render_to_view). [`render`](Self::render) still
    /// works and reads back through its own texture.
    ///
    /// Without the adapter the renderer assumes only the sample counts WebGPU guarantees
    /// (1 and 4), so `Medium` and `Best` use 4. For `*Srgb` formats the shaders write linear
    /// values, so opaque colours store the same bytes as the CPU backend; blending then
    /// happens in linear light, so translucent edges differ slightly.
    #[must_use]
    pub fn with_device(
        device: wgpu::Device,
        queue: wgpu::Queue,
        format: wgpu::TextureFormat,
    ) -> GpuRenderer {
        GpuRenderer::from_gpu(Gpu::wrap(device, queue, None, vec![1, 4], false), format, false)
    }

    fn from_gpu(gpu: Gpu, format: wgpu::TextureFormat, owns_device: bool) -> GpuRenderer {
        let pipelines = Pipelines::new(&gpu.device);
        let globals = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("kinetica globals"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        // Made inside an error scope: a device that cannot render float textures refuses
        // these pipelines with a validation error, and filters then run on the CPU.
        let (blur, refused) = gpu.scoped(|| blur::BlurPipelines::new(&gpu.device));
        let blur = refused.is_none().then_some(blur);
        let tallest = gpu.device.limits().max_texture_dimension_2d;
        GpuRenderer {
            gpu,
            owns_device,
            format,
            pipelines,
            blur,
            globals,
            records: Records::default(),
            record_page_rows: tallest,
            frames: FrameBuilder::with_threads(crate::cpu::default_threads()),
            frame: 0,
            groups: HashMap::new(),
            textures: HashMap::new(),
            ramps: RampAtlas::new(tallest),
            msaa: None,
            resolve: None,
            stats: FrameStats::default(),
            spare: Vec::new(),
            spare_records: Vec::new(),
            texels_last_frame: 0,
            blur_passes_last_frame: 0,
        }
    }

    /// The adapter's name (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)") and backend, when this
    /// renderer chose the adapter.
    pub fn adapter_name(&self) -> Option<String> {
        self.gpu.adapter.as_ref().map(|a| format!("{} ({:?})", a.name, a.backend))
    }

    /// The adapter's full description, when this renderer chose the adapter.
    pub fn adapter_info(&self) -> Option<&wgpu::AdapterInfo> {
        self.gpu.adapter.as_ref()
    }

    /// Whether the adapter is a software rasteriser (wgpu's `DeviceType::Cpu`, such as
    /// llvmpipe or lavapipe); `false` on a host's device, whose adapter it was not told.
    pub fn is_software(&self) -> bool {
        self.gpu.adapter.as_ref().is_some_and(|a| a.device_type == wgpu::DeviceType::Cpu)
    }

    /// The device drawn with.
    pub fn device(&self) -> &wgpu::Device {
        &self.gpu.device
    }

    /// The queue drawn with.
    pub fn queue(&self) -> &wgpu::Queue {
        &self.gpu.queue
    }

    /// MSAA samples per pixel used for `quality` on this device.
    pub fn sample_count(&self, quality: StageQuality) -> u32 {
        self.gpu.samples_for(quality)
    }

    /// Texels the last frame uploaded for bitmaps, text and filtered layers: a bitmap that
    /// changed in a few pixels re-uploads only the rectangle around them, and unchanged
    /// bitmaps and text nothing.
    pub fn texels_uploaded_last_frame(&self) -> usize {
        self.texels_last_frame
    }

    /// Filter shader passes the last frame ran. Layers whose filters are all `BlurFilter`s
    /// are blurred on the GPU (one pass per axis per quality step), and a lone
    /// `DropShadowFilter` or `GlowFilter` runs as an imprint pass, those box passes and a
    /// compose pass; other filter lists run on the CPU backend and arrive as finished layers.
    pub fn blur_passes_last_frame(&self) -> usize {
        self.blur_passes_last_frame
    }

    /// How many path tessellations the last frame needed (0 when every mesh came from the
    /// cache, as when only transforms and colour transforms change).
    pub fn tessellations_last_frame(&self) -> usize {
        self.frames.cache.last_frame()
    }

    /// How many draw calls the last frame issued (consecutive solid paths share one, and so
    /// do consecutive gradient paths and consecutive bitmaps of one BitmapData); the same as
    /// [`last_frame_stats`](Self::last_frame_stats)`().draw_calls`.
    pub fn draw_calls_last_frame(&self) -> usize {
        self.stats.draw_calls
    }

    /// Draw calls, uploads and records of the last frame drawn or
    /// [prepared](Self::prepare); see [`FrameStats`].
    pub fn last_frame_stats(&self) -> FrameStats {
        self.stats
    }

    /// How many threads may build one frame's draws (see [`set_threads`](Self::set_threads)).
    pub fn threads(&self) -> usize {
        self.frames.threads.max(1)
    }

    /// Lets up to `threads` threads (on rayon's pool) build each frame's draws; 0 and 1 build
    /// on the calling thread alone. By default, as many as the machine has cores (at most
    /// 8). A large frame of bitmaps and cached solid fills is cut into that many equal runs
    /// of items built at once from what the caches hold; whatever needs more (a drawing
    /// seen for the first time, a tessellation, a filter, text, gradients, strokes) is built
    /// in order on the calling thread. The draws are the same for every count.
    pub fn set_threads(&mut self, threads: usize) {
        self.frames.threads = threads.min(crate::cpu::MAX_THREADS);
    }

    /// Turns the tessellation cache off (every frame tessellates everything) or back on; for
    /// measuring what the cache saves.
    pub fn set_tessellation_cache(&mut self, enabled: bool) {
        self.frames.cache.disabled = !enabled;
    }

    /// Renders `list` at the stage's size on its background colour and reads it back.
    ///
    /// # Errors
    /// [`GpuError::Render`] with [`RenderError::InvalidSize`](crate::RenderError::InvalidSize) for an empty or oversized stage;
    /// [`GpuError::DeviceLost`] when the device was lost (a headless renderer has already
    /// made a new device, so the next call works); [`GpuError::Wgpu`] or
    /// [`GpuError::Readback`] when the GPU reported an error.
    pub fn render(&mut self, list: &RenderList<'_>) -> Result<RgbaImage, GpuError> {
        self.render_scaled(list, 1.0)
    }

    /// Renders `list` with every length multiplied by `scale`, as
    /// [`CpuRenderer::render_scaled`](crate::CpuRenderer::render_scaled).
    ///
    /// # Errors
    /// As [`render`](Self::render), and [`RenderError::InvalidScale`](crate::RenderError::InvalidScale) for a scale that is not
    /// positive and finite.
    pub fn render_scaled(
        &mut self,
        list: &RenderList<'_>,
        scale: f64,
    ) -> Result<RgbaImage, GpuError> {
        let ((w, h), view) = crate::raster::scaled_view(list, scale)?;
        self.check_device()?;
        let format = HEADLESS_FORMAT;
        let resolve = attachment(&self.gpu.device, &mut self.resolve, (w, h, 1), format, true);
        let target_view = resolve.view.clone();
        let texture = resolve.texture.clone();
        self.draw(list, &target_view, (w, h), format, &view)?;
        self.read_back(&texture, w, h)
    }

    /// Renders `list` stretched over `target`'s size on its background colour and reads it
    /// back into `target`'s premultiplied pixels, as
    /// [`CpuRenderer::draw`](crate::CpuRenderer::draw) draws into one.
    ///
    /// # Errors
    /// [`GpuError::Render`] with [`RenderError::InvalidSize`](crate::RenderError::InvalidSize)
    /// for an empty stage or a pixmap larger than [`MAX_DIMENSION`](crate::MAX_DIMENSION) on
    /// a side, and the GPU errors of [`render`](Self::render).
    pub fn render_into(
        &mut self,
        list: &RenderList<'_>,
        target: &mut tiny_skia::Pixmap,
    ) -> Result<(), GpuError> {
        let (w, h) = (target.width(), target.height());
        crate::raster::check_size(f64::from(w), f64::from(h))?;
        let Some(view) = crate::raster::fill_view(list, (w, h)) else {
            let size = crate::RenderError::InvalidSize { width: list.width, height: list.height };
            return Err(size.into());
        };
        self.check_device()?;
        let format = HEADLESS_FORMAT;
        let resolve = attachment(&self.gpu.device, &mut self.resolve, (w, h, 1), format, true);
        let (target_view, texture) = (resolve.view.clone(), resolve.texture.clone());
        self.draw(list, &target_view, (w, h), format, &view)?;
        let stride = w as usize * 4;
        let pixels = target.data_mut();
        let (result, caught) = self.gpu.scoped(|| {
            read_texture_rows(&self.gpu, &texture, w, h, |y, row| {
                pixels[y * stride..(y + 1) * stride].copy_from_slice(row);
            })
        });
        self.finish_read_back(caught)?;
        result
    }

    /// Draws `list` into `target` (a view of a `width`×`height` texture in the format given
    /// to [`with_device`](Self::with_device), or [`HEADLESS_FORMAT`]), the stage scaled to
    /// fill it. A 0×0 target (a minimised window) draws nothing and is not an error.
    ///
    /// # Errors
    /// [`GpuError::DeviceLost`] or [`GpuError::Wgpu`] as for [`render`](Self::render).
    pub fn render_to_view(
        &mut self,
        list: &RenderList<'_>,
        target: &wgpu::TextureView,
        width: u32,
        height: u32,
    ) -> Result<(), GpuError> {
        let Some(view) = crate::raster::fill_view(list, (width, height)) else { return Ok(()) };
        if width == 0 || height == 0 {
            return Ok(());
        }
        self.check_device()?;
        self.draw(list, target, (width, height), self.format, &view)
    }

    /// The CPU half of a frame without drawing: tessellation (through the cache), records
    /// and batches, and their uploads. [`render_to_view`](Self::render_to_view) does this
    /// and then encodes and submits the draws; benchmarks time it alone.
    ///
    /// The uploads are submitted (an empty submission), so their staging memory is reused
    /// as in a drawn frame. Returns the number of draw calls the frame would issue (also in
    /// [`last_frame_stats`](Self::last_frame_stats), with the uploads it made).
    pub fn prepare(&mut self, list: &RenderList<'_>, view: &Matrix) -> usize {
        let target = ((list.width * view.a).ceil() as u32, (list.height * view.d).ceil() as u32);
        let draws = self.prepare_draws(list, view, target).len();
        self.stats.draw_calls = draws;
        // The uploads go to the queue as a frame's would: without a submission wgpu keeps
        // every write's staging memory, and a caller preparing frame after frame (as the
        // benchmarks do) would pile up fresh memory, page faults included, forever.
        self.gpu.queue.submit(std::iter::empty());
        draws
    }

    fn check_device(&mut self) -> Result<(), GpuError> {
        if !self.gpu.is_lost() {
            return Ok(());
        }
        if self.owns_device
            && let Ok(gpu) = Gpu::headless(HEADLESS_FORMAT)
        {
            *self = GpuRenderer::from_gpu(gpu, HEADLESS_FORMAT, true);
        }
        Err(GpuError::DeviceLost)
    }

    fn prepare_draws(
        &mut self,
        list: &RenderList<'_>,
        view: &Matrix,
        target: (u32, u32),
    ) -> Vec<Draw> {
        self.frame += 1;
        let frame = self.frame;
        self.texels_last_frame = 0;
        self.blur_passes_last_frame = 0;
        // The last frame's element and record lists, so a large frame reuses their memory
        // instead of growing fresh lists (copies and page faults at 100,000 elements); the
        // build replaces what they still hold.
        let mut built = frame::Elements {
            items: std::mem::take(&mut self.spare),
            records: std::mem::take(&mut self.spare_records),
            gradients: Vec::new(),
        };
        built.items.reserve(list.items.len());
        built.records.reserve(list.items.len());
        let mut made = Vec::new();
        let textures = &self.textures;
        let has_layer = |k: u64| textures.contains_key(&PaintKey::Layer(k));
        self.frames.build(&mut frame::FrameContext {
            list,
            view: *view,
            target,
            frame,
            out: &mut built,
            layers: &mut made,
            has_layer: &has_layer,
            gpu_filters: self.blur.is_some(),
        });
        let frame::Elements { items: elements, mut records, gradients } = built;
        let mut made: HashMap<u64, frame::LayerTexels> =
            made.into_iter().map(|l| (l.key, l)).collect();
        let mut stats = FrameStats { records: elements.len(), ..FrameStats::default() };
        // A frame without gradients still lets the atlas free last frame's rows, but need
        // not look at each of its elements.
        let (painted, gradient_records): (&[Element], &mut [frame::Record]) =
            if gradients.is_empty() { (&[], &mut []) } else { (&elements, &mut records) };
        let ramp_pages = self.ramps.assign(
            &self.gpu,
            &self.pipelines,
            painted,
            &gradients,
            gradient_records,
            &mut stats,
        );
        let page_rows = self.record_page_rows;
        // The list the pages held until now comes back, for the next frame to fill.
        self.spare_records = self.records.upload(
            &self.gpu,
            &self.pipelines,
            &self.globals,
            records,
            page_rows,
            &mut stats,
        );
        let per_page = Records::page_capacity(page_rows);
        let ramp_page = |i: usize| ramp_pages.get(i).copied().unwrap_or(0);
        // A run's vertices, and its indices, must each fit one buffer.
        let max_buffer = self.gpu.device.limits().max_buffer_size as usize;
        let max_vertices = max_buffer / std::mem::size_of::<pipelines::Vertex>();
        let max_indices = max_buffer / 4;
        let mut draws = Vec::new();
        let mut start = 0;
        while start < elements.len() {
            let first = &elements[start];
            let kind = first.paint.kind();
            let page_end = (start / per_page + 1) * per_page;
            let limit = elements.len().min(page_end);
            let compatible = |k: usize| {
                same_paint(&first.paint, &elements[k].paint)
                    && (kind != PaintKind::Gradient || ramp_page(k) == ramp_page(start))
            };
            let same_mesh_from = |k: usize| {
                let id = elements[k].mesh.id;
                let mut r = k + 1;
                while r < limit && elements[r].mesh.id == id && compatible(r) {
                    r += 1;
                }
                r
            };
            let same_end = same_mesh_from(start);
            // One mesh for the whole run, or a long stretch of one: an instanced draw, the
            // mesh's buffers once and one record per instance.
            let instanced =
                same_end - start >= MIN_INSTANCES || same_end == limit || !compatible(same_end);
            let end = if instanced {
                same_end
            } else {
                // Different meshes: their vertices concatenated into one batch, up to the
                // next long stretch of one mesh (drawn instanced on its own).
                let (mut vertices, mut indices) = (0, 0);
                let mut end = start;
                'run: while end < limit && compatible(end) {
                    let stretch = same_mesh_from(end);
                    if end > start && stretch - end >= MIN_INSTANCES {
                        break;
                    }
                    while end < stretch {
                        let mesh = &elements[end].mesh;
                        let (v, i) = (mesh.vertices as usize, mesh.indices as usize);
                        if end > start && (vertices + v > max_vertices || indices + i > max_indices)
                        {
                            break 'run;
                        }
                        vertices += v;
                        indices += i;
                        end += 1;
                    }
                }
                end
            };
            let run = &elements[start..end];
            let meshes = if instanced { &run[..1] } else { run };
            let same_meshes = |g: &GroupBuffers| {
                g.signature.len() == meshes.len()
                    && g.signature.iter().zip(meshes).all(|(&id, e)| id == e.mesh.id)
            };
            // Two runs of this frame whose keys collide must not share (and overwrite) one
            // batch: the later one probes on to the next free or matching key.
            let mut group = signature_hash(meshes);
            while self.groups.get(&group).is_some_and(|g| g.frame == frame && !same_meshes(g)) {
                group = group.wrapping_add(1);
            }
            let entry = self.groups.entry(group);
            let buffers = match entry {
                std::collections::hash_map::Entry::Occupied(o) if same_meshes(o.get()) => {
                    o.into_mut()
                }
                e => {
                    let signature = meshes.iter().map(|e| e.mesh.id).collect();
                    let frames = &self.frames;
                    let mesh_of = |r: &tessellate::MeshRef| frames.mesh_of(r);
                    let built =
                        build_group(&self.gpu.device, meshes, mesh_of, signature, &mut stats);
                    match e {
                        std::collections::hash_map::Entry::Occupied(mut o) => {
                            o.insert(built);
                            o.into_mut()
                        }
                        std::collections::hash_map::Entry::Vacant(v) => v.insert(built),
                    }
                }
            };
            let instances = if instanced { run.len() as u32 } else { 1 };
            buffers.frame = frame;
            let paint = match run[0].paint {
                PaintSource::Solid => None,
                PaintSource::Gradient(_) => Some(PaintKey::Ramps(ramp_page(start))),
                PaintSource::Bitmap(key) => {
                    let k = PaintKey::Bitmap(key);
                    let Some(data) = list.bitmaps.get(key) else {
                        start = end;
                        continue;
                    };
                    self.texels_last_frame += self.upload_bitmap(k, data, &mut stats);
                    if let Some(t) = self.textures.get_mut(&k) {
                        t.frame = frame;
                    }
                    Some(k)
                }
                PaintSource::Layer(key) => {
                    let k = PaintKey::Layer(key);
                    if let Some(l) = made.remove(&key) {
                        // The frame builder plans GPU filters only when `blur` is there;
                        // without it every layer comes already filtered.
                        let t = match (&l.gpu, &self.blur) {
                            (Some(f), Some(blur)) => {
                                let size = (l.width, l.height);
                                let done = blur.run(&self.gpu, size, &l.rgba, f);
                                self.blur_passes_last_frame += f.pass_count();
                                bind_texture(&self.gpu, &self.pipelines, done, size, 0)
                            }
                            _ => paint_texture(
                                &self.gpu,
                                &self.pipelines,
                                l.width,
                                l.height,
                                &l.rgba,
                                0,
                            ),
                        };
                        self.texels_last_frame += (l.width * l.height) as usize;
                        stats.upload(l.rgba.len());
                        self.textures.insert(k, t);
                    }
                    let Some(t) = self.textures.get_mut(&k) else {
                        start = end;
                        continue;
                    };
                    t.frame = frame;
                    Some(k)
                }
            };
            let (page, first_record) = (start / per_page, (start % per_page) as u32);
            draws.push(Draw { kind, group, paint, page, first_record, instances });
            start = end;
        }
        self.stats = stats;
        self.spare = elements;
        self.groups.retain(|_, g| g.frame == frame);
        self.textures.retain(|_, t| t.frame == frame);
        draws
    }

    /// Brings the texture of bitmap `k` up to `data`'s version, writing only the region that
    /// changed since the version it holds ([`BitmapData::changed_since`]); returns the texels
    /// written.
    ///
    /// [`BitmapData::changed_since`]: kinetica_core::bitmap::BitmapData::changed_since
    fn upload_bitmap(
        &mut self,
        k: PaintKey,
        data: &kinetica_core::bitmap::BitmapData,
        stats: &mut FrameStats,
    ) -> usize {
        use kinetica_core::bitmap::Changes;
        let (w, h) = (data.width(), data.height());
        let texels = |x: u32, y: u32, rw: u32, rh: u32| -> Vec<u8> {
            let mut out = Vec::with_capacity((rw * rh * 4) as usize);
            for row in y..y + rh {
                let start = (row * w + x) as usize;
                for &c in &data.pixels()[start..start + rw as usize] {
                    out.extend_from_slice(&crate::raster::argb_to_rgba(c));
                }
            }
            out
        };
        // Only a texture made from this very bitmap can be patched (the data behind one
        // BitmapId can be replaced).
        let same = |t: &&mut PaintTexture| t.size == (w, h) && t.source == data.instance_id();
        if let Some(t) = self.textures.get_mut(&k).filter(same) {
            let region = match data.changed_since(t.version) {
                Changes::None => return 0,
                Changes::Region(r) => (r.x, r.y, r.width, r.height),
                Changes::All => (0, 0, w, h),
            };
            let (x, y, rw, rh) = region;
            self.gpu.queue.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &t.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d { x, y, z: 0 },
                    aspect: wgpu::TextureAspect::All,
                },
                &texels(x, y, rw, rh),
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(rw * 4),
                    rows_per_image: None,
                },
                wgpu::Extent3d { width: rw, height: rh, depth_or_array_layers: 1 },
            );
            t.version = data.version();
            stats.upload((rw * rh * 4) as usize);
            return (rw * rh) as usize;
        }
        let mut t =
            paint_texture(&self.gpu, &self.pipelines, w, h, &texels(0, 0, w, h), data.version());
        t.source = data.instance_id();
        self.textures.insert(k, t);
        stats.upload((w * h * 4) as usize);
        (w * h) as usize
    }

    fn draw(
        &mut self,
        list: &RenderList<'_>,
        target: &wgpu::TextureView,
        size: (u32, u32),
        format: wgpu::TextureFormat,
        view: &Matrix,
    ) -> Result<(), GpuError> {
        let oom = self.gpu.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
        self.encode(list, target, size, format, view);
        let caught = pollster::block_on(validation.pop()).or(pollster::block_on(oom.pop()));
        // A lost device fails validation too; report the loss, which is what to act on.
        if self.gpu.is_lost() {
            return self.check_device();
        }
        if let Some(e) = caught {
            return Err(GpuError::Wgpu(e.to_string()));
        }
        self.check_errors()
    }

    fn encode(
        &mut self,
        list: &RenderList<'_>,
        target: &wgpu::TextureView,
        (w, h): (u32, u32),
        format: wgpu::TextureFormat,
        view: &Matrix,
    ) {
        let draws = self.prepare_draws(list, view, (w, h));
        let samples = self.gpu.samples_for(list.quality);
        let srgb = u32::from(format.is_srgb());
        let globals: [u32; 4] = [(w as f32).to_bits(), (h as f32).to_bits(), srgb, 0];
        self.gpu.queue.write_buffer(&self.globals, 0, bytemuck::cast_slice(&globals));
        self.stats.upload(std::mem::size_of_val(&globals));
        for kind in [PaintKind::Solid, PaintKind::Gradient, PaintKind::Bitmap] {
            self.pipelines.get(&self.gpu.device, format, samples, kind);
        }
        let msaa = (samples > 1).then(|| {
            attachment(&self.gpu.device, &mut self.msaa, (w, h, samples), format, false)
                .view
                .clone()
        });
        let (r, g, b) = kinetica_core::geom::color::extract24(list.background);
        let mut clear = [r, g, b].map(|c| f64::from(c) / 255.0);
        if format.is_srgb() {
            clear = clear
                .map(|c| if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) });
        }
        let mut encoder = self
            .gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("kinetica") });
        {
            let (view, resolve_target) = match &msaa {
                Some(m) => (m, Some(target)),
                None => (target, None),
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("kinetica stage"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color {
                            r: clear[0],
                            g: clear[1],
                            b: clear[2],
                            a: 1.0,
                        }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            let mut current = None;
            let mut bound_page = None;
            let mut issued = 0;
            for d in &draws {
                let (Some(group), Some(pipeline), Some(records)) = (
                    self.groups.get(&d.group),
                    self.pipelines.built(format, samples, d.kind),
                    self.records.pages.get(d.page),
                ) else {
                    continue;
                };
                if current != Some(d.kind) {
                    pass.set_pipeline(pipeline);
                    current = Some(d.kind);
                }
                match d.paint {
                    None => {}
                    Some(PaintKey::Ramps(page)) => {
                        let Some(ramps) = self.ramps.bind_group(page) else { continue };
                        pass.set_bind_group(1, ramps, &[]);
                    }
                    Some(k) => {
                        let Some(t) = self.textures.get(&k) else { continue };
                        pass.set_bind_group(1, &t.bind_group, &[]);
                    }
                }
                if bound_page != Some(d.page) {
                    pass.set_bind_group(0, &records.bind_group, &[]);
                    bound_page = Some(d.page);
                }
                pass.set_vertex_buffer(0, group.vertices.slice(..));
                pass.set_index_buffer(group.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(
                    0..group.index_count,
                    0,
                    d.first_record..d.first_record + d.instances,
                );
                issued += 1;
            }
            self.stats.draw_calls = issued;
        }
        self.gpu.queue.submit([encoder.finish()]);
    }

    fn check_errors(&mut self) -> Result<(), GpuError> {
        if self.gpu.is_lost() {
            return self.check_device();
        }
        let errors = self.gpu.take_errors();
        if errors.is_empty() { Ok(()) } else { Err(GpuError::Wgpu(errors.join("; "))) }
    }

    fn read_back(
        &mut self,
        texture: &wgpu::Texture,
        w: u32,
        h: u32,
    ) -> Result<RgbaImage, GpuError> {
        let (result, caught) = self.gpu.scoped(|| read_texture(&self.gpu, texture, w, h));
        self.finish_read_back(caught)?;
        result
    }

    /// What a read-back's error scopes caught, or the device's loss, as the error to report.
    fn finish_read_back(&mut self, caught: Option<String>) -> Result<(), GpuError> {
        if self.gpu.is_lost() {
            return self.check_device().and(Err(GpuError::DeviceLost));
        }
        if let Some(e) = caught {
            return Err(GpuError::Wgpu(e));
        }
        self.check_errors()
    }
}

/// Whether two elements may share a draw: the same pipeline and the same paint texture
/// (solid paths always, gradients on the ramp atlas, bitmaps of one BitmapData, or the same
/// layer texture).
fn same_paint(a: &PaintSource, b: &PaintSource) -> bool {
    match (a, b) {
        (PaintSource::Solid, PaintSource::Solid)
        | (PaintSource::Gradient(_), PaintSource::Gradient(_)) => true,
        (PaintSource::Bitmap(x), PaintSource::Bitmap(y)) => x == y,
        (PaintSource::Layer(x), PaintSource::Layer(y)) => x == y,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetica_core::Stage;
    use kinetica_core::graphics::{GradientOptions, GradientType};

    fn gpu() -> Option<GpuRenderer> {
        match GpuRenderer::new_headless() {
            Ok(r) => Some(r),
            Err(e) if std::env::var_os("KINETICA_SKIP_GPU").is_some() => {
                eprintln!("SKIPPING GPU unit test (KINETICA_SKIP_GPU set): {e}");
                None
            }
            Err(e) => panic!("the GPU unit tests need an adapter: {e}"),
        }
    }

    /// 3,000 small shapes in a grid: solid squares, gradient squares with 40 distinct ramps
    /// (each used many times), and sprites of two bitmaps, interleaved in runs.
    fn crowd() -> Stage {
        let mut stage: Stage = Stage::new(300.0, 200.0);
        let root = stage.root();
        let mut bitmaps = Vec::new();
        for c in [0xFF20_C040_u32, 0x80E0_4010] {
            let mut data = kinetica_core::bitmap::BitmapData::new(3, 3, true, c).unwrap();
            data.set_pixel32(1.0, 1.0, 0xFFFF_FFFF);
            bitmaps.push(stage.bitmaps_mut().insert(data));
        }
        for i in 0..3000_u32 {
            let (x, y) = (f64::from(i % 75) * 4.0, f64::from(i / 75) * 5.0);
            let id = match (i / 7) % 4 {
                0 | 1 => {
                    let s = stage.create_shape();
                    let g = stage.get_mut(s).unwrap().graphics_mut();
                    if (i / 7) % 4 == 0 {
                        g.begin_fill(i.wrapping_mul(2_654_435_761) & 0xFF_FFFF, 1.0);
                    } else {
                        let m = Matrix::gradient_box(3.0, 3.0, 0.0, 0.0, 0.0);
                        g.begin_gradient_fill(
                            GradientType::Linear,
                            &[0xFF0000 + (i % 40), 0x0000FF],
                            &[1.0, 1.0],
                            &[0.0, 255.0],
                            &GradientOptions::with_matrix(m),
                        );
                    }
                    g.draw_rect(0.0, 0.0, 3.0, 3.0);
                    g.end_fill();
                    s
                }
                k => {
                    let key = bitmaps[k as usize - 2];
                    let r = kinetica_core::display::BitmapRef::new(key, 3, 3);
                    stage.display_mut().create_bitmap(r)
                }
            };
            stage.add_child(root, id).unwrap();
            stage.get_mut(id).unwrap().set_position(x, y);
        }
        stage
    }

    /// `n` small items in paint order, by `i % 8`: solid circles (0–2), sprites of one
    /// bitmap (3), a fill under a stroke (4: a share builds the fill, then must give the
    /// item back), gradient squares (5), rotated squares (6) and transparent-stroked circles
    /// (7); item 5,000 is blurred.
    fn mixed(n: u32) -> (Stage, Vec<kinetica_core::ObjectId>) {
        let mut stage: Stage = Stage::new(400.0, 300.0);
        let root = stage.root();
        let data = kinetica_core::bitmap::BitmapData::new(3, 3, true, 0xFF20_C040).unwrap();
        let bitmap = stage.bitmaps_mut().insert(data);
        let mut ids = Vec::new();
        for i in 0..n {
            let id = if i % 8 == 3 {
                let r = kinetica_core::display::BitmapRef::new(bitmap, 3, 3);
                stage.display_mut().create_bitmap(r)
            } else {
                let s = stage.create_shape();
                let g = stage.get_mut(s).unwrap().graphics_mut();
                match i % 8 {
                    4 | 7 => {
                        g.line_style(1.0, 0x202020, if i % 8 == 4 { 1.0 } else { 0.5 });
                        g.begin_fill(0x30A0F0, 1.0);
                        g.draw_circle(0.0, 0.0, 2.0);
                    }
                    5 => {
                        let m = Matrix::gradient_box(3.0, 3.0, 0.0, 0.0, 0.0);
                        let o = GradientOptions::with_matrix(m);
                        g.begin_gradient_fill(
                            GradientType::Linear,
                            &[0xFF0000, 0x0000FF],
                            &[1.0, 1.0],
                            &[0.0, 255.0],
                            &o,
                        );
                        g.draw_rect(0.0, 0.0, 3.0, 3.0);
                    }
                    _ => {
                        g.begin_fill(i.wrapping_mul(2_654_435_761) & 0xFF_FFFF, 1.0);
                        g.draw_circle(0.0, 0.0, 2.0);
                    }
                }
                g.end_fill();
                if i % 8 == 6 {
                    stage.get_mut(s).unwrap().set_rotation(30.0);
                }
                s
            };
            stage.add_child(root, id).unwrap();
            let (x, y) = (f64::from(i % 130) * 3.0, f64::from(i / 130) * 3.0);
            stage.get_mut(id).unwrap().set_position(x, y);
            if i == 5000 {
                let blur = kinetica_core::filters::BlurFilter::new(2.0, 2.0, 1);
                stage.get_mut(id).unwrap().set_filters(vec![blur.into()]);
            }
            ids.push(id);
        }
        (stage, ids)
    }

    #[test]
    fn a_frame_built_on_several_threads_draws_what_one_thread_draws() {
        let Some(mut one) = gpu() else { return };
        let Some(mut four) = gpu() else { return };
        one.set_threads(1);
        four.set_threads(4);
        let (mut stage, ids) = mixed(12_000);
        let root = stage.root();
        for frame in 0..4_u32 {
            if frame > 0 {
                for &id in &ids {
                    let o = stage.get_mut(id).unwrap();
                    let (x, y) = (o.x(), o.y());
                    o.set_position(x + 0.5, y + 0.25);
                }
            }
            if frame == 2 {
                // A drawing seen anew and a new object, both in the last share.
                let g = stage.get_mut(ids[10_000]).unwrap().graphics_mut();
                g.begin_fill(0xFF00FF, 1.0);
                g.draw_rect(0.0, 0.0, 4.0, 4.0);
                let s = stage.create_shape();
                stage.get_mut(s).unwrap().graphics_mut().begin_fill(0x00FF00, 1.0);
                stage.get_mut(s).unwrap().graphics_mut().draw_circle(0.0, 0.0, 3.0);
                stage.add_child_at(root, s, 9_500).unwrap();
                stage.get_mut(s).unwrap().set_position(200.0, 150.0);
            }
            let list = stage.render_list();
            let expected = one.render(&list).unwrap();
            assert!(four.render(&list).unwrap() == expected, "frame {frame}: pixels differ");
            assert_eq!(one.last_frame_stats(), four.last_frame_stats(), "frame {frame}");
            assert_eq!(one.frames.shared_last_frame, 0);
            let shared = four.frames.shared_last_frame;
            if frame == 0 {
                assert_eq!(shared, 0, "nothing is known before the first frame");
            } else {
                // The first share stops at its first fill under a stroke (item 4).
                assert_eq!(shared, 4, "frame {frame}");
            }
        }
        // Without strokes, gradients or turns, the shares take the whole moving frame.
        let (mut stage, ids) = same_kind(12_000);
        for frame in 0..5 {
            for &id in &ids {
                let o = stage.get_mut(id).unwrap();
                let x = o.x();
                o.set_x(x + 0.5);
            }
            if frame == 2 {
                // Redrawn in the last share: the shares before it are kept whole.
                stage.get_mut(ids[11_000]).unwrap().graphics_mut().draw_rect(0.0, 0.0, 2.0, 2.0);
            }
            if frame == 3 {
                // Out of the coordinate range, so drawn as nothing: the first share makes
                // fewer elements than items, and the later ones move down behind it.
                for &i in &[10, 15, 2_000] {
                    stage.get_mut(ids[i]).unwrap().set_x(2e8);
                }
            }
            let list = stage.render_list();
            let expected = one.render(&list).unwrap();
            assert!(four.render(&list).unwrap() == expected, "frame {frame}: pixels differ");
            assert_eq!(one.last_frame_stats(), four.last_frame_stats(), "frame {frame}");
            let want = match frame {
                0 => 0,
                2 => 11_000,
                _ => list.items.len(),
            };
            assert_eq!(four.frames.shared_last_frame, want, "frame {frame}");
            let drawn = four.last_frame_stats().records;
            assert_eq!(drawn, if frame >= 3 { list.items.len() - 3 } else { list.items.len() });
        }
    }

    /// `n` solid circles and sprites, alternating in runs of five.
    fn same_kind(n: u32) -> (Stage, Vec<kinetica_core::ObjectId>) {
        let (mut stage, _) = mixed(0);
        let root = stage.root();
        let data = kinetica_core::bitmap::BitmapData::new(3, 3, true, 0xFF20_C040).unwrap();
        let bitmap = stage.bitmaps_mut().insert(data);
        let mut ids = Vec::new();
        for i in 0..n {
            let id = if (i / 5) % 2 == 0 {
                let s = stage.create_shape();
                let g = stage.get_mut(s).unwrap().graphics_mut();
                g.begin_fill(0x30A0F0, 1.0);
                g.draw_circle(0.0, 0.0, 1.0 + f64::from(i % 3));
                s
            } else {
                let r = kinetica_core::display::BitmapRef::new(bitmap, 3, 3);
                stage.display_mut().create_bitmap(r)
            };
            stage.add_child(root, id).unwrap();
            let (x, y) = (f64::from(i % 130) * 3.0, f64::from(i / 130) * 3.0);
            stage.get_mut(id).unwrap().set_position(x, y);
            ids.push(id);
        }
        (stage, ids)
    }

    #[test]
    fn record_and_ramp_pages_draw_what_one_page_draws() {
        let Some(mut whole) = gpu() else { return };
        let Some(mut paged) = gpu() else { return };
        // 2 rows of 256 records and 8 ramps a page: 3,000 records need 6 record pages and
        // the 40 distinct ramps 5 ramp pages.
        paged.record_page_rows = 2;
        paged.ramps = RampAtlas::new(8);
        let stage = crowd();
        let list = stage.render_list();
        let expected = whole.render(&list).unwrap();
        assert_eq!(paged.render(&list).unwrap(), expected);
        assert_eq!(paged.records.pages.len(), 6);
        let (one, many) = (whole.last_frame_stats(), paged.last_frame_stats());
        assert_eq!((one.records, many.records), (3000, 3000));
        // Pages split runs, they never merge them.
        assert!(many.draw_calls > one.draw_calls, "{one:?} {many:?}");
        // A second frame of the same list finds every ramp and record in place.
        assert_eq!(paged.render(&list).unwrap(), expected);
        let again = paged.last_frame_stats();
        assert_eq!(again.uploads, 1, "only the globals: {again:?}");
    }

    #[test]
    fn runs_break_only_where_the_paint_changes() {
        let Some(mut r) = gpu() else { return };
        let stage = crowd();
        let list = stage.render_list();
        r.render(&list).unwrap();
        // The items cycle solid, gradient, bitmap A, bitmap B in runs of 7: one draw a run.
        let runs = 3000_usize.div_ceil(7);
        let stats = r.last_frame_stats();
        assert_eq!(stats.draw_calls, runs, "{stats:?}");
        // Identical ramps share rows: 40 distinct ramps, one upload of their rows.
        assert_eq!(r.ramps.distinct_ramps(), 40);
    }
}
