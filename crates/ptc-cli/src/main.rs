//! `ptc`: reproduce the paper's examples, simulate a configured closed loop,
//! design the gain, sweep initial states.
//!
//! A command-line parsing error is printed as clap renders it (the message,
//! the usage line, the help hint) with exit code 2; every other error is one
//! line on stderr with exit code 1.

mod common;
mod config;
mod design;
mod output_files;
mod plant_figure;
mod plant_run;
mod reproduce;
mod reproduce_plants;
mod simulate;
mod sweep;
mod timed_run;
mod worst_case;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// Predefined-time controllers (Gómez-Gutiérrez 2020): simulation and design.
#[derive(Debug, Parser)]
#[command(name = "ptc", version, about)]
struct Cli {
    /// What to do.
    #[command(subcommand)]
    command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    /// Runs the paper's three examples (every initial state, autonomous and
    /// redesigned laws) and writes figures, summary.md and summary.json.
    Reproduce {
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Simulates the closed loop described by a TOML file (see docs/config.md).
    Simulate {
        /// The configuration file.
        config: PathBuf,
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// The memory the run may need for its results (overrides output.max_memory;
        /// default 2GiB): bytes or a size such as 4GiB.
        #[arg(long)]
        max_memory: Option<String>,
    },
    /// Gain design: eta, the gain bound, the slack, alpha for a gain budget or a slack target.
    Design(design::DesignArgs),
    /// Empirical UBST over a box of initial states.
    Sweep(sweep::SweepArgs),
    /// The slowest-settling initial state (and disturbance) of a box: a global search.
    WorstCase(worst_case::WorstCaseArgs),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            // --help and --version are not errors. A parser error is printed
            // whole: what was wrong, the usage line and the help hint.
            let code = if e.use_stderr() { 2 } else { 0 };
            if e.use_stderr() {
                eprint!("{e}");
            } else {
                print!("{e}");
            }
            return ExitCode::from(code);
        }
    };
    let r = match cli.command {
        Command::Reproduce { out } => reproduce::run(&out),
        Command::Simulate {
            config,
            out,
            max_memory,
        } => simulate::run(&config, &out, max_memory.as_deref()),
        Command::Design(a) => design::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::WorstCase(a) => worst_case::run(&a),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let one_line = e.replace('\n', " ");
            eprintln!("error: {}", one_line.trim());
            ExitCode::FAILURE
        }
    }
}
