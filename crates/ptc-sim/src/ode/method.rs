//! Which method (Runge–Kutta pair or Rosenbrock method) the integrator
//! steps with.

use core::fmt;
use core::str::FromStr;

/// The method of the adaptive integrator ([`Options::method`](super::Options::method)).
///
/// * [`Method::Dopri5`]: Dormand–Prince 5(4), 6 evaluations per step
///   attempt (FSAL), 4th-order dense output at no extra cost. Best at
///   moderate tolerances and on non-smooth right-hand sides (the sign law,
///   the singular gain at `Tc`), where long high-order steps are not possible.
/// * [`Method::Dop853`]: Dormand–Prince 8(5,3) (Hairer's `DOP853`), 11
///   evaluations per step attempt plus 1 (FSAL) per accepted step, a 7th-order
///   dense output for 3 more evaluations per step that needs it. Best at tight
///   tolerances on smooth stretches: its error falls as `h⁸`.
/// * [`Method::Rodas`]: the Rosenbrock method RODAS of Hairer and Wanner
///   (order 4(3), L-stable, stiffly accurate), 5 evaluations and one LU
///   factorisation of `I/(hγ) − J` per step attempt, plus 1 evaluation per
///   accepted step and one Jacobian per step (`N + 1` evaluations by
///   forward differences); 3rd-order dense output at no extra cost. Best on
///   stiff problems whose solution is smooth at the tolerance asked for
///   (its step is not bounded by stability). On the paper's closed loops
///   at rtol 1e-10 it costs 3–53× the evaluations of [`Method::Auto`]:
///   its order is low for the smooth stretches, and past convergence,
///   where the law is stiff, its steps are limited by accuracy (the state
///   sits at the atol level while the gain `κ(t)` varies on the time scale
///   `Tc − t`), not by stability, so it takes about as many steps as
///   Dormand–Prince 5(4) at its stability limit (docs/method.md §7.9).
/// * [`Method::Auto`]: [`Method::Dop853`] if the relative tolerance is below
///   [`AUTO_DOP853_BELOW`], [`Method::Dopri5`] otherwise
///   ([`resolve`](Self::resolve)); starting with DOP853 it switches to
///   Dormand–Prince 5(4) when Hairer's stiffness test fires (15 steps at the
///   stability limit, `|hλ| > 6.1`), until the next restart. It never picks
///   RODAS, for the reason above.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Method {
    /// Pick by tolerance (see [`resolve`](Self::resolve)).
    Auto,
    /// Dormand–Prince 5(4) (Hairer's `DOPRI5`). The default of the bare
    /// integrator.
    #[default]
    Dopri5,
    /// Dormand–Prince 8(5,3) (Hairer's `DOP853`).
    Dop853,
    /// The Rosenbrock method RODAS 4(3) (Hairer's `rodas.f`).
    Rodas,
}

/// [`Method::Auto`] takes [`Method::Dop853`] when the smallest relative
/// tolerance is below this value.
///
/// Work per unit time of the two pairs scales as `evals/step · rtol^(-1/q)`
/// with `q = 5` (Dopri5) and `q = 8` (DOP853), 6 against 12 evaluations per
/// step; where the lines cross depends on how smooth the problem is. On the
/// paper's closed loops (evaluations summed over each example's initial
/// states, atol = rtol/100) DOP853 is ahead on Ex:Linear at every rtol from
/// 1e-6 down, level or ahead on all three examples at 1e-9 and 1e-10, and
/// behind at 1e-8 on Ex:Polyakov (the sign law limits its steps) and on
/// Ex:Basin1 with a converged-state cut-off at 1e-9 (the sweep's
/// settings): the threshold lies between 1e-9 and 1e-8.
pub const AUTO_DOP853_BELOW: f64 = 5e-9;

impl Method {
    /// The concrete pair for a run whose smallest relative tolerance is
    /// `rtol`: [`Method::Auto`] becomes [`Method::Dop853`] if
    /// `rtol < AUTO_DOP853_BELOW`, else [`Method::Dopri5`]; the others are
    /// returned as they are.
    pub fn resolve(self, rtol: f64) -> Self {
        match self {
            Self::Auto if rtol < AUTO_DOP853_BELOW => Self::Dop853,
            Self::Auto => Self::Dopri5,
            other => other,
        }
    }

    /// The name used in configuration files and the Python API
    /// (`"auto"`, `"dopri5"`, `"dop853"`, `"rodas"`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::Dopri5 => "dopri5",
            Self::Dop853 => "dop853",
            Self::Rodas => "rodas",
        }
    }

    /// All methods, in the order of [`name`](Self::name)'s documentation.
    pub const ALL: [Self; 4] = [Self::Auto, Self::Dopri5, Self::Dop853, Self::Rodas];
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A method name that is not one of [`Method::name`]'s.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnknownMethod;

impl fmt::Display for UnknownMethod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("unknown method (expected \"auto\", \"dopri5\", \"dop853\" or \"rodas\")")
    }
}

impl std::error::Error for UnknownMethod {}

impl FromStr for Method {
    type Err = UnknownMethod;

    /// Parses [`Method::name`] (case-insensitive).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(s.trim()))
            .ok_or(UnknownMethod)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn auto_resolves_by_tolerance() {
        assert_eq!(Method::Auto.resolve(1e-10), Method::Dop853);
        assert_eq!(Method::Auto.resolve(1e-9), Method::Dop853);
        assert_eq!(Method::Auto.resolve(1e-8), Method::Dopri5);
        assert_eq!(Method::Auto.resolve(1e-7), Method::Dopri5);
        assert_eq!(Method::Auto.resolve(1e-6), Method::Dopri5);
        assert_eq!(Method::Dopri5.resolve(1e-12), Method::Dopri5);
        assert_eq!(Method::Dop853.resolve(1e-3), Method::Dop853);
        assert_eq!(Method::Rodas.resolve(1e-12), Method::Rodas);
    }

    #[test]
    fn names_round_trip() {
        for m in Method::ALL {
            assert_eq!(m.name().parse::<Method>().unwrap(), m);
            assert_eq!(m.to_string(), m.name());
        }
        assert_eq!(" DOP853 ".parse::<Method>(), Ok(Method::Dop853));
        assert_eq!("Rodas".parse::<Method>(), Ok(Method::Rodas));
        assert_eq!("rk45".parse::<Method>(), Err(UnknownMethod));
    }
}
