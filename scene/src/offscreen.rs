//! Rendering without a window: a headless device, an off-screen target, and the
//! pixels read back. Screenshots, image tests and the benchmark use it.

use crate::camera::Camera;
use crate::gpu::{COLOR_FORMAT, FrameStats, SceneRenderer};
use crate::snapshot::SceneSnapshot;

#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    #[error(
        "no graphics adapter found (on Linux, install Mesa's Vulkan drivers: apt install mesa-vulkan-drivers): {0}"
    )]
    NoAdapter(String),
    #[error("the graphics device could not be opened: {0}")]
    NoDevice(String),
    #[error(
        "an image of {width} x {height} pixels is not possible here: each side must be 1 to {max} pixels"
    )]
    Size { width: u32, height: u32, max: u32 },
    #[error("the GPU reported an error while rendering: {0}")]
    Render(String),
    #[error("the rendered image could not be read back: {0}")]
    Readback(String),
}

/// A device for off-screen work, with WebGL2's limits so what passes here runs in a browser.
#[derive(Debug)]
pub struct Headless {
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
}

impl Headless {
    /// The first adapter the system offers (lavapipe on a machine without a GPU).
    /// `WGPU_BACKEND` chooses the backends; otherwise Vulkan, Metal or DX12 come first
    /// and OpenGL is the fallback (probing it first prints display-server noise).
    pub fn new() -> Result<Self, GpuError> {
        let adapter = match wgpu::Backends::from_env() {
            Some(backends) => request_adapter(backends),
            None => request_adapter(wgpu::Backends::PRIMARY)
                .or_else(|_| request_adapter(wgpu::Backends::all())),
        }?;
        // WebGL2's limits, with the adapter's own texture size so large screenshots work.
        let limits = wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits());
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("omnimod headless"),
            required_limits: limits,
            ..wgpu::DeviceDescriptor::default()
        }))
        .map_err(|e| GpuError::NoDevice(e.to_string()))?;
        // wgpu's default is to panic on an error outside an error scope; log it instead:
        // every render here runs in a scope and reports its errors as values.
        device.on_uncaptured_error(std::sync::Arc::new(|e| log::error!("wgpu: {e}")));
        Ok(Self {
            adapter,
            device,
            queue,
        })
    }

    pub fn adapter_name(&self) -> String {
        let info = self.adapter.get_info();
        format!("{} ({:?})", info.name, info.backend)
    }

    pub fn max_side(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }
}

fn request_adapter(backends: wgpu::Backends) -> Result<wgpu::Adapter, GpuError> {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    desc.backends = backends;
    let instance = wgpu::Instance::new(desc);
    pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::from_env().unwrap_or_default(),
        force_fallback_adapter: false,
        compatible_surface: None,
        apply_limit_buckets: false,
    }))
    .map_err(|e| GpuError::NoAdapter(e.to_string()))
}

/// An off-screen colour texture the scene renders into and the pixels come back from.
#[derive(Debug)]
pub struct OffscreenTarget {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    width: u32,
    height: u32,
}

impl OffscreenTarget {
    pub fn new(gpu: &Headless, width: u32, height: u32) -> Result<Self, GpuError> {
        let max = gpu.max_side();
        if width == 0 || height == 0 || width > max || height > max {
            return Err(GpuError::Size { width, height, max });
        }
        let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("offscreen scene"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: COLOR_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        Ok(Self {
            texture,
            view,
            width,
            height,
        })
    }

    pub fn view(&self) -> &wgpu::TextureView {
        &self.view
    }

    /// The pixels, sRGB-encoded RGBA rows from the top.
    pub fn read(&self, gpu: &Headless) -> Result<image::RgbaImage, GpuError> {
        let row = self.width * 4;
        let padded =
            row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("offscreen readback"),
            size: u64::from(padded) * u64::from(self.height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("offscreen readback"),
            });
        encoder.copy_texture_to_buffer(
            self.texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: Some(self.height),
                },
            },
            self.texture.size(),
        );
        gpu.queue.submit([encoder.finish()]);
        let slice = buffer.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |result| {
            // The receiver only goes away if this function has already returned.
            tx.send(result).ok();
        });
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| GpuError::Readback(e.to_string()))?;
        rx.recv()
            .map_err(|e| GpuError::Readback(e.to_string()))?
            .map_err(|e| GpuError::Readback(e.to_string()))?;
        let mut pixels = Vec::with_capacity((row * self.height) as usize);
        {
            let data = slice
                .get_mapped_range()
                .map_err(|e| GpuError::Readback(e.to_string()))?;
            for r in 0..self.height {
                let start = (r * padded) as usize;
                pixels.extend_from_slice(&data[start..start + row as usize]);
            }
        }
        buffer.unmap();
        image::RgbaImage::from_raw(self.width, self.height, pixels)
            .ok_or_else(|| GpuError::Readback("the pixel buffer has the wrong size".to_owned()))
    }
}

/// Renders `snapshot` once into a new `width` x `height` image.
pub fn render_image(
    gpu: &Headless,
    renderer: &mut SceneRenderer,
    camera: &Camera,
    snapshot: &SceneSnapshot,
    width: u32,
    height: u32,
) -> Result<(image::RgbaImage, FrameStats), GpuError> {
    let scope = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
    let out = OffscreenTarget::new(gpu, width, height).and_then(|target| {
        let stats = renderer.render(&gpu.device, &gpu.queue, target.view(), camera, snapshot);
        Ok((target.read(gpu)?, stats))
    });
    if let Some(err) = pollster::block_on(scope.pop()) {
        return Err(GpuError::Render(err.to_string()));
    }
    out
}
