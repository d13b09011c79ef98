//! The arguments of `ptc sweep` (and the parsers `ptc worst-case` shares):
//! the box, the state count, the disturbance family and the outputs.

use clap::Args;
use ptc_sim::disturbance::{BuiltinDisturbance, DisturbanceFamily};
use std::path::PathBuf;

/// Arguments of `ptc sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The configuration file (x0 is ignored).
    pub config: PathBuf,
    /// The box: lo1,hi1,lo2,hi2,... (2n values).
    #[arg(
        long = "box",
        value_delimiter = ',',
        allow_hyphen_values = true,
        required = true
    )]
    pub bounds: Vec<f64>,
    /// A regular grid with K points per axis (K^n states).
    #[arg(long, conflicts_with = "random", allow_negative_numbers = true, value_parser = whole_number)]
    pub grid: Option<usize>,
    /// M states uniform in the box.
    #[arg(long, requires = "seed", allow_negative_numbers = true, value_parser = whole_number)]
    pub random: Option<usize>,
    /// Seed of --random.
    #[arg(long, allow_negative_numbers = true, value_parser = seed)]
    pub seed: Option<u64>,
    /// Settling threshold.
    #[arg(long, default_value_t = 1e-6, allow_hyphen_values = true)]
    pub eps: f64,
    /// Worker threads (default or 0: all cores; at most min(4 x cores, states)).
    #[arg(long, allow_negative_numbers = true, value_parser = whole_number)]
    pub threads: Option<usize>,
    /// More settling thresholds, reported per run in the CSV: e1,e2,...
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub settle_eps: Vec<f64>,
    /// A disturbance family as a sweep dimension.
    #[command(flatten)]
    pub family: FamilyArgs,
    /// Sample periods as a sweep dimension (sampled mode): h1,h2,...
    #[arg(long = "h", value_delimiter = ',', allow_hyphen_values = true)]
    pub h: Vec<f64>,
    /// Measurement-noise amplitudes as a sweep dimension (sampled mode,
    /// seeded by its noise_seed): a1,a2,... (0: none)
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub noise: Vec<f64>,
    /// Actuator saturations as a sweep dimension (sampled mode):
    /// s1,s2,... (inf: none)
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub u_sat: Vec<f64>,
    /// Writes sweep.csv (one row per run, streamed) and sweep.json here.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// A disturbance family on the command line (replacing the config's
/// disturbance).
#[derive(Debug, Args)]
pub struct FamilyArgs {
    /// The family: sines, square or piecewise_constant.
    #[arg(long)]
    pub family: Option<String>,
    /// Its bound L (default: the config disturbance's bound).
    #[arg(long, allow_hyphen_values = true)]
    pub family_bound: Option<f64>,
    /// Its range: frequencies (sines) or periods (square) lo,hi; the piece
    /// length (piecewise_constant).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub family_range: Vec<f64>,
    /// How many members of the family each state runs under (ptc sweep).
    #[arg(long, allow_negative_numbers = true, value_parser = whole_number)]
    pub members: Option<usize>,
    /// The family's seed (ptc sweep).
    #[arg(long, default_value_t = 0, allow_negative_numbers = true, value_parser = seed)]
    pub family_seed: u64,
}

impl FamilyArgs {
    /// The family, if `--family` was given; `dist` is the config's
    /// disturbance (its bound is the default bound).
    pub fn family(&self, dist: BuiltinDisturbance) -> Result<Option<DisturbanceFamily>, String> {
        let Some(kind) = &self.family else {
            return Ok(None);
        };
        let bound = self.family_bound.unwrap_or(dist.bound());
        let range = |what: &str| match self.family_range.as_slice() {
            [lo, hi] => Ok([*lo, *hi]),
            _ => Err(format!(
                "--family {kind} needs --family-range lo,hi ({what})"
            )),
        };
        let fam = match kind.as_str() {
            "sines" => DisturbanceFamily::Sines {
                bound,
                frequency: range("frequencies")?,
            },
            "square" => DisturbanceFamily::Square {
                bound,
                period: range("periods")?,
            },
            "piecewise_constant" => match self.family_range.as_slice() {
                [interval] => DisturbanceFamily::PiecewiseConstant {
                    bound,
                    interval: *interval,
                },
                _ => return Err("--family piecewise_constant needs --family-range INTERVAL".into()),
            },
            other => {
                return Err(format!(
                    "--family {other:?}: expected sines, square or piecewise_constant"
                ))
            }
        };
        fam.validate()?;
        Ok(Some(fam))
    }
}

/// The box `--box lo1,hi1,...` of order `n` as its lower and upper bounds.
pub fn box_bounds(n: usize, bounds: &[f64]) -> Result<(Vec<f64>, Vec<f64>), String> {
    if bounds.len() != 2 * n {
        return Err(format!(
            "--box has {} values; n = {n} needs 2n = {} (lo1,hi1,lo2,hi2,...)",
            bounds.len(),
            2 * n
        ));
    }
    if bounds.iter().any(|v| !v.is_finite()) {
        return Err("--box values must be finite".into());
    }
    let (mut lo, mut hi) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for (i, pair) in bounds.chunks_exact(2).enumerate() {
        if let [l, h] = *pair {
            if l > h {
                return Err(format!("--box: axis {} has lo = {l} > hi = {h}", i + 1));
            }
            lo.push(l);
            hi.push(h);
        }
    }
    Ok((lo, hi))
}

/// A count given on the command line: a whole number `>= 0`. A negative
/// value is named as such instead of being read as a flag.
pub fn whole_number(s: &str) -> Result<usize, String> {
    if s.trim_start().starts_with('-') {
        return Err("must be a whole number >= 0, not negative".into());
    }
    s.parse::<usize>()
        .map_err(|e| format!("must be a whole number >= 0 ({e})"))
}

/// The seed of `--random`: a whole number in `0..=2^64 - 1`. A negative
/// value is named as such instead of being read as a flag.
pub fn seed(s: &str) -> Result<u64, String> {
    if s.trim_start().starts_with('-') {
        return Err("the seed must be a whole number >= 0, not negative".into());
    }
    s.parse::<u64>()
        .map_err(|e| format!("the seed must be a whole number in 0..=18446744073709551615 ({e})"))
}
