//! Optional live window (cargo feature `window`): shows the frames of a [`WindowApp`] until it returns
//! `None` or the window is closed, and turns winit's input into the app's plain events. Each frame is
//! drawn by the offscreen [`Renderer`], the app draws its HUD on the image, and the image is copied into
//! the window's surface, so what the window shows is exactly what a screenshot saves. A window resized
//! smaller shows the image's top-left part (down to 1×1); larger, the rest stays black.

use std::sync::Arc;

use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{Key as WKey, NamedKey};
use winit::window::{Window, WindowId};

use super::{Frame, Image, RenderError, Renderer};
use crate::window::controls::{Button, InputEvent, Key, Modifiers};

/// What the window shows and whom it tells about input.
pub trait WindowApp {
    /// A user input event.
    fn input(&mut self, event: InputEvent);
    /// The next frame; `None` closes the window.
    fn next_frame(&mut self) -> Option<Frame>;
    /// The frame as rendered: draw on it (HUD), keep it.
    fn drawn(&mut self, image: &mut Image);
    /// A window size the app asks for, px.
    fn take_resize(&mut self) -> Option<(u32, u32)>;
}

/// The window's surface and the device that presents to it.
struct Display {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    config: wgpu::SurfaceConfiguration,
    /// The surface is BGRA: swap red and blue when copying.
    bgra: bool,
    /// Re-used copy of the image in the surface's channel order.
    scratch: Vec<u8>,
}

struct App<'a, A> {
    renderer: Renderer,
    app: &'a mut A,
    image: Image,
    title: String,
    display: Option<Display>,
    error: Option<RenderError>,
}

fn device_error(message: impl ToString) -> RenderError {
    RenderError::Device {
        adapter: "window surface".into(),
        message: message.to_string(),
    }
}

/// The error for a machine with no display to open a window on.
fn no_display(detail: impl std::fmt::Display) -> RenderError {
    RenderError::Device {
        adapter: "window".into(),
        message: format!(
            "no display to open the window on ({detail}): set DISPLAY (or WAYLAND_DISPLAY), or run under \
             Xvfb: `apt-get install xvfb`, then `xvfb-run -a -s \"-screen 0 1280x1024x24\" coresim run ... \
             --window`"
        ),
    }
}

/// Shows `app`'s frames in a `width` × `height` window titled `title` until it returns `None` or the user
/// closes the window. winit allows one event loop per process, so call this once.
pub fn show(
    width: u32,
    height: u32,
    title: &str,
    app: &mut impl WindowApp,
) -> Result<(), RenderError> {
    #[cfg(target_os = "linux")]
    if std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none() {
        return Err(no_display("neither DISPLAY nor WAYLAND_DISPLAY is set"));
    }
    let renderer = Renderer::new(width, height)?;
    let mut builder = EventLoop::builder();
    // On Linux the window may run on any thread (e.g. from a test or beside the physics thread); other
    // platforms need the main thread.
    #[cfg(target_os = "linux")]
    winit::platform::x11::EventLoopBuilderExtX11::with_any_thread(&mut builder, true);
    #[cfg(target_os = "linux")]
    winit::platform::wayland::EventLoopBuilderExtWayland::with_any_thread(&mut builder, true);
    let event_loop = builder.build().map_err(no_display)?;
    event_loop.set_control_flow(ControlFlow::Poll);
    let mut app = App {
        renderer,
        app,
        image: Image::filled(width, height, [0; 4]),
        title: title.into(),
        display: None,
        error: None,
    };
    event_loop.run_app(&mut app).map_err(device_error)?;
    app.error.map_or(Ok(()), Err)
}

impl Display {
    fn new(
        event_loop: &ActiveEventLoop,
        title: &str,
        width: u32,
        height: u32,
    ) -> Result<Self, RenderError> {
        let attrs = Window::default_attributes()
            .with_title(title)
            .with_inner_size(PhysicalSize::new(width, height))
            .with_resizable(true);
        let window = Arc::new(event_loop.create_window(attrs).map_err(device_error)?);
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let surface = instance
            .create_surface(window.clone())
            .map_err(device_error)?;
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: Some(&surface),
            apply_limit_buckets: false,
        }))
        .map_err(|_| RenderError::NoAdapter {
            backends: "any (window surface)".into(),
        })?;
        let (device, queue) =
            pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
                .map_err(device_error)?;
        let caps = surface.get_capabilities(&adapter);
        if !caps.usages.contains(wgpu::TextureUsages::COPY_DST) {
            return Err(device_error(
                "the window surface cannot be written by copy (no COPY_DST)",
            ));
        }
        use wgpu::TextureFormat as F;
        let format = [
            F::Rgba8UnormSrgb,
            F::Bgra8UnormSrgb,
            F::Rgba8Unorm,
            F::Bgra8Unorm,
        ]
        .into_iter()
        .find(|f| caps.formats.contains(f))
        .ok_or_else(|| {
            device_error(format!(
                "no 8-bit RGBA/BGRA surface format in {:?}",
                caps.formats
            ))
        })?;
        let size = window.inner_size();
        let mut config = surface
            .get_default_config(&adapter, size.width.max(1), size.height.max(1))
            .ok_or_else(|| device_error("surface not supported by the adapter"))?;
        config.format = format;
        config.usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_DST;
        surface.configure(&device, &config);
        let bgra = matches!(format, F::Bgra8UnormSrgb | F::Bgra8Unorm);
        Ok(Self {
            window,
            surface,
            device,
            queue,
            config,
            bgra,
            scratch: Vec::new(),
        })
    }

    /// Copies `image` (its top-left part, if the window is smaller) to the surface and presents it.
    fn present(&mut self, image: &Image) {
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => return,
            _ => {
                self.surface.configure(&self.device, &self.config);
                return;
            }
        };
        let data = if self.bgra {
            self.scratch.clear();
            self.scratch.extend(
                image
                    .rgba
                    .chunks_exact(4)
                    .flat_map(|p| [p[2], p[1], p[0], p[3]]),
            );
            &self.scratch
        } else {
            &image.rgba
        };
        self.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            data,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(image.width * 4),
                rows_per_image: None,
            },
            wgpu::Extent3d {
                width: image.width.min(self.config.width),
                height: image.height.min(self.config.height),
                depth_or_array_layers: 1,
            },
        );
        self.queue.submit([]);
        self.queue.present(texture);
    }
}

