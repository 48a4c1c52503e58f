// The floor: one quad around the camera target, with a procedural grid drawn
// with screen-space derivatives so lines stay one pixel wide and antialiased
// at every zoom, and fade into the background far away.

struct Frame {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    light: vec4<f32>,
    // xy: world position of the local origin, a whole number of metres; z: floor half-size; w: fade start (mm).
    grid: vec4<f32>,
    background: vec4<f32>,
    // The theme's floor, 100 mm lines and metre lines (linear RGB).
    floor: vec4<f32>,
    minor: vec4<f32>,
    major: vec4<f32>,
};

@group(0) @binding(0) var<uniform> frame: Frame;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) local: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    // Two triangles, from the vertex index alone: no vertex buffer.
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    let local = corners[index] * frame.grid.z;
    var out: VertexOut;
    out.clip = frame.view_proj * vec4<f32>(local, 0.0, 1.0);
    out.local = local;
    return out;
}

// Coverage of lines every `spacing` mm, `width` pixels wide.
fn lines(p: vec2<f32>, spacing: f32, width: f32) -> vec2<f32> {
    let cell = p / spacing;
    let d = abs(fract(cell - 0.5) - 0.5) / max(fwidth(cell), vec2<f32>(1e-6));
    return 1.0 - min(d / width, vec2<f32>(1.0));
}

// The target is Rgba8Unorm holding sRGB-encoded values (what egui samples and PNGs store),
// so the shader encodes: lighting is computed in linear light, then encoded once here.
fn encode_srgb(linear: vec3<f32>) -> vec3<f32> {
    let c = clamp(linear, vec3<f32>(0.0), vec3<f32>(1.0));
    let low = c * 12.92;
    let high = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, c <= vec3<f32>(0.0031308));
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    // The local origin sits on a whole metre, so the local position has the grid's phase
    // and keeps f32 precision however far from the world origin the robot has gone.
    let minor = lines(in.local, 100.0, 1.0);
    let major = lines(in.local, 1000.0, 1.6);
    let world = in.local + frame.grid.xy;
    let axis = 1.0 - min(abs(world) / max(fwidth(world), vec2<f32>(1e-6)) / 2.2, vec2<f32>(1.0));
    var color = frame.floor.rgb;
    color = mix(color, frame.minor.rgb, max(minor.x, minor.y) * 0.8);
    color = mix(color, frame.major.rgb, max(major.x, major.y));
    // x axis (y = 0) red, y axis (x = 0) green, as in the labels.
    color = mix(color, vec3<f32>(0.80, 0.18, 0.15), axis.y);
    color = mix(color, vec3<f32>(0.15, 0.60, 0.22), axis.x);
    let fade = smoothstep(frame.grid.w, frame.grid.z, length(in.local));
    return vec4<f32>(encode_srgb(mix(color, frame.background.rgb, fade)), 1.0);
}
