//! Single-precision kernels for training small neural networks on one core:
//! matrix products C = β·C + A·B with A read through arbitrary strides (so
//! Aᵀ costs nothing) and B and C row-major ([`gemm`]), and the Adam step
//! with its gradient scaling over one flat parameter buffer ([`adam_step`],
//! [`sum_of_squares`]).
//!
//! The shapes of a small network's training step are skinny (768 × 369 × 64,
//! 3321 × 768 × 7 and the like): one operand is narrow, so a general GEMM's
//! packing of both operands into cache blocks costs as much as it saves.
//! This crate never packs A: a register tile of C accumulates rank-1
//! updates, one broadcast of A against vector loads of B per step of the
//! inner dimension, which keeps both FMA units busy. AVX-512 uses 12 × 32
//! tiles (or 24 × 16 where at most 16 columns remain), AVX2 6 × 16 (or
//! 12 × 8 where at most 8 columns remain), both in
//! intrinsics with masked loads and stores for the last columns and shorter
//! tiles for the last rows, so any shape runs without padding. From 48 rows
//! of C on, the AVX2 path copies B's whole 16-wide column panels into one
//! contiguous run each (`k × 16`: a weight matrix or a gradient, reused by
//! every 6-row strip) and walks the rows in chunks of 96, so a tile's B is
//! one sequential stream from L1 rather than `k` lines a row of B apart
//! (up to a quarter faster on Zen 3 for the update's 768-row products); a
//! last block of 9 to 15 columns (the heads' 9) is packed too, zeros past
//! its width, and a product reading A transposed (a weight gradient) walks
//! k in blocks of 128, so a block of the panel stays in L1 over a chunk.
//! Other CPUs
//! get plain Rust over 4 × 8 tiles. Rates per CPU are in the workspace's
//! docs/BENCHMARKS.md (`cargo bench -p fast-kernels --bench gemm` times
//! every path the CPU has, side by side).
//!
//! [`isa`] picks the path once per process: the widest the CPU has, or the
//! one the `MVPM_ISA` environment variable names (`avx512`, `avx2`,
//! `portable`; [`try_isa`] refuses one the CPU lacks), so every path
//! can be tested and timed on one machine. [`gemm_with`] runs any path the
//! CPU has, for comparing them in one run.
//!
//! What is deliberately absent: threads (callers split rows, which are
//! independent), f64, any allocation, and a NEON path (aarch64 runs the
//! portable loop, whose `mul_add` is an instruction there; SIMD code that
//! cannot be tested here does not ship). Every kernel is single-threaded
//! and sums in an order fixed by the source, whatever vectors the CPU has
//! (products use fused multiply-adds on every path, `mul_add` in the
//! portable one, so the same inputs give the same bits on every machine).
//! On an x86-64 build without FMA the portable `mul_add` is a library call,
//! about a hundred times slower ([`Isa::fuses_in_hardware`] says so).
//!
//! [`fma_peak_gflops`] measures the roofline profiles compare against: the
//! fused multiply-add rate one thread reaches on a path.
//!
//! The Adam step is element-wise and multiversioned the same way: compiled
//! for AVX-512, for AVX2 and for the baseline, picked by [`isa`].
//! [`widen_f16`] reads half-precision values back as f32 (a replay
//! buffer's observations), 16 or 8 a conversion instruction; it is exact,
//! so the paths differ only in speed. [`advise_huge_pages`] asks Linux to
//! back such a buffer with 2 MiB pages (the crate's one call into the
//! system, `madvise`, through `libc`). [`add_coded_rows`] and
//! [`add_coded_gradients`] add table entries picked by small codes per row,
//! and sum each entry's gradient over the rows that picked it (a KAN's
//! looked-up columns), one chain of adds per row or entry on every path.
//!
//! ```
//! use fast_kernels::{Mat, gemm};
//! // C (2 × 2) = A (2 × 3) · B (3 × 2)
//! let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
//! let b = [1.0, 0.0, 0.0, 1.0, 1.0, 1.0];
//! let mut c = [0.0; 4];
//! gemm(Mat::rows(&a, 2, 3, 3), Mat::rows(&b, 3, 2, 2), 0.0, &mut c, 2);
//! assert_eq!(c, [4.0, 5.0, 10.0, 11.0]);
//! // Aᵀ (3 × 2) · C (2 × 2) reads A in place.
//! let mut d = [0.0; 6];
//! gemm(Mat::transposed(&a, 2, 3, 3), Mat::rows(&c, 2, 2, 2), 0.0, &mut d, 2);
//! assert_eq!(d[0], 1.0 * 4.0 + 4.0 * 10.0);
//! ```
//!
//! The `unsafe` is confined to raw-pointer tiles, the intrinsics and the
//! calls of the multiversioned copies, behind the bounds checks of the safe
//! entry points.

#![deny(missing_docs)]

mod adam;
mod coded;
mod gemm;
mod isa;
mod peak;
mod widen;

pub use adam::{AdamStep, adam_step, sum_of_squares};
pub use coded::{add_coded_gradients, add_coded_rows};
pub use gemm::{Mat, gemm, gemm_chain_with, gemm_with};
pub use isa::{ISA_VARIABLE, Isa, IsaError, isa, try_isa};
pub use peak::fma_peak_gflops;
pub use widen::{advise_huge_pages, widen_f16};
