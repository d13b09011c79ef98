//! `ptc sweep`.
use clap::Args;
/// Arguments of `ptc sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {}
/// `ptc sweep`.
pub fn run(_a: &SweepArgs) -> Result<(), String> {
    Err("todo".into())
}
