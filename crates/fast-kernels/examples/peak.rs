//! The roofline of this CPU: the FMA rate one thread reaches on every path
//! the CPU has (`cargo run --release -p fast-kernels --example peak`).
//! Run two at once to see whether two threads share one core's FMA units.

use std::io::Write;

fn main() {
    let mut out = std::io::stdout().lock();
    for isa in fast_kernels::Isa::ALL.into_iter().filter(|i| i.is_supported()) {
        // A closed pipe (`| head -1`) ends the listing, not in a panic.
        if writeln!(out, "{isa}: {:.1} GFLOP/s", fast_kernels::fma_peak_gflops(isa, 1.0)).is_err() {
            return;
        }
    }
}
