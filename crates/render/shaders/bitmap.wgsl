// Bitmap items and bitmap fills: texels of straight colour, fetched nearest or bilinear
// (premultiplied, as tiny-skia filters), clamped or tiled, then the colour transform.
// Parameters: p0, p1 = bitmap width and height, p2 = repeat (1) or clamp (0),
// p3 = smooth (1) or nearest (0).

@group(1) @binding(0) var bitmap: texture_2d<f32>;

fn texel(at: vec2<i32>, in: VsOut) -> vec4<f32> {
    let size = vec2<i32>(in.params.xy);
    var p = at;
    if in.params.z > 0.5 {
        p = ((at % size) + size) % size;
    } else {
        p = clamp(at, vec2<i32>(0), size - vec2<i32>(1));
    }
    let straight = floor(textureLoad(bitmap, p, 0) * 255.0 + 0.5);
    return transform_color(straight, in.color_mul, in.color_add);
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    if in.params.w < 0.5 {
        return output(texel(vec2<i32>(floor(in.paint)), in));
    }
    let q = in.paint - vec2<f32>(0.5);
    let base = vec2<i32>(floor(q));
    let f = q - floor(q);
    let top = mix(texel(base, in), texel(base + vec2<i32>(1, 0), in), f.x);
    let bottom = mix(texel(base + vec2<i32>(0, 1), in), texel(base + vec2<i32>(1, 1), in), f.x);
    return output(mix(top, bottom, f.y));
}
