//! [`OutputSettings`]: the `[output]` table, what `ptc simulate` writes.

use serde::{Deserialize, Deserializer};

/// The rows of the CSV file.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CsvRows {
    /// Every accepted step (or sample).
    #[default]
    Steps,
    /// The uniform grid (`sim.grid_dt`).
    Grid,
}

/// The `[output]` table.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSettings {
    /// File stem (default: the config file's stem).
    pub name: Option<String>,
    /// `NAME.csv` (default true).
    #[serde(default = "yes")]
    pub csv: bool,
    /// Rows of the CSV (default `"steps"`).
    #[serde(default)]
    pub csv_rows: CsvRows,
    /// `NAME.json` (default true).
    #[serde(default = "yes")]
    pub json: bool,
    /// `NAME.png` (default true).
    #[serde(default = "yes")]
    pub png: bool,
    /// `NAME.svg` (default true).
    #[serde(default = "yes")]
    pub svg: bool,
    /// The memory a run may need for its results, in bytes: an integer or
    /// a size such as `"4GiB"` ([`ptc_sim::dynamic::parse_bytes`]); default
    /// [`ptc_sim::dynamic::DEFAULT_MAX_MEMORY`].
    #[serde(default, deserialize_with = "memory_size")]
    pub max_memory: Option<u64>,
}

/// `max_memory`: an integer number of bytes or a size string.
fn memory_size<'de, D: Deserializer<'de>>(d: D) -> Result<Option<u64>, D::Error> {
    struct Size;
    impl serde::de::Visitor<'_> for Size {
        type Value = Option<u64>;
        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("a size in bytes, or a string such as \"4GiB\"")
        }
        fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Self::Value, E> {
            self.visit_str(&v.to_string())
        }
        fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Self::Value, E> {
            self.visit_str(&v.to_string())
        }
        fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Self::Value, E> {
            self.visit_str(&v.to_string())
        }
        fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Self::Value, E> {
            ptc_sim::dynamic::parse_bytes(v)
                .map(Some)
                .map_err(|e| E::custom(format!("max_memory = {e}")))
        }
    }
    d.deserialize_any(Size)
}

fn yes() -> bool {
    true
}

impl Default for OutputSettings {
    fn default() -> Self {
        Self {
            name: None,
            csv: true,
            csv_rows: CsvRows::default(),
            json: true,
            png: true,
            svg: true,
            max_memory: None,
        }
    }
}
