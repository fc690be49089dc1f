//! The gradient ramp atlas: one 256-texel row of straight colours per gradient drawn in the
//! frame, so consecutive gradient paths share one texture and one draw call.

use super::context::Gpu;
use super::frame::{Element, PaintSource};
use super::pipelines::Pipelines;
use kinetica_core::render_list::GraphicsKey;
use std::collections::{HashMap, HashSet};

/// Index of the ramp row in a record (its paint parameter p1; see `shaders/common.wgsl`).
const ROW_FLOAT: usize = 7;

pub(crate) struct RampAtlas {
    texture: wgpu::Texture,
    pub bind_group: wgpu::BindGroup,
    capacity: u32,
    rows: HashMap<(GraphicsKey, usize), u32>,
    free: Vec<u32>,
}

impl RampAtlas {
    fn new(gpu: &Gpu, pipelines: &Pipelines, capacity: u32) -> RampAtlas {
        let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("kinetica gradient ramps"),
            size: wgpu::Extent3d { width: 256, height: capacity, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8Unorm,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let bind_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("kinetica gradient ramps"),
            layout: &pipelines.texture_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(&view),
            }],
        });
        RampAtlas {
            texture,
            bind_group,
            capacity,
            rows: HashMap::new(),
            free: (0..capacity).rev().collect(),
        }
    }

    /// Gives every gradient in `elements` a row (uploading ramps not already there, keeping
    /// those that are) and writes the row into its record. Rows of gradients not drawn this
    /// frame are freed; the atlas grows when the frame needs more rows than it has.
    ///
    /// `Err(max)` when the frame has more gradients than the device's tallest texture.
    pub(crate) fn assign(
        slot: &mut Option<RampAtlas>,
        gpu: &Gpu,
        pipelines: &Pipelines,
        elements: &mut [Element<'_>],
    ) -> Result<(), usize> {
        let needed: HashSet<(GraphicsKey, usize)> = elements
            .iter()
            .filter_map(|e| match e.paint {
                PaintSource::Gradient { key, index, .. } => Some((key, index)),
                _ => None,
            })
            .collect();
        if needed.is_empty() {
            return Ok(());
        }
        let max = gpu.device.limits().max_texture_dimension_2d;
        if needed.len() > max as usize {
            return Err(max as usize);
        }
        if slot.as_ref().is_none_or(|a| (a.capacity as usize) < needed.len()) {
            let capacity = (needed.len() as u32).next_power_of_two().clamp(64, max);
            *slot = Some(RampAtlas::new(gpu, pipelines, capacity));
        }
        let Some(atlas) = slot.as_mut() else { return Ok(()) };
        let free = &mut atlas.free;
        atlas.rows.retain(|k, row| {
            let keep = needed.contains(k);
            if !keep {
                free.push(*row);
            }
            keep
        });
        for e in elements.iter_mut() {
            let PaintSource::Gradient { key, index, gradient } = e.paint else { continue };
            let row = match atlas.rows.get(&(key, index)) {
                Some(&row) => row,
                None => {
                    let Some(row) = atlas.free.pop() else { continue };
                    let texels: Vec<u8> = gradient
                        .ramp()
                        .iter()
                        .flat_map(|&c| crate::raster::argb_to_rgba(c))
                        .collect();
                    gpu.queue.write_texture(
                        wgpu::TexelCopyTextureInfo {
                            texture: &atlas.texture,
                            mip_level: 0,
                            origin: wgpu::Origin3d { x: 0, y: row, z: 0 },
                            aspect: wgpu::TextureAspect::All,
                        },
                        &texels,
                        wgpu::TexelCopyBufferLayout {
                            offset: 0,
                            bytes_per_row: Some(256 * 4),
                            rows_per_image: None,
                        },
                        wgpu::Extent3d { width: 256, height: 1, depth_or_array_layers: 1 },
                    );
                    atlas.rows.insert((key, index), row);
                    row
                }
            };
            e.record[ROW_FLOAT] = row as f32;
        }
        Ok(())
    }
}
