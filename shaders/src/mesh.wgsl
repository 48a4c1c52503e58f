// Lit instanced meshes. Each instance places one unit mesh with a translation,
// a rotation (unit quaternion) and a per-axis scale; colour alpha is how unlit
// it is (1 for markers that must read the same from every side).

struct Frame {
    view_proj: mat4x4<f32>,
    // Camera position, in the same camera-relative millimetres as the instances.
    eye: vec4<f32>,
    // Unit vector towards the key light.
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

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    // Darkens painted stripes (1 = bare), so spinning parts show that they spin.
    @location(2) shade: f32,
};

struct InstanceIn {
    @location(3) translation: vec4<f32>,
    @location(4) rotation: vec4<f32>,
    @location(5) scale: vec4<f32>,
    @location(6) color: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec3<f32>,
    @location(3) unlit: f32,
};

fn rotate(q: vec4<f32>, v: vec3<f32>) -> vec3<f32> {
    let t = 2.0 * cross(q.xyz, v);
    return v + q.w * t + cross(q.xyz, t);
}

@vertex
fn vs_main(v: VertexIn, i: InstanceIn) -> VertexOut {
    var out: VertexOut;
    let world = i.translation.xyz + rotate(i.rotation, v.position * i.scale.xyz);
    out.clip = frame.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    // The inverse transpose of rotation * scale: normals stay normal under stretching.
    out.normal = rotate(i.rotation, v.normal / i.scale.xyz);
    out.color = i.color.rgb * v.shade;
    out.unlit = i.color.a;
    return out;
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
    let n = normalize(in.normal);
    let l = frame.light.xyz;
    let to_eye = normalize(frame.eye.xyz - in.world);
    // Soft lighting: a hemisphere ambient (sky above, floor bounce below), a wrapped key light, a faint highlight.
    let ambient = mix(vec3<f32>(0.32, 0.30, 0.28), vec3<f32>(0.52, 0.56, 0.62), n.z * 0.5 + 0.5);
    let key = max((dot(n, l) + 0.25) / 1.25, 0.0);
    let half_way = normalize(l + to_eye);
    let highlight = pow(max(dot(n, half_way), 0.0), 40.0) * 0.12;
    let lit = in.color * (ambient + 0.62 * key) + vec3<f32>(highlight);
    return vec4<f32>(encode_srgb(mix(lit, in.color, in.unlit)), 1.0);
}
