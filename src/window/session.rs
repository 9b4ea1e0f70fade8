//! One window session: input (live or scripted) → camera, drag, run control; snapshot → frame; HUD on
//! the drawn image. It knows nothing of winit: `render::window` feeds it events and draws its frames,
//! and a test can drive it directly.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use glam::DVec3;

use super::controls::{Action, Button, InputEvent, Modifiers, action_for};
use super::drag::{Constraint, DragCommand, DragHandle, proxy_point};
use super::hud::{Hud, HudInfo};
use super::orbit::Orbit;
use super::pick::{Pick, pick, ray_through_pixel};
use super::report::{DragRecord, WindowReport};
use super::scene::{GrfMode, ground_arrows, spring_line};
use super::script::WindowScript;
use crate::model::{LoadPoint, Model};
use crate::render::camera::ViewCamera;
use crate::render::extract::Extractor;
use crate::render::{Camera, Frame, Image};
use crate::runtime::{LatestSnapshot, RunControl, StopFlag};
use crate::sim::snapshot::Snapshot;

/// An active drag.
#[derive(Clone, Copy, Debug)]
struct Grab {
    pick: Pick,
    view_dir: DVec3,
    proxy: DVec3,
}

/// Everything a session needs from the run it shows.
pub struct SessionParts {
    pub model: Arc<Model>,
    pub start: Snapshot,
    pub latest: LatestSnapshot,
    pub control: RunControl,
    pub drag: DragHandle,
    pub camera: Camera,
    pub size: (u32, u32),
    pub script: Option<WindowScript>,
    /// Where F12 screenshots go (numbered beside it) and where the last frame is saved at the end.
    pub screenshot: Option<PathBuf>,
    /// A signal asked the run to stop: the window closes.
    pub interrupt: Option<StopFlag>,
}

/// See the module docs.
pub struct Session {
    p: SessionParts,
    extractor: Extractor,
    orbit: Orbit,
    snap: Snapshot,
    view: ViewCamera,
    pointer: (f64, f64),
    buttons: [bool; 3],
    mods: Modifiers,
    grab: Option<Grab>,
    grf: GrfMode,
    labels: bool,
    hud_on: bool,
    help: bool,
    /// Lockstep: paused, and ticks granted by single steps.
    paused: bool,
    pending_steps: u64,
    frame_index: u64,
    closing: bool,
    shots: u32,
    shoot: bool,
    hud: Hud,
    first_frame: Option<Instant>,
    frames: u64,
    drags: Vec<DragRecord>,
    last_image: Option<Image>,
    /// A window size a script asked for, px.
    resize: Option<(u32, u32)>,
    /// This frame's scripted events.
    due: Vec<InputEvent>,
    /// The smallest window size seen, px.
    smallest: Option<(u32, u32)>,
}

impl Session {
    pub fn new(p: SessionParts) -> Self {
        let extractor = Extractor::new(&p.model, &p.start);
        let frame = extractor.frame(&p.model, &p.start, p.camera);
        let orbit = Orbit::from_camera(p.camera, &frame);
        let view = ViewCamera::new(&frame, p.size.0, p.size.1);
        let snap = p.start;
        Self {
            paused: false,
            extractor,
            orbit,
            snap,
            view,
            pointer: (0.0, 0.0),
            buttons: [false; 3],
            mods: Modifiers::default(),
            grab: None,
            grf: GrfMode::Split,
            labels: true,
            hud_on: true,
            help: false,
            pending_steps: 0,
            frame_index: 0,
            closing: false,
            shots: 0,
            shoot: false,
            hud: Hud::default(),
            first_frame: None,
            frames: 0,
            drags: Vec::new(),
            last_image: None,
            resize: None,
            due: Vec::new(),
            smallest: None,
            p,
        }
    }

    fn lockstep(&self) -> bool {
        self.p.script.as_ref().is_some_and(|s| s.lockstep)
    }

    /// A live input event; ignored while a script plays, except the close button.
    pub fn input(&mut self, e: InputEvent) {
        if self.p.script.is_none() || matches!(e, InputEvent::Close | InputEvent::Resized { .. }) {
            self.handle(e);
        }
    }

    fn handle(&mut self, e: InputEvent) {
        match e {
            InputEvent::PointerMoved { x, y } => {
                let (dx, dy) = ((x - self.pointer.0) as f32, (y - self.pointer.1) as f32);
                self.pointer = (x, y);
                if self.buttons[1] {
                    self.orbit.orbit(dx, dy);
                }
                if self.buttons[2] {
                    self.orbit.pan(-dx, dy, self.p.size.1);
                }
            }
            InputEvent::Pressed(b) => {
                self.buttons[b as usize] = true;
                if b == Button::Left {
                    self.start_drag();
                }
            }
            InputEvent::Released(b) => {
                self.buttons[b as usize] = false;
                if b == Button::Left {
                    self.end_drag();
                }
            }
            InputEvent::Wheel(lines) => self.orbit.zoom(lines as f32),
            InputEvent::Modifiers(m) => self.mods = m,
            InputEvent::Key(k) => {
                if let Some(a) = action_for(k, self.mods) {
                    self.act(a);
                }
            }
            InputEvent::Close => self.act(Action::Quit),
            InputEvent::Resize { width, height } => self.resize = Some((width, height)),
            InputEvent::Resized { width, height } => {
                let (w, h) = self.smallest.unwrap_or((u32::MAX, u32::MAX));
                self.smallest = Some((w.min(width), h.min(height)));
            }
        }
    }

