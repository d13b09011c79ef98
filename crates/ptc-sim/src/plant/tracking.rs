//! [`Tracking`]: a plant, a reference and the controller's coordinates — the
//! closed loop as both simulators see it.
//!
//! With `R(t) = s (r, r', …, r^(n−1))` and `ρ(t) = s r^(n)` (`s` the
//! plant's [`Plant::reference_scale`]), the controller sees the error
//! `e = Z(t, x) − R(t)` and its output `w` drives the chain with
//! `v = ρ + w`, so `e_i' = e_{i+1}`, `e_n' = w + π`: the predefined-time
//! claim holds for `e`.

use super::error::{PlantError, PlantFault};
use super::plant_trait::Plant;
use super::reference::{Reference, REFERENCE_LEN};
use crate::closed_loop::{ChainDynamics, HeldPlant};
use nalgebra::SVector;
use std::sync::OnceLock;

/// A plant `P` tracking the reference `R` (one run: it keeps the run's first
/// fault).
pub struct Tracking<'a, P: ?Sized, R: ?Sized> {
    plant: &'a P,
    /// `None`: regulation, `R ≡ 0`.
    reference: Option<&'a R>,
    scale: f64,
    fault: OnceLock<PlantFault>,
}

impl<'a, P: ?Sized, R: ?Sized> Tracking<'a, P, R> {
    /// `plant` tracking `reference` (`None`: regulation to `z = 0`), with
    /// the plant's [`Plant::reference_scale`] (asked only for a reference).
    pub fn new<const N: usize>(plant: &'a P, reference: Option<&'a R>) -> Result<Self, PlantError>
    where
        P: Plant<N>,
        R: Reference,
    {
        if N + 1 > REFERENCE_LEN {
            return Err(PlantError::DimensionMismatch {
                what: "plant",
                have: N,
                expected: REFERENCE_LEN - 1,
            });
        }
        let scale = match reference {
            Some(_) => plant.reference_scale()?,
            None => 1.0,
        };
        Ok(Self {
            plant,
            reference,
            scale,
            fault: OnceLock::new(),
        })
    }

    /// The first fault of the run (a user error or a named condition).
    pub fn fault(&self) -> Option<&PlantFault> {
        self.fault.get()
    }

    /// Keeps `e` as the run's fault (the first one wins).
    fn record(&self, e: PlantFault) {
        let _ = self.fault.set(e);
    }
}

impl<P: ?Sized, R: Reference + ?Sized> Tracking<'_, P, R> {
    /// `true` for a plant whose closed loop is the chain
    /// ([`Plant::closed_loop_is_chain`]) under regulation or a reference
    /// with exact derivatives ([`Reference::exact_derivatives`]): with
    /// `F_z = (z_2, …, z_n, v + δ)`, `R_i' = R_{i+1}` and `v = R_n' + w`,
    /// `e' = F_z(e + R, v, δ) − R' = (e_2, …, e_n, w + δ)`, the chain's own
    /// right-hand side.
    pub fn is_chain<const N: usize>(&self) -> bool
    where
        P: Plant<N>,
    {
        self.plant.closed_loop_is_chain() && self.reference.is_none_or(|r| r.exact_derivatives())
    }

    /// `(R(t), R'(t))` in chain coordinates: `s r^(0..n)` and `s r^(1..=n)`.
    pub fn reference_at<const N: usize>(&self, t: f64) -> (SVector<f64, N>, SVector<f64, N>)
    where
        P: Plant<N>,
    {
        let Some(reference) = self.reference else {
            return (SVector::zeros(), SVector::zeros());
        };
        let mut buf = [0.0f64; REFERENCE_LEN];
        if let Some(head) = buf.get_mut(..=N) {
            if let Err(f) = reference.derivatives(t, head) {
                self.record(f);
                head.iter_mut().for_each(|v| *v = f64::NAN);
            }
        }
        let s = self.scale;
        let lo = SVector::<f64, N>::from_fn(|i, _| s * buf.get(i).copied().unwrap_or(0.0));
        let hi = SVector::<f64, N>::from_fn(|i, _| s * buf.get(i + 1).copied().unwrap_or(0.0));
        if self.fault.get().is_none() && !(lo.iter().chain(hi.iter()).all(|v| v.is_finite())) {
            self.record(PlantError::NonFiniteReference { t }.into());
        }
        (lo, hi)
    }

    /// `x` from the controller's coordinates `e` at `t`.
    pub fn plant_state<const N: usize>(&self, t: f64, e: &SVector<f64, N>) -> SVector<f64, N>
    where
        P: Plant<N>,
    {
        let (r, _) = self.reference_at(t);
        self.plant.to_plant(t, &(e + r))
    }

    /// The plant state the reference stands for, `Z⁻¹(t, R(t))`.
    pub fn reference_state<const N: usize>(&self, t: f64) -> SVector<f64, N>
    where
        P: Plant<N>,
    {
        let (r, _) = self.reference_at(t);
        self.plant.to_plant(t, &r)
    }

    /// `v = ρ(t) + w`, the chain input for the controller output `w`.
    pub fn chain_input<const N: usize>(&self, t: f64, w: f64) -> f64
    where
        P: Plant<N>,
    {
        let (_, rd) = self.reference_at(t);
        rd.iter().next_back().copied().unwrap_or(0.0) + w
    }

    /// The plant input for the chain input `v` at `x`; NaN after a fault.
    pub fn plant_input<const N: usize>(&self, t: f64, x: &SVector<f64, N>, v: f64) -> f64
    where
        P: Plant<N>,
    {
        self.plant.feedback(t, x, v).unwrap_or_else(|e| {
            self.record(e);
            f64::NAN
        })
    }

    /// The chain input `v` the plant input `u` makes at `x`; NaN after a fault.
    pub fn chain_input_of<const N: usize>(&self, t: f64, x: &SVector<f64, N>, u: f64) -> f64
    where
        P: Plant<N>,
    {
        self.plant.chain_input(t, x, u).unwrap_or_else(|e| {
            self.record(e);
            f64::NAN
        })
    }
}

