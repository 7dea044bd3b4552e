//! The `mvpm` runner as a library: the command-line front end's modules,
//! shared by the `mvpm` binary and the Python extension (`python/`), which
//! loads maps, configs and checkpoints and draws pictures exactly as the
//! command line does.
//!
//! Only this crate (and `xtask`) touches the filesystem and the terminal; the
//! library crates below it receive text and structs. Errors are `anyhow`
//! errors whose chain names the file, line or flag at fault.

#![deny(unsafe_code)]

/// A line on stderr that can never end the run: progress and notes go to a
/// terminal or a log that may be gone (`mvpm train 2>&1 | head -1`).
#[macro_export]
macro_rules! note {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

pub mod args;
pub mod bench;
pub mod cli;
pub mod config;
pub mod env_source;
pub mod eval;
pub mod experiment;
pub mod files;
pub mod layout;
pub mod memory;
pub mod plots;
pub mod policies;
pub mod render;
pub mod rollout;
pub mod signals;
pub mod train;

use std::sync::OnceLock;

/// `RAYON_NUM_THREADS` as the user set it (before `main` pins it), or `None`.
static USER_THREADS: OnceLock<Option<usize>> = OnceLock::new();

/// The threads the user gave this process through `RAYON_NUM_THREADS`, if any.
pub fn user_threads() -> Option<usize> {
    USER_THREADS.get().copied().flatten()
}

/// Records the `RAYON_NUM_THREADS` the user gave (before a front end pins it).
pub fn set_user_threads(threads: Option<usize>) {
    let _ = USER_THREADS.set(threads);
}
