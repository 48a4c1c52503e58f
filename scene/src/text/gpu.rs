//! The labels on the GPU: the glyph atlas as a texture, one instance per glyph,
//! one draw call for all of them, blended over the scene after the meshes.

use bytemuck::{Pod, Zeroable};

use super::atlas::{Atlas, Full, START_SIDE};
use super::font::Font;
use super::layout::{self, Laid, Screen};
use super::{Label, PlacedLabel};
use crate::pipelines::COLOR_FORMAT;
use crate::theme::SceneTheme;

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GlyphInstance {
    pub rect: [f32; 4],
    pub uv: [f32; 4],
    pub fill: [f32; 4],
    pub halo: [f32; 4],
}

#[derive(Debug)]
struct AtlasTexture {
    side: u32,
    texture: wgpu::Texture,
    bind_group: wgpu::BindGroup,
}

#[derive(Debug)]
pub struct TextRenderer {
    font: Font,
    atlas: Atlas,
    max_side: u32,
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    texture: Option<AtlasTexture>,
    instances: wgpu::Buffer,
    capacity: u64,
    glyphs: u32,
    placed: Vec<PlacedLabel>,
}

impl TextRenderer {
    pub fn new(
        device: &wgpu::Device,
        font: Font,
        samples: u32,
        depth: wgpu::DepthStencilState,
    ) -> Self {
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("scene text"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("scene text"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..wgpu::SamplerDescriptor::default()
        });
        let pipeline = pipeline(device, &layout, samples, depth);
        let capacity = 256;
        // WebGL2 guarantees 2048 texels a side; more is never needed for labels.
        let max_side = device.limits().max_texture_dimension_2d.min(2048);
        Self {
            font,
            atlas: Atlas::new(START_SIDE.min(max_side)),
            max_side,
            pipeline,
            layout,
            sampler,
            texture: None,
            instances: instance_buffer(device, capacity),
            capacity,
            glyphs: 0,
            placed: Vec::new(),
        }
    }

    /// The labels of the last frame, as laid out.
    pub fn placed(&self) -> &[PlacedLabel] {
        &self.placed
    }

