// Shared by every Kinetica pipeline: the frame's globals, the per-draw record table, the
// vertex stage and Flash's colour transform. Each pipeline's file is appended to this one.
//
// A record is six RGBA32F texels in the `records` texture (256 records per row):
//   0: mesh → device matrix a, b, c, d        1: tx, ty, paint parameters p0, p1
//   2: colour multipliers r, g, b, a          3: colour offsets r, g, b, a (0..255 units)
//   4: solid colour r, g, b, a (0..255, straight) or mesh → paint matrix a, b, c, d
//   5: mesh → paint tx, ty, paint parameters p2, p3
// Matrices follow Flash: x' = a·x + c·y + tx, y' = b·x + d·y + ty.

struct Globals {
    viewport: vec2<f32>,
    // 1 when the target stores sRGB-encoded texels and expects linear shader output.
    srgb_target: u32,
    _pad: u32,
};

@group(0) @binding(0) var<uniform> globals: Globals;
@group(0) @binding(1) var records: texture_2d<f32>;

const RECORD_TEXELS: u32 = 6u;
const RECORDS_PER_ROW: u32 = 256u;

fn record_texel(item: u32, i: u32) -> vec4<f32> {
    let x = (item % RECORDS_PER_ROW) * RECORD_TEXELS + i;
    return textureLoad(records, vec2<u32>(x, item / RECORDS_PER_ROW), 0);
}

struct VsOut {
    @builtin(position) position: vec4<f32>,
    // Paint-space position (gradient square or bitmap pixels), interpolated to the pixel
    // centre as the CPU backend samples it.
    @location(0) paint: vec2<f32>,
    @location(1) @interpolate(flat) color_mul: vec4<f32>,
    @location(2) @interpolate(flat) color_add: vec4<f32>,
    // p0, p1, p2, p3 of the record.
    @location(3) @interpolate(flat) params: vec4<f32>,
    // Solid pipelines: the final premultiplied colour.
    @location(4) @interpolate(flat) solid: vec4<f32>,
};

// Flash's ColorTransform on a straight 0..255 colour (truncating, as the CPU backend does),
// then premultiplied with the same integer rounding; returns 0..1 premultiplied.
fn transform_color(straight: vec4<f32>, mul: vec4<f32>, add: vec4<f32>) -> vec4<f32> {
    let c = floor(clamp(straight * mul + add, vec4<f32>(0.0), vec4<f32>(255.0)));
    let rgb = floor((c.rgb * c.a + vec3<f32>(127.0)) / 255.0);
    return vec4<f32>(rgb, c.a) / 255.0;
}

fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        return c / 12.92;
    }
    return pow((c + 0.055) / 1.055, 2.4);
}

// The colour to write: unchanged for plain UNORM targets (so blending happens on encoded
// values, as on the CPU); decoded to linear for sRGB targets, which re-encode on store.
fn output(premultiplied: vec4<f32>) -> vec4<f32> {
    if globals.srgb_target == 0u || premultiplied.a <= 0.0 {
        return premultiplied;
    }
    let s = premultiplied.rgb / premultiplied.a;
    let l = vec3<f32>(srgb_to_linear(s.r), srgb_to_linear(s.g), srgb_to_linear(s.b));
    return vec4<f32>(l * premultiplied.a, premultiplied.a);
}

@vertex
fn vs_main(
    @location(0) position: vec2<f32>,
    @location(1) local_item: u32,
    @builtin(instance_index) first_item: u32,
) -> VsOut {
    let item = first_item + local_item;
    let m = record_texel(item, 0u);
    let t = record_texel(item, 1u);
    let p = record_texel(item, 4u);
    let pt = record_texel(item, 5u);
    let device = vec2<f32>(
        m.x * position.x + m.z * position.y + t.x,
        m.y * position.x + m.w * position.y + t.y,
    );
    var out: VsOut;
    out.position = vec4<f32>(
        device.x / globals.viewport.x * 2.0 - 1.0,
        1.0 - device.y / globals.viewport.y * 2.0,
        0.0,
        1.0,
    );
    out.paint = vec2<f32>(
        p.x * position.x + p.z * position.y + pt.x,
        p.y * position.x + p.w * position.y + pt.y,
    );
    out.color_mul = record_texel(item, 2u);
    out.color_add = record_texel(item, 3u);
    out.params = vec4<f32>(t.z, t.w, pt.z, pt.w);
    out.solid = transform_color(p, out.color_mul, out.color_add);
    return out;
}
