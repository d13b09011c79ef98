//! A [`BuiltPlant`]'s model at one point: its dynamics, its map to the chain
//! and its feedback, for a front end that closes the loop itself (the
//! python-control interop).

use super::erasure::vector;
use super::plant_run::with_plant;
use super::plant_spec::BuiltPlant;
use crate::plant::{PlantError, PlantRunError};

/// `have == expected`, else the named mismatch.
fn sized(what: &'static str, have: usize, expected: usize) -> Result<(), PlantRunError> {
    if have == expected {
        Ok(())
    } else {
        Err(PlantError::DimensionMismatch {
            what,
            have,
            expected,
        }
        .into())
    }
}

/// `(x_2, …, x_n, top)` of each chain of the chain-major `x`.
fn shifted(x: &[f64], n: usize, tops: &[f64], delta: f64) -> Vec<f64> {
    (0..x.len())
        .map(|i| {
            if (i + 1) % n == 0 {
                tops.get(i / n).copied().unwrap_or(0.0) + delta
            } else {
                x.get(i + 1).copied().unwrap_or(0.0)
            }
        })
        .collect()
}

impl BuiltPlant {
    /// The order of each chain for the plant state `x` (the chain plant's is
    /// `x`'s length), checked against the plant's.
    fn order_of(&self, x: &[f64]) -> Result<usize, PlantRunError> {
        let n = self.chain_order().unwrap_or(x.len());
        sized("x", x.len(), self.state_len(n))?;
        if n == 0 || n > crate::dispatch::N_MAX {
            return Err(PlantError::DimensionMismatch {
                what: "x",
                have: n,
                expected: n.clamp(1, crate::dispatch::N_MAX),
            }
            .into());
        }
        Ok(n)
    }

    /// `x' = F(t, x, u, δ)`, the plant's own dynamics at the state `x`
    /// ([`BuiltPlant::state_len`] entries) under the inputs `u`
    /// ([`BuiltPlant::chains`] entries) and the matched disturbance `δ`.
    pub fn dynamics(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        delta: f64,
    ) -> Result<Vec<f64>, PlantRunError> {
        let n = self.order_of(x)?;
        sized("u", u.len(), self.chains())?;
        if let Some(r) = self.with_multi(|p| {
            let mut tops = vec![0.0; p.chains()];
            p.top_derivatives(t, x, u, &mut tops)
                .map(|()| shifted(x, n, &tops, delta))
        }) {
            return r.map_err(PlantRunError::from);
        }
        let u = u.first().copied().unwrap_or(0.0);
        crate::with_n!(n, N => with_plant::<N, _>(self, |p| {
            Ok(p.dynamics(t, &vector::<N>(x), u, delta)?.iter().copied().collect())
        }), _ => Err(PlantError::DimensionMismatch { what: "x", have: n, expected: 1 }.into()))
    }

    /// `z = Z(t, x)`, the chain coordinates of the plant state `x`
    /// (chain-major for several chains, where `z = x`).
    pub fn to_chain(&self, t: f64, x: &[f64]) -> Result<Vec<f64>, PlantRunError> {
        let n = self.order_of(x)?;
        if self.chains() > 1 {
            return Ok(x.to_vec());
        }
        crate::with_n!(n, N => with_plant::<N, _>(self, |p| {
            Ok(p.to_chain(t, &vector::<N>(x)).iter().copied().collect())
        }), _ => Err(PlantError::DimensionMismatch { what: "x", have: n, expected: 1 }.into()))
    }

    /// `u = U(t, x, v)`: the inputs that make the chains' inputs `v`
    /// ([`BuiltPlant::chains`] entries) at the plant state `x`; the named
    /// stop of a run where the feedback is undefined
    /// ([`PlantError::GainBelowMin`], a singular decoupling matrix).
    pub fn feedback(&self, t: f64, x: &[f64], v: &[f64]) -> Result<Vec<f64>, PlantRunError> {
        let n = self.order_of(x)?;
        sized("v", v.len(), self.chains())?;
        if let Some(r) = self.with_multi(|p| {
            let mut u = vec![0.0; p.chains()];
            p.feedback(t, x, v, &mut u).map(|()| u)
        }) {
            return r.map_err(PlantRunError::from);
        }
        let v = v.first().copied().unwrap_or(0.0);
        crate::with_n!(n, N => with_plant::<N, _>(self, |p| {
            Ok(vec![p.feedback(t, &vector::<N>(x), v)?])
        }), _ => Err(PlantError::DimensionMismatch { what: "x", have: n, expected: 1 }.into()))
    }

    /// The factor `s` that puts a reference on the plant's first state onto
    /// the chain (`z_1 = s x_1` when tracking; 1 but for a linear plant), for
    /// chains of order `n`; [`PlantError::ReferenceOutput`] when `x_1` is not
    /// a flat output.
    pub fn reference_scale(&self, n: usize) -> Result<f64, PlantRunError> {
        if self.chains() > 1 {
            return Ok(1.0);
        }
        crate::with_n!(n, N => with_plant::<N, _>(self, |p| Ok(p.reference_scale()?)),
            _ => Err(PlantError::DimensionMismatch { what: "plant", have: n, expected: 1 }.into()))
    }
}
