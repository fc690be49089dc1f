//! GPU resources the renderer keeps between frames or makes per frame: batch buffers,
//! paint textures, render attachments, and the readback of a finished frame.

use super::context::Gpu;
use super::error::GpuError;
use super::frame::{Element, RECORD_FLOATS, Record};
use super::pipelines::{Pipelines, Vertex};
use super::tessellate::{Mesh, MeshRef};
use crate::FrameStats;
use crate::raster::demultiply_rgba;
use image::RgbaImage;
use wgpu::util::DeviceExt;

pub(crate) struct GroupBuffers {
    pub signature: Vec<u64>,
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
    pub frame: u64,
}

pub(crate) struct PaintTexture {
    pub version: u64,
    /// The [`BitmapData::id`](kinetica_core::bitmap::BitmapData::id) it holds (0 for
    /// textures that are not a library bitmap's).
    pub source: u64,
    /// Kept so a changed region can be written into it.
    pub texture: wgpu::Texture,
    pub size: (u32, u32),
    pub bind_group: wgpu::BindGroup,
    pub frame: u64,
}

/// The frame's records, in pages: each page is one float texture of up to the device's
/// tallest texture in rows, so a frame of any size fits (a draw never spans two pages).
#[derive(Default)]
pub(crate) struct Records {
    pub pages: Vec<RecordPage>,
    /// The last frame's records, padded to whole rows: what the pages hold (each page its
    /// share, up to its `held_rows`), so a new frame writes only the rows that differ
    /// without keeping a copy of its own.
    held: Vec<Record>,
}

/// One texture of records and the bind group that shows it to the shaders.
pub(crate) struct RecordPage {
    texture: wgpu::Texture,
    pub bind_group: wgpu::BindGroup,
    rows: usize,
    /// How many of its first rows hold the page's share of [`Records::held`] (none when the
    /// page is new), so unchanged rows are not written again.
    held_rows: usize,
}

pub(crate) struct Attachment {
    pub size: (u32, u32, u32),
    pub format: wgpu::TextureFormat,
    pub texture: wgpu::Texture,
    pub view: wgpu::TextureView,
}

/// Reads a `w`×`h` texture back as a straight-alpha image.
pub(crate) fn read_texture(
    gpu: &Gpu,
    texture: &wgpu::Texture,
    w: u32,
    h: u32,
) -> Result<RgbaImage, GpuError> {
    let mut pixels = Vec::with_capacity((w * h * 4) as usize);
    read_texture_rows(gpu, texture, w, h, |_, row| {
        for px in row.chunks_exact(4) {
            pixels.extend_from_slice(&demultiply_rgba([px[0], px[1], px[2], px[3]]));
        }
    })?;
    RgbaImage::from_raw(w, h, pixels).ok_or_else(|| GpuError::Readback("short image buffer".into()))
}

/// Reads a `w`×`h` texture back, handing `row(y, bytes)` each row's premultiplied RGBA
/// bytes (what the stage target holds) in order.
pub(crate) fn read_texture_rows(
    gpu: &Gpu,
    texture: &wgpu::Texture,
    w: u32,
    h: u32,
    mut each_row: impl FnMut(usize, &[u8]),
) -> Result<(), GpuError> {
    let device = &gpu.device;
    let row =
        (w * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("kinetica readback"),
        size: u64::from(row) * u64::from(h),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder =
        device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("read") });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: Some(h),
            },
        },
        wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
    );
    gpu.queue.submit([encoder.finish()]);
    let (tx, rx) = std::sync::mpsc::channel();
    buffer.map_async(wgpu::MapMode::Read, .., move |r| {
        tx.send(r).ok();
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| GpuError::Readback(e.to_string()))?;
    rx.recv()
        .map_err(|e| GpuError::Readback(e.to_string()))?
        .map_err(|e| GpuError::Readback(e.to_string()))?;
    let mapped = buffer.get_mapped_range(..).map_err(|e| GpuError::Readback(e.to_string()))?;
    for y in 0..h as usize {
        let start = y * row as usize;
        each_row(y, &mapped[start..start + w as usize * 4]);
    }
    drop(mapped);
    buffer.unmap();
    Ok(())
}

