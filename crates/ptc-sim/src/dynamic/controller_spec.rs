//! [`ControllerSpec`]: a controller described by its parts, order chosen at
//! run time, and its builder.

use super::builtin_law::LawSpec;
use super::controller::{ControllerInfo, DynController, Erased};
use super::error::{BuildError, Part};
use super::law_source::LawSource;
use ptc_core::{AutonomousController, Law, PredefinedTimeController, TimeBaseGenerator};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// `η`: a value in `(0, 1]`, or `Auto`: `η = 1 − exp(−α T_f)` from the law's
/// settling bound `T_f` (Corollary 2; `1` when the bound is unknown).
///
/// Serde reads a number or the word `"auto"`; anything else is an error
/// that says so (`invalid type: sequence, expected a number in (0, 1] or
/// "auto"`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
#[serde(into = "EtaRepr")]
pub enum EtaSpec {
    /// The least `η` the law's settling bound admits.
    #[default]
    Auto,
    /// This `η`.
    Value(f64),
}

/// How `η` is written in a table.
#[derive(Serialize)]
#[serde(untagged)]
enum EtaRepr {
    Value(f64),
    Word(String),
}

impl From<EtaSpec> for EtaRepr {
    fn from(e: EtaSpec) -> Self {
        match e {
            EtaSpec::Auto => EtaRepr::Word("auto".into()),
            EtaSpec::Value(v) => EtaRepr::Value(v),
        }
    }
}

impl<'de> Deserialize<'de> for EtaSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = EtaSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a number in (0, 1] or \"auto\"")
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<EtaSpec, E> {
                Ok(EtaSpec::Value(v))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<EtaSpec, E> {
                // An integer `eta = 1` is the number 1 (exact below 2^53).
                Ok(EtaSpec::Value(v as f64))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<EtaSpec, E> {
                Ok(EtaSpec::Value(v as f64))
            }
            fn visit_str<E: serde::de::Error>(self, w: &str) -> Result<EtaSpec, E> {
                if w == "auto" {
                    Ok(EtaSpec::Auto)
                } else {
                    Err(E::custom(format!(
                        "eta = {w:?}: must be a number in (0, 1] or \"auto\""
                    )))
                }
            }
        }
        d.deserialize_any(Visitor)
    }
}

/// The time-base generator `κ(t) = η / (α (Tc − η (t − t0)))` on
/// `[t0, t0 + Tc)`, saturated at `kappa_max`.
///
/// Serde reads the `ptc` command's `[gain]` table: `tc`, `alpha` (default
/// 1), `eta` (default `"auto"`), `t0` (default 0), `kappa_max` (default:
/// ptc-core's), unknown fields rejected.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GainSpec {
    /// `Tc > 0`, the predefined upper bound of the settling time.
    pub tc: f64,
    /// `α > 0`.
    #[serde(default = "one")]
    pub alpha: f64,
    /// `η`.
    #[serde(default)]
    pub eta: EtaSpec,
    /// The start of the window.
    #[serde(default)]
    pub t0: f64,
    /// The saturation level of `κ` (`None`: ptc-core's default
    /// `η / (α Tc ε)`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kappa_max: Option<f64>,
}

fn one() -> f64 {
    1.0
}

impl GainSpec {
    /// The spec that rebuilds `g` exactly (every field explicit).
    pub fn from_generator(g: &TimeBaseGenerator<f64>) -> Self {
        Self {
            tc: g.tc(),
            alpha: g.alpha(),
            eta: EtaSpec::Value(g.eta()),
            t0: g.t0(),
            kappa_max: Some(g.kappa_max()),
        }
    }

    /// The generator for a law with settling bound `t_f` (used by
    /// [`EtaSpec::Auto`]); returns it and the `η` it uses.
    pub fn build(
        &self,
        t_f: Option<f64>,
    ) -> Result<(TimeBaseGenerator<f64>, f64), ptc_core::Error> {
        let eta = match self.eta {
            EtaSpec::Auto => ptc_core::design::eta(self.alpha, t_f.unwrap_or(f64::INFINITY))?,
            EtaSpec::Value(v) => v,
        };
        let mut g = TimeBaseGenerator::new(self.tc, self.alpha, eta)?.with_t0(self.t0)?;
        if let Some(k) = self.kappa_max {
            g = g.with_kappa_max(k)?;
        }
        Ok((g, eta))
    }
}

/// `w_L`, the `ptc` command's `w_l`: a list of linear gains, or `"same"`
/// (`w_L0` used autonomously).
///
/// Serde reads a list of numbers or the word `"same"`; anything else is an
/// error that says so.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(into = "PostLawRepr")]
pub enum PostLawSpec {
    /// [`LinearLaw`](ptc_core::LinearLaw) with these gains `(k_1, …, k_n)`.
    Gains(Vec<f64>),
    /// The redesigned law itself, used autonomously.
    Same,
}

