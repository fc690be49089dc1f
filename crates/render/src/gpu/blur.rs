//! Filters as GPU passes: a layer's premultiplied pixels are uploaded once, then
//! `BlurFilter`s run as one box pass per axis per quality step in float textures
//! (ping-pong), and a `DropShadowFilter` or `GlowFilter` as an imprint pass (the alpha moved,
//! inverted when inner), the same box passes, and a compose pass (strength, tint, inner,
//! knockout, hide object). The result is written as straight RGBA8 for the bitmap pipeline.
//! The arithmetic is the CPU backend's (same kernel and edge weights, same composition), so
//! both backends draw the same filters.

use super::context::Gpu;
use kinetica_core::filters::{sanitize_blur, sanitize_quality};
use wgpu::util::DeviceExt;

const SOURCE: &str = include_str!("../../shaders/blur.wgsl");
const WORK: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
/// The format of the finished layer (what the bitmap pipeline reads).
pub(crate) const OUT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The filter pipelines.
pub(crate) struct BlurPipelines {
    layout: wgpu::BindGroupLayout,
    blur: wgpu::RenderPipeline,
    imprint: wgpu::RenderPipeline,
    shadow: wgpu::RenderPipeline,
    out: wgpu::RenderPipeline,
}

/// What the GPU runs on a layer.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum GpuFilter {
    /// Box passes (one or more `BlurFilter`s).
    Blur(Vec<BoxPass>),
    /// A drop shadow or glow.
    Shadow(ShadowPlan),
}

/// A drop shadow or glow, its lengths already in target pixels.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ShadowPlan {
    pub passes: Vec<BoxPass>,
    /// The shift, rounded as the CPU backend rounds it.
    pub offset: [i32; 2],
    pub inner: bool,
    pub knockout: bool,
    pub hide_object: bool,
    pub strength: f32,
    pub alpha: f32,
    /// Straight RGB in 0..1.
    pub color: [f32; 3],
}

impl ShadowPlan {
    /// The plan of a drop shadow (lengths already scaled to the view).
    pub(crate) fn drop_shadow(d: &kinetica_core::filters::DropShadowFilter) -> ShadowPlan {
        let off = kinetica_core::filters::offset(d.distance, d.angle);
        let clean = |v: f64, hi: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, hi) as f32 };
        let (r, g, b) = kinetica_core::geom::color::extract24(d.color);
        ShadowPlan {
            passes: passes(d.blur_x, d.blur_y, d.quality),
            offset: [off.x.round() as i32, off.y.round() as i32],
            inner: d.inner,
            knockout: d.knockout,
            hide_object: d.hide_object,
            strength: clean(d.strength, 255.0),
            alpha: clean(d.alpha, 1.0),
            color: [r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0],
        }
    }

    /// The plan of a glow: a shadow at distance 0 that never hides the object.
    pub(crate) fn glow(g: &kinetica_core::filters::GlowFilter) -> ShadowPlan {
        ShadowPlan::drop_shadow(&kinetica_core::filters::DropShadowFilter {
            distance: 0.0,
            angle: 0.0,
            color: g.color,
            alpha: g.alpha,
            blur_x: g.blur_x,
            blur_y: g.blur_y,
            strength: g.strength,
            quality: g.quality,
            inner: g.inner,
            knockout: g.knockout,
            hide_object: false,
        })
    }
}

impl GpuFilter {
    /// Shader passes this runs.
    pub(crate) fn pass_count(&self) -> usize {
        match self {
            GpuFilter::Blur(p) => p.len(),
            GpuFilter::Shadow(s) => s.passes.len() + 2,
        }
    }
}

/// One step's uniform: see `Pass` in `blur.wgsl` (64 bytes).
#[allow(clippy::too_many_arguments)]
fn uniform(
    dir: [i32; 2],
    r: i32,
    flags: i32,
    frac: f32,
    inv: f32,
    strength: f32,
    alpha: f32,
    offset: [i32; 2],
    color: [f32; 3],
) -> Vec<u8> {
    let mut b = Vec::with_capacity(64);
    for v in [dir[0], dir[1], r, flags] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    for v in [frac, inv, strength, alpha] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    for v in [offset[0], offset[1], 0, 0] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    for v in [color[0], color[1], color[2], 1.0] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    b
}

/// One box pass: along x or y, with the CPU backend's kernel for a `blur`-wide box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BoxPass {
    pub horizontal: bool,
    pub r: i32,
    pub frac: f32,
    pub inv: f32,
}

/// The passes of `BlurFilter(blur_x, blur_y, quality)`, in the CPU backend's order.
pub(crate) fn passes(blur_x: f64, blur_y: f64, quality: u32) -> Vec<BoxPass> {
    let (bx, by, q) = (sanitize_blur(blur_x), sanitize_blur(blur_y), sanitize_quality(quality));
    let kernel = |b: f64, horizontal: bool| {
        let half = (b - 1.0) / 2.0;
        let r = half.floor();
        BoxPass { horizontal, r: r as i32, frac: (half - r) as f32, inv: (1.0 / b) as f32 }
    };
    let mut out = Vec::new();
    for _ in 0..q {
        if bx > 1.0 {
            out.push(kernel(bx, true));
        }
        if by > 1.0 {
            out.push(kernel(by, false));
        }
    }
    out
}

