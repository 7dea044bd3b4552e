//! What a run would allocate, estimated from its configuration before
//! anything is allocated, against the memory the machine has: a refusal
//! with the figure beats an abort from a failed allocation.

use std::fmt::Write as _;

use anyhow::{Result, bail};

/// The environment variable that overrides the memory a run may use, in
/// bytes or with a K, M, G or T suffix (powers of 1000).
pub const LIMIT_VAR: &str = "MVPM_MEMORY_LIMIT";

/// Bytes a run may use: `MVPM_MEMORY_LIMIT` when set, else the machine's
/// available memory (`MemAvailable` of /proc/meminfo), else no limit.
pub fn limit() -> Result<Option<u128>> {
    if let Ok(text) = std::env::var(LIMIT_VAR) {
        return parse_size(&text).map(Some);
    }
    let Ok(meminfo) = std::fs::read_to_string("/proc/meminfo") else { return Ok(None) };
    let available = meminfo.lines().find_map(|line| {
        let kib = line.strip_prefix("MemAvailable:")?.trim().strip_suffix("kB")?.trim();
        kib.parse::<u128>().ok().map(|k| k * 1024)
    });
    Ok(available)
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
                _ => bail!("{LIMIT_VAR}={text}: expected bytes, or a number with K, M, G or T"),
            };
            (&text[..at], scale)
        }
        _ => (text, 1.0),
    };
    match number.trim().parse::<f64>() {
        Ok(n) if n.is_finite() && n >= 0.0 => Ok((n * scale) as u128),
        _ => bail!("{LIMIT_VAR}={text}: expected bytes, or a number with K, M, G or T"),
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
/// largest part, its figure and what to lower.
pub fn check(parts: &[Part]) -> Result<()> {
    let Some(limit) = limit()? else { return Ok(()) };
    let total: u128 = parts.iter().map(|p| p.bytes).sum();
    if total <= limit {
        return Ok(());
    }
    let Some(largest) = parts.iter().max_by_key(|p| p.bytes) else { return Ok(()) };
    let mut message = format!("{} needs {}", largest.what, human(largest.bytes));
    if parts.len() > 1 {
        let _ = write!(message, " of the {} this run needs", human(total));
    }
    let source = if std::env::var(LIMIT_VAR).is_ok() { LIMIT_VAR } else { "available" };
    bail!("{message}; {} {source}: lower {}", human(limit), largest.lower)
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
