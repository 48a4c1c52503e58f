//! The scene renderer: owns its pipelines and buffers, and draws a snapshot into
//! any colour target it is given. It knows nothing of egui: the app composites
//! its target, tests and screenshots read it back.

use bytemuck::{Pod, Zeroable};
use wgpu::util::DeviceExt as _;

use crate::camera::Camera;
use crate::draw::{self, DrawList, Instance};
use crate::mesh::{Kind, Meshes};
use crate::pipelines::{depth_state, ground_pipeline, instance_buffer, mesh_pipeline};
use crate::snapshot::SceneSnapshot;
use crate::text::PlacedLabel;
use crate::text::font::Font;
use crate::text::gpu::TextRenderer;
use crate::text::layout::Screen;
use crate::theme::SceneTheme;

pub use crate::pipelines::COLOR_FORMAT;
use crate::pipelines::DEPTH_FORMAT;
/// Multisampling where the adapter has it; a single sample otherwise.
const PREFERRED_SAMPLES: u32 = 4;

#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct FrameUniform {
    view_proj: [[f32; 4]; 4],
    eye: [f32; 4],
    light: [f32; 4],
    grid: [f32; 4],
    background: [f32; 4],
    floor: [f32; 4],
    minor: [f32; 4],
    major: [f32; 4],
}

/// What a frame cost: for the benchmark and the tests.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameStats {
    pub draw_calls: u32,
    /// Mesh instances.
    pub instances: u32,
    /// Labels laid out, and their glyphs.
    pub labels: u32,
    pub glyphs: u32,
}

#[derive(Debug)]
struct Targets {
    size: [u32; 2],
    /// The multisampled colour, resolved into the caller's target; absent with one sample.
    msaa: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

#[derive(Debug)]
pub struct SceneRenderer {
    mesh_pipeline: wgpu::RenderPipeline,
    ground_pipeline: wgpu::RenderPipeline,
    frame_buffer: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    ranges: [crate::mesh::Range; Kind::COUNT],
    instances: wgpu::Buffer,
    instance_capacity: u64,
    targets: Option<Targets>,
    samples: u32,
    /// `None` only if the font could not be read (logged once): the scene then has no labels.
    text: Option<TextRenderer>,
    theme: SceneTheme,
    text_scale: f32,
}

impl SceneRenderer {
    /// Builds the pipelines for targets of `COLOR_FORMAT`, multisampled when `adapter` allows it.
    pub fn new(device: &wgpu::Device, adapter: &wgpu::Adapter) -> Self {
        let flags = adapter.get_texture_format_features(COLOR_FORMAT).flags;
        let depth_flags = adapter.get_texture_format_features(DEPTH_FORMAT).flags;
        let samples = if flags.sample_count_supported(PREFERRED_SAMPLES)
            && depth_flags.sample_count_supported(PREFERRED_SAMPLES)
        {
            PREFERRED_SAMPLES
        } else {
            1
        };
        Self::with_samples(device, samples)
    }

    pub fn with_samples(device: &wgpu::Device, samples: u32) -> Self {
        let meshes = Meshes::build();
        let frame_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("scene frame"),
            size: size_of::<FrameUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("scene frame"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("scene frame"),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: frame_buffer.as_entire_binding(),
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let mesh_pipeline = mesh_pipeline(device, &pipeline_layout, samples);
        let ground_pipeline = ground_pipeline(device, &pipeline_layout, samples);
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("scene meshes"),
            contents: bytemuck::cast_slice(&meshes.vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("scene mesh indices"),
            contents: bytemuck::cast_slice(&meshes.indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        let instance_capacity = 1024;
        let instances = instance_buffer(device, instance_capacity);
        let text = match Font::new() {
            Ok(font) => Some(TextRenderer::new(device, font, samples, depth_state())),
            Err(e) => {
                log::error!("{e}");
                None
            }
        };
        Self {
            mesh_pipeline,
            ground_pipeline,
            frame_buffer,
            bind_group,
            vertices,
            indices,
            ranges: meshes.ranges,
            instances,
            instance_capacity,
            targets: None,
            samples,
            text,
            theme: SceneTheme::default(),
            text_scale: 1.0,
        }
    }

    /// The palette for the app's theme; the default is the scene's usual look.
    pub fn set_theme(&mut self, theme: SceneTheme) {
        self.theme = theme;
    }

    /// How big labels are: the UI's pixels per point (1 in screenshots by default).
    pub fn set_text_scale(&mut self, scale: f32) {
        if scale.is_finite() && scale > 0.0 {
            self.text_scale = scale;
        }
    }

    /// The labels of the last frame as laid out, in pixels of its target.
    pub fn labels(&self) -> &[PlacedLabel] {
        self.text.as_ref().map_or(&[], TextRenderer::placed)
    }

    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// Draws `snapshot` seen by `camera` into `target` (a `COLOR_FORMAT` texture view).
    /// A target with a zero side draws nothing.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        camera: &Camera,
        snapshot: &SceneSnapshot,
    ) -> FrameStats {
        let Some((_, view)) = view_of(target, camera) else {
            return FrameStats::default();
        };
        let list = draw::build_themed(snapshot, view.origin, view.right, &self.theme);
        self.render_list(device, queue, target, camera, &list)
    }

    /// Draws a list already built for `camera` (its instances relative to the view's
    /// origin, as `draw::build` makes them) into `target`.
    pub fn render_list(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        camera: &Camera,
        list: &DrawList,
    ) -> FrameStats {
        let Some((size, view)) = view_of(target, camera) else {
            return FrameStats::default();
        };
        self.write_frame(queue, camera, &view);
        self.upload(device, queue, list);
        let screen = Screen {
            view_proj: view.view_proj,
            origin: view.origin,
            size,
            scale: self.text_scale,
        };
        let glyphs = match &mut self.text {
            Some(text) => text.prepare(device, queue, &list.labels, &screen, &self.theme),
            None => 0,
        };
        self.ensure_targets(device, size);
        let Some(targets) = &self.targets else {
            return FrameStats::default();
        };
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("scene"),
        });
        let stats = {
            let (view, resolve) = match &targets.msaa {
                Some(msaa) => (msaa, Some(target)),
                None => (target, None),
            };
            // The clear colour goes into the target as is: sRGB-encoded, like the shaders' output.
            let bg = self.theme.background.encoded();
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: resolve,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color {
                            r: f64::from(bg[0]),
                            g: f64::from(bg[1]),
                            b: f64::from(bg[2]),
                            a: 1.0,
                        }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &targets.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            let mut stats = self.draw(&mut pass, list);
            if let Some(text) = &self.text {
                stats.draw_calls += text.draw(&mut pass);
                stats.labels = u32::try_from(text.placed().len()).unwrap_or(u32::MAX);
            }
            stats.glyphs = glyphs;
            stats
        };
        queue.submit([encoder.finish()]);
        stats
    }