pub(crate) fn attachment<'s>(
    device: &wgpu::Device,
    slot: &'s mut Option<Attachment>,
    size: (u32, u32, u32),
    format: wgpu::TextureFormat,
    readable: bool,
) -> &'s Attachment {
    if slot.as_ref().is_none_or(|a| a.size != size || a.format != format) {
        let mut usage = wgpu::TextureUsages::RENDER_ATTACHMENT;
        if readable {
            usage |= wgpu::TextureUsages::COPY_SRC;
        }
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("kinetica target"),
            size: wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: size.2,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        *slot = Some(Attachment { size, format, texture, view });
    }
    slot.as_ref().expect("just filled")
}

/// The vertex and index buffers of one batch: every mesh of `run`, its vertices tagged with
/// their element's place in the run (added to the draw's first record in the shader).
/// `mesh_of` finds each element's mesh (one that cannot be found adds nothing).
pub(crate) fn build_group<'m>(
    device: &wgpu::Device,
    run: &[Element],
    mesh_of: impl Fn(&MeshRef) -> Option<&'m Mesh>,
    signature: Vec<u64>,
    stats: &mut FrameStats,
) -> GroupBuffers {
    let vertex_count: usize = run.iter().map(|e| e.mesh.vertices as usize).sum();
    let index_count: usize = run.iter().map(|e| e.mesh.indices as usize).sum();
    let mut vertices = Vec::with_capacity(vertex_count);
    let mut indices = Vec::with_capacity(index_count);
    for (item, e) in run.iter().enumerate() {
        let Some(mesh) = mesh_of(&e.mesh) else { continue };
        let base = vertices.len() as u32;
        vertices
            .extend(mesh.vertices.iter().map(|&position| Vertex { position, item: item as u32 }));
        indices.extend(mesh.indices.iter().map(|i| i + base));
    }
    let (vertex_count, index_count) = (vertices.len(), indices.len());
    let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("kinetica vertices"),
        contents: bytemuck::cast_slice(&vertices),
        usage: wgpu::BufferUsages::VERTEX,
    });
    stats.upload(vertex_count * std::mem::size_of::<Vertex>());
    stats.upload(index_count * 4);
    let index_count = indices.len() as u32;
    let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("kinetica indices"),
        contents: bytemuck::cast_slice(&indices),
        usage: wgpu::BufferUsages::INDEX,
    });
    GroupBuffers { signature, vertices, indices, index_count, frame: 0 }
}

pub(crate) fn paint_texture(
    gpu: &Gpu,
    pipelines: &Pipelines,
    width: u32,
    height: u32,
    rgba: &[u8],
    version: u64,
) -> PaintTexture {
    let size = wgpu::Extent3d { width, height, depth_or_array_layers: 1 };
    let texture = gpu.device.create_texture_with_data(
        &gpu.queue,
        &wgpu::TextureDescriptor {
            label: Some("kinetica paint"),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8Unorm,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        rgba,
    );
    bind_texture(gpu, pipelines, texture, (width, height), version)
}

/// A paint texture over an existing texture (the GPU blur's output).
pub(crate) fn bind_texture(
    gpu: &Gpu,
    pipelines: &Pipelines,
    texture: wgpu::Texture,
    size: (u32, u32),
    version: u64,
) -> PaintTexture {
    let view = texture.create_view(&Default::default());
    let bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("kinetica paint"),
        layout: &pipelines.texture_layout,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: wgpu::BindingResource::TextureView(&view),
        }],
    });
    PaintTexture { version, source: 0, texture, size, bind_group, frame: 0 }
}

/// Records per row of the record texture (must match `shaders/common.wgsl`).
pub(crate) const RECORDS_PER_ROW: usize = 256;
const RECORD_TEXELS: usize = RECORD_FLOATS / 4;
const ROW_FLOATS: usize = RECORDS_PER_ROW * RECORD_FLOATS;

impl Records {
    /// Records one page holds when a page has at most `page_rows` rows.
    pub(crate) fn page_capacity(page_rows: u32) -> usize {
        RECORDS_PER_ROW * page_rows.max(1) as usize
    }