impl BlurPipelines {
    pub(crate) fn new(device: &wgpu::Device) -> BlurPipelines {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("kinetica blur"),
            source: wgpu::ShaderSource::Wgsl(SOURCE.into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("kinetica blur"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: false },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: false },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("kinetica blur"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let make = |entry: &str, format: wgpu::TextureFormat| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("kinetica blur"),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        BlurPipelines {
            blur: make("fs_blur", WORK),
            imprint: make("fs_imprint", WORK),
            shadow: make("fs_shadow", OUT),
            out: make("fs_out", OUT),
            layout,
        }
    }

    /// Runs `filter` on `premultiplied` RGBA8 pixels (`w × h`) and returns the finished
    /// straight-colour texture. The work is submitted before the caller's frame, so the
    /// frame can sample the result.
    pub(crate) fn run(
        &self,
        gpu: &Gpu,
        (w, h): (u32, u32),
        premultiplied: &[u8],
        filter: &GpuFilter,
    ) -> wgpu::Texture {
        let device = &gpu.device;
        let size = wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 };
        let texture = |format, usage, label| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let input = device.create_texture_with_data(
            &gpu.queue,
            &wgpu::TextureDescriptor {
                label: Some("kinetica blur input"),
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: wgpu::TextureFormat::Rgba8Unorm,
                usage: wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            },
            wgpu::util::TextureDataOrder::LayerMajor,
            premultiplied,
        );
        let work = wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::RENDER_ATTACHMENT;
        let ping = [texture(WORK, work, "kinetica blur a"), texture(WORK, work, "kinetica blur b")];
        let out = texture(OUT, work | wgpu::TextureUsages::COPY_DST, "kinetica blurred layer");
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("kinetica blur"),
        });
        let original = input.create_view(&Default::default());
        let mut source = original.clone();
        let box_step = |p: &BoxPass| {
            let dir = if p.horizontal { [1i32, 0] } else { [0, 1] };
            (&self.blur, uniform(dir, p.r, 0, p.frac, p.inv, 0.0, 0.0, [0, 0], [0.0; 3]))
        };
        let mut steps: Vec<(&wgpu::RenderPipeline, Vec<u8>)> = Vec::new();
        match filter {
            GpuFilter::Blur(passes) => {
                steps.extend(passes.iter().map(box_step));
                steps.push((&self.out, vec![0u8; 64]));
            }
            GpuFilter::Shadow(s) => {
                let flags =
                    i32::from(s.inner) | i32::from(s.knockout) << 1 | i32::from(s.hide_object) << 2;
                let u = |p: &BoxPass| {
                    uniform(
                        [0, 0],
                        p.r,
                        flags,
                        p.frac,
                        p.inv,
                        s.strength,
                        s.alpha,
                        s.offset,
                        s.color,
                    )
                };
                let none = BoxPass { horizontal: true, r: 0, frac: 0.0, inv: 1.0 };
                steps.push((&self.imprint, u(&none)));
                steps.extend(s.passes.iter().map(box_step));
                steps.push((&self.shadow, u(&none)));
            }
        }
        let last = steps.len() - 1;
        for (i, (pipeline, uniform)) in steps.into_iter().enumerate() {
            let target = if i == last {
                out.create_view(&Default::default())
            } else {
                ping[i % 2].create_view(&Default::default())
            };
            let buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("kinetica blur pass"),
                contents: &uniform,
                usage: wgpu::BufferUsages::UNIFORM,
            });
            let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("kinetica blur pass"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(&source),
                    },
                    wgpu::BindGroupEntry { binding: 1, resource: buffer.as_entire_binding() },
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: wgpu::BindingResource::TextureView(&original),
                    },
                ],
            });
            {
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("kinetica blur pass"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &target,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                });
                pass.set_pipeline(pipeline);
                pass.set_bind_group(0, &group, &[]);
                pass.draw(0..3, 0..1);
            }
            source = target;
        }
        gpu.queue.submit([encoder.finish()]);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_follow_the_cpu_kernel() {
        let p = passes(8.0, 4.0, 3);
        assert_eq!(p.len(), 6);
        assert_eq!(p[0], BoxPass { horizontal: true, r: 3, frac: 0.5, inv: 0.125 });
        assert_eq!(p[1], BoxPass { horizontal: false, r: 1, frac: 0.5, inv: 0.25 });
        assert!(passes(1.0, 0.0, 3).is_empty(), "blur ≤ 1 is none");
        assert_eq!(passes(5.0, 0.0, 99).len(), 15, "quality clamps to 15");
    }

    #[test]
    fn shader_validates() {
        let module = naga::front::wgsl::parse_str(SOURCE).expect("blur.wgsl parses");
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::all(),
        )
        .validate(&module)
        .expect("blur.wgsl validates");
    }
}
