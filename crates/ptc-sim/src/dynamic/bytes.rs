//! Memory sizes as the run-time layer reads and prints them: [`parse_bytes`]
//! (`"2GiB"`, `"2147483648"`) and [`fmt_bytes`] (`"11.3 GiB"`).

/// `bytes` for a message: `"11.3 GiB"`, `"512.0 MiB"`, `"12.0 KiB"`,
/// `"100 B"`.
pub fn fmt_bytes(bytes: u64) -> String {
    const KIB: f64 = 1024.0;
    let b = bytes as f64;
    if b >= KIB * KIB * KIB {
        format!("{:.1} GiB", b / (KIB * KIB * KIB))
    } else if b >= KIB * KIB {
        format!("{:.1} MiB", b / (KIB * KIB))
    } else if b >= KIB {
        format!("{:.1} KiB", b / KIB)
    } else {
        format!("{bytes} B")
    }
}

/// Reads a memory size: a number of bytes (`"2147483648"`, `"2e9"`) or a
/// number with a unit, binary (`KiB`, `MiB`, `GiB`, `TiB`) or decimal
/// (`kB`, `MB`, `GB`, `TB`), case-insensitive, spaces allowed (`"2 GiB"`,
/// `"512MiB"`). The size must be finite, `>= 1` byte and at most
/// `u64::MAX`.
///
/// ```
/// use ptc_sim::dynamic::parse_bytes;
/// assert_eq!(parse_bytes("2GiB"), Ok(2 << 30));
/// assert_eq!(parse_bytes("1.5 kB"), Ok(1500));
/// assert!(parse_bytes("-1").is_err());
/// ```
pub fn parse_bytes(s: &str) -> Result<u64, String> {
    let t = s.trim();
    let split = t
        .find(|c: char| c.is_ascii_alphabetic() && c != 'e' && c != 'E')
        .unwrap_or(t.len());
    let (num, unit) = t.split_at(split);
    let scale: f64 = match unit.trim().to_ascii_lowercase().as_str() {
        "" | "b" => 1.0,
        "kib" => 1024.0,
        "mib" => 1024.0 * 1024.0,
        "gib" => 1024.0 * 1024.0 * 1024.0,
        "tib" => 1024.0 * 1024.0 * 1024.0 * 1024.0,
        "kb" => 1e3,
        "mb" => 1e6,
        "gb" => 1e9,
        "tb" => 1e12,
        other => {
            return Err(format!(
                "{s:?}: unknown unit {other:?} (expected B, KiB, MiB, GiB, TiB, kB, MB, GB or TB)"
            ))
        }
    };
    let v: f64 = num
        .trim()
        .parse()
        .map_err(|_| format!("{s:?}: expected a size such as 2GiB or 2147483648"))?;
    let bytes = v * scale;
    if !(bytes.is_finite() && bytes >= 1.0 && bytes <= u64::MAX as f64) {
        return Err(format!(
            "{s:?}: the size must be finite and at least 1 byte"
        ));
    }
    Ok(bytes as u64)
}
