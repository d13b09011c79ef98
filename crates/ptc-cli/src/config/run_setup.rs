//! [`RunSetup`]: the controller, disturbance and simulator a configuration
//! file describes, built through [`ControllerSpec`].

use super::schema::Config;
use ptc_sim::closed_loop::SimOptions;
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::dynamic::{
    BuildError, BuiltPlant, BuiltReference, ControllerSpec, DynController, LawError, Part, SimMode,
};
use std::sync::Arc;

/// What a run of a configuration needs, validated.
pub struct RunSetup {
    /// The controller (`n = ctrl.n()`; its bound is `ctrl.info()`).
    pub ctrl: Arc<dyn DynController>,
    /// The disturbance `δ(t)`.
    pub dist: BuiltinDisturbance,
    /// The simulator options of `[sim]` (and `[mode]`'s divergence bound).
    pub opts: SimOptions,
    /// The simulator of `[mode]`.
    pub mode: SimMode,
    /// The plant of `[plant]`, checked against `n`.
    pub plant: BuiltPlant,
    /// The reference of `[reference]`.
    pub reference: BuiltReference,
}

impl RunSetup {
    /// Builds and validates the parts of `cfg`; an error names the key as
    /// the file spells it (`law.k`, `w_l`, `gain`, `mode`, ...).
    pub fn from_config(cfg: &Config) -> Result<Self, String> {
        let spec =
            ControllerSpec::from_tables(cfg.autonomous, cfg.law.clone(), cfg.gain, cfg.w_l.clone())
                .map_err(|e| message(cfg, &e))?;
        let ctrl = spec
            .order(Some(cfg.n))
            .and_then(|n| spec.build(n))
            .map_err(|e| message(cfg, &e))?;
        cfg.disturbance
            .validate()
            .map_err(|e| format!("disturbance: {e}"))?;
        let mut opts = cfg.sim.to_options()?;
        let mode = cfg
            .mode
            .to_mode(&mut opts)
            .map_err(|e| format!("mode: {e}"))?;
        let plant = cfg.plant.build().map_err(|e| format!("plant: {e}"))?;
        plant
            .check_order(cfg.n)
            .map_err(|e| format!("plant: {e} (n = {})", cfg.n))?;
        let reference = cfg
            .reference
            .build()
            .map_err(|e| format!("reference: {e}"))?;
        Ok(Self {
            ctrl,
            dist: cfg.disturbance,
            opts,
            mode,
            plant,
            reference,
        })
    }

    /// `true` unless the plant is the chain and there is no reference (the
    /// paper's runs, whose outputs are the chain's).
    pub fn uses_plant(&self) -> bool {
        !(matches!(self.plant, BuiltPlant::Chain) && self.reference.is_none())
    }
}

/// The key of the file a part of the controller is written under.
const fn key(part: Part) -> &'static str {
    match part {
        Part::Law => "law",
        Part::PostLaw => "w_l",
        Part::Gain => "gain",
        Part::Controller => "controller",
    }
}

/// A build error in the file's own words: `law.k` and `w_l` for a gain list
/// whose length is not `n`, the table's name otherwise.
fn message(cfg: &Config, e: &BuildError) -> String {
    let gains = |part: Part, have: usize, order: usize| {
        let what = match part {
            Part::Law => "law.k",
            other => key(other),
        };
        format!("{what} has {have} values but the plant order is n = {order}")
    };
    match e {
        BuildError::Law {
            part,
            error: LawError::GainCount { have, order },
        } => gains(*part, *have, *order),
        BuildError::Law { part, error } => format!("{}: {error}", key(*part)),
        BuildError::Core { part, error } => format!("{}: {error}", key(*part)),
        BuildError::OrderMismatch {
            name,
            order,
            other: "n",
            other_order,
        } if *name == "post_law" || cfg.law.fixed_order().is_none() => {
            let part = if *name == "post_law" {
                Part::PostLaw
            } else {
                Part::Law
            };
            gains(part, *order, *other_order)
        }
        other => other.to_string(),
    }
}
