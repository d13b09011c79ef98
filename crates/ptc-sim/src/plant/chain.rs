//! The chain of integrators as a [`Plant`]: the identity map.

use super::error::{PlantError, PlantFault};
use super::plant_trait::Plant;
use crate::closed_loop::chain_zoh_step;
use nalgebra::SVector;

/// `x_i' = x_{i+1}`, `x_n' = u + δ`: `z = x`, `u = v`, `π = δ`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Chain;

impl<const N: usize> Plant<N> for Chain {
    #[inline]
    fn dynamics(
        &self,
        _t: f64,
        x: &SVector<f64, N>,
        u: f64,
        delta: f64,
    ) -> Result<SVector<f64, N>, PlantFault> {
        Ok(crate::closed_loop::chain(x, u + delta))
    }
    #[inline]
    fn to_chain(&self, _t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        *x
    }
    #[inline]
    fn to_plant(&self, _t: f64, z: &SVector<f64, N>) -> SVector<f64, N> {
        *z
    }
    #[inline]
    fn feedback(&self, _t: f64, _x: &SVector<f64, N>, v: f64) -> Result<f64, PlantFault> {
        Ok(v)
    }
    #[inline]
    fn chain_input(&self, _t: f64, _x: &SVector<f64, N>, u: f64) -> Result<f64, PlantFault> {
        Ok(u)
    }
    #[inline]
    fn chain_disturbance(
        &self,
        _t: f64,
        _x: &SVector<f64, N>,
        delta: f64,
    ) -> Result<f64, PlantFault> {
        Ok(delta)
    }
    #[inline]
    fn chain_rhs(
        &self,
        _t: f64,
        z: &SVector<f64, N>,
        v: f64,
        delta: f64,
    ) -> Result<SVector<f64, N>, PlantFault> {
        Ok(crate::closed_loop::chain(z, v + delta))
    }
    /// `true`: the chain with `z = x`, `u = v`.
    fn closed_loop_is_chain(&self) -> bool {
        true
    }
    fn reference_scale(&self) -> Result<f64, PlantError> {
        Ok(1.0)
    }
    fn exact_step(&self, _t: f64, x: &SVector<f64, N>, u: f64, h: f64) -> Option<SVector<f64, N>> {
        Some(chain_zoh_step(x, u, h))
    }
}
