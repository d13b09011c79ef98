//! `ptc simulate`.
use std::path::Path;
/// `ptc simulate CONFIG --out DIR`.
pub fn run(_c: &Path, _o: &Path) -> Result<(), String> {
    Err("todo".into())
}
