//! The WGSL programs (in `crates/render/shaders/`) and the render pipelines built from them:
//! one per paint kind, per target format and sample count.

use std::collections::HashMap;

/// What a draw paints with; each kind has its own pipeline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum PaintKind {
    /// One colour per record: consecutive solid draws share one batch.
    Solid,
    /// A gradient through its 256-texel ramp.
    Gradient,
    /// A bitmap item or bitmap fill.
    Bitmap,
}

const COMMON: &str = include_str!("../../shaders/common.wgsl");

/// The complete WGSL source of a pipeline: the shared part, then the paint's fragment stage.
pub(crate) fn shader_source(kind: PaintKind) -> String {
    let paint = match kind {
        PaintKind::Solid => include_str!("../../shaders/solid.wgsl"),
        PaintKind::Gradient => include_str!("../../shaders/gradient.wgsl"),
        PaintKind::Bitmap => include_str!("../../shaders/bitmap.wgsl"),
    };
    format!("{COMMON}\n{paint}")
}

/// One vertex: a position in the mesh's space and the draw's index within its batch.
#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub(crate) struct Vertex {
    pub position: [f32; 2],
    pub item: u32,
}

const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x2, 1 => Uint32];

/// Bind group layouts and pipelines, built lazily per (format, samples).
pub(crate) struct Pipelines {
    pub globals_layout: wgpu::BindGroupLayout,
    pub texture_layout: wgpu::BindGroupLayout,
    modules: HashMap<PaintKind, wgpu::ShaderModule>,
    solid_layout: wgpu::PipelineLayout,
    textured_layout: wgpu::PipelineLayout,
    built: HashMap<(wgpu::TextureFormat, u32, PaintKind), wgpu::RenderPipeline>,
}

fn texture_entry(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: false },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

impl Pipelines {
    /// Compiles the shaders and builds the layouts.
    pub(crate) fn new(device: &wgpu::Device) -> Pipelines {
        let globals_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("kinetica globals"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
                texture_entry(1, wgpu::ShaderStages::VERTEX),
            ],
        });
        let texture_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("kinetica paint texture"),
            entries: &[texture_entry(0, wgpu::ShaderStages::FRAGMENT)],
        });
        let solid_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("kinetica solid"),
            bind_group_layouts: &[Some(&globals_layout)],
            immediate_size: 0,
        });
        let textured_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("kinetica textured"),
            bind_group_layouts: &[Some(&globals_layout), Some(&texture_layout)],
            immediate_size: 0,
        });
        let modules = [PaintKind::Solid, PaintKind::Gradient, PaintKind::Bitmap]
            .into_iter()
            .map(|k| {
                let source = shader_source(k);
                let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some("kinetica shader"),
                    source: wgpu::ShaderSource::Wgsl(source.into()),
                });
                (k, module)
            })
            .collect();
        Pipelines {
            globals_layout,
            texture_layout,
            modules,
            solid_layout,
            textured_layout,
            built: HashMap::new(),
        }
    }

    /// A pipeline already built by [`get`](Self::get).
    pub(crate) fn built(
        &self,
        format: wgpu::TextureFormat,
        samples: u32,
        kind: PaintKind,
    ) -> Option<&wgpu::RenderPipeline> {
        self.built.get(&(format, samples, kind))
    }

    /// The pipeline for `kind` drawing into `format` with `samples` per pixel.
    pub(crate) fn get(
        &mut self,
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        samples: u32,
        kind: PaintKind,
    ) -> &wgpu::RenderPipeline {
        let (modules, solid, textured) = (&self.modules, &self.solid_layout, &self.textured_layout);
        self.built.entry((format, samples, kind)).or_insert_with(|| {
            let module = &modules[&kind];
            let layout = if kind == PaintKind::Solid { solid } else { textured };
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("kinetica pipeline"),
                layout: Some(layout),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[Some(wgpu::VertexBufferLayout {
                        array_stride: std::mem::size_of::<Vertex>() as wgpu::BufferAddress,
                        step_mode: wgpu::VertexStepMode::Vertex,
                        attributes: &VERTEX_ATTRIBUTES,
                    })],
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    cull_mode: None,
                    ..Default::default()
                },
                depth_stencil: None,
                multisample: wgpu::MultisampleState {
                    count: samples,
                    mask: !0,
                    alpha_to_coverage_enabled: false,
                },
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some("fs_main"),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shader_validates_with_naga() {
        for kind in [PaintKind::Solid, PaintKind::Gradient, PaintKind::Bitmap] {
            let source = shader_source(kind);
            let module = naga::front::wgsl::parse_str(&source)
                .unwrap_or_else(|e| panic!("{kind:?}: {}", e.emit_to_string(&source)));
            naga::valid::Validator::new(
                naga::valid::ValidationFlags::all(),
                naga::valid::Capabilities::empty(),
            )
            .validate(&module)
            .unwrap_or_else(|e| panic!("{kind:?}: {}", e.emit_to_string(&source)));
            for entry in ["vs_main", "fs_main"] {
                assert!(module.entry_points.iter().any(|e| e.name == entry), "{kind:?} {entry}");
            }
        }
    }
}
