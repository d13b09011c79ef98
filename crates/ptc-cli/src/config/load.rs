//! [`load`]: reads a configuration file; a parse error names the line and
//! the key as the file writes it (`gain.eta`, `law.kind`).

use super::schema::Config;
use ptc_sim::dynamic::BuildError;
use std::path::Path;

/// Reads and parses a config file.
///
/// A parse error names the file, the line and the key there with its table
/// (`FILE: line 17: gain.eta = "sometimes": must be ...`, `FILE: line 10,
/// law.foo: unknown field ...`), or the table when the error is about a
/// whole table (`FILE: line 7, in [gain]: missing field ...`).
pub fn load(path: &Path) -> Result<Config, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let cfg: Config = toml::from_str(&text).map_err(|e| {
        let file = path.display();
        match e.span() {
            Some(s) => {
                let at = key_in_table(&text, s.start, e.message()).unwrap_or(s.start);
                format!("{file}: {}", located(&text, at, e.message()))
            }
            None => format!("{file}: {}", e.message()),
        }
    })?;
    if !(1..=ptc_sim::dispatch::N_MAX).contains(&cfg.n) {
        return Err(BuildError::UnsupportedOrder(cfg.n).to_string());
    }
    Ok(cfg)
}

/// `message` about the text at byte `start`, prefixed with its line and
/// its key or table.
fn located(text: &str, start: usize, message: &str) -> String {
    let before = text.get(..start).unwrap_or_default();
    let line_no = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line = text
        .get(line_start..)
        .and_then(|rest| rest.lines().next())
        .unwrap_or_default();
    let table = header(line).or_else(|| {
        let above = text.get(..line_start).unwrap_or_default();
        above.lines().rev().find_map(header)
    });
    match (key(line), table) {
        (Some(k), _) => {
            let full = table.map_or_else(|| k.to_string(), |t| format!("{t}.{k}"));
            match message.strip_prefix(k).filter(|m| m.starts_with(" = ")) {
                Some(rest) => format!("line {line_no}: {full}{rest}"),
                None => format!("line {line_no}, {full}: {message}"),
            }
        }
        (None, Some(t)) => format!("line {line_no}, in [{t}]: {message}"),
        (None, None) => format!("line {line_no}: {message}"),
    }
}

/// Where the key a message is about starts, when the parser's span is a
/// whole table's (its header): the tables of a `kind = ...` enum (`[law]`,
/// `[mode]`, `[plant]`, ...) are read through a buffer that keeps no
/// position of their keys. The key is found in the table's lines by the
/// message: `unknown field `foo`` names it; `invalid type: string "x"`,
/// `integer `3``, `floating point `1.5``, `boolean `true``, `sequence` and
/// `invalid value: ...` give its value, matched against the text after
/// `=`. `None` when the span is not a header or no line of the table matches
/// (the first one if several do).
fn key_in_table(text: &str, start: usize, message: &str) -> Option<usize> {
    let before = text.get(..start)?;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let rest = text.get(line_start..)?;
    let mut lines = rest.split_inclusive('\n');
    header(lines.next()?)?;
    let unknown = message
        .strip_prefix("unknown field `")
        .and_then(|m| m.split('`').next());
    let value = value_in(message);
    let mut at = line_start + rest.lines().next().map_or(0, |l| l.len() + 1);
    for line in lines {
        if header(line).is_some() {
            break;
        }
        if let Some(k) = key(line) {
            let v = code(line).split_once('=').map(|(_, v)| v.trim());
            let hit = unknown.is_some_and(|u| u == k)
                || (unknown.is_none() && value.as_ref().is_some_and(|want| v.is_some_and(want)));
            if hit {
                return Some(at + line.len() - line.trim_start().len());
            }
        }
        at += line.len();
    }
    None
}

/// A test of a value's text for the value a serde message quotes.
type ValueTest = Box<dyn Fn(&str) -> bool>;