/// How `w_l` is written in a table.
#[derive(Serialize)]
#[serde(untagged)]
enum PostLawRepr {
    Gains(Vec<f64>),
    Word(String),
}

impl From<PostLawSpec> for PostLawRepr {
    fn from(p: PostLawSpec) -> Self {
        match p {
            PostLawSpec::Gains(k) => PostLawRepr::Gains(k),
            PostLawSpec::Same => PostLawRepr::Word("same".into()),
        }
    }
}

impl<'de> Deserialize<'de> for PostLawSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = PostLawSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a list of gains or \"same\"")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<PostLawSpec, A::Error> {
                let mut k = Vec::new();
                while let Some(v) = seq.next_element::<f64>()? {
                    k.push(v);
                }
                Ok(PostLawSpec::Gains(k))
            }
            fn visit_str<E: serde::de::Error>(self, w: &str) -> Result<PostLawSpec, E> {
                if w == "same" {
                    Ok(PostLawSpec::Same)
                } else {
                    Err(E::custom(format!(
                        "w_l = {w:?}: must be a list of gains or \"same\""
                    )))
                }
            }
        }
        d.deserialize_any(Visitor)
    }
}

/// The post-window law `w_L` of a [`ControllerKind::Predefined`].
#[derive(Debug, Clone)]
pub enum PostLaw {
    /// `w_L0` used autonomously.
    Same,
    /// Another law.
    Law(LawSource),
}

impl From<PostLawSpec> for PostLaw {
    fn from(p: PostLawSpec) -> Self {
        match p {
            PostLawSpec::Same => PostLaw::Same,
            PostLawSpec::Gains(k) => PostLaw::Law(LawSource::Spec(LawSpec::Linear { k })),
        }
    }
}

/// Which controller: Theorem 1's, or the law alone.
#[derive(Debug, Clone)]
pub enum ControllerKind {
    /// `u = w_L0(x)` (no time-base generator, `κ = 1`).
    Autonomous,
    /// Theorem 1: `u = κⁿ υ(Ω⁻¹ x)` on `[t0, t0 + Tc)`, `w_L(x)` outside.
    Predefined {
        /// The time-base generator.
        gain: GainSpec,
        /// `w_L`.
        post_law: PostLaw,
    },
}

/// A controller by its parts, its order chosen when it is built.
///
/// ```
/// use ptc_sim::dynamic::{ControllerSpec, LawSpec, PostLawSpec, GainSpec, EtaSpec};
/// // Ex:Linear, as the `ptc` command's tables give it.
/// let gain = GainSpec { tc: 10.0, alpha: 1.0, eta: EtaSpec::Auto, t0: 0.0, kappa_max: None };
/// let spec = ControllerSpec::from_tables(
///     false,
///     LawSpec::Linear { k: vec![21.0, 134.75, 257.25] },
///     Some(gain),
///     Some(PostLawSpec::Gains(vec![6.0, 11.0, 6.0])),
/// )?;
/// let n = spec.order(None)?;
/// let ctrl = spec.build(n)?;
/// assert_eq!(ctrl.n(), 3);
/// assert!(ctrl.control(0.0, &[1.0, 0.0, 0.0]).is_finite());
/// # Ok::<(), ptc_sim::dynamic::BuildError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ControllerSpec {
    /// `w_L0`.
    pub law: LawSource,
    /// Redesigned or autonomous.
    pub kind: ControllerKind,
    /// The output limit `|u| <= u_max` (`None`: the largest float).
    pub u_max: Option<f64>,
}

impl ControllerSpec {
    /// The controller of the `ptc` command's tables: `autonomous`, `[law]`,
    /// `[gain]` and `w_l`. A redesigned controller needs `[gain]` and
    /// `w_l`; an autonomous one takes neither.
    pub fn from_tables(
        autonomous: bool,
        law: LawSpec,
        gain: Option<GainSpec>,
        w_l: Option<PostLawSpec>,
    ) -> Result<Self, BuildError> {
        let kind = if autonomous {
            if gain.is_some() || w_l.is_some() {
                return Err(BuildError::Invalid(
                    "autonomous = true takes no [gain] and no w_l",
                ));
            }
            ControllerKind::Autonomous
        } else {
            let gain = gain.ok_or(BuildError::Invalid(
                "a [gain] table is required (or autonomous = true)",
            ))?;
            let post_law = w_l.ok_or(BuildError::Invalid(
                "w_l is required: a list of n linear gains, or \"same\" (w_L0 used autonomously)",
            ))?;
            ControllerKind::Predefined {
                gain,
                post_law: post_law.into(),
            }
        };
        Ok(Self {
            law: LawSource::Spec(law),
            kind,
            u_max: None,
        })
    }

