//! GPU resources the renderer keeps between frames or makes per frame: batch buffers,
//! paint textures, render attachments, and the readback of a finished frame.

use super::context::Gpu;
use super::error::GpuError;
use super::frame::{Element, RECORD_FLOATS};
use super::pipelines::{Pipelines, Vertex};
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

pub(crate) struct Records {
    pub texture: wgpu::Texture,
    pub bind_group: wgpu::BindGroup,
    pub rows: usize,
    pub uploaded: Vec<f32>,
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

pub(crate) fn build_group(
    device: &wgpu::Device,
    run: &[Element<'_>],
    signature: Vec<u64>,
) -> GroupBuffers {
    let vertex_count: usize = run.iter().map(|e| e.mesh.vertices.len()).sum();
    let index_count: usize = run.iter().map(|e| e.mesh.indices.len()).sum();
    let mut vertices = Vec::with_capacity(vertex_count);
    let mut indices = Vec::with_capacity(index_count);
    for (item, e) in run.iter().enumerate() {
        let base = vertices.len() as u32;
        vertices
            .extend(e.mesh.vertices.iter().map(|&position| Vertex { position, item: item as u32 }));
        indices.extend(e.mesh.indices.iter().map(|i| i + base));
    }
    let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("kinetica vertices"),
        contents: bytemuck::cast_slice(&vertices),
        usage: wgpu::BufferUsages::VERTEX,
    });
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
    /// Writes the frame's records, only the rows that differ from what the texture holds.
    pub(crate) fn upload(
        slot: &mut Option<Records>,
        gpu: &Gpu,
        pipelines: &Pipelines,
        globals: &wgpu::Buffer,
        elements: &[Element<'_>],
    ) {
        let rows = elements.len().div_ceil(RECORDS_PER_ROW).max(1);
        let device = &gpu.device;
        if slot.as_ref().is_none_or(|r| r.rows < rows) {
            let rows = rows.next_power_of_two();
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
            *slot = Some(Records { texture, bind_group, rows, uploaded: Vec::new() });
        }
        let Some(records) = slot.as_mut() else { return };
        let mut data: Vec<f32> = Vec::with_capacity(rows * ROW_FLOATS);
        for e in elements {
            data.extend_from_slice(&e.record);
        }
        data.resize(rows * ROW_FLOATS, 0.0);
        for row in 0..rows {
            let span = row * ROW_FLOATS..(row + 1) * ROW_FLOATS;
            if records.uploaded.get(span.clone()) == Some(&data[span.clone()]) {
                continue;
            }
            gpu.queue.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &records.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d { x: 0, y: row as u32, z: 0 },
                    aspect: wgpu::TextureAspect::All,
                },
                bytemuck::cast_slice(&data[span]),
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some((ROW_FLOATS * 4) as u32),
                    rows_per_image: None,
                },
                wgpu::Extent3d {
                    width: (RECORDS_PER_ROW * RECORD_TEXELS) as u32,
                    height: 1,
                    depth_or_array_layers: 1,
                },
            );
        }
        records.uploaded = data;
    }
}
