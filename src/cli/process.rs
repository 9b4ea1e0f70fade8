//! Process-wide settings made once at start-up, before any thread exists.

/// Restores SIGPIPE's default action, so `coresim sweep | head` ends quietly when `head` closes the pipe
/// instead of panicking in `println!` (Rust ignores SIGPIPE by default). Subcommands write their files
/// before printing, so no output file is lost to a closed pipe.
///
/// Points `XDG_RUNTIME_DIR` at the temporary folder when it is unset: the GL driver's Wayland probe
/// otherwise prints "XDG_RUNTIME_DIR is invalid or not set" twice on every headless render.
pub fn prepare() {
    #[cfg(unix)]
    // SAFETY: called first thing in `main`, before any thread is spawned; `signal` with `SIG_DFL`
    // installs no Rust code as a handler.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        // SAFETY: called first thing in `main`, before any thread is spawned, so nothing reads the
        // environment concurrently.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir()) };
    }
}
