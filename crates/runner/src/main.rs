//! `mvpm`: the command-line runner of the workspace.
//!
//! Every subcommand parses its flags, loads maps and configs (the only place
//! besides `xtask` that touches the filesystem), drives the library crates and
//! prints its results. Errors end the process with one line on stderr and a
//! non-zero exit code, never a panic.

#![deny(unsafe_code)]

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let user = std::env::var("RAYON_NUM_THREADS").ok().and_then(|v| v.trim().parse().ok()).filter(|&n| n > 0);
    runner::set_user_threads(user);
    pin_rayon_threads();
    ignore_file_size_signal();
    // The kernels' instruction set is decided here, once: a bad MVPM_ISA is
    // refused in one line rather than by a panic inside a kernel.
    if let Err(err) = fast_kernels::try_isa() {
        eprintln!("mvpm: {err}");
        return ExitCode::from(2);
    }
    let cli = match runner::Cli::try_parse() {
        Ok(cli) => cli,
        Err(err) => {
            use clap::error::ErrorKind;
            if matches!(err.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                // Help and version go to stdout with exit 0, as clap prints them.
                let _ = err.print();
                return ExitCode::SUCCESS;
            }
            if err.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                let _ = err.print();
                return ExitCode::from(2);
            }
            // clap's first paragraph says what is wrong (a list of missing
            // flags follows on indented lines); usage and tips come after it.
            let rendered = err.to_string();
            let paragraph: Vec<&str> =
                rendered.lines().take_while(|l| !l.trim().is_empty()).map(str::trim).collect();
            eprintln!("mvpm: {}", paragraph.join(" ").trim_start_matches("error: "));
            return ExitCode::from(2);
        }
    };
    let outcome = runner::run(cli.command);
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) if is_broken_pipe(&err) => ExitCode::SUCCESS,
        Err(err) => {
            let message = format!("{err:#}").replace('\n', " ");
            let _ = writeln!(std::io::stderr(), "mvpm: {message}");
            match err.downcast_ref::<runner::Interrupted>() {
                Some(interrupted) => ExitCode::from(128u8.saturating_add(interrupted.signal as u8)),
                None => ExitCode::FAILURE,
            }
        }
    }
}

/// candle's CPU backend re-counts the CPUs on every matmul when
/// `RAYON_NUM_THREADS` is unset (about 29 µs a call), so it is set once here,
/// before any thread exists, unless the user chose a value.
#[allow(unsafe_code)]
fn pin_rayon_threads() {
    if std::env::var_os("RAYON_NUM_THREADS").is_none() {
        let n = std::thread::available_parallelism().map_or(1, |n| n.get());
        // SAFETY: called first thing in `main`, while the process has one thread.
        unsafe { std::env::set_var("RAYON_NUM_THREADS", n.to_string()) };
    }
}

/// A write past a file-size limit (`ulimit -f`) fails with an error naming
/// the file, as a full disk does, instead of killing the process unannounced.
#[allow(unsafe_code)]
fn ignore_file_size_signal() {
    // SAFETY: setting a signal's disposition to "ignore" has no preconditions.
    unsafe { libc::signal(libc::SIGXFSZ, libc::SIG_IGN) };
}

/// A reader that closed our stdout early (`mvpm rollout ... | head`) is not an error.
fn is_broken_pipe(err: &anyhow::Error) -> bool {
    err.chain().any(|cause| {
        cause.downcast_ref::<std::io::Error>().is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
    })
}