    /// Lays out `labels` and uploads what drawing them needs; returns the glyph count.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        labels: &[Label],
        screen: &Screen,
        theme: &SceneTheme,
    ) -> u32 {
        let mut laid = layout::lay_out(&self.font, labels, screen);
        let bytes = |c: [f32; 3]| c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8);
        for l in &mut laid {
            let label = &labels[l.label_index];
            l.placed.color = bytes(theme.text(label.paint).encoded());
            l.placed.halo = bytes(label.halo.unwrap_or(theme.halo).encoded());
        }
        let glyphs = match self.glyphs(&laid, labels, screen, theme) {
            Ok(g) => g,
            Err(Full) => {
                // Start again, bigger if the device allows, with only this frame's glyphs.
                self.atlas = Atlas::new((self.atlas.side() * 2).min(self.max_side));
                self.glyphs(&laid, labels, screen, theme)
                    .unwrap_or_else(|Full| {
                        log::warn!(
                            "the scene's labels do not fit a {0} x {0} atlas",
                            self.max_side
                        );
                        Vec::new()
                    })
            }
        };
        self.placed = laid.into_iter().map(|l| l.placed).collect();
        self.upload_atlas(device, queue);
        let count = glyphs.len() as u64;
        if count > self.capacity {
            self.capacity = count.next_power_of_two();
            self.instances = instance_buffer(device, self.capacity);
        }
        if count > 0 {
            queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(&glyphs));
        }
        self.glyphs = u32::try_from(count).unwrap_or(u32::MAX);
        self.glyphs
    }

    fn glyphs(
        &mut self,
        laid: &[Laid],
        labels: &[Label],
        screen: &Screen,
        theme: &SceneTheme,
    ) -> Result<Vec<GlyphInstance>, Full> {
        let (w, h) = (screen.size[0] as f32, screen.size[1] as f32);
        // Pixels (y down) to clip space (y up).
        let clip = |r: [f32; 4]| {
            [
                r[0] / w * 2.0 - 1.0,
                1.0 - r[1] / h * 2.0,
                r[2] / w * 2.0 - 1.0,
                1.0 - r[3] / h * 2.0,
            ]
        };
        let side = self.atlas.side() as f32;
        let opacity = theme.halo_opacity.clamp(0.0, 1.0);
        let mut out = Vec::new();
        for l in laid {
            let label = &labels[l.label_index];
            let fill = theme.text(label.paint).encoded();
            let fill = [fill[0], fill[1], fill[2], 1.0];
            let halo = label.halo.unwrap_or(theme.halo).encoded();
            let halo = [halo[0], halo[1], halo[2], opacity];
            if theme.boxed {
                let [u, v] = self.atlas.solid_uv();
                out.push(GlyphInstance {
                    rect: clip(l.placed.rect),
                    uv: [u, v, u, v],
                    fill,
                    halo,
                });
            }
            for g in &l.line.glyphs {
                let Some(e) = self.atlas.glyph(&self.font, g.id, l.px)? else {
                    continue;
                };
                let x0 = (l.pen[0] + g.x).round() + e.left as f32;
                let y0 = l.pen[1] + e.top as f32;
                let (x1, y1) = (x0 + e.width as f32, y0 + e.height as f32);
                out.push(GlyphInstance {
                    rect: clip([x0, y0, x1, y1]),
                    uv: [
                        e.x as f32 / side,
                        e.y as f32 / side,
                        (e.x + e.width) as f32 / side,
                        (e.y + e.height) as f32 / side,
                    ],
                    fill,
                    halo,
                });
            }
        }
        Ok(out)
    }

    fn upload_atlas(&mut self, device: &wgpu::Device, queue: &wgpu::Queue) {
        let side = self.atlas.side();
        if self.texture.as_ref().is_none_or(|t| t.side != side) {
            self.texture = Some(self.atlas_texture(device, side));
            self.atlas.dirty = true;
        }
        let Some(texture) = &self.texture else { return };
        if !self.atlas.dirty {
            return;
        }
        queue.write_texture(
            texture.texture.as_image_copy(),
            self.atlas.pixels(),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(side * 4),
                rows_per_image: Some(side),
            },
            texture.texture.size(),
        );
        self.atlas.dirty = false;
    }

    fn atlas_texture(&self, device: &wgpu::Device, side: u32) -> AtlasTexture {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("scene glyph atlas"),
            size: wgpu::Extent3d {
                width: side,
                height: side,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8Unorm,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("scene glyph atlas"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        AtlasTexture {
            side,
            texture,
            bind_group,
        }
    }

    /// Draws the prepared glyphs; returns the number of draw calls (0 or 1).
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) -> u32 {
        let Some(texture) = &self.texture else {
            return 0;
        };
        if self.glyphs == 0 {
            return 0;
        }
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &texture.bind_group, &[]);
        let bytes = u64::from(self.glyphs) * size_of::<GlyphInstance>() as u64;
        pass.set_vertex_buffer(0, self.instances.slice(..bytes));
        pass.draw(0..6, 0..self.glyphs);
        1
    }
}

fn instance_buffer(device: &wgpu::Device, capacity: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("scene glyphs"),
        size: capacity * size_of::<GlyphInstance>() as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

fn pipeline(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    samples: u32,
    depth: wgpu::DepthStencilState,
) -> wgpu::RenderPipeline {
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("text.wgsl"),
        source: wgpu::ShaderSource::Wgsl(omnimod_shaders::TEXT.into()),
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("scene text"),
        bind_group_layouts: &[Some(layout)],
        immediate_size: 0,
    });
    let attributes =
        wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Float32x4, 3 => Float32x4];
    let buffers = [Some(wgpu::VertexBufferLayout {
        array_stride: size_of::<GlyphInstance>() as u64,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes: &attributes,
    })];
    let targets = [Some(wgpu::ColorTargetState {
        format: COLOR_FORMAT,
        blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
        write_mask: wgpu::ColorWrites::ALL,
    })];
    // Labels lie over everything: no depth test, no depth written.
    let depth = wgpu::DepthStencilState {
        depth_write_enabled: Some(false),
        depth_compare: Some(wgpu::CompareFunction::Always),
        ..depth
    };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("text.wgsl"),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &buffers,
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: Some(depth),
        multisample: wgpu::MultisampleState {
            count: samples,
            ..wgpu::MultisampleState::default()
        },
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &targets,
        }),
        multiview_mask: None,
        cache: None,
    })
}
