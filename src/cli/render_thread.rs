//! The frames of `coresim run --frames`, rendered and encoded on a thread of their own. In a paced
//! run (`--realtime`) that thread first puts itself below every normal thread (`SCHED_IDLE`, which
//! needs no privilege) before the renderer starts, so the renderer's workers (lavapipe's rasterizer
//! threads) inherit it: the physics thread runs whenever it is due, and a frame the renderer is still
//! busy for is dropped, never a tick. Free-running runs wait for every frame, at equal priority.

use std::sync::Arc;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

use anyhow::anyhow;

use super::frames::FrameWriter;
use crate::model::Model;
use crate::runtime::StopFlag;
use crate::sim::snapshot::Snapshot;

/// The render thread: fed the physics thread's taps, it returns its [`FrameWriter`] when they end.
pub struct RenderThread {
    handle: JoinHandle<anyhow::Result<FrameWriter>>,
    taps: SyncSender<Receiver<Snapshot>>,
}

impl RenderThread {
    /// Starts the thread, lowers it below the physics when `below_physics`, opens the renderer with
    /// `open` there, and returns once it is ready (or with `open`'s error). A lowering the OS refuses
    /// is said at once, on stderr: the paced physics may then miss its target with frames.
    pub fn start(
        open: impl FnOnce() -> anyhow::Result<FrameWriter> + Send + 'static,
        model: Arc<Model>,
        stop: StopFlag,
        below_physics: bool,
    ) -> anyhow::Result<Self> {
        let (ready_tx, ready_rx) = sync_channel::<anyhow::Result<()>>(1);
        let (taps_tx, taps_rx) = sync_channel::<Receiver<Snapshot>>(1);
        let handle = std::thread::Builder::new()
            .name("coresim-render".into())
            .spawn(move || {
                if below_physics && let Err(refused) = crate::runtime::pacing::yield_to_others() {
                    eprintln!(
                        "warning: --frames: {refused}; the renderer runs at the physics thread's \
                         priority, and the paced physics may miss its target (p99.9 <= 2x a bare \
                         loop's) on this machine"
                    );
                }
                let mut writer = match open() {
                    Ok(w) => w,
                    Err(e) => {
                        let _ = ready_tx.send(Err(e));
                        return Err(anyhow!("the renderer did not start"));
                    }
                };
                let _ = ready_tx.send(Ok(()));
                if let Ok(taps) = taps_rx.recv() {
                    for snap in taps {
                        if stop.requested() {
                            break;
                        }
                        writer.write(&model, &snap)?;
                    }
                }
                Ok(writer)
            })?;
        ready_rx
            .recv()
            .map_err(|_| anyhow!("the render thread ended before the renderer started"))??;
        Ok(Self {
            handle,
            taps: taps_tx,
        })
    }

    /// Hands the thread the physics thread's taps to render.
    pub fn feed(&self, taps: Receiver<Snapshot>) {
        // A thread that has ended has an error to give at `finish`.
        let _ = self.taps.send(taps);
    }

    /// Waits for the last frame; the writer, or the error that stopped the rendering.
    pub fn finish(self) -> anyhow::Result<FrameWriter> {
        drop(self.taps);
        self.handle
            .join()
            .map_err(|_| anyhow!("the render thread panicked"))?
    }
}
