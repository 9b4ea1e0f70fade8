//! The interactive window's logic, apart from winit: picking, drag to push (a virtual coupling on
//! `sim::Spring`), the key map, the orbit camera, the HUD, scripted input and the session that ties them
//! to a run. `render::window` (cargo feature `window`) opens the real window and feeds this module its
//! events; everything here builds and is tested without a display.

pub mod controls;
pub mod drag;
pub mod hud;
pub mod orbit;
pub mod pick;
pub mod report;
pub mod scene;
pub mod script;
pub mod session;

pub use drag::{DragHandle, DragSource};
pub use report::WindowReport;
pub use script::WindowScript;
pub use session::{Session, SessionParts};
