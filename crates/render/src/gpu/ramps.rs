//! The gradient ramp atlas: one 256-texel row of straight colours per distinct ramp drawn in
//! the frame, so consecutive gradient paths share one texture and one draw call. Paths whose
//! ramps are identical (the same stops, whatever drawing they belong to) share a row, and
//! when one texture is full the atlas adds another page, so a frame may hold any number of
//! gradients.

use super::context::Gpu;
use super::frame::{Element, GradientPaint, PaintSource, Record};
use super::pipelines::Pipelines;
use crate::FrameStats;
use kinetica_core::render_list::GraphicsKey;
use std::collections::HashMap;
use std::sync::Arc;

/// Index of the ramp row in a record (its paint parameter p1; see `shaders/common.wgsl`).
const ROW_FLOAT: usize = 7;

/// Rows a page starts with; it doubles up to the page limit before another page is added.
const FIRST_ROWS: u32 = 64;

/// One ramp: Flash's 256 straight `0xAARRGGBB` entries.
type Ramp = [u32; 256];

/// Where a ramp lies: page and row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
struct Slot {
    page: u32,
    row: u32,
}

/// One texture of ramp rows.
struct Page {
    texture: wgpu::Texture,
    bind_group: wgpu::BindGroup,
    /// The ramp each row holds, so a page that grows can be written again, and the frame
    /// that last drew it, so rows no path drew are freed.
    rows: Vec<Option<(Arc<Ramp>, u64)>>,
}

/// Ramp rows kept between frames.
pub(crate) struct RampAtlas {
    pages: Vec<Page>,
    /// The most rows one page has (the device's tallest texture; smaller in tests).
    pub page_rows: u32,
    /// The row of each distinct ramp held.
    by_ramp: HashMap<Arc<Ramp>, Slot>,
    /// The row each gradient path drew with last, and in which frame: a path whose drawing
    /// did not change finds its row without computing its ramp again.
    by_path: HashMap<(GraphicsKey, usize), (Slot, u64)>,
    free: Vec<Slot>,
    frame: u64,
}

impl Page {
    fn new(gpu: &Gpu, pipelines: &Pipelines, rows: u32) -> Page {
        let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("kinetica gradient ramps"),
            size: wgpu::Extent3d { width: 256, height: rows, depth_or_array_layers: 1 },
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
        Page { texture, bind_group, rows: vec![None; rows as usize] }
    }

    /// Writes rows `first..first + ramps.len()`, one write for the run.
    fn write(&self, gpu: &Gpu, first: u32, ramps: &[&Ramp], stats: &mut FrameStats) {
        let texels: Vec<u8> = ramps
            .iter()
            .flat_map(|ramp| ramp.iter().flat_map(|&c| crate::raster::argb_to_rgba(c)))
            .collect();
        gpu.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &self.texture,
                mip_level: 0,
                origin: wgpu::Origin3d { x: 0, y: first, z: 0 },
                aspect: wgpu::TextureAspect::All,
            },
            &texels,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(256 * 4),
                rows_per_image: None,
            },
            wgpu::Extent3d { width: 256, height: ramps.len() as u32, depth_or_array_layers: 1 },
        );
        stats.upload(texels.len());
    }
}

impl RampAtlas {
    /// An empty atlas whose pages hold at most `page_rows` ramps.
    pub(crate) fn new(page_rows: u32) -> RampAtlas {
        RampAtlas {
            pages: Vec::new(),
            page_rows: page_rows.max(1),
            by_ramp: HashMap::new(),
            by_path: HashMap::new(),
            free: Vec::new(),
            frame: 0,
        }
    }

    /// How many distinct ramps the atlas holds.
    #[cfg(test)]
    pub(crate) fn distinct_ramps(&self) -> usize {
        self.by_ramp.len()
    }

    /// The bind group of ramp page `page`.
    pub(crate) fn bind_group(&self, page: u32) -> Option<&wgpu::BindGroup> {
        self.pages.get(page as usize).map(|p| &p.bind_group)
    }

