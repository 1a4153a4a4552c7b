//! The wgpu renderer of one canvas: set up once (WebGPU where the browser has it, WebGL2
//! otherwise), then `resize`, `update` with new scene data and `render` from a camera, only when
//! asked. The device, queue and surface live as long as the renderer.

use super::camera::ViewCamera;
use super::data::SceneData;
use super::mesh::{self, BoxInstance, Geometry, Segment};
use bytemuck::{Pod, Zeroable};
use std::borrow::Cow;
use std::fmt;
use std::sync::Arc;

/// Which graphics interface to ask the browser for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BackendChoice {
    /// WebGPU where the browser offers a working adapter, WebGL2 otherwise.
    Auto,
    /// WebGL2 only (headless browsers render WebGL2 but show WebGPU canvases blank).
    WebGl2,
}

/// The graphics interface a renderer ended up with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Backend {
    WebGpu,
    WebGl2,
}

/// Why a renderer could not be set up or could not draw.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RenderError {
    /// The canvas gave no drawing surface (WebGL2 and WebGPU both unavailable, or the canvas is
    /// already used by another kind of context).
    Surface(String),
    /// No graphics adapter can draw to the canvas.
    Adapter(String),
    /// The adapter refused a device.
    Device(String),
    /// The surface offers no colour format.
    NoFormat,
    /// The frame could not be acquired (the canvas is hidden or its surface was lost); try again.
    Frame(String),
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::Surface(e) => {
                write!(f, "the canvas cannot be drawn on ({e}); the 3D view needs WebGL2 or WebGPU")
            }
            RenderError::Adapter(e) => write!(f, "no graphics adapter can draw the 3D view ({e})"),
            RenderError::Device(e) => write!(f, "the graphics adapter refused a device ({e})"),
            RenderError::NoFormat => write!(f, "the canvas offers no colour format the 3D view can use"),
            RenderError::Frame(e) => write!(f, "the 3D view could not get a frame to draw ({e}); it will try again"),
        }
    }
}

impl std::error::Error for RenderError {}

/// The background above the floor, 8-bit sRGB as the canvas shows it.
pub const CLEAR_RGB8: [u8; 3] = [219, 227, 237];
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct Globals {
    clip_from_world: [[f32; 4]; 4],
    eye: [f32; 4],
    viewport: [f32; 4],
    light: [f32; 4],
    options: [f32; 4],
}

/// A buffer that grows to hold what `update` gives it.
#[derive(Debug)]
struct GrowingBuffer {
    buffer: wgpu::Buffer,
    capacity: u64,
    label: &'static str,
    usage: wgpu::BufferUsages,
}

impl GrowingBuffer {
    fn new(device: &wgpu::Device, label: &'static str, usage: wgpu::BufferUsages, capacity: u64) -> Self {
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: capacity,
            usage: usage | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        GrowingBuffer { buffer, capacity, label, usage }
    }

    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) {
        let needed = bytes.len() as u64;
        if needed > self.capacity {
            *self = GrowingBuffer::new(device, self.label, self.usage, needed.next_power_of_two());
        }
        if !bytes.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytes);
        }
    }
}

/// The share of the resolution a software adapter draws at (see
/// [`Renderer::pixels_per_css_pixel`]): 0.75 draws 56 % of the pixels.
pub const SOFTWARE_SCALE: f64 = 0.75;