impl<A: WindowApp> App<'_, A> {
    fn fail(&mut self, event_loop: &ActiveEventLoop, error: RenderError) {
        self.error = Some(error);
        event_loop.exit();
    }

    fn redraw(&mut self, event_loop: &ActiveEventLoop) {
        let Some(frame) = self.app.next_frame() else {
            event_loop.exit();
            return;
        };
        if let Err(e) = self.renderer.render_into(&frame, &mut self.image) {
            return self.fail(event_loop, e);
        }
        self.app.drawn(&mut self.image);
        if let Some(display) = &mut self.display {
            display.present(&self.image);
            if let Some((w, h)) = self.app.take_resize() {
                let _ = display.window.request_inner_size(PhysicalSize::new(w, h));
            }
        }
    }
}

/// The app's event for a winit window event, if it has one.
fn input_event(event: &WindowEvent) -> Option<InputEvent> {
    let button = |b: &MouseButton| match b {
        MouseButton::Left => Some(Button::Left),
        MouseButton::Right => Some(Button::Right),
        MouseButton::Middle => Some(Button::Middle),
        _ => None,
    };
    Some(match event {
        WindowEvent::CursorMoved { position, .. } => InputEvent::PointerMoved {
            x: position.x,
            y: position.y,
        },
        WindowEvent::MouseInput {
            state, button: b, ..
        } => match state {
            ElementState::Pressed => InputEvent::Pressed(button(b)?),
            ElementState::Released => InputEvent::Released(button(b)?),
        },
        WindowEvent::MouseWheel { delta, .. } => InputEvent::Wheel(match delta {
            MouseScrollDelta::LineDelta(_, y) => f64::from(*y),
            MouseScrollDelta::PixelDelta(p) => p.y / 40.0,
        }),
        WindowEvent::ModifiersChanged(m) => InputEvent::Modifiers(Modifiers {
            shift: m.state().shift_key(),
            ctrl: m.state().control_key(),
        }),
        WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed => {
            InputEvent::Key(match &event.logical_key {
                WKey::Named(NamedKey::Space) => Key::Space,
                WKey::Named(NamedKey::ArrowRight) => Key::Right,
                WKey::Named(NamedKey::Escape) => Key::Escape,
                WKey::Named(NamedKey::F1) => Key::F1,
                WKey::Named(NamedKey::F12) => Key::F12,
                WKey::Character(c) => Key::Char(c.chars().next()?.to_ascii_lowercase()),
                _ => return None,
            })
        }
        _ => return None,
    })
}

impl<A: WindowApp> ApplicationHandler for App<'_, A> {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.display.is_none() {
            let (w, h) = self.renderer.size();
            match Display::new(event_loop, &self.title, w, h) {
                Ok(d) => self.display = Some(d),
                Err(e) => self.fail(event_loop, e),
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        if let Some(e) = input_event(&event) {
            self.app.input(e);
        }
        match event {
            WindowEvent::CloseRequested => {
                self.app.input(InputEvent::Close);
                event_loop.exit();
            }
            WindowEvent::RedrawRequested => self.redraw(event_loop),
            WindowEvent::Resized(size) if size.width > 0 && size.height > 0 => {
                self.app.input(InputEvent::Resized {
                    width: size.width,
                    height: size.height,
                });
                if let Some(d) = &mut self.display {
                    d.config.width = size.width;
                    d.config.height = size.height;
                    d.surface.configure(&d.device, &d.config);
                }
            }
            _ => {}
        }
    }

    fn about_to_wait(&mut self, _event_loop: &ActiveEventLoop) {
        if let Some(d) = &self.display {
            d.window.request_redraw();
        }
    }
}
