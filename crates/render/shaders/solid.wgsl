// Solid colour: the record's colour, already transformed and premultiplied by the vertex stage.

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    return output(in.solid);
}