/// Draws scene data into one canvas.
#[derive(Debug)]
pub struct Renderer {
    // Kept alive for as long as the renderer draws (dropping them ends rendering).
    _instance: wgpu::Instance,
    adapter: wgpu::Adapter,
    surface: wgpu::Surface<'static>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    config: wgpu::SurfaceConfiguration,
    backend: Backend,
    encode_srgb: bool,
    clear: wgpu::Color,
    depth: wgpu::TextureView,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    opaque_pipeline: wgpu::RenderPipeline,
    translucent_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    /// The cube's corners and the 36 indices of its triangles, for each box.
    cube: (Vec<[f32; 3]>, Vec<u16>),
    boxes: GrowingBuffer,
    segments: GrowingBuffer,
    counts: Counts,
    /// The boxes of the last update, in the order [`mesh::geometry`] gives, and the eye they were
    /// last sorted and uploaded for.
    instances: Vec<BoxInstance>,
    sorted_for: Option<[f32; 16]>,
    /// How many of the boxes the index buffer holds now (those in the view), and how many of
    /// those are opaque.
    drawn: (u32, u32),
    box_indices: GrowingBuffer,
}

/// A box's corner with the box's own values: boxes are drawn as one list of triangles, not as
/// instances of one cube (a software rasteriser such as SwiftShader runs an instanced draw once
/// per instance, which made 2000 boxes cost 40 ms before a pixel was drawn).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct BoxVertex {
    corner: [f32; 3],
    instance: BoxInstance,
}

#[derive(Debug, Clone, Copy, Default)]
struct Counts {
    opaque: u32,
    segments: u32,
}

impl Renderer {
    /// Sets up a renderer on the canvas: WebGPU where the browser has it, WebGL2 otherwise. The
    /// canvas's drawing buffer takes its current `width` and `height` (at least 1).
    pub async fn new(canvas: web_sys::HtmlCanvasElement) -> Result<Renderer, RenderError> {
        Renderer::with_backend(canvas, BackendChoice::Auto).await
    }

