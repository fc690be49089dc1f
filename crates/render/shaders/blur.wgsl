// BlurFilter on the GPU: one box pass per draw, along `dir`, over premultiplied colour in a
// float texture (the CPU backend's arithmetic: `r` whole texels each side, the next texel
// each side weighted `frac`, all times `inv` = 1 / blur; outside the layer is transparent).
// `fs_out` turns the result into the straight colour the bitmap shader reads.

struct Pass {
    dir: vec2<i32>,
    r: i32,
    _pad: i32,
    frac: f32,
    inv: f32,
    _pad2: vec2<f32>,
};

@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var<uniform> pass_: Pass;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    // One triangle covering the target.
    let x = f32(i32(i & 1u) * 4 - 1);
    let y = f32(i32(i >> 1u) * 4 - 1);
    return vec4<f32>(x, y, 0.0, 1.0);
}

fn fetch(at: vec2<i32>) -> vec4<f32> {
    let size = vec2<i32>(textureDimensions(src));
    if at.x < 0 || at.y < 0 || at.x >= size.x || at.y >= size.y {
        return vec4<f32>(0.0);
    }
    return textureLoad(src, at, 0);
}

@fragment
fn fs_blur(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let c = vec2<i32>(floor(pos.xy));
    var acc = vec4<f32>(0.0);
    for (var k = -pass_.r; k <= pass_.r; k++) {
        acc += fetch(c + pass_.dir * k);
    }
    let edge = fetch(c - pass_.dir * (pass_.r + 1)) + fetch(c + pass_.dir * (pass_.r + 1));
    return (acc + pass_.frac * edge) * pass_.inv;
}

@fragment
fn fs_out(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let p = clamp(fetch(vec2<i32>(floor(pos.xy))), vec4<f32>(0.0), vec4<f32>(1.0));
    // Quantise as the CPU layer does (premultiplied bytes), then demultiply.
    let q = floor(p * 255.0 + 0.5);
    if q.a <= 0.0 {
        return vec4<f32>(0.0);
    }
    return vec4<f32>(floor(min(q.rgb, vec3<f32>(q.a)) * 255.0 / q.a + 0.5) / 255.0, q.a / 255.0);
}
