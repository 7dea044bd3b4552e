//! Sums of table entries picked by small codes, and their gradient: a KAN
//! whose first-layer columns hold one of a few values (cell states, one-hot
//! codes) tabulates each column's edge functions at those values, adds a
//! row's entries in place of computing them, and takes the table's gradient
//! as each entry's sum of the output gradients of the rows that picked it.
//!
//! The table is `values × width` entries of `padded` floats (a multiple of
//! 8), entry `(code · width + column) · padded`. A row's lookup sum is one
//! chain of adds from +0 over its columns in order, and an entry's gradient
//! one chain over the rows in order, 8 lanes at a time on every path, so the
//! paths give the same bits. The vector path does a column in one 8-wide load
//! and add with no index check and runs four rows' chains side by side,
//! where the learner's code before these kernels (the portable path here)
//! took two 4-wide halves and a bounds check a column, one row at a time:
//! 10.7 % of a KAN-Mix update's samples on Zen 3 then, 5.5 % after. From
//! 16 rows on, the lookups read a copy of the table laid out column by
//! column, eight rows side by side (see `avx2::add_rows_relaid`).

use crate::isa::{Isa, isa};

/// For every row `r` of `codes` (`width` codes a row) that `skip` (rows in
/// ascending order) does not name: `out[r · n_out ..][..n_out]` += the sum
/// over the row's columns, in order from +0, of the entries its codes pick
/// (their first `n_out` floats).
///
/// # Panics
///
/// When `padded` is not a positive multiple of 8 at least `n_out`, the
/// table does not hold whole rows of `width` entries, the lengths of
/// `codes` and `out` disagree, or a looked-up row holds a code past the
/// table's values.
pub fn add_coded_rows(
    table: &[f32],
    width: usize,
    padded: usize,
    codes: &[u8],
    skip: &[usize],
    out: &mut [f32],
    n_out: usize,
) {
    let (rows, values) = check(table, width, padded, codes, n_out);
    assert_eq!(
        out.len(),
        rows * n_out,
        "add_coded_rows: out holds {} floats, not {rows} rows of {n_out}",
        out.len()
    );
    match isa() {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: AVX2 is present (AVX-512 CPUs have it too); the shapes
        // were checked just now and each row's codes are checked inside.
        Isa::Avx2 | Isa::Avx512 => unsafe {
            avx2::add_rows(table, width, padded, codes, skip, out, n_out, values)
        },
        _ => add_rows_portable(table, width, padded, codes, skip, out, n_out, values),
    }
}

/// For every row `r` of `codes` in order and each of its columns: the entry
/// its code picks += `dy[r · n_out ..][..n_out]` (its padding lanes += 0).
///
/// # Panics
///
/// As [`add_coded_rows`], with `sums` the table, `dy` holding the rows'
/// gradients, and any code past the table's values.
pub fn add_coded_gradients(
    sums: &mut [f32],
    width: usize,
    padded: usize,
    codes: &[u8],
    dy: &[f32],
    n_out: usize,
) {
    let (rows, values) = check(sums, width, padded, codes, n_out);
    assert_eq!(
        dy.len(),
        rows * n_out,
        "add_coded_gradients: dy holds {} floats, not {rows} rows of {n_out}",
        dy.len()
    );
    assert!(max_code(codes) < values, "add_coded_gradients: a code picks no entry of the table");
    match isa() {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: AVX2 is present; the shapes and every code were checked.
        Isa::Avx2 | Isa::Avx512 => unsafe { avx2::add_gradients(sums, width, padded, codes, dy, n_out) },
        _ => add_gradients_portable(sums, width, padded, codes, dy, n_out),
    }
}

/// The rows of `codes` and the values the table holds, after the shape checks.
fn check(table: &[f32], width: usize, padded: usize, codes: &[u8], n_out: usize) -> (usize, usize) {
    assert!(
        padded > 0 && padded.is_multiple_of(8) && n_out <= padded,
        "coded tables: {padded} padded floats for {n_out}"
    );
    assert!(
        width > 0 && table.len().is_multiple_of(width * padded),
        "coded tables: not whole rows of {width} entries"
    );
    assert!(codes.len().is_multiple_of(width), "coded tables: not whole rows of {width} codes");
    (codes.len() / width, table.len() / (width * padded))
}

fn max_code(codes: &[u8]) -> usize {
    usize::from(codes.iter().copied().max().unwrap_or(0))
}

