//! The `ptc simulate` / `ptc sweep` configuration file (TOML), documented in
//! `docs/config.md`; examples in `examples/config/`.
//!
//! The tables `[law]`, `[gain]`, `w_l`, `[mode]`, `[disturbance]`, `[plant]` and `[reference]` are
//! the run-time layer's own types ([`ptc_sim::dynamic`],
//! [`ptc_sim::disturbance::BuiltinDisturbance`]), so a law the layer knows
//! is a law the file can name. Unknown keys are rejected.
//!
//! | concept | file |
//! |---|---|
//! | the file's schema | `schema.rs` (`Config`) |
//! | `[sim]`: the integration settings | `sim_settings.rs` |
//! | `[output]`: what `simulate` writes | `output_settings.rs` |
//! | reading a file, with the line and table of an error | `load.rs` ([`load()`]) |
//! | the controller, disturbance and simulator of a file | `run_setup.rs` ([`RunSetup`]) |

mod load;
mod output_settings;
mod run_setup;
mod schema;
mod sim_settings;

pub use load::load;
pub use output_settings::CsvRows;
pub use run_setup::RunSetup;
pub use schema::Config;