    fn act(&mut self, a: Action) {
        let lockstep = self.lockstep();
        let c = &self.p.control;
        match a {
            Action::TogglePause if lockstep => self.paused = !self.paused,
            Action::TogglePause => c.toggle_pause(),
            Action::Step(n) if lockstep => {
                self.paused = true;
                self.pending_steps += n;
            }
            Action::Step(n) => {
                c.pause();
                c.step(n);
            }
            Action::Reset => c.reset(),
            Action::Rate(f) => c.set_rate(c.rate() * f),
            Action::RealTime => c.set_rate(1.0),
            Action::Camera(p) => {
                let frame = self
                    .extractor
                    .frame(&self.p.model, &self.snap, self.p.camera);
                self.orbit = Orbit::preset(p, &frame);
            }
            Action::CycleGrf => {
                self.grf = match self.grf {
                    GrfMode::Total => GrfMode::Split,
                    GrfMode::Split => GrfMode::Off,
                    GrfMode::Off => GrfMode::Total,
                }
            }
            Action::ToggleLabels => self.labels = !self.labels,
            Action::ToggleHud => self.hud_on = !self.hud_on,
            Action::Screenshot => self.shoot = true,
            Action::ToggleHelp => self.help = !self.help,
            Action::Quit => {
                self.closing = true;
                c.stop();
            }
        }
    }

    fn constraint(&self) -> Constraint {
        match (self.mods.shift, self.mods.ctrl) {
            (true, _) => Constraint::Ground,
            (false, true) => Constraint::Vertical,
            _ => Constraint::ViewPlane,
        }
    }

    fn start_drag(&mut self) {
        let (w, h) = self.p.size;
        let ray = ray_through_pixel(&self.view, self.pointer.0, self.pointer.1, w, h);
        if let Some(pick) = pick(&self.p.model, &self.snap, &ray) {
            let view_dir = (self.view.target - self.view.eye).as_dvec3().normalize();
            self.grab = Some(Grab {
                pick,
                view_dir,
                proxy: pick.point,
            });
            self.drags.push(DragRecord::new(
                &self.p.model,
                &pick,
                self.snap.tick,
                self.constraint(),
            ));
        }
    }

    fn end_drag(&mut self) {
        if let (Some(g), Some(rec)) = (self.grab.take(), self.drags.last_mut()) {
            rec.end(g.proxy, self.snap.tick);
        }
        self.p.drag.set(None);
    }

    /// Moves the proxy under the pointer and sends the coupling to the physics.
    fn update_drag(&mut self) {
        let constraint = self.constraint();
        let up = self.p.model.terrain.normal;
        let (w, h) = self.p.size;
        let ray = ray_through_pixel(&self.view, self.pointer.0, self.pointer.1, w, h);
        let Some(g) = &mut self.grab else {
            return;
        };
        if let Some(p) = proxy_point(&ray, g.pick.point, g.view_dir, up, constraint) {
            g.proxy = p;
        }
        self.p.drag.set(Some(DragCommand {
            point: LoadPoint::Body {
                body: g.pick.body,
                offset_m: g.pick.offset,
            },
            proxy_m: g.proxy,
        }));
    }

    /// The next frame to draw; `None` closes the window.
    pub fn next_frame(&mut self) -> Option<Frame> {
        if let Some(s) = &self.p.script {
            if self.frame_index > s.last_frame {
                self.closing = true;
            }
            self.due.clear();
            self.due.extend(s.events_at(self.frame_index));
            for i in 0..self.due.len() {
                self.handle(self.due[i]);
            }
        }
        if self.p.interrupt.as_ref().is_some_and(StopFlag::requested) {
            self.act(Action::Quit);
        }
        if self.closing {
            return None;
        }
        self.update_drag();
        if let Some(s) = &self.p.script
            && s.lockstep
        {
            let grant = if self.paused {
                std::mem::take(&mut self.pending_steps)
            } else {
                s.ticks_per_frame
            };
            self.p.control.advance_and_wait(grant);
        }
        self.frame_index += 1;
        if let Some(s) = self.p.latest.get() {
            self.snap = s;
        }
        if self.p.control.is_finished() {
            self.closing = true;
        }
        Some(self.frame())
    }

