//! Keeping stdout clean while a backend runs (for `--json -`).

/// While alive, file descriptor 1 (stdout) points at stderr, so that anything a solver
/// backend prints itself (pounce's and IPOPT's logs and banners, from Rust or C) goes to
/// stderr. Dropping it restores stdout. A no-op off Unix, or if the descriptors cannot be
/// duplicated.
pub struct StdoutToStderr {
    #[cfg(unix)]
    saved: Option<libc::c_int>,
}

impl StdoutToStderr {
    /// Point stdout at stderr until the guard is dropped.
    pub fn new() -> Self {
        use std::io::Write;
        let _ = std::io::stdout().flush();
        #[cfg(unix)]
        {
            // SAFETY: fflush(NULL) flushes every C stream; dup/dup2 act on the process's
            // standard descriptors. No Rust memory is involved.
            unsafe { libc::fflush(std::ptr::null_mut()) };
            let saved = unsafe { libc::dup(1) };
            if saved < 0 {
                return StdoutToStderr { saved: None };
            }
            if unsafe { libc::dup2(2, 1) } < 0 {
                unsafe { libc::close(saved) };
                return StdoutToStderr { saved: None };
            }
            StdoutToStderr { saved: Some(saved) }
        }
        #[cfg(not(unix))]
        StdoutToStderr {}
    }
}

impl Drop for StdoutToStderr {
    fn drop(&mut self) {
        use std::io::Write;
        let _ = std::io::stdout().flush();
        #[cfg(unix)]
        if let Some(saved) = self.saved.take() {
            // SAFETY: as above; `saved` is a descriptor this guard owns.
            unsafe {
                libc::fflush(std::ptr::null_mut());
                libc::dup2(saved, 1);
                libc::close(saved);
            }
        }
    }
}
