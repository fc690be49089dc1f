// Filters on the GPU, one full-target draw per pass, over premultiplied colour in float
// textures, with the CPU backend's arithmetic:
// - fs_blur: one box pass along `dir` (`r` whole texels each side, the next texel each side
//   weighted `frac`, all times `inv` = 1 / blur; outside the layer is transparent);
// - fs_imprint: a shadow's or glow's coverage source, the layer's alpha moved by `offset`
//   (inverted for inner effects, where outside counts as covered);
// - fs_shadow: the blurred coverage times `strength` (clamped), tinted, composed with the
//   original layer (inner, knockout, hide object), then written as fs_out does;
// - fs_out: the result as the straight colour the bitmap shader reads.

struct Pass {
    dir: vec2<i32>,
    r: i32,
    // bit 0 inner, bit 1 knockout, bit 2 hide object
    flags: i32,
    frac: f32,
    inv: f32,
    strength: f32,
    alpha: f32,
    offset: vec2<i32>,
    _pad: vec2<i32>,
    color: vec4<f32>,
};

@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var<uniform> pass_: Pass;
@group(0) @binding(2) var original: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    // One triangle covering the target.
    let x = f32(i32(i & 1u) * 4 - 1);
    let y = f32(i32(i >> 1u) * 4 - 1);
    return vec4<f32>(x, y, 0.0, 1.0);
}

fn inside(t: texture_2d<f32>, at: vec2<i32>) -> bool {
    let size = vec2<i32>(textureDimensions(t));
    return at.x >= 0 && at.y >= 0 && at.x < size.x && at.y < size.y;
}

fn fetch(at: vec2<i32>) -> vec4<f32> {
    if !inside(src, at) {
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
fn fs_imprint(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let at = vec2<i32>(floor(pos.xy)) - pass_.offset;
    let inner = (pass_.flags & 1) != 0;
    var a = select(0.0, 1.0, inner);
    if inside(original, at) {
        a = textureLoad(original, at, 0).a;
        if inner {
            a = 1.0 - a;
        }
    }
    return vec4<f32>(0.0, 0.0, 0.0, a);
}

fn straight_out(p_in: vec4<f32>) -> vec4<f32> {
    let p = clamp(p_in, vec4<f32>(0.0), vec4<f32>(1.0));
    // Quantise as the CPU layer does (premultiplied bytes), then demultiply.
    let q = floor(p * 255.0 + 0.5);
    if q.a <= 0.0 {
        return vec4<f32>(0.0);
    }
    return vec4<f32>(floor(min(q.rgb, vec3<f32>(q.a)) * 255.0 / q.a + 0.5) / 255.0, q.a / 255.0);
}

@fragment
fn fs_shadow(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let c = vec2<i32>(floor(pos.xy));
    let o = textureLoad(original, c, 0);
    let inner = (pass_.flags & 1) != 0;
    let knockout = (pass_.flags & 2) != 0;
    let hide = (pass_.flags & 4) != 0;
    var cov = min(fetch(c).a * pass_.strength, 1.0);
    if inner {
        cov = cov * o.a;
    }
    let k = cov * pass_.alpha;
    let e = vec4<f32>(pass_.color.rgb * k, k);
    var out: vec4<f32>;
    if knockout {
        out = select(e * (1.0 - o.a), e, inner);
    } else if hide {
        out = e;
    } else if inner {
        out = e + o * (1.0 - e.a);
    } else {
        out = o + e * (1.0 - o.a);
    }
    return straight_out(out);
}

@fragment
fn fs_out(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return straight_out(fetch(vec2<i32>(floor(pos.xy))));
}