    /// Writes the frame's records, page by page (`page_rows` rows at most in each), writing
    /// only the runs of rows that differ from what the textures hold; counts the writes in
    /// `stats`. Keeps `records` (padded to whole rows) as what the pages hold, and gives
    /// back the list it held before, for the next frame to fill (it still holds that
    /// frame's records, which the next build replaces).
    pub(crate) fn upload(
        &mut self,
        gpu: &Gpu,
        pipelines: &Pipelines,
        globals: &wgpu::Buffer,
        mut records: Vec<Record>,
        page_rows: u32,
        stats: &mut FrameStats,
    ) -> Vec<Record> {
        let capacity = Records::page_capacity(page_rows);
        // An empty frame still binds one (empty) page.
        let pages = records.len().div_ceil(capacity).max(1);
        // Whole rows, so every run of rows is written straight from the list; the padding
        // is never drawn.
        records.resize(records.len().next_multiple_of(RECORDS_PER_ROW), [0.0; RECORD_FLOATS]);
        self.pages.truncate(pages);
        for p in 0..pages {
            let range = p * capacity..((p + 1) * capacity).min(records.len());
            let chunk = &records[range.clone()];
            let held = self.held.get(range.start..range.end.min(self.held.len())).unwrap_or(&[]);
            let rows = chunk.len().div_ceil(RECORDS_PER_ROW).max(1);
            if self.pages.get(p).is_none_or(|page| page.rows < rows) {
                let rows = rows.next_power_of_two().min(page_rows.max(1) as usize).max(rows);
                let page = RecordPage::new(&gpu.device, pipelines, globals, rows);
                if p < self.pages.len() {
                    self.pages[p] = page;
                } else {
                    self.pages.push(page);
                }
            }
            self.pages[p].write(gpu, chunk, held, stats);
        }
        std::mem::replace(&mut self.held, records)
    }
}

impl RecordPage {
    fn new(
        device: &wgpu::Device,
        pipelines: &Pipelines,
        globals: &wgpu::Buffer,
        rows: usize,
    ) -> RecordPage {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("kinetica records"),
            size: wgpu::Extent3d {
                width: (RECORDS_PER_ROW * RECORD_TEXELS) as u32,
                height: rows as u32,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba32Float,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("kinetica globals"),
            layout: &pipelines.globals_layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: globals.as_entire_binding() },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
            ],
        });
        // A new page holds nothing yet: every row it shows is written before a draw reads it.
        RecordPage { texture, bind_group, rows, held_rows: 0 }
    }

    /// Brings the texture up to `records` (whole rows), one write per run of consecutive
    /// rows that differ from `held`, what its first `held_rows` rows hold. Rows past the
    /// frame's records keep whatever they held: no draw reads them.
    fn write(&mut self, gpu: &Gpu, records: &[Record], held: &[Record], stats: &mut FrameStats) {
        let used = records.len() / RECORDS_PER_ROW;
        let kept = self.held_rows.min(held.len() / RECORDS_PER_ROW);
        // Compared as bits, so a row equal to what the texture holds is not written.
        fn bits(r: &[Record]) -> &[u32] {
            bytemuck::cast_slice(r)
        }
        let changed: Vec<bool> = records
            .chunks_exact(RECORDS_PER_ROW)
            .enumerate()
            .map(|(row, new)| {
                row >= kept || bits(new) != bits(&held[row * RECORDS_PER_ROW..][..RECORDS_PER_ROW])
            })
            .collect();
        self.held_rows = used;
        let mut row = 0;
        while row < used {
            if !changed[row] {
                row += 1;
                continue;
            }
            let first = row;
            while row < used && changed[row] {
                row += 1;
            }
            let floats: &[f32] =
                bytemuck::cast_slice(&records[first * RECORDS_PER_ROW..row * RECORDS_PER_ROW]);
            gpu.queue.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &self.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d { x: 0, y: first as u32, z: 0 },
                    aspect: wgpu::TextureAspect::All,
                },
                bytemuck::cast_slice(floats),
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some((ROW_FLOATS * 4) as u32),
                    rows_per_image: None,
                },
                wgpu::Extent3d {
                    width: (RECORDS_PER_ROW * RECORD_TEXELS) as u32,
                    height: (row - first) as u32,
                    depth_or_array_layers: 1,
                },
            );
            stats.upload(floats.len() * 4);
        }
    }
}
