//! The latest snapshot, for consumers that only want the newest (the renderer, a window). The physics
//! thread never waits on it: if a reader holds the lock, that tick is simply not offered.

use std::sync::{Arc, Mutex, TryLockError};

use crate::sim::snapshot::Snapshot;

/// A shared slot holding the most recent snapshot.
#[derive(Clone, Default)]
pub struct LatestSnapshot {
    slot: Arc<Mutex<Option<Snapshot>>>,
}

impl LatestSnapshot {
    /// Offers a snapshot without blocking; returns false if a reader held the slot.
    pub fn offer(&self, snapshot: &Snapshot) -> bool {
        match self.slot.try_lock() {
            Ok(mut guard) => {
                *guard = Some(*snapshot);
                true
            }
            Err(TryLockError::WouldBlock) => false,
            Err(TryLockError::Poisoned(p)) => {
                *p.into_inner() = Some(*snapshot);
                true
            }
        }
    }

    /// The newest snapshot so far.
    pub fn get(&self) -> Option<Snapshot> {
        match self.slot.lock() {
            Ok(g) => *g,
            Err(p) => *p.into_inner(),
        }
    }
}