/// The value an `invalid type` / `invalid value` message is about.
fn value_in(message: &str) -> Option<ValueTest> {
    let m = message
        .strip_prefix("invalid type: ")
        .or_else(|| message.strip_prefix("invalid value: "))?;
    let (what, _) = m.split_once(", expected").unwrap_or((m, ""));
    if let Some(s) = what.strip_prefix("string ") {
        let s = s.to_string();
        return Some(Box::new(move |v: &str| {
            v == s || v.trim_matches('\'') == s.trim_matches('"')
        }));
    }
    for kind in ["integer ", "floating point ", "boolean "] {
        if let Some(lit) = what.strip_prefix(kind) {
            let lit = lit.trim_matches('`').to_string();
            return Some(Box::new(move |v: &str| {
                v == lit
                    || (v
                        .parse::<f64>()
                        .ok()
                        .is_some_and(|a| Some(a) == lit.parse::<f64>().ok()))
            }));
        }
    }
    match what {
        "sequence" => Some(Box::new(|v: &str| v.starts_with('['))),
        "map" => Some(Box::new(|v: &str| v.starts_with('{'))),
        _ => None,
    }
}

/// The part of a line before its comment.
fn code(line: &str) -> &str {
    line.split('#').next().unwrap_or_default().trim()
}

/// The table a `[table]` header line opens.
fn header(line: &str) -> Option<&str> {
    let l = code(line);
    l.strip_prefix('[')?.strip_suffix(']').map(str::trim)
}

/// The key a `key = value` line sets.
fn key(line: &str) -> Option<&str> {
    let (k, _) = code(line).split_once('=')?;
    let k = k.trim();
    let bare = |c: char| c.is_ascii_alphanumeric() || "_-.".contains(c);
    (!k.is_empty() && k.chars().all(bare)).then_some(k)
}

#[cfg(test)]
mod tests {
    use super::{key_in_table, located};

    const TEXT: &str = "n = 2\n[law]\nkind = \"x\"\n[gain] # the gain\neta = \"sometimes\"\n";

    #[test]
    fn an_error_names_its_line_and_key_with_the_table() {
        let at = |s: &str| TEXT.find(s).unwrap_or(TEXT.len());
        assert_eq!(
            located(TEXT, at("\"some"), "eta = \"sometimes\": must be a number"),
            "line 5: gain.eta = \"sometimes\": must be a number"
        );
        assert_eq!(
            located(TEXT, at("\"x\""), "unknown variant `x`"),
            "line 3, law.kind: unknown variant `x`"
        );
        assert_eq!(
            located(TEXT, at("[gain]"), "missing field `tc`"),
            "line 4, in [gain]: missing field `tc`"
        );
        assert_eq!(located(TEXT, at("2"), "bad"), "line 1, n: bad");
    }

    /// A table read through a buffer (`[law]`, `[mode]`, ...) has its
    /// errors' spans at its header: the key is found by the message.
    #[test]
    fn an_error_at_a_table_header_points_at_its_key() {
        let text = "n = 3\n[law]\nkind = \"linear\"\nk = \"abc\"\nfoo = 1\n[gain]\ntc = 1.0\n";
        let head = text.find("[law]").unwrap_or(0);
        let msg = |m: &str| {
            let at = key_in_table(text, head, m).unwrap_or(head);
            located(text, at, m)
        };
        assert_eq!(
            msg("invalid type: string \"abc\", expected a sequence"),
            "line 4, law.k: invalid type: string \"abc\", expected a sequence"
        );
        assert_eq!(
            msg("unknown field `foo`, expected `k`"),
            "line 5, law.foo: unknown field `foo`, expected `k`"
        );
        assert_eq!(
            msg("invalid type: integer `1`, expected a string"),
            "line 5, law.foo: invalid type: integer `1`, expected a string"
        );
        // No key of the table holds the value, or no key is named: the header.
        assert_eq!(
            msg("missing field `k`"),
            "line 2, in [law]: missing field `k`"
        );
        assert_eq!(
            key_in_table(text, head, "invalid type: map, expected f64"),
            None
        );
        // A span that is not a header is left alone.
        assert_eq!(
            key_in_table(text, text.find("1.0").unwrap_or(0), "unknown field `tc`"),
            None
        );
        assert_eq!(located("= =", 0, "bad"), "line 1: bad");
    }
}