    /// [`Renderer::new`] with the choice of graphics interface. A canvas keeps the kind of
    /// context it was first given: if WebGPU is offered but then refuses a device, try again on a
    /// fresh canvas with [`BackendChoice::WebGl2`].
    pub async fn with_backend(
        canvas: web_sys::HtmlCanvasElement,
        choice: BackendChoice,
    ) -> Result<Renderer, RenderError> {
        let (width, height) = (canvas.width().max(1), canvas.height().max(1));
        let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle();
        descriptor.backends = match choice {
            BackendChoice::Auto => wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL,
            BackendChoice::WebGl2 => wgpu::Backends::GL,
        };
        // Drops WebGPU when the browser has `navigator.gpu` but no adapter behind it.
        let instance = wgpu::util::new_instance_with_webgpu_detection(descriptor).await;
        let surface = canvas_surface(&instance, canvas)?;
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::default(),
                force_fallback_adapter: false,
                compatible_surface: Some(&surface),
                apply_limit_buckets: false,
            })
            .await
            .map_err(|e| RenderError::Adapter(e.to_string()))?;
        let backend =
            if adapter.get_info().backend == wgpu::Backend::BrowserWebGpu { Backend::WebGpu } else { Backend::WebGl2 };
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("reconcile renderer"),
                required_features: wgpu::Features::empty(),
                required_limits: wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
                experimental_features: wgpu::ExperimentalFeatures::disabled(),
                memory_hints: wgpu::MemoryHints::MemoryUsage,
                trace: wgpu::Trace::Off,
            })
            .await
            .map_err(|e| RenderError::Device(e.to_string()))?;
        // A mistake in a draw call is reported on the console instead of ending the page.
        device.on_uncaptured_error(Arc::new(|error: wgpu::Error| {
            web_sys::console::error_1(&format!("3D view: {error}").into());
        }));

        let capabilities = surface.get_capabilities(&adapter);
        let mut config = surface.get_default_config(&adapter, width, height).ok_or(RenderError::NoFormat)?;
        // An sRGB target encodes the shader's linear output itself; prefer one.
        if let Some(srgb) = capabilities.formats.iter().find(|f| f.is_srgb()) {
            config.format = *srgb;
        }
        if capabilities.alpha_modes.contains(&wgpu::CompositeAlphaMode::Opaque) {
            config.alpha_mode = wgpu::CompositeAlphaMode::Opaque;
        }
        surface.configure(&device, &config);
        let encode_srgb = !config.format.is_srgb();
        let clear = clear_colour(config.format.is_srgb());

        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("reconcile shader"),
            source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(include_str!("shader.wgsl"))),
        });
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("globals"),
            size: size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("globals"),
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
            label: Some("globals"),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: globals.as_entire_binding() }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("reconcile"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipelines = Pipelines { device: &device, layout: &pipeline_layout, shader: &shader, format: config.format };
        let opaque_pipeline = pipelines.boxes("opaque boxes", false);
        let translucent_pipeline = pipelines.boxes("translucent boxes", true);
        let line_pipeline = pipelines.lines();

        let vertex = wgpu::BufferUsages::VERTEX;
        let boxes = GrowingBuffer::new(&device, "box vertices", vertex, 64 * 8 * size_of::<BoxVertex>() as u64);
        let box_indices = GrowingBuffer::new(&device, "box indices", wgpu::BufferUsages::INDEX, 64 * 36 * 4);
        let segments = GrowingBuffer::new(&device, "segment vertices", vertex, 1024 * 6 * size_of::<Segment>() as u64);
        let depth = depth_view(&device, width, height);
        Ok(Renderer {
            _instance: instance,
            adapter,
            surface,
            device,
            queue,
            config,
            backend,
            encode_srgb,
            clear,
            depth,
            globals,
            bind_group,
            opaque_pipeline,
            translucent_pipeline,
            line_pipeline,
            cube: mesh::cube(),
            box_indices,
            boxes,
            segments,
            counts: Counts::default(),
            instances: Vec::new(),
            sorted_for: None,
            drawn: (0, 0),
        })
    }

    /// The graphics interface in use.
    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// The graphics adapter as the browser names it (e.g. "ANGLE (Google, Vulkan 1.3.0
    /// (SwiftShader Device ...))"), and its kind.
    pub fn adapter_name(&self) -> String {
        let info = self.adapter.get_info();
        format!("{} ({:?}, {})", info.name, info.device_type, info.driver)
    }

    /// Whether the adapter draws on the CPU (SwiftShader, llvmpipe): a device without a usable GPU.
    pub fn software(&self) -> bool {
        let info = self.adapter.get_info();
        let named = format!("{} {} {}", info.name, info.driver, info.driver_info).to_lowercase();
        info.device_type == wgpu::DeviceType::Cpu
            || ["swiftshader", "llvmpipe", "softpipe", "software"].iter().any(|s| named.contains(s))
    }

    /// How many drawing-buffer pixels a view gives each CSS pixel, for a device pixel ratio: the
    /// ratio itself on a GPU; on a software adapter at most 1, times [`SOFTWARE_SCALE`], so a
    /// device without a GPU keeps a usable frame rate (the browser scales the picture up).
    pub fn pixels_per_css_pixel(&self, device_pixel_ratio: f64) -> f64 {
        if self.software() { device_pixel_ratio.min(1.0) * SOFTWARE_SCALE } else { device_pixel_ratio }
    }

    /// The drawing buffer's size, pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.config.width, self.config.height)
    }

    /// Sizes the drawing buffer (device pixels: the canvas's CSS size times the device pixel
    /// ratio). Nothing is drawn until the next [`Renderer::render`].
    pub fn resize(&mut self, width: u32, height: u32) {
        let limit = self.device.limits().max_texture_dimension_2d;
        let (width, height) = (width.clamp(1, limit), height.clamp(1, limit));
        if (width, height) == (self.config.width, self.config.height) {
            return;
        }
        self.config.width = width;
        self.config.height = height;
        self.surface.configure(&self.device, &self.config);
        self.depth = depth_view(&self.device, width, height);
    }

    /// Takes new scene data; it is drawn by the next [`Renderer::render`].
    pub fn update(&mut self, scene: &SceneData) {
        let Geometry { boxes, opaque, segments } = mesh::geometry(scene);
        // Each segment's quad as six vertices of its own (the line shader tells them apart by
        // their index).
        let segment_vertices: Vec<Segment> = segments.iter().flat_map(|s| [*s; 6]).collect();
        self.segments.write(&self.device, &self.queue, bytemuck::cast_slice(&segment_vertices));
        let vertices: Vec<BoxVertex> = boxes
            .iter()
            .flat_map(|instance| self.cube.0.iter().map(|&corner| BoxVertex { corner, instance: *instance }))
            .collect();
        self.boxes.write(&self.device, &self.queue, bytemuck::cast_slice(&vertices));
        let count = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
        self.counts = Counts { opaque: count(opaque), segments: count(segments.len()) };
        // The order they are drawn in is set by the next render, for its eye.
        self.instances = boxes;
        self.sorted_for = None;
    }

    /// Orders the triangles of the boxes in view for a camera (its eye and `clip_from_world`),
    /// unless they already are: a box wholly outside the view is left out, the opaque boxes are
    /// drawn nearest first (the depth test then rejects what they hide before it is shaded), the
    /// floor after them, the translucent ones farthest first (so they blend over what is behind).
    fn sort_for(&mut self, eye: [f32; 3], clip_from_world: &nalgebra::Matrix4<f32>) {
        let key: [f32; 16] = clip_from_world.as_slice().try_into().unwrap_or([0.0; 16]);
        if self.sorted_for == Some(key) {
            return;
        }
        let opaque = usize::try_from(self.counts.opaque).unwrap_or(usize::MAX).min(self.instances.len());
        let distance = |i: &usize| (0..3).map(|k| (self.instances[*i].centre[k] - eye[k]).powi(2)).sum::<f32>();
        let in_view = |i: &usize| in_view(clip_from_world, &self.instances[*i]);
        // The floor is the last of the opaque boxes and stays there.
        let mut near = (0..opaque.saturating_sub(1)).filter(in_view).collect::<Vec<_>>();
        near.sort_by(|a, b| distance(a).total_cmp(&distance(b)));
        let mut far = (opaque..self.instances.len()).filter(in_view).collect::<Vec<_>>();
        far.sort_by(|a, b| distance(b).total_cmp(&distance(a)));
        let floor = opaque.checked_sub(1);
        let count = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
        self.drawn = (
            count(near.len() + far.len() + usize::from(floor.is_some())),
            count(near.len() + usize::from(floor.is_some())),
        );
        let corners = u32::try_from(self.cube.0.len()).unwrap_or(8);
        let indices: Vec<u32> = near
            .into_iter()
            .chain(floor)
            .chain(far)
            .flat_map(|b| {
                let first = u32::try_from(b).unwrap_or(u32::MAX / 8) * corners;
                self.cube.1.iter().map(move |&k| first + u32::from(k))
            })
            .collect();
        self.box_indices.write(&self.device, &self.queue, bytemuck::cast_slice(&indices));
        self.sorted_for = Some(key);
    }

    /// Draws one frame of the last scene data from the camera.
    pub fn render(&mut self, camera: &dyn ViewCamera) -> Result<(), RenderError> {
        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(frame) | wgpu::CurrentSurfaceTexture::Suboptimal(frame) => frame,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                // Configured again for the next call; this frame is skipped.
                self.surface.configure(&self.device, &self.config);
                return Err(RenderError::Frame("the surface was out of date".into()));
            }
            wgpu::CurrentSurfaceTexture::Timeout => return Err(RenderError::Frame("timed out".into())),
            wgpu::CurrentSurfaceTexture::Occluded => return Err(RenderError::Frame("the canvas is hidden".into())),
            wgpu::CurrentSurfaceTexture::Validation => return Err(RenderError::Frame("invalid surface".into())),
        };
        let (width, height) = (self.config.width as f32, self.config.height as f32);
        let clip_from_world = camera.clip_from_world(f64::from(width) / f64::from(height)).cast::<f32>();
        let eye = camera.eye().cast::<f32>();
        self.sort_for([eye.x, eye.y, eye.z], &clip_from_world);
        let light = nalgebra::Vector3::new(-0.5_f32, -0.2, 0.84).normalize();
        let globals = Globals {
            clip_from_world: clip_from_world.into(),
            eye: [eye.x, eye.y, eye.z, 1.0],
            viewport: [width, height, 1.0 / width, 1.0 / height],
            light: [light.x, light.y, light.z, 0.0],
            options: [if self.encode_srgb { 1.0 } else { 0.0 }, 0.0, 0.0, 0.0],
        };
        self.queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&globals));

        let view = frame.texture.create_view(&wgpu::TextureViewDescriptor::default());
        let mut encoder = self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: wgpu::LoadOp::Clear(self.clear), store: wgpu::StoreOp::Store },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.depth,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.bind_group, &[]);
            let Counts { segments, .. } = self.counts;
            let (boxes, opaque) = self.drawn;
            if boxes > 0 {
                pass.set_vertex_buffer(0, self.boxes.buffer.slice(..));
                pass.set_index_buffer(self.box_indices.buffer.slice(..), wgpu::IndexFormat::Uint32);
                let per_box = u32::try_from(self.cube.1.len()).unwrap_or(36);
                pass.set_pipeline(&self.opaque_pipeline);
                pass.draw_indexed(0..opaque * per_box, 0, 0..1);
                if boxes > opaque {
                    pass.set_pipeline(&self.translucent_pipeline);
                    pass.draw_indexed(opaque * per_box..boxes * per_box, 0, 0..1);
                }
            }
            if segments > 0 {
                pass.set_pipeline(&self.line_pipeline);
                pass.set_vertex_buffer(0, self.segments.buffer.slice(..));
                pass.draw(0..segments * 6, 0..1);
            }
        }
        self.queue.submit(Some(encoder.finish()));
        self.queue.present(frame);
        Ok(())
    }
}

