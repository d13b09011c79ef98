//! Plants other than the chain of integrators: tracking, controllable
//! linear plants, feedback-linearizable plants in normal form, and the
//! worked examples' native plants.
//!
//! A [`Plant`] is its dynamics `x' = F(t, x, u, δ)`, a change of coordinates
//! `z = Z(t, x)` to the chain and the feedback `u = U(t, x, v)` that makes
//! `z_i' = z_{i+1}`, `z_n' = v + π` (SPEC-plants; docs/method.md for the
//! chain itself). A run ([`simulate_plant`], [`simulate_plant_sampled`],
//! [`sweep_plant`]) puts the plant and a [`Reference`] together as a
//! [`Tracking`] closed loop: the controller sees `e = Z(t, x) − R(t)`
//! and drives `v = ρ(t) + w`, so its predefined-time claim holds for `e`.
//!
//! * Continuous mode integrates `e` with the plant's dynamics pushed through
//!   the map ([`Plant::chain_rhs`]), so the Filippov sliding of a sign law,
//!   which lives on the controller's surface, is the chain's; the outputs are
//!   mapped back to `x`, `u`, `v` and the error. A plant whose closed loop is
//!   the chain itself ([`Plant::closed_loop_is_chain`]: the chain, a linear
//!   plant) is run on the chain's own right-hand side under regulation or a
//!   reference with exact derivatives (the built-ins,
//!   [`Reference::exact_derivatives`]).
//! * Sampled mode steps the plant itself over each period with `u` held,
//!   adds the noise to the measured `x` and saturates `u`.
//!
//! | plant | type | map, feedback |
//! |---|---|---|
//! | the chain | [`Chain`] | `z = x`, `u = v` |
//! | linear `(A, b)` | [`Linear`] (ptc-core's `LinearPlant`) | `z = T x`, `u = v − k·z`, `π = δ` |
//! | DC motor | [`DcMotor`] | linear |
//! | normal form `(f, g)` | [`NormalFormPlant`] of a [`NormalForm`] | `z = x`, `u = (v − f)/g`, `π = g δ` |
//! | damped pendulum | [`Pendulum`] | normal form |
//! | several chains (computed torque) | [`TwoLinkArm`], [`simulate_arm`] | `τ = M(q) v + c(q, q') + g(q)` |
//! | several chains, normal form `(f, G)` | [`MultiNormalFormPlant`] of a [`MultiNormalForm`], [`simulate_multi`] | `u = G⁻¹ (v − f)` |

mod chain;
mod dc_motor;
mod error;
mod linear;
mod multi_chain;
mod multi_normal_form;
mod multi_plant;
mod normal_form;
mod output;
mod pendulum;
mod plant_trait;
mod reference;
mod run;
mod tracking;
mod two_link_arm;
mod zoh;

pub use chain::Chain;
pub use dc_motor::DcMotor;
pub use error::{PlantError, PlantFault, PlantRunError, UserError};
pub use linear::Linear;
pub use multi_chain::{
    simulate_arm, simulate_multi, sweep_multi, ArmResult, ArmTrajectory, MultiResult,
    MultiTrajectory,
};
pub use multi_normal_form::{default_max_condition, MultiNormalForm, MultiNormalFormPlant};
pub use multi_plant::MultiChainPlant;
pub use normal_form::{NormalForm, NormalFormPlant};
pub use output::{PlantResult, PlantTrajectory};
pub use pendulum::{standard_gravity, Pendulum};
pub use plant_trait::Plant;
pub use reference::{Polynomial, Reference, Regulation, Sine, REFERENCE_LEN};
pub use run::{simulate_plant, simulate_plant_sampled, sweep_plant};
pub use tracking::Tracking;
pub use two_link_arm::TwoLinkArm;
