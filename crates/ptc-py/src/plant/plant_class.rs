//! `ptc._ptc.Plant`: a plant the simulators run, validated at construction.

use super::user_calls::{PyMultiNormalForm, PyNormalForm};
use crate::errors::{type_err, value_err};
use crate::sim::simulate_plant::run_err;
use numpy::PyArray1;
use ptc_sim::dynamic::{BuiltPlant, DcMotorTable, PendulumTable, PlantSpec, TwoLinkArmTable};
use ptc_sim::plant::PlantError;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::sync::Arc;

/// A plant rejected at construction as `ValueError`, naming the argument.
pub fn plant_err(e: PlantError) -> PyErr {
    match e {
        PlantError::DimensionMismatch {
            what,
            have,
            expected,
        } => value_err(what, format!("has {have} values but {expected} are needed")),
        PlantError::Parameter { name, value, must } => {
            value_err(name, format!("= {value} must be {must}"))
        }
        PlantError::Core(c) => PyValueError::new_err(c.to_string()),
        other => PyValueError::new_err(other.to_string()),
    }
}

/// A plant: what `ptc.plants` builds (see there for each kind).
#[pyclass(frozen, module = "ptc._ptc", name = "Plant")]
pub struct PyPlant {
    /// The validated plant.
    pub built: BuiltPlant,
}

#[pymethods]
impl PyPlant {
    /// The chain of integrators `x_n' = u + delta` (what `plant=None` runs).
    #[staticmethod]
    fn chain() -> Self {
        Self {
            built: BuiltPlant::Chain,
        }
    }

    /// `x' = A x + b (u + delta)`; `a` is `n` rows of `n` values, `b` has `n`;
    /// the pair must be controllable and well conditioned.
    #[staticmethod]
    fn linear(a: Vec<Vec<f64>>, b: Vec<f64>) -> PyResult<Self> {
        Ok(Self {
            built: PlantSpec::Linear { a, b }.build().map_err(plant_err)?,
        })
    }

