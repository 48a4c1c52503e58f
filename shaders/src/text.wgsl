// Labels: one screen-space quad per glyph, sampled from the glyph atlas, whose
// red channel is the glyph's coverage and green its halo. Positions arrive in
// clip space, already on whole pixels, so glyphs stay crisp at any zoom.

@group(0) @binding(0) var atlas: texture_2d<f32>;
@group(0) @binding(1) var atlas_sampler: sampler;

struct GlyphIn {
    // Clip-space corners: top-left xy, bottom-right zw.
    @location(0) rect: vec4<f32>,
    // Atlas coordinates of the same corners.
    @location(1) uv: vec4<f32>,
    // sRGB-encoded colours; alpha is opacity.
    @location(2) fill: vec4<f32>,
    @location(3) halo: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) fill: vec4<f32>,
    @location(2) halo: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) index: u32, g: GlyphIn) -> VertexOut {
    // Two triangles from the vertex index: no vertex buffer beside the instances.
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(0.0, 0.0), vec2<f32>(1.0, 0.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(0.0, 0.0), vec2<f32>(1.0, 1.0), vec2<f32>(0.0, 1.0),
    );
    let c = corners[index];
    var out: VertexOut;
    out.clip = vec4<f32>(mix(g.rect.xy, g.rect.zw, c), 0.0, 1.0);
    out.uv = mix(g.uv.xy, g.uv.zw, c);
    out.fill = g.fill;
    out.halo = g.halo;
    return out;
}

// Premultiplied: the glyph over its halo, blended over the scene (One, OneMinusSrcAlpha).
@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let t = textureSample(atlas, atlas_sampler, in.uv);
    let fill = t.r * in.fill.a;
    let halo = t.g * in.halo.a * (1.0 - fill);
    return vec4<f32>(in.fill.rgb * fill + in.halo.rgb * halo, fill + halo);
}