    /// Gives every gradient in `elements` (whose paints lie in `gradients`) a row (uploading
    /// ramps not already held, keeping those that are) and writes the row into its record;
    /// frees the rows no gradient of this frame drew. Returns each element's ramp page, or an
    /// empty list when every gradient is on page 0 (the common case, with no list to build).
    pub(crate) fn assign(
        &mut self,
        gpu: &Gpu,
        pipelines: &Pipelines,
        elements: &[Element],
        gradients: &[GradientPaint<'_>],
        records: &mut [Record],
        stats: &mut FrameStats,
    ) -> Vec<u32> {
        self.frame += 1;
        let frame = self.frame;
        let mut pages: Vec<u32> = Vec::new();
        // Rows filled this frame, written after the pass in runs of consecutive rows.
        let mut fresh: Vec<(Slot, Arc<Ramp>)> = Vec::new();
        for (i, (e, record)) in elements.iter().zip(records.iter_mut()).enumerate() {
            let PaintSource::Gradient(g) = e.paint else { continue };
            let Some(&GradientPaint { key, index, gradient }) = gradients.get(g as usize) else {
                continue;
            };
            let slot = match self.by_path.get_mut(&(key, index)) {
                Some((slot, seen)) => {
                    *seen = frame;
                    *slot
                }
                None => {
                    let ramp = Arc::new(gradient.ramp());
                    let slot = match self.by_ramp.get(&ramp) {
                        Some(&slot) => slot,
                        None => {
                            let slot = self.allocate(gpu, pipelines, &mut fresh);
                            self.pages[slot.page as usize].rows[slot.row as usize] =
                                Some((ramp.clone(), frame));
                            self.by_ramp.insert(ramp.clone(), slot);
                            fresh.push((slot, ramp));
                            slot
                        }
                    };
                    self.by_path.insert((key, index), (slot, frame));
                    slot
                }
            };
            if let Some(Some((_, seen))) =
                self.pages[slot.page as usize].rows.get_mut(slot.row as usize)
            {
                *seen = frame;
            }
            record[ROW_FLOAT] = slot.row as f32;
            if slot.page != 0 || !pages.is_empty() {
                pages.resize(i, 0);
                pages.push(slot.page);
            }
        }
        if !pages.is_empty() {
            pages.resize(elements.len(), 0);
        }
        self.write_fresh(gpu, fresh, stats);
        self.release(frame);
        pages
    }

    /// A free row, growing the last page (up to `page_rows`) or adding a page when none is
    /// left. A page that grows is a new texture: its held rows are queued in `fresh` again.
    fn allocate(
        &mut self,
        gpu: &Gpu,
        pipelines: &Pipelines,
        fresh: &mut Vec<(Slot, Arc<Ramp>)>,
    ) -> Slot {
        if let Some(slot) = self.free.pop() {
            return slot;
        }
        let last = self.pages.len().checked_sub(1);
        let (page, from, to) = match last.map(|p| (p, self.pages[p].rows.len() as u32)) {
            Some((p, rows)) if rows < self.page_rows => {
                let to = rows.saturating_mul(2).min(self.page_rows);
                let mut grown = Page::new(gpu, pipelines, to);
                for (row, held) in self.pages[p].rows.iter().enumerate() {
                    if let Some((ramp, _)) = held {
                        // A row already queued this frame is queued twice; the write drops
                        // the repeat.
                        fresh.push((Slot { page: p as u32, row: row as u32 }, ramp.clone()));
                    }
                }
                grown.rows[..rows as usize].clone_from_slice(&self.pages[p].rows);
                self.pages[p] = grown;
                (p, rows, to)
            }
            _ => {
                let rows = FIRST_ROWS.min(self.page_rows);
                self.pages.push(Page::new(gpu, pipelines, rows));
                (self.pages.len() - 1, 0, rows)
            }
        };
        self.free.extend((from..to).rev().map(|row| Slot { page: page as u32, row }));
        self.free.pop().unwrap_or(Slot { page: page as u32, row: from })
    }

    /// Writes the queued rows, one write per run of consecutive rows of a page.
    fn write_fresh(&self, gpu: &Gpu, mut fresh: Vec<(Slot, Arc<Ramp>)>, stats: &mut FrameStats) {
        fresh.sort_unstable_by_key(|(s, _)| (s.page, s.row));
        fresh.dedup_by_key(|(s, _)| *s);
        let mut start = 0;
        while start < fresh.len() {
            let mut end = start + 1;
            while end < fresh.len()
                && fresh[end].0.page == fresh[start].0.page
                && fresh[end].0.row == fresh[end - 1].0.row + 1
            {
                end += 1;
            }
            let run: Vec<&Ramp> = fresh[start..end].iter().map(|(_, r)| &**r).collect();
            let first = fresh[start].0;
            self.pages[first.page as usize].write(gpu, first.row, &run, stats);
            start = end;
        }
    }

    /// Forgets paths not drawn in `frame` and frees the rows no path drew in it.
    fn release(&mut self, frame: u64) {
        self.by_path.retain(|_, (_, seen)| *seen == frame);
        for (p, page) in self.pages.iter_mut().enumerate() {
            for (row, held) in page.rows.iter_mut().enumerate() {
                if let Some((ramp, seen)) = held
                    && *seen != frame
                {
                    self.by_ramp.remove(ramp);
                    self.free.push(Slot { page: p as u32, row: row as u32 });
                    *held = None;
                }
            }
        }
    }
}
