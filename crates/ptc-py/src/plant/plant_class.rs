//! `ptc._ptc.Plant`: a plant the simulators run, validated at construction.

use super::user_calls::PyNormalForm;
use crate::errors::{type_err, value_err};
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

/// A plant the simulators run; build one with :mod:`ptc.plants`.
///
/// Examples
/// --------
/// >>> from ptc import _ptc
/// >>> _ptc.Plant.chain().kind
/// 'chain'
#[pyclass(frozen, module = "ptc._ptc", name = "Plant")]
pub struct PyPlant {
    /// The validated plant.
    pub built: BuiltPlant,
}

#[pymethods]
impl PyPlant {
    /// Build the chain of integrators ``x_n' = u + delta`` (what ``plant=None`` runs).
    ///
    /// Returns
    /// -------
    /// Plant
    ///     The chain plant, of any order.
    #[staticmethod]
    fn chain() -> Self {
        Self {
            built: BuiltPlant::Chain,
        }
    }

    /// Build the linear plant ``x' = A x + b (u + delta)``.
    ///
    /// Parameters
    /// ----------
    /// a : sequence of sequence of float
    ///     ``A``: ``n`` rows of ``n`` values.
    /// b : sequence of float
    ///     ``b``: ``n`` values.
    ///
    /// Returns
    /// -------
    /// Plant
    ///     The plant.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If the pair is not controllable or badly conditioned, naming ``a`` or ``b``.
    #[staticmethod]
    fn linear(
        #[pyo3(from_py_with = crate::args::name::a)] a: Vec<Vec<f64>>,
        #[pyo3(from_py_with = crate::args::name::b)] b: Vec<f64>,
    ) -> PyResult<Self> {
        Ok(Self {
            built: PlantSpec::Linear { a, b }.build().map_err(plant_err)?,
        })
    }

    /// Build the DC motor of the worked example (:func:`ptc.plants.dc_motor`).
    ///
    /// Parameters
    /// ----------
    /// resistance, inductance, inertia, friction, torque_constant, back_emf_constant : float, optional
    ///     The physical parameters; ``None`` takes the example's value.
    ///
    /// Returns
    /// -------
    /// Plant
    ///     The plant.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If a parameter is not positive and finite, naming it.
    #[staticmethod]
    #[pyo3(signature = (resistance=None, inductance=None, inertia=None, friction=None,
        torque_constant=None, back_emf_constant=None))]
    fn dc_motor(
        #[pyo3(from_py_with = crate::args::name::resistance)] resistance: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::inductance)] inductance: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::inertia)] inertia: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::friction)] friction: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::torque_constant)] torque_constant: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::back_emf_constant)] back_emf_constant: Option<f64>,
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

    /// Build the damped pendulum of the worked example (:func:`ptc.plants.pendulum`).
    ///
    /// Parameters
    /// ----------
    /// mass, length, damping, gravity : float, optional
    ///     The physical parameters; ``None`` takes the example's value.
    ///
    /// Returns
    /// -------
    /// Plant
    ///     The plant.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If a parameter is out of its range, naming it.
    #[staticmethod]
    #[pyo3(signature = (mass=None, length=None, damping=None, gravity=None))]
    fn pendulum(
        #[pyo3(from_py_with = crate::args::name::mass)] mass: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::length)] length: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::damping)] damping: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::gravity)] gravity: Option<f64>,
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

    /// Build the two-link planar arm of the worked example (:func:`ptc.plants.two_link_arm`).
    ///
    /// Parameters
    /// ----------
    /// masses, lengths, centers, inertias : tuple of float, optional
    ///     The links' parameters, one per link; ``None`` takes the example's value.
    /// gravity : float, optional
    ///     The gravity; ``None`` takes the example's value.
    ///
    /// Returns
    /// -------
    /// Plant
    ///     The plant, of two chains.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If a parameter is out of its range, naming it.
    #[staticmethod]
    #[pyo3(signature = (masses=None, lengths=None, centers=None, inertias=None, gravity=None))]
    fn two_link_arm(
        #[pyo3(from_py_with = crate::args::name::masses)] masses: Option<[f64; 2]>,
        #[pyo3(from_py_with = crate::args::name::lengths)] lengths: Option<[f64; 2]>,
        #[pyo3(from_py_with = crate::args::name::centers)] centers: Option<[f64; 2]>,
        #[pyo3(from_py_with = crate::args::name::inertias)] inertias: Option<[f64; 2]>,
        #[pyo3(from_py_with = crate::args::name::gravity)] gravity: Option<f64>,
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

    /// Build the normal-form plant ``x_i' = x_{i+1}``, ``x_n' = f(t, x) + g(t, x)(u + delta)``.
    ///
    /// Parameters
    /// ----------
    /// f, g : callable
    ///     Python callables ``(t, x) -> float``.
    /// g_min : float
    ///     The declared lower bound ``g_min > 0`` of ``g``.
    /// n : int
    ///     The order.
    ///
    /// Returns
    /// -------
    /// Plant
    ///     The plant.
    ///
    /// Raises
    /// ------
    /// TypeError
    ///     If ``f`` or ``g`` is not callable, naming it.
    /// ValueError
    ///     If ``g_min`` is not positive and finite (naming ``g_min``), or ``n`` is
    ///     out of range.
    #[staticmethod]
    fn normal_form(
        f: &Bound<'_, PyAny>,
        g: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::name::g_min)] g_min: f64,
        #[pyo3(from_py_with = crate::args::name::n)] n: usize,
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
        Ok(Self {
            built: BuiltPlant::NormalForm(Arc::new(PyNormalForm {
                f: f.clone().unbind(),
                g: g.clone().unbind(),
                g_min,
                n,
            })),
        })
    }

    /// The plant's kind: ``"chain"``, ``"linear"``, ``"dc_motor"``, ``"pendulum"``, ``"two_link_arm"`` or ``"normal_form"``.
    #[getter]
    fn kind(&self) -> &'static str {
        self.built.name()
    }

    /// The order of each chain (``None`` for the chain plant: any).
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