    /// The plant order: the one the laws agree on, or `n` when every law
    /// works at any order. A law whose order disagrees with `n` or with the
    /// other law gives [`BuildError::OrderMismatch`]; when one of them is a
    /// fixed-order law ([`LawSpec::fixed_order`]: Aldana-López,
    /// Bhat–Bernstein), it gives instead that law's own dimension error for
    /// the other order.
    pub fn order(&self, n: Option<usize>) -> Result<usize, BuildError> {
        if let Some(n) = n {
            if !(1..=crate::dispatch::N_MAX).contains(&n) {
                return Err(BuildError::UnsupportedOrder(n));
            }
        }
        let mut laws: Vec<(&LawSource, Part)> = vec![(&self.law, Part::Law)];
        if let ControllerKind::Predefined {
            post_law: PostLaw::Law(l),
            ..
        } = &self.kind
        {
            laws.push((l, Part::PostLaw));
        }
        let fixed = laws.iter().any(|(l, _)| l.is_fixed_order());
        let mut found: Option<(usize, &'static str)> = n.map(|n| (n, "n"));
        for (law, part) in &laws {
            let Some(k) = law.order() else { continue };
            match found {
                Some((m, _)) if m != k && fixed => {
                    if let Some(e) = fixed_order_error(&laws, m, k) {
                        return Err(e);
                    }
                }
                Some((m, other)) if m != k => {
                    return Err(BuildError::OrderMismatch {
                        name: part.name(),
                        order: k,
                        other,
                        other_order: m,
                    })
                }
                Some(_) => {}
                None => found = Some((k, part.name())),
            }
        }
        let (n, _) = found.ok_or(BuildError::OrderUnknown)?;
        if (1..=crate::dispatch::N_MAX).contains(&n) {
            Ok(n)
        } else {
            Err(BuildError::UnsupportedOrder(n))
        }
    }

    /// The controller at order `n` (`1..=N_MAX`), behind [`DynController`].
    pub fn build(&self, n: usize) -> Result<Arc<dyn DynController>, BuildError> {
        crate::with_n!(n, N => self.build_at::<N>(), other => Err(BuildError::UnsupportedOrder(other)))
    }

    /// The controller at order `N`.
    pub fn build_at<const N: usize>(&self) -> Result<Arc<dyn DynController>, BuildError> {
        let w0 = self.law.build::<N>().map_err(|error| BuildError::Law {
            part: Part::Law,
            error,
        })?;
        let core = |part: Part| move |error: ptc_core::Error| BuildError::Core { part, error };
        match &self.kind {
            ControllerKind::Autonomous => {
                let info = ControllerInfo {
                    tc_end: None,
                    ubst: w0.settling_bound(),
                    eta: None,
                };
                let mut c = AutonomousController::new(w0);
                if let Some(u) = self.u_max {
                    c = c.with_u_max(u).map_err(core(Part::Controller))?;
                }
                Ok(Arc::new(Erased::<_, N>::with_info(c, info)))
            }
            ControllerKind::Predefined { gain, post_law } => {
                let (g, eta) = gain.build(w0.settling_bound()).map_err(core(Part::Gain))?;
                let wl = match post_law {
                    PostLaw::Same => w0.clone(),
                    PostLaw::Law(l) => l.build::<N>().map_err(|error| BuildError::Law {
                        part: Part::PostLaw,
                        error,
                    })?,
                };
                let mut c =
                    PredefinedTimeController::new(g, w0, wl).map_err(core(Part::Controller))?;
                if let Some(u) = self.u_max {
                    c = c.with_u_max(u).map_err(core(Part::Controller))?;
                }
                let end = g.t0() + g.tc();
                let info = ControllerInfo {
                    tc_end: Some(end),
                    ubst: Some(end),
                    eta: Some(eta),
                };
                Ok(Arc::new(
                    Erased::<_, N>::with_info(c, info)
                        .with_design(ptc_core::design::sampled::design),
                ))
            }
        }
    }
}

/// The error for a fixed-order law (one with [`LawSpec::fixed_order`]) that
/// meets a different order: the law's own error at the order that is not its
/// own ([`LawSpec::order_error`]), so the message is the law's (ptc-core's
/// `UnsupportedDimension`) and no law is special-cased here; an order out of
/// `1..=N_MAX` is [`BuildError::UnsupportedOrder`]. `None` if no fixed-order
/// law is involved.
fn fixed_order_error(laws: &[(&LawSource, Part)], m: usize, k: usize) -> Option<BuildError> {
    laws.iter().find_map(|(law, part)| {
        let LawSource::Spec(spec) = law else {
            return None;
        };
        let own = spec.fixed_order()?;
        let other = if m == own { k } else { m };
        if !(1..=crate::dispatch::N_MAX).contains(&other) {
            return Some(BuildError::UnsupportedOrder(other));
        }
        let error = spec.order_error(other)?;
        Some(BuildError::Law { part: *part, error })
    })
}
