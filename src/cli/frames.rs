//! Image sequences of a run (`coresim run --frames DIR --fps F`), and an optional video through ffmpeg.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::Context;

use crate::model::Model;
use crate::render::extract::Extractor;
use crate::render::{Camera, Image, RenderError, Renderer};
use crate::sim::snapshot::Snapshot;

/// Renders snapshots to `DIR/frame_00000.png`, `frame_00001.png`, ...
pub struct FrameWriter {
    dir: PathBuf,
    renderer: Renderer,
    extractor: Extractor,
    camera: Camera,
    image: Image,
    written: usize,
}

impl FrameWriter {
    pub fn new(
        dir: &Path,
        model: &Model,
        start: &Snapshot,
        camera: Camera,
        (w, h): (u32, u32),
    ) -> anyhow::Result<Self> {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            renderer: open_renderer(w, h)?,
            extractor: Extractor::new(model, start),
            camera,
            image: Image::filled(w, h, [0; 4]),
            written: 0,
        })
    }

    /// Renders and writes one frame.
    pub fn write(&mut self, model: &Model, snap: &Snapshot) -> anyhow::Result<()> {
        let frame = self.extractor.frame(model, snap, self.camera);
        self.renderer.render_into(&frame, &mut self.image)?;
        self.image
            .write_png(&self.dir.join(format!("frame_{:05}.png", self.written)))?;
        self.written += 1;
        Ok(())
    }

    pub fn written(&self) -> usize {
        self.written
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }
}

/// A renderer for `w` × `h` images; a size the adapter cannot take is reported against `--size`.
pub fn open_renderer(w: u32, h: u32) -> anyhow::Result<Renderer> {
    Renderer::new(w, h).map_err(|e| match e {
        RenderError::Size { .. } | RenderError::TooLarge { .. } => {
            anyhow::Error::new(e).context(format!("--size {w}x{h}"))
        }
        e => e.into(),
    })
}

/// Ticks between frames for `fps` frames per second at `tick_rate_hz`; they must divide exactly so frame
/// times are exact.
pub fn ticks_per_frame(tick_rate_hz: u32, fps: u32) -> anyhow::Result<u64> {
    anyhow::ensure!(
        fps > 0 && tick_rate_hz.is_multiple_of(fps),
        "--fps {fps}: must divide the tick rate {tick_rate_hz} Hz (e.g. 10, 20, 25, 50)"
    );
    Ok(u64::from(tick_rate_hz / fps))
}

/// Encodes `dir/frame_%05d.png` into `out` with ffmpeg (H.264, yuv420p), under a temporary name that
/// is renamed to `out` only when ffmpeg succeeds.
pub fn encode_video(dir: &Path, fps: u32, out: &Path) -> anyhow::Result<()> {
    let temp = crate::output::atomic::temp_path(out);
    crate::output::temp_files::register(&temp);
    let encoded = ffmpeg(dir, fps, &temp);
    let done = match encoded {
        Ok(()) => std::fs::rename(&temp, out)
            .with_context(|| format!("--video {}: renaming the encoded file", out.display())),
        Err(e) => {
            // Best effort: the encoding error is the one worth reporting.
            let _ = std::fs::remove_file(&temp);
            Err(e)
        }
    };
    crate::output::temp_files::forget(&temp);
    done
}

fn ffmpeg(dir: &Path, fps: u32, out: &Path) -> anyhow::Result<()> {
    let status = Command::new("ffmpeg")
        .args([
            "-y",
            "-loglevel",
            "error",
            "-framerate",
            &fps.to_string(),
            "-i",
        ])
        .arg(dir.join("frame_%05d.png"))
        .args([
            "-pix_fmt",
            "yuv420p",
            "-vf",
            "pad=ceil(iw/2)*2:ceil(ih/2)*2",
        ])
        .arg(out)
        .status();
    match status {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            anyhow::bail!(
                "--video needs ffmpeg, which is not installed (apt-get install ffmpeg); the frames are in {}",
                dir.display()
            )
        }
        Err(e) => Err(e).context("running ffmpeg"),
        Ok(s) if !s.success() => {
            anyhow::bail!("ffmpeg failed ({s}); the frames are in {}", dir.display())
        }
        Ok(_) => Ok(()),
    }
}