    fn frame(&mut self) -> Frame {
        let mut frame = self
            .extractor
            .frame(&self.p.model, &self.snap, self.p.camera);
        frame.camera = self.orbit.camera(&frame);
        ground_arrows(&mut frame, self.grf);
        if let Some(g) = &self.grab {
            let at = self.snap.body_poses[g.pick.body].transform_point(g.pick.offset);
            frame
                .primitives
                .extend(spring_line(at.as_vec3(), g.proxy.as_vec3()));
        }
        self.view = ViewCamera::new(&frame, self.p.size.0, self.p.size.1);
        frame
    }

    /// The coupling's force this frame, N, world (our source adds the run's first spring).
    fn drag_force(&self) -> Option<DVec3> {
        (self.grab.is_some() && self.snap.inputs.springs().next().is_some())
            .then_some(self.snap.spring_forces[0])
    }

    /// Draws the HUD, labels and key list on the rendered `image`; keeps it as the last frame when it is
    /// to be saved.
    pub fn drawn(&mut self, image: &mut Image) {
        let now = Instant::now();
        let since = *self.first_frame.get_or_insert(now);
        self.frames += 1;
        let force = self.drag_force();
        let drag = match (&self.grab, force) {
            (Some(g), Some(f)) => format!(
                "drag {} {:.1} N ({:?})",
                self.p.model.bodies[g.pick.body].name,
                f.length(),
                self.constraint()
            ),
            _ => "drag: none (left-drag a body to push it)".into(),
        };
        let c = &self.p.control;
        let mode = match &self.p.script {
            Some(s) if s.lockstep => format!(
                "lockstep, {} ticks/frame{}",
                s.ticks_per_frame,
                if self.paused { ", PAUSED" } else { "" }
            ),
            _ if c.is_paused() => "PAUSED".into(),
            _ => format!("running ×{:.3}", c.rate()),
        };
        let pacing = (!self.lockstep() && self.frames > 1).then(|| {
            format!(
                "{:.1} frames/s",
                (self.frames - 1) as f64 / (now - since).as_secs_f64()
            )
        });
        let events = c.events();
        if self.hud_on {
            let info = HudInfo {
                mode: &mode,
                pacing: pacing.as_deref(),
                drag: &drag,
                events: &events,
                wheels: &self.p.model.layout.wheel_names,
            };
            self.hud.draw(image, &self.snap, self.p.model.dt_s, &info);
        }
        if self.labels {
            let at = self.grab.map(|g| {
                self.snap.body_poses[g.pick.body]
                    .transform_point(g.pick.offset)
                    .as_vec3()
            });
            let text = force.map(|f| format!("{:.1} N", f.length()));
            let drag_label = text.as_deref().zip(at);
            self.hud.draw_labels(
                image,
                &self.view,
                &self.snap,
                &self.p.model.layout.wheel_names,
                drag_label,
            );
        }
        if self.help {
            self.hud.draw_help(image);
        }
        if self.shoot {
            self.shoot = false;
            self.shots += 1;
            let path = numbered(self.p.screenshot.as_deref(), self.shots);
            if let Err(e) = image.write_png(&path) {
                eprintln!("screenshot: {e}");
            }
        }
        // Kept only to be saved at the end (`--window-screenshot`).
        if self.p.screenshot.is_some() {
            match &mut self.last_image {
                Some(last) => last.clone_from(image),
                None => self.last_image = Some(image.clone()),
            }
        }
    }

    /// A window size asked for since the last call, px.
    pub fn take_resize(&mut self) -> Option<(u32, u32)> {
        self.resize.take()
    }

    /// What the session did, for the summary; saves the last frame to the screenshot path.
    pub fn finish(mut self) -> anyhow::Result<WindowReport> {
        if let Some(g) = self.grab.take()
            && let Some(rec) = self.drags.last_mut()
        {
            rec.end(g.proxy, self.snap.tick);
        }
        if let (Some(path), Some(image)) = (&self.p.screenshot, &self.last_image) {
            image.write_png(path)?;
        }
        let wall_s = self.first_frame.map_or(0.0, |t| t.elapsed().as_secs_f64());
        let report = WindowReport {
            frames: self.frames,
            wall_s,
            frames_per_s: if wall_s > 0.0 {
                (self.frames.saturating_sub(1)) as f64 / wall_s
            } else {
                0.0
            },
            size: self.p.size,
            smallest_window: self.smallest,
            lockstep: self.lockstep(),
            ticks_per_frame: self.p.script.as_ref().map(|s| s.ticks_per_frame),
            resets: self.p.control.resets(),
            coupling: self.p.drag.stats(),
            drags: self.drags,
            screenshot: self.p.screenshot.as_ref().map(|p| p.display().to_string()),
        };
        Ok(report)
    }
}

/// `base` with `-N` before its extension (or `coresim-screenshot-N.png`).
fn numbered(base: Option<&std::path::Path>, n: u32) -> PathBuf {
    match base {
        Some(b) => {
            let stem = b
                .file_stem()
                .map_or("screenshot".into(), |s| s.to_string_lossy());
            b.with_file_name(format!("{stem}-{n}.png"))
        }
        None => PathBuf::from(format!("coresim-screenshot-{n}.png")),
    }
}
