//! SIGINT, SIGTERM and SIGHUP become a flag that long-running commands poll
//! between units of work (a batch of training episodes, a run of an
//! experiment), so that they stop at a point they can resume from: training
//! writes a checkpoint, an experiment stops its children the same way. A
//! second signal ends the process at once, as it would have without us.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use anyhow::{Context, Result};
use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
use signal_hook::flag;

static RECEIVED: AtomicUsize = AtomicUsize::new(0);
static ARMED: AtomicBool = AtomicBool::new(false);

/// Starts catching the signals (call once, early).
pub fn install() -> Result<()> {
    for signal in [SIGINT, SIGTERM, SIGHUP] {
        // Handlers run in the order registered: the first signal finds
        // ARMED false and only records itself; a second one ends the process.
        flag::register_conditional_default(signal, &ARMED).context("cannot install a signal handler")?;
        flag::register_usize(signal, &RECEIVED, signal as usize)
            .context("cannot install a signal handler")?;
        flag::register(signal, &ARMED).context("cannot install a signal handler")?;
    }
    Ok(())
}

/// The signal received, if one was.
pub fn received() -> Option<i32> {
    match RECEIVED.load(Ordering::SeqCst) {
        0 => None,
        signal => Some(signal as i32),
    }
}

/// The signal's name, for messages.
pub fn name(signal: i32) -> &'static str {
    match signal {
        SIGINT => "SIGINT",
        SIGTERM => "SIGTERM",
        SIGHUP => "SIGHUP",
        _ => "a signal",
    }
}

/// A command stopped by a signal at a point it can resume from; `main`
/// exits with 128 + the signal's number, as a shell reports it.
#[derive(Debug)]
pub struct Interrupted {
    /// The signal's number.
    pub signal: i32,
    /// Where the command stands, for the message.
    pub what: String,
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "stopped by {}: {}", name(self.signal), self.what)
    }
}

impl std::error::Error for Interrupted {}
