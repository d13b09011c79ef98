//! Closed-loop simulation of the chain of integrators under a ptc-core
//! controller: the continuous (ideal, Filippov) simulator and the
//! sampled-data (zero-order hold) simulator.

mod chain_dynamics;
mod continuous;
mod divergence;
mod events;
mod held_plant;
mod options;
mod plant;
mod recorder;
mod result;
mod root_solver;
mod row_sink;
mod sampled;
mod sliding;

pub use chain_dynamics::{ChainDynamics, IntegratorChain};
pub use continuous::{simulate, simulate_on};
pub use divergence::{Divergence, DivergenceReason, DEFAULT_DIVERGENCE_RATIO, OVERFLOW_HEADROOM};
pub use held_plant::HeldPlant;
pub use options::{SimOptions, DEFAULT_ATOL, DEFAULT_RTOL};
pub use plant::{chain, chain_zoh_step};
pub use result::{Mode, Regime, Settling, SimError, SimResult, SimStats, Trajectory};
pub use row_sink::{Row, RowSink, Streamed};
pub use sampled::{simulate_sampled, simulate_sampled_on, Discretization, SampledOptions};