impl<P: Plant<N> + ?Sized, R: Reference + ?Sized, const N: usize> ChainDynamics<N>
    for Tracking<'_, P, R>
{
    /// `e' = F_z(t, e + R, ρ + w, δ) − R'` with `F_z` the plant's
    /// [`Plant::chain_rhs`]; under regulation (`R ≡ 0`, `ρ = 0`) `e` is the
    /// chain state itself, `e' = F_z(t, e, w, δ)`, and no reference is
    /// evaluated.
    #[inline]
    fn rhs(&self, t: f64, e: &SVector<f64, N>, w: f64, delta: f64) -> SVector<f64, N> {
        let zd = if self.reference.is_none() {
            self.plant.chain_rhs(t, e, w, delta)
        } else {
            let (r, rd) = self.reference_at(t);
            let rho = rd.iter().next_back().copied().unwrap_or(0.0);
            self.plant
                .chain_rhs(t, &(e + r), rho + w, delta)
                .map(|zd| zd - rd)
        };
        zd.unwrap_or_else(|f| {
            self.record(f);
            SVector::repeat(f64::NAN)
        })
    }

    fn chain_disturbance(&self, t: f64, e: &SVector<f64, N>, delta: f64) -> f64 {
        let x = self.plant_state(t, e);
        self.plant
            .chain_disturbance(t, &x, delta)
            .unwrap_or_else(|f| {
                self.record(f);
                f64::NAN
            })
    }

    fn admissible(&self, t: f64, e: &SVector<f64, N>) -> bool {
        let x = self.plant_state(t, e);
        self.plant.feedback(t, &x, 0.0).map_or_else(
            |f| {
                self.record(f);
                false
            },
            |u| u.is_finite(),
        )
    }
}

impl<P: Plant<N> + ?Sized, R: Reference + ?Sized, const N: usize> HeldPlant<N>
    for Tracking<'_, P, R>
{
    fn rhs(&self, t: f64, x: &SVector<f64, N>, u: f64, delta: f64) -> SVector<f64, N> {
        self.plant.dynamics(t, x, u, delta).unwrap_or_else(|f| {
            self.record(f);
            SVector::repeat(f64::NAN)
        })
    }

    fn error(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        let (r, _) = self.reference_at(t);
        self.plant.to_chain(t, x) - r
    }

    fn input(&self, t: f64, x: &SVector<f64, N>, w: f64) -> f64 {
        let v = self.chain_input(t, w);
        self.plant_input(t, x, v)
    }

    fn exact_step(&self, t: f64, x: &SVector<f64, N>, u: f64, h: f64) -> Option<SVector<f64, N>> {
        self.plant.exact_step(t, x, u, h)
    }
}
