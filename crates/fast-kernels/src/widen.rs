//! IEEE half-precision values widened to single precision: a replay
//! buffer's stored observations read back for a batch.
//!
//! The conversion is exact (every f16 is an f32), so the paths differ only
//! in speed: AVX-512's `vcvtph2ps` takes 16 values an instruction, AVX2's
//! (with F16C) 8, and elsewhere each value goes through `half`. The vector
//! loops are inlined into one call per slice, where `half`'s own slice
//! conversion calls a function per 8 values.

use crate::isa::{Isa, isa};

/// `dst[i] = f32(src[i])`, `src` holding the bits of IEEE binary16 values.
///
/// # Panics
///
/// When the slices differ in length.
pub fn widen_f16(src: &[u16], dst: &mut [f32]) {
    assert_eq!(src.len(), dst.len(), "widen_f16: the slices differ in length");
    match isa() {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX-512F (checked by `isa`).
        Isa::Avx512 => unsafe { widen_avx512(src, dst) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: F16C is checked just now (every AVX2 CPU known has it,
        // but the AVX2 path does not ask for it).
        Isa::Avx2 if std::is_x86_feature_detected!("f16c") => unsafe { widen_f16c(src, dst) },
        _ => widen_generic(src, dst),
    }
}

fn widen_generic(src: &[u16], dst: &mut [f32]) {
    for (d, &s) in dst.iter_mut().zip(src) {
        *d = half::f16::from_bits(s).to_f32();
    }
}

/// # Safety
///
/// The CPU must have AVX-512F; the slices are of equal length.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn widen_avx512(src: &[u16], dst: &mut [f32]) {
    use std::arch::x86_64::*;
    let n = src.len();
    let whole = n - n % 16;
    let (ps, pd) = (src.as_ptr(), dst.as_mut_ptr());
    // SAFETY: every block of 16 lies below `whole ≤ n` in both slices.
    unsafe {
        for i in (0..whole).step_by(16) {
            let h = _mm256_loadu_si256(ps.add(i).cast());
            _mm512_storeu_ps(pd.add(i), _mm512_cvtph_ps(h));
        }
    }
    widen_generic(&src[whole..], &mut dst[whole..]);
}

/// # Safety
///
/// The CPU must have AVX and F16C; the slices are of equal length.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx,f16c")]
unsafe fn widen_f16c(src: &[u16], dst: &mut [f32]) {
    use std::arch::x86_64::*;
    let n = src.len();
    let whole = n - n % 8;
    let (ps, pd) = (src.as_ptr(), dst.as_mut_ptr());
    // SAFETY: every block of 8 lies below `whole ≤ n` in both slices.
    unsafe {
        for i in (0..whole).step_by(8) {
            let h = _mm_loadu_si128(ps.add(i).cast());
            _mm256_storeu_ps(pd.add(i), _mm256_cvtph_ps(h));
        }
    }
    widen_generic(&src[whole..], &mut dst[whole..]);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every bit pattern, in slices whose lengths leave every tail, on
    /// every path the CPU has: the bits of `half`'s conversion (NaNs stay
    /// NaNs; a replay buffer never holds one).
    #[test]
    fn every_half_widens_to_its_exact_value_on_every_path() {
        let all: Vec<u16> = (0..=u16::MAX).collect();
        let want: Vec<f32> = all.iter().map(|&b| half::f16::from_bits(b).to_f32()).collect();
        type Widen = dyn Fn(&[u16], &mut [f32]);
        let mut paths: Vec<(&str, Box<Widen>)> =
            vec![("dispatched", Box::new(widen_f16)), ("portable", Box::new(widen_generic))];
        #[cfg(target_arch = "x86_64")]
        {
            if Isa::Avx512.is_supported() {
                // SAFETY: checked just now.
                paths.push(("avx512", Box::new(|s, d| unsafe { widen_avx512(s, d) })));
            }
            if std::is_x86_feature_detected!("f16c") {
                // SAFETY: checked just now.
                paths.push(("f16c", Box::new(|s, d| unsafe { widen_f16c(s, d) })));
            }
        }
        for (name, widen) in &paths {
            for len in [0, 1, 7, 8, 15, 16, 17, 31, all.len()] {
                for start in [0, 3, 40_000] {
                    let src = &all[start.min(all.len() - len)..][..len];
                    let mut got = vec![f32::INFINITY; len];
                    widen(src, &mut got);
                    for (i, (&g, &b)) in got.iter().zip(src).enumerate() {
                        let w = want[usize::from(b)];
                        assert!(
                            g.to_bits() == w.to_bits() || (g.is_nan() && w.is_nan()),
                            "{name}, length {len}, entry {i} ({b:#06x}): {g} against {w}"
                        );
                    }
                }
            }
        }
    }
}

/// Asks the kernel to back `values` with 2 MiB pages where it can (Linux's
/// transparent huge pages; most systems grant them on request only, the
/// `madvise` mode). A replay buffer of hundreds of MiB is read a few KiB at
/// each of hundreds of random places per batch, and with 4 KiB pages nearly
/// every place missed the TLB. Call it on a fresh allocation, before it is
/// first written. The advice changes where the values lie in physical
/// memory, never what they are; elsewhere, and where the kernel declines,
/// it does nothing.
pub fn advise_huge_pages<T>(values: &[T]) {
    #[cfg(target_os = "linux")]
    {
        const HUGE: usize = 2 << 20;
        let (start, len) = (values.as_ptr() as usize, std::mem::size_of_val(values));
        let (first, end) = (start.next_multiple_of(HUGE), (start + len) / HUGE * HUGE);
        if end > first {
            // SAFETY: [first, end) lies inside the slice's allocation, and
            // MADV_HUGEPAGE only advises: no byte of it changes. A refusal
            // (an old kernel, huge pages off) leaves the pages as they were.
            unsafe { libc::madvise(first as *mut libc::c_void, end - first, libc::MADV_HUGEPAGE) };
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = values;
}

#[cfg(test)]
mod advice_tests {
    use super::advise_huge_pages;

    #[test]
    fn advice_changes_no_value_of_any_length() {
        // Shorter than a huge page, none whole inside, and several whole.
        for len in [0usize, 1, 3 << 20, 9 << 20] {
            let mut values: Vec<u16> = (0..len).map(|i| (i % 65_521) as u16).collect();
            advise_huge_pages(&values);
            assert!(
                values.iter().enumerate().all(|(i, &v)| v == (i % 65_521) as u16),
                "{len} values changed"
            );
            // Written after the advice, as a replay buffer is.
            values.iter_mut().for_each(|v| *v = v.wrapping_add(1));
            assert!(values.iter().enumerate().all(|(i, &v)| v == (i % 65_521) as u16 + 1));
        }
    }
}