/// Whether any part of a box may be in the view of `clip_from_world`: false only when all its
/// corners lie beyond one same plane of the view's frustum (wgpu's clip space: x and y within
/// ±w, z within 0..w).
fn in_view(clip_from_world: &nalgebra::Matrix4<f32>, b: &BoxInstance) -> bool {
    let corners = (0..8).map(|i: u8| {
        let corner = nalgebra::Vector4::new(
            b.centre[0] + if i & 1 == 0 { -0.5 } else { 0.5 } * b.size[0],
            b.centre[1] + if i & 2 == 0 { -0.5 } else { 0.5 } * b.size[1],
            b.centre[2] + if i & 4 == 0 { -0.5 } else { 0.5 } * b.size[2],
            1.0,
        );
        clip_from_world * corner
    });
    let mut outside = [true; 6];
    for c in corners {
        let beyond = [c.x < -c.w, c.x > c.w, c.y < -c.w, c.y > c.w, c.z < 0.0, c.z > c.w];
        for (all, now) in outside.iter_mut().zip(beyond) {
            *all &= now;
        }
    }
    !outside.iter().any(|&all| all)
}

/// [`CLEAR_RGB8`] as the target takes it: linear light for an sRGB target (which encodes it),
/// the sRGB values themselves otherwise.
fn clear_colour(srgb_target: bool) -> wgpu::Color {
    let channel = |c: u8| {
        let v = f64::from(c) / 255.0;
        if !srgb_target {
            v
        } else if v <= 0.04045 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    let [r, g, b] = CLEAR_RGB8;
    wgpu::Color { r: channel(r), g: channel(g), b: channel(b), a: 1.0 }
}

fn depth_view(device: &wgpu::Device, width: u32, height: u32) -> wgpu::TextureView {
    device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some("depth"),
            size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: DEPTH_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        })
        .create_view(&wgpu::TextureViewDescriptor::default())
}

