//! The layer against the generic code it erases: same laws, same
//! controllers and same runs, bit for bit.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

//!
//! | file | what |
//! |---|---|
//! | `laws` | each built-in law from its spec is the core law; the order rules |
//! | `plants` | plants and references through the erased controller, their errors |
//! | `runs` | the erased controller, run and sweep are the generic ones |
//! | `specs` | the tables the command reads, the order and build errors |

mod laws;
mod plants;
mod runs;
mod specs;

use super::*;
use crate::closed_loop::{simulate as simulate_n, Discretization, SampledOptions, SimOptions};
use crate::disturbance::BuiltinDisturbance;
use nalgebra::SVector;
use ptc_core::{examples, AldanaLopezParams, Controller, Error, Law};
use serde::Deserialize;
use std::sync::Arc;

pub(super) fn polyakov_params() -> AldanaLopezParams<f64> {
    *examples::polyakov_law::<f64>().unwrap().params()
}

/// Sample states of order `N`: around the origin, large, signs mixed.
pub(super) fn states<const N: usize>() -> Vec<SVector<f64, N>> {
    let mut out = vec![SVector::zeros()];
    for (a, b) in [
        (1.0, 0.5),
        (-3.0, 2.0),
        (50.0, -7.5),
        (1e-9, 3e-7),
        (-1e4, 1e3),
    ] {
        out.push(SVector::from_fn(|i, _| {
            if i % 2 == 0 {
                a
            } else {
                b * (i as f64 + 1.0)
            }
        }));
    }
    out
}

/// Every `Law` method of `got` equals that of `want`, bit for bit.
pub(super) fn same_law<const N: usize>(got: &impl Law<f64, N>, want: &impl Law<f64, N>) {
    assert_eq!(got.linear_row(), want.linear_row());
    assert_eq!(got.settling_bound(), want.settling_bound());
    for z in states::<N>() {
        for kappa in [1.0, 0.1, 37.5] {
            assert_eq!(
                got.eval(&z, kappa).to_bits(),
                want.eval(&z, kappa).to_bits()
            );
            for side in [-1.0, 1.0] {
                assert_eq!(
                    got.eval_on_side(&z, kappa, side).to_bits(),
                    want.eval_on_side(&z, kappa, side).to_bits()
                );
            }
        }
        assert_eq!(
            got.switching(&z).map(f64::to_bits),
            want.switching(&z).map(f64::to_bits)
        );
        assert_eq!(
            got.surface_last(&z).map(f64::to_bits),
            want.surface_last(&z).map(f64::to_bits)
        );
    }
}

/// Ex:Linear as specs.
pub(super) fn linear_spec() -> ControllerSpec {
    ControllerSpec::from_tables(
        false,
        LawSpec::Linear {
            k: vec![21.0, 134.75, 257.25],
        },
        Some(GainSpec {
            tc: 10.0,
            alpha: 1.0,
            eta: EtaSpec::Value(1.0),
            t0: 0.0,
            kappa_max: None,
        }),
        Some(PostLawSpec::Gains(vec![6.0, 11.0, 6.0])),
    )
    .unwrap()
}

/// Ex:Polyakov as specs (`η` from the law's bound).
pub(super) fn polyakov_spec() -> ControllerSpec {
    ControllerSpec::from_tables(
        false,
        LawSpec::AldanaLopez(polyakov_params()),
        Some(GainSpec {
            tc: 10.0,
            alpha: 1.0,
            eta: EtaSpec::Auto,
            t0: 0.0,
            kappa_max: None,
        }),
        Some(PostLawSpec::Same),
    )
    .unwrap()
}