    fn draw(&self, pass: &mut wgpu::RenderPass<'_>, list: &DrawList) -> FrameStats {
        let mut stats = FrameStats::default();
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.set_pipeline(&self.ground_pipeline);
        pass.draw(0..6, 0..1);
        stats.draw_calls += 1;
        pass.set_pipeline(&self.mesh_pipeline);
        pass.set_vertex_buffer(0, self.vertices.slice(..));
        pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
        let stride = size_of::<Instance>() as u64;
        let mut first = 0u64;
        for kind in Kind::ALL {
            let count = list.by_kind[kind.index()].len() as u64;
            if count > 0 {
                let r = self.ranges[kind.index()];
                // Each kind's instances are bound at their offset and drawn from instance 0:
                // WebGL2 has neither base-vertex nor base-instance draws.
                let slice = self
                    .instances
                    .slice(first * stride..(first + count) * stride);
                pass.set_vertex_buffer(1, slice);
                let n = u32::try_from(count).unwrap_or(u32::MAX);
                pass.draw_indexed(r.first_index..r.first_index + r.index_count, 0, 0..n);
                stats.draw_calls += 1;
                stats.instances += n;
            }
            first += count;
        }
        stats
    }

    fn write_frame(&self, queue: &wgpu::Queue, camera: &Camera, view: &crate::camera::View) {
        // Enough floor to reach the horizon of a zoomed-out view, bounded so f32 stays exact.
        let half = (camera.distance * 6.0).clamp(6000.0, 200_000.0) as f32;
        let light = omnimod_sim::glam::Vec3::new(-0.35, -0.55, 0.76).normalize();
        let bg = self.theme.background.linear();
        let rgba = |p: crate::paint::Paint| {
            let c = p.linear();
            [c[0], c[1], c[2], 1.0]
        };
        let uniform = FrameUniform {
            view_proj: view.view_proj.to_cols_array_2d(),
            eye: [view.eye.x, view.eye.y, view.eye.z, 0.0],
            light: [light.x, light.y, light.z, 0.0],
            grid: [
                view.origin.x as f32,
                view.origin.y as f32,
                half,
                half * 0.45,
            ],
            background: [bg[0], bg[1], bg[2], 1.0],
            floor: rgba(self.theme.floor),
            minor: rgba(self.theme.grid_minor),
            major: rgba(self.theme.grid_major),
        };
        queue.write_buffer(&self.frame_buffer, 0, bytemuck::bytes_of(&uniform));
    }

    fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, list: &DrawList) {
        let total = list.len() as u64;
        if total > self.instance_capacity {
            self.instance_capacity = total.next_power_of_two();
            self.instances = instance_buffer(device, self.instance_capacity);
        }
        let mut all: Vec<Instance> = Vec::with_capacity(list.len());
        for kind in &list.by_kind {
            all.extend_from_slice(kind);
        }
        if !all.is_empty() {
            queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(&all));
        }
    }

    fn ensure_targets(&mut self, device: &wgpu::Device, size: [u32; 2]) {
        if self.targets.as_ref().is_some_and(|t| t.size == size) {
            return;
        }
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let texture = |label, format| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: self.samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let msaa = (self.samples > 1).then(|| texture("scene msaa colour", COLOR_FORMAT));
        let depth = texture("scene depth", DEPTH_FORMAT);
        self.targets = Some(Targets { size, msaa, depth });
    }
}

/// The target's size and the camera's view of it; `None` for a target with a zero
/// side, which draws nothing.
fn view_of(target: &wgpu::TextureView, camera: &Camera) -> Option<([u32; 2], crate::camera::View)> {
    let texture = target.texture();
    let size = [texture.width(), texture.height()];
    (size[0] > 0 && size[1] > 0).then(|| (size, camera.view(size[0] as f32 / size[1] as f32)))
}