/// What every pipeline shares.
struct Pipelines<'a> {
    device: &'a wgpu::Device,
    layout: &'a wgpu::PipelineLayout,
    shader: &'a wgpu::ShaderModule,
    format: wgpu::TextureFormat,
}

/// Blends colour by its alpha and leaves the target's alpha as cleared (opaque).
const BLEND: wgpu::BlendState = wgpu::BlendState {
    color: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::SrcAlpha,
        dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
        operation: wgpu::BlendOperation::Add,
    },
    alpha: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::Zero,
        dst_factor: wgpu::BlendFactor::One,
        operation: wgpu::BlendOperation::Add,
    },
};

impl Pipelines<'_> {
    fn pipeline(
        &self,
        label: &str,
        entry: (&str, &str),
        buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
        cull_mode: Option<wgpu::Face>,
        blend: Option<wgpu::BlendState>,
        depth_write: bool,
    ) -> wgpu::RenderPipeline {
        self.device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(label),
            layout: Some(self.layout),
            vertex: wgpu::VertexState {
                module: self.shader,
                entry_point: Some(entry.0),
                compilation_options: Default::default(),
                buffers,
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                front_face: wgpu::FrontFace::Ccw,
                cull_mode,
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(depth_write),
                depth_compare: Some(wgpu::CompareFunction::LessEqual),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            }),
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: self.shader,
                entry_point: Some(entry.1),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: self.format,
                    blend,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        })
    }

    /// Box faces with their outlines: opaque ones write depth; translucent ones (ghosts) blend and
    /// do not.
    fn boxes(&self, label: &str, translucent: bool) -> wgpu::RenderPipeline {
        // The corner, then the box's values; the shading and the outline's width and dash are read
        // as one vector with the padding.
        const VERTEX: [wgpu::VertexAttribute; 6] = wgpu::vertex_attr_array![
            0 => Float32x3, 2 => Float32x3, 3 => Float32x3, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4
        ];
        let buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: size_of::<BoxVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &VERTEX,
        })];
        // Translucent boxes show their back faces too, so their hidden edges show through.
        let (cull, blend) = if translucent { (None, Some(BLEND)) } else { (Some(wgpu::Face::Back), None) };
        self.pipeline(label, ("box_vertex", "box_fragment"), &buffers, cull, blend, !translucent)
    }

    /// Lines: screen-space quads, blended for their soft edges, depth-tested but not written.
    fn lines(&self) -> wgpu::RenderPipeline {
        const SEGMENT: [wgpu::VertexAttribute; 5] = wgpu::vertex_attr_array![
            0 => Float32x3, 1 => Float32, 2 => Float32x3, 3 => Float32, 4 => Float32x4
        ];
        let buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: size_of::<Segment>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &SEGMENT,
        })];
        self.pipeline("lines", ("line_vertex", "line_fragment"), &buffers, None, Some(BLEND), false)
    }
}

/// The drawing surface of a canvas. Only a browser has canvases: the crate also builds natively
/// (for `cargo clippy --workspace` and tools), where this says so instead.
#[cfg(target_arch = "wasm32")]
fn canvas_surface(
    instance: &wgpu::Instance,
    canvas: web_sys::HtmlCanvasElement,
) -> Result<wgpu::Surface<'static>, RenderError> {
    instance.create_surface(wgpu::SurfaceTarget::Canvas(canvas)).map_err(|e| RenderError::Surface(e.to_string()))
}

#[cfg(not(target_arch = "wasm32"))]
fn canvas_surface(
    _instance: &wgpu::Instance,
    _canvas: web_sys::HtmlCanvasElement,
) -> Result<wgpu::Surface<'static>, RenderError> {
    Err(RenderError::Surface("a canvas surface exists only in a browser (wasm32)".into()))
}
