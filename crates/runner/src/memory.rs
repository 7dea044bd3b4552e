//! What a run would allocate, estimated from its configuration before
//! anything is allocated, against the memory the machine has: a refusal
//! with the figure beats an abort from a failed allocation, and a run that
//! takes every last byte leaves the machine swapping. So a run may use at
//! most 80 % of the available memory unless `MVPM_MEMORY_LIMIT` sets the
//! figure by hand.

use std::fmt::Write as _;

use anyhow::{Result, bail};

/// The environment variable that overrides the memory a run may use, in
/// bytes or with a K, M, G or T suffix (powers of 1000).
pub const LIMIT_VAR: &str = "MVPM_MEMORY_LIMIT";

/// The environment variable that stands for the machine's available
/// memory (`MemAvailable` of /proc/meminfo otherwise): for a container
/// whose limit /proc does not show, and for tests.
pub const AVAILABLE_VAR: &str = "MVPM_MEMORY_AVAILABLE";

/// The share of the available memory a run may take: the rest is the
/// margin for the estimate's error, the page cache and the other processes.
pub const HEADROOM_FRACTION: f64 = 0.8;

/// What a run may use, and where the figure comes from.
#[derive(Debug, Clone, PartialEq)]
pub struct Limit {
    pub bytes: u128,
    /// "8.0 GB MVPM_MEMORY_LIMIT", "19.0 GB allowed (80 % of 23.8 GB available)".
    pub source: String,
}

/// Bytes a run may use: `MVPM_MEMORY_LIMIT` when set, else 80 % of the
/// machine's available memory, else no limit.
pub fn limit() -> Result<Option<Limit>> {
    if let Ok(text) = std::env::var(LIMIT_VAR) {
        let bytes = parse_size(&text)?;
        return Ok(Some(Limit { bytes, source: format!("{} {LIMIT_VAR}", human(bytes)) }));
    }
    let available = match std::env::var(AVAILABLE_VAR) {
        Ok(text) => Some(parse_size(&text)?),
        Err(_) => std::fs::read_to_string("/proc/meminfo").ok().and_then(|meminfo| {
            meminfo.lines().find_map(|line| {
                let kib = line.strip_prefix("MemAvailable:")?.trim().strip_suffix("kB")?.trim();
                kib.parse::<u128>().ok().map(|k| k * 1024)
            })
        }),
    };
    Ok(available.map(|available| {
        let bytes = (available as f64 * HEADROOM_FRACTION) as u128;
        let source = format!(
            "{} allowed ({:.0} % of {} available)",
            human(bytes),
            HEADROOM_FRACTION * 100.0,
            human(available)
        );
        Limit { bytes, source }
    }))
}

/// "12.5G", "800M", "1000000" → bytes.
pub fn parse_size(text: &str) -> Result<u128> {
    let text = text.trim();
    let (number, scale) = match text.char_indices().last() {
        Some((at, unit)) if unit.is_ascii_alphabetic() => {
            let scale = match unit.to_ascii_uppercase() {
                'K' => 1e3,
                'M' => 1e6,
                'G' => 1e9,
                'T' => 1e12,
                _ => bail!(
                    "{text}: expected bytes, or a number with K, M, G or T ({LIMIT_VAR}, {AVAILABLE_VAR})"
                ),
            };
            (&text[..at], scale)
        }
        _ => (text, 1.0),
    };
    match number.trim().parse::<f64>() {
        Ok(n) if n.is_finite() && n >= 0.0 => Ok((n * scale) as u128),
        _ => bail!("{text}: expected bytes, or a number with K, M, G or T ({LIMIT_VAR}, {AVAILABLE_VAR})"),
    }
}

/// A human figure: "12.1 GB".
pub fn human(bytes: u128) -> String {
    let b = bytes as f64;
    match b {
        b if b >= 1e12 => format!("{:.1} TB", b / 1e12),
        b if b >= 1e9 => format!("{:.1} GB", b / 1e9),
        b if b >= 1e6 => format!("{:.1} MB", b / 1e6),
        b => format!("{:.0} KB", b / 1e3),
    }
}

/// One part of an estimate: what it is, its bytes, and the key that shrinks it.
#[derive(Debug, Clone)]
pub struct Part {
    pub what: String,
    pub bytes: u128,
    pub lower: &'static str,
}

/// Refuses when the parts add up to more than the limit, naming the
/// largest part, its figure and what to lower. Returns the total and the
/// limit, for the line a large run prints before it allocates.
pub fn check(parts: &[Part]) -> Result<(u128, Option<Limit>)> {
    let limit = limit()?;
    let total: u128 = parts.iter().map(|p| p.bytes).sum();
    let Some(allowed) = limit.as_ref().filter(|l| total > l.bytes) else { return Ok((total, limit)) };
    let Some(largest) = parts.iter().max_by_key(|p| p.bytes) else { return Ok((total, limit)) };
    let mut message = format!("{} needs {}", largest.what, human(largest.bytes));
    if parts.len() > 1 {
        let _ = write!(message, " of the {} this run needs", human(total));
    }
    let more =
        if std::env::var(LIMIT_VAR).is_ok() { String::new() } else { format!(" (or set {LIMIT_VAR})") };
    bail!("{message}; {}: lower {}{more}", allowed.source, largest.lower)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_with_units() {
        assert_eq!(parse_size("12.5G").unwrap(), 12_500_000_000);
        assert_eq!(parse_size("800m").unwrap(), 800_000_000);
        assert_eq!(parse_size("1000").unwrap(), 1000);
        assert!(parse_size("lots").is_err());
        assert_eq!(human(12_100_000_000), "12.1 GB");
    }
}
