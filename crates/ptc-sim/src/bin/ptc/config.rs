//! The `ptc simulate` / `ptc sweep` configuration (TOML).
