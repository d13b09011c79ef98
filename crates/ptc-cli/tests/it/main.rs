//! Integration tests of the `ptc` command line.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing,
    missing_docs
)]

mod common;

mod arguments;
mod design;
mod messages;
mod plants;
mod reproduce;
mod simulate;
mod sweep;