/// The lanes of an 8-float chunk that hold one of `n_out` outputs.
fn chunk_lanes(n_out: usize, chunk: usize) -> usize {
    n_out.saturating_sub(chunk * 8).min(8)
}

/// Calls `row(r, its codes)` for every row of `codes` (`width` a row) that
/// `skip` does not name, after checking that each of its codes is below
/// `values`: both paths look rows up through here, so the vector path's
/// unchecked loads rest on this one check.
#[inline(always)]
fn for_looked_up_rows(
    codes: &[u8],
    width: usize,
    skip: &[usize],
    values: usize,
    mut row: impl FnMut(usize, &[u8]),
) {
    let mut skip = skip.iter().peekable();
    for (r, codes) in codes.chunks_exact(width).enumerate() {
        if skip.next_if_eq(&&r).is_none() {
            assert!(
                max_code(codes) < values,
                "add_coded_rows: a code of row {r} picks no entry of the table"
            );
            row(r, codes);
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn add_rows_portable(
    table: &[f32],
    width: usize,
    padded: usize,
    codes: &[u8],
    skip: &[usize],
    out: &mut [f32],
    n_out: usize,
    values: usize,
) {
    for_looked_up_rows(codes, width, skip, values, |r, codes| {
        let out = &mut out[r * n_out..(r + 1) * n_out];
        for chunk in 0..padded / 8 {
            let mut acc = [0f32; 8];
            for (column, &code) in codes.iter().enumerate() {
                let at = (usize::from(code) * width + column) * padded + chunk * 8;
                for (a, v) in acc.iter_mut().zip(&table[at..at + 8]) {
                    *a += v;
                }
            }
            let lanes = chunk_lanes(n_out, chunk);
            for (v, a) in out[chunk * 8..chunk * 8 + lanes].iter_mut().zip(acc) {
                *v += a;
            }
        }
    });
}

fn add_gradients_portable(
    sums: &mut [f32],
    width: usize,
    padded: usize,
    codes: &[u8],
    dy: &[f32],
    n_out: usize,
) {
    for (r, codes) in codes.chunks_exact(width).enumerate() {
        for chunk in 0..padded / 8 {
            // The row's gradient in this chunk's lanes, zero past `n_out`.
            let mut d = [0f32; 8];
            let lanes = chunk_lanes(n_out, chunk);
            d[..lanes].copy_from_slice(&dy[r * n_out + chunk * 8..][..lanes]);
            for (column, &code) in codes.iter().enumerate() {
                let at = (usize::from(code) * width + column) * padded + chunk * 8;
                for (s, d) in sums[at..at + 8].iter_mut().zip(d) {
                    *s += d;
                }
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use std::arch::x86_64::*;

    use std::cell::RefCell;

    use super::{chunk_lanes, for_looked_up_rows};

    /// The mask of [`chunk_lanes`]: the lanes that hold one of `n_out` outputs.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn lanes_of(n_out: usize, chunk: usize) -> __m256i {
        let lanes = chunk_lanes(n_out, chunk) as i32;
        _mm256_cmpgt_epi32(_mm256_set1_epi32(lanes), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7))
    }

    /// Rows looked up side by side: a row's sum is one chain of adds, so
    /// one row at a time waits on each add's latency.
    const SIDE_BY_SIDE: usize = 4;

    /// Rows from which the table is first laid out again for the lookups
    /// (below); a team decision's few rows read it where it lies.
    const RELAID_MIN_ROWS: usize = 16;

    /// Rows looked up side by side in the relaid table: eight chains fill
    /// both add ports through the adds' latency.
    const RELAID_SIDE_BY_SIDE: usize = 8;

    thread_local! {
        /// The table relaid, kept between calls so a warm update allocates nothing.
        static RELAID: RefCell<Vec<f32>> = const { RefCell::new(Vec::new()) };
    }

    /// # Safety
    ///
    /// AVX2 must be present, and the shapes those `add_coded_rows` checks.
    #[target_feature(enable = "avx2")]
    #[allow(clippy::too_many_arguments)]
    pub(super) unsafe fn add_rows(
        table: &[f32],
        width: usize,
        padded: usize,
        codes: &[u8],
        skip: &[usize],
        out: &mut [f32],
        n_out: usize,
        values: usize,
    ) {
        if codes.len() / width >= RELAID_MIN_ROWS + skip.len() {
            // SAFETY: the caller's contract.
            return unsafe { add_rows_relaid(table, width, padded, codes, skip, out, n_out, values) };
        }
        let (pt, pc, po) = (table.as_ptr(), codes.as_ptr(), out.as_mut_ptr());
        let entry = |chunk: usize, column: usize, code: usize| (code * width + column) * padded + chunk * 8;
        in_groups::<SIDE_BY_SIDE>(
            codes,
            width,
            skip,
            values,
            // SAFETY (both): the rows' codes were checked as they came.
            |group| unsafe { add_chains(pt, entry, padded / 8, width, pc, group, po, n_out) },
            |r| unsafe { add_chains(pt, entry, padded / 8, width, pc, [r], po, n_out) },
        );
    }

    /// Calls `group` with the looked-up rows of `codes` (see
    /// [`for_looked_up_rows`]) `R` at a time, in order, and `one` with each
    /// row left over.
    #[inline(always)]
    fn in_groups<const R: usize>(
        codes: &[u8],
        width: usize,
        skip: &[usize],
        values: usize,
        mut group: impl FnMut([usize; R]),
        mut one: impl FnMut(usize),
    ) {
        let (mut rows, mut filled) = ([0usize; R], 0);
        for_looked_up_rows(codes, width, skip, values, |r, _| {
            rows[filled] = r;
            filled += 1;
            if filled == R {
                group(rows);
                filled = 0;
            }
        });
        rows[..filled].iter().for_each(|&r| one(r));
    }

    /// The pairs (index in the table, index in its relaid copy) of every
    /// 8-float piece of a table of `values × width` entries of `padded`
    /// floats: the copy holds entry piece `((chunk · width + column) ·
    /// values + code) · 8`.
    fn relaid_pieces(width: usize, padded: usize, values: usize) -> impl Iterator<Item = (usize, usize)> {
        (0..padded / 8).flat_map(move |chunk| {
            (0..width).flat_map(move |column| {
                (0..values).map(move |code| {
                    (
                        (code * width + column) * padded + chunk * 8,
                        ((chunk * width + column) * values + code) * 8,
                    )
                })
            })
        })
    }

    /// [`add_rows`] through the table laid out chunk by chunk, column by
    /// column, value by value (entry `((chunk · width + column) · values +
    /// code) · 8`): a lookup's address is then the column's pointer plus
    /// the code times 32 bytes, a shift, where the table's own layout costs
    /// two multiplies by run-time strides a lookup, and the multiplier
    /// bounded the loop. The relaying copies the table once (a few thousand
    /// floats against the rows' lookups); each row's chain of adds is the
    /// same, so are the bits.
    ///
    /// # Safety
    ///
    /// As [`add_rows`].
    #[target_feature(enable = "avx2")]
    #[allow(clippy::too_many_arguments)]
    unsafe fn add_rows_relaid(
        table: &[f32],
        width: usize,
        padded: usize,
        codes: &[u8],
        skip: &[usize],
        out: &mut [f32],
        n_out: usize,
        values: usize,
    ) {
        let chunks = padded / 8;
        // Taken out of its slot, so no closure (compiled without AVX2) holds the loops.
        let mut relaid = RELAID.with_borrow_mut(std::mem::take);
        relaid.clear();
        relaid.resize(table.len(), 0.0);
        for (from, to) in relaid_pieces(width, padded, values) {
            relaid[to..to + 8].copy_from_slice(&table[from..from + 8]);
        }
        let (pt, pc, po) = (relaid.as_ptr(), codes.as_ptr(), out.as_mut_ptr());
        let entry =
            |chunk: usize, column: usize, code: usize| (chunk * width + column) * values * 8 + code * 8;
        in_groups::<RELAID_SIDE_BY_SIDE>(
            codes,
            width,
            skip,
            values,
            // SAFETY (both): the rows' codes were checked as they came.
            |group| unsafe { add_chains(pt, entry, chunks, width, pc, group, po, n_out) },
            |r| unsafe { add_chains(pt, entry, chunks, width, pc, [r], po, n_out) },
        );
        RELAID.with_borrow_mut(|slot| *slot = relaid);
    }

    /// Rows `rows` of either lookup path, their chains side by side:
    /// `entry(chunk, column, code)` is the offset of the table's piece from
    /// `pt`, the one thing the two layouts do differently.
    ///
    /// # Safety
    ///
    /// Called from AVX2 code only; for every code of the rows, each piece
    /// `entry` gives lies inside the table at `pt`, and `out` holds the rows.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    unsafe fn add_chains<const R: usize>(
        pt: *const f32,
        entry: impl Fn(usize, usize, usize) -> usize,
        chunks: usize,
        width: usize,
        pc: *const u8,
        rows: [usize; R],
        po: *mut f32,
        n_out: usize,
    ) {
        // SAFETY: the caller's contract; the masked lanes of `out` are each
        // row's first `n_out`.
        unsafe {
            let row_codes = rows.map(|r| pc.add(r * width));
            for chunk in 0..chunks {
                let mut acc = [_mm256_setzero_ps(); R];
                for column in 0..width {
                    for (acc, codes) in acc.iter_mut().zip(&row_codes) {
                        let code = usize::from(*codes.add(column));
                        *acc = _mm256_add_ps(*acc, _mm256_loadu_ps(pt.add(entry(chunk, column, code))));
                    }
                }
                let mask = lanes_of(n_out, chunk);
                for (acc, &r) in acc.iter().zip(&rows) {
                    let at = po.add(r * n_out + chunk * 8);
                    _mm256_maskstore_ps(at, mask, _mm256_add_ps(_mm256_maskload_ps(at, mask), *acc));
                }
            }
        }
    }

    /// # Safety
    ///
    /// AVX2 must be present, the shapes those `add_coded_gradients` checks,
    /// and every code below the table's values.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn add_gradients(
        sums: &mut [f32],
        width: usize,
        padded: usize,
        codes: &[u8],
        dy: &[f32],
        n_out: usize,
    ) {
        if codes.len() / width >= RELAID_MIN_ROWS {
            // SAFETY: the caller's contract.
            return unsafe { add_gradients_relaid(sums, width, padded, codes, dy, n_out) };
        }
        let (ps, pd) = (sums.as_mut_ptr(), dy.as_ptr());
        for (r, codes) in codes.chunks_exact(width).enumerate() {
            for chunk in 0..padded / 8 {
                // SAFETY: the masked lanes of `dy` are row r's first
                // `n_out`, and every code picks an entry of `sums`.
                unsafe {
                    let d = _mm256_maskload_ps(pd.add(r * n_out + chunk * 8), lanes_of(n_out, chunk));
                    for (column, &code) in codes.iter().enumerate() {
                        let at = ps.add((usize::from(code) * width + column) * padded + chunk * 8);
                        _mm256_storeu_ps(at, _mm256_add_ps(_mm256_loadu_ps(at), d));
                    }
                }
            }
        }
    }

    /// [`add_gradients`] into a copy of `sums` laid out as
    /// [`add_rows_relaid`]'s table, copied back at the end: every entry still
    /// adds the rows' gradients in row order, one chain, so the same bits,
    /// with a shift where two multiplies bounded each entry's address.
    ///
    /// # Safety
    ///
    /// As [`add_gradients`].
    #[target_feature(enable = "avx2")]
    unsafe fn add_gradients_relaid(
        sums: &mut [f32],
        width: usize,
        padded: usize,
        codes: &[u8],
        dy: &[f32],
        n_out: usize,
    ) {
        let (chunks, values) = (padded / 8, sums.len() / (width * padded));
        let mut relaid = RELAID.with_borrow_mut(std::mem::take);
        relaid.clear();
        relaid.resize(sums.len(), 0.0);
        for (from, to) in relaid_pieces(width, padded, values) {
            relaid[to..to + 8].copy_from_slice(&sums[from..from + 8]);
        }
        let (ps, pd) = (relaid.as_mut_ptr(), dy.as_ptr());
        for (r, codes) in codes.chunks_exact(width).enumerate() {
            for chunk in 0..chunks {
                // SAFETY: the masked lanes of `dy` are row r's first
                // `n_out`, and every code is below `values` (checked), so
                // each entry lies in the relaid copy.
                unsafe {
                    let d = _mm256_maskload_ps(pd.add(r * n_out + chunk * 8), lanes_of(n_out, chunk));
                    let mut column_at = ps.add(chunk * width * values * 8);
                    for &code in codes {
                        let at = column_at.add(usize::from(code) * 8);
                        _mm256_storeu_ps(at, _mm256_add_ps(_mm256_loadu_ps(at), d));
                        column_at = column_at.add(values * 8);
                    }
                }
            }
        }
        for (to, from) in relaid_pieces(width, padded, values) {
            sums[to..to + 8].copy_from_slice(&relaid[from..from + 8]);
        }
        RELAID.with_borrow_mut(|slot| *slot = relaid);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(i: usize, salt: usize) -> f32 {
        let h = (i.wrapping_mul(2_654_435_761) ^ salt.wrapping_mul(40_503)) % 20_011;
        h as f32 / 7_001.0 - 1.4
    }

    /// Every path the CPU has against the portable one, bit for bit, and
    /// the portable one against the sums spelled out: tables of 3 values,
    /// outputs that fill a vector, leave padding or take two, rows skipped
    /// (holding a code past the table, as the learner's uncoded rows do).
    #[test]
    fn every_path_gives_the_bits_of_the_chains_in_order() {
        let mut paths: Vec<Isa> = vec![Isa::Portable];
        #[cfg(target_arch = "x86_64")]
        if Isa::Avx2.is_supported() {
            paths.push(Isa::Avx2);
        }
        for (width, n_out, rows) in [
            (1usize, 7usize, 1usize),
            (5, 8, 6),
            (136, 7, 33),
            (136, 7, 70),
            (9, 9, 17),
            (9, 17, 40),
            (4, 16, 2),
            (3, 1, 0),
        ] {
            let padded = n_out.div_ceil(8) * 8;
            let table: Vec<f32> = (0..3 * width * padded).map(|i| value(i, 1)).collect();
            let skip: Vec<usize> = (0..rows).filter(|r| r % 5 == 3).collect();
            let codes: Vec<u8> = (0..rows * width)
                .map(|i| if skip.contains(&(i / width)) && i % 2 == 0 { u8::MAX } else { (i * 7 % 3) as u8 })
                .collect();
            let base: Vec<f32> = (0..rows * n_out).map(|i| value(i, 2)).collect();
            let dy: Vec<f32> = (0..rows * n_out).map(|i| value(i, 3)).collect();
            let looked_up: Vec<u8> = codes.iter().map(|&c| if c == u8::MAX { 1 } else { c }).collect();

            let mut want = base.clone();
            for r in (0..rows).filter(|r| !skip.contains(r)) {
                for o in 0..n_out {
                    let mut sum = 0f32;
                    for c in 0..width {
                        sum += table[(usize::from(codes[r * width + c]) * width + c) * padded + o];
                    }
                    want[r * n_out + o] += sum;
                }
            }
            let mut want_grad = table.clone();
            for r in 0..rows {
                for c in 0..width {
                    for o in 0..padded {
                        let d = if o < n_out { dy[r * n_out + o] } else { 0.0 };
                        want_grad[(usize::from(looked_up[r * width + c]) * width + c) * padded + o] += d;
                    }
                }
            }
            for &path in &paths {
                let mut out = base.clone();
                let mut grad = table.clone();
                let values = 3;
                match path {
                    #[cfg(target_arch = "x86_64")]
                    // SAFETY: AVX2 checked above; the shapes are the checks'.
                    Isa::Avx2 => unsafe {
                        avx2::add_rows(&table, width, padded, &codes, &skip, &mut out, n_out, values);
                        avx2::add_gradients(&mut grad, width, padded, &looked_up, &dy, n_out);
                    },
                    _ => {
                        add_rows_portable(&table, width, padded, &codes, &skip, &mut out, n_out, values);
                        add_gradients_portable(&mut grad, width, padded, &looked_up, &dy, n_out);
                    }
                }
                let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                let shape = format!("{path}, width {width}, {n_out} outputs, {rows} rows");
                assert_eq!(bits(&out), bits(&want), "lookups on {shape}");
                assert_eq!(bits(&grad), bits(&want_grad), "gradients on {shape}");
            }
            // The dispatched entry points take the same shapes.
            let mut out = base.clone();
            add_coded_rows(&table, width, padded, &codes, &skip, &mut out, n_out);
            assert_eq!(
                out.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                want.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
            );
        }
    }

    #[test]
    #[should_panic(expected = "picks no entry")]
    fn a_looked_up_code_past_the_table_panics_on_every_path() {
        let table = vec![0f32; 2 * 3 * 8];
        let mut out = vec![0f32; 2 * 7];
        // Row 1 is looked up and holds code 2 of a table of 2 values.
        add_coded_rows(&table, 3, 8, &[0, 1, 0, 1, 2, 0], &[], &mut out, 7);
    }
}