    /// The DC motor of the worked example; `None` takes the example's value.
    #[staticmethod]
    #[pyo3(signature = (resistance=None, inductance=None, inertia=None, friction=None,
        torque_constant=None, back_emf_constant=None))]
    fn dc_motor(
        resistance: Option<f64>,
        inductance: Option<f64>,
        inertia: Option<f64>,
        friction: Option<f64>,
        torque_constant: Option<f64>,
        back_emf_constant: Option<f64>,
    ) -> PyResult<Self> {
        let d = DcMotorTable::default();
        let t = DcMotorTable {
            resistance: resistance.unwrap_or(d.resistance),
            inductance: inductance.unwrap_or(d.inductance),
            inertia: inertia.unwrap_or(d.inertia),
            friction: friction.unwrap_or(d.friction),
            torque_constant: torque_constant.unwrap_or(d.torque_constant),
            back_emf_constant: back_emf_constant.unwrap_or(d.back_emf_constant),
        };
        Ok(Self {
            built: PlantSpec::DcMotor(t).build().map_err(plant_err)?,
        })
    }

    /// The damped pendulum of the worked example; `None` takes the example's value.
    #[staticmethod]
    #[pyo3(signature = (mass=None, length=None, damping=None, gravity=None))]
    fn pendulum(
        mass: Option<f64>,
        length: Option<f64>,
        damping: Option<f64>,
        gravity: Option<f64>,
    ) -> PyResult<Self> {
        let d = PendulumTable::default();
        let t = PendulumTable {
            mass: mass.unwrap_or(d.mass),
            length: length.unwrap_or(d.length),
            damping: damping.unwrap_or(d.damping),
            gravity: gravity.unwrap_or(d.gravity),
        };
        Ok(Self {
            built: PlantSpec::Pendulum(t).build().map_err(plant_err)?,
        })
    }

    /// The two-link planar arm of the worked example; `None` takes the
    /// example's value.
    #[staticmethod]
    #[pyo3(signature = (masses=None, lengths=None, centers=None, inertias=None, gravity=None))]
    fn two_link_arm(
        masses: Option<[f64; 2]>,
        lengths: Option<[f64; 2]>,
        centers: Option<[f64; 2]>,
        inertias: Option<[f64; 2]>,
        gravity: Option<f64>,
    ) -> PyResult<Self> {
        let d = TwoLinkArmTable::default();
        let t = TwoLinkArmTable {
            masses: masses.unwrap_or(d.masses),
            lengths: lengths.unwrap_or(d.lengths),
            centers: centers.unwrap_or(d.centers),
            inertias: inertias.unwrap_or(d.inertias),
            gravity: gravity.unwrap_or(d.gravity),
        };
        Ok(Self {
            built: PlantSpec::TwoLinkArm(t).build().map_err(plant_err)?,
        })
    }

    /// `x_i' = x_{i+1}`, `x_n' = f(t, x) + g(t, x)(u + delta)` with Python
    /// callables `f` and `g` of order `n` and the declared `g_min > 0`; with
    /// `chains = m >= 2`, `y^(n) = f(t, x) + G(t, x) u + delta` for `m`
    /// chains (state chain-major, `f` returning `m` values, `g` an `(m, m)`
    /// array, `1/|G^-1|_1 >= g_min` and `cond_1(G) <= max_condition`).
    #[staticmethod]
    #[pyo3(signature = (f, g, g_min, n, chains=1, max_condition=None))]
    fn normal_form(
        f: &Bound<'_, PyAny>,
        g: &Bound<'_, PyAny>,
        g_min: f64,
        n: usize,
        chains: usize,
        max_condition: Option<f64>,
    ) -> PyResult<Self> {
        for (name, func) in [("f", f), ("g", g)] {
            if !func.is_callable() {
                return Err(type_err(name, "must be a callable (t, x) -> float"));
            }
        }
        if !(g_min.is_finite() && g_min > 0.0) {
            return Err(value_err(
                "g_min",
                format!("= {g_min} must be finite and > 0"),
            ));
        }
        if !(1..=crate::order::N_MAX).contains(&n) {
            return Err(crate::errors::unsupported(n));
        }
        if chains == 0 {
            return Err(value_err("chains", "must be at least 1"));
        }
        if chains == 1 {
            if max_condition.is_some() {
                return Err(value_err(
                    "max_condition",
                    "applies to several chains (chains >= 2) only",
                ));
            }
            return Ok(Self {
                built: BuiltPlant::NormalForm(Arc::new(PyNormalForm {
                    f: f.clone().unbind(),
                    g: g.clone().unbind(),
                    g_min,
                    n,
                })),
            });
        }
        let max_condition = max_condition.unwrap_or_else(ptc_sim::plant::default_max_condition);
        if !(max_condition.is_finite() && max_condition >= 1.0) {
            return Err(value_err(
                "max_condition",
                format!("= {max_condition} must be finite and >= 1"),
            ));
        }
        Ok(Self {
            built: BuiltPlant::MultiNormalForm(Arc::new(PyMultiNormalForm {
                f: f.clone().unbind(),
                g: g.clone().unbind(),
                g_min,
                max_condition,
                n,
                m: chains,
            })),
        })
    }

    /// `x' = F(t, x, u, delta)`: the plant's own dynamics (`u` one value per
    /// chain).
    #[pyo3(signature = (t, x, u, delta=0.0))]
    fn dynamics<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        x: Vec<f64>,
        u: Vec<f64>,
        delta: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let out = self
            .built
            .dynamics(t, &x, &u, delta)
            .map_err(|e| run_err(py, e))?;
        Ok(PyArray1::from_vec(py, out))
    }

    /// `z = Z(t, x)`: the chain coordinates of the plant state `x`.
    fn to_chain<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        x: Vec<f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let out = self.built.to_chain(t, &x).map_err(|e| run_err(py, e))?;
        Ok(PyArray1::from_vec(py, out))
    }

    /// `u = U(t, x, v)`: the plant inputs that make the chains' inputs `v`.
    fn feedback<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        x: Vec<f64>,
        v: Vec<f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let out = self.built.feedback(t, &x, &v).map_err(|e| run_err(py, e))?;
        Ok(PyArray1::from_vec(py, out))
    }

    /// The factor `s` with which a reference on `x_1` enters the chain
    /// (`z_1 = s x_1`) for chains of order `n`.
    fn reference_scale(&self, py: Python<'_>, n: usize) -> PyResult<f64> {
        self.built.reference_scale(n).map_err(|e| run_err(py, e))
    }

    /// The plant's kind: `"chain"`, `"linear"`, `"dc_motor"`, `"pendulum"`,
    /// `"two_link_arm"` or `"normal_form"`.
    #[getter]
    fn kind(&self) -> &'static str {
        self.built.name()
    }

    /// The order of each chain (`None` for the chain plant: any).
    #[getter]
    fn n(&self) -> Option<usize> {
        self.built.chain_order()
    }

    /// The number of chains (inputs).
    #[getter]
    fn chains(&self) -> usize {
        self.built.chains()
    }

    fn __repr__(&self) -> String {
        format!("<ptc._ptc.Plant {}>", self.built.name())
    }
}
