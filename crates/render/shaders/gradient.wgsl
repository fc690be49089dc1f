// Flash gradients: the pixel centre in the gradient square (−819.2..819.2), its position
// after the spread method, and the colour from the 256-texel ramp of straight colours
// (already blended in rgb or linear-rgb), then the colour transform. Each gradient's ramp
// is one row of the `ramp` atlas.
// Parameters: p0 = focal point ratio, p1 = ramp row, p2 = kind (0 linear, 1 radial),
// p3 = spread (0 pad, 1 reflect, 2 repeat).

@group(1) @binding(0) var ramp: texture_2d<f32>;

const HALF_SIZE: f32 = 819.2;

fn raw_position(g: vec2<f32>, radial: bool, focal_ratio: f32) -> f32 {
    if !radial {
        return (g.x + HALF_SIZE) / (2.0 * HALF_SIZE);
    }
    let f = vec2<f32>(focal_ratio * HALF_SIZE, 0.0);
    let d = g - f;
    let dd = dot(d, d);
    if dd == 0.0 {
        return 0.0;
    }
    // The edge circle along the ray from the focus: |f + s·d| = r, s > 0.
    let fd = dot(f, d);
    let disc = fd * fd - dd * (dot(f, f) - HALF_SIZE * HALF_SIZE);
    let s = (-fd + sqrt(max(disc, 0.0))) / dd;
    if s > 0.0 {
        return 1.0 / s;
    }
    return 1.0;
}

fn spread(raw: f32, method: u32) -> f32 {
    if method == 1u {
        let m = raw - 2.0 * floor(raw / 2.0);
        return select(m, 2.0 - m, m > 1.0);
    }
    if method == 2u {
        return raw - floor(raw);
    }
    return clamp(raw, 0.0, 1.0);
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let radial = in.params.z > 0.5;
    let t = spread(raw_position(in.paint, radial, in.params.x), u32(in.params.w + 0.5));
    // Rounds half up, as the CPU backend's f64::round does for non-negative values.
    let index = u32(clamp(floor(t * 255.0 + 0.5), 0.0, 255.0));
    let straight = floor(textureLoad(ramp, vec2<u32>(index, u32(in.params.y + 0.5)), 0) * 255.0 + 0.5);
    return output(transform_color(straight, in.color_mul, in.color_add));
}
