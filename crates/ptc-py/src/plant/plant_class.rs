//! `ptc._ptc.Plant`: a plant the simulators run, validated at construction.

use super::plant_errors::{plant_err, run_err};
use super::user_calls::{PyMultiNormalForm, PyNormalForm};
use crate::errors::{type_err, value_err};
use numpy::PyArray1;
use ptc_sim::dynamic::{BuiltPlant, DcMotorTable, PendulumTable, PlantSpec, TwoLinkArmTable};
use pyo3::prelude::*;
use std::sync::Arc;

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
    /// With ``chains = m >= 2``, the plant is ``m`` chains of order ``n``
    /// (the state chain-major, of length ``m n``) with
    /// ``y^(n) = f(t, x) + G(t, x) u + delta``; the feedback is
    /// ``u = G^-1 (v - f)`` (docs/method.md §9.4).
    ///
    /// Parameters
    /// ----------
    /// f, g : callable
    ///     Python callables ``(t, x) -> float`` (one chain), or ``f`` returning
    ///     ``m`` values and ``g`` an ``(m, m)`` array (``m`` chains).
    /// g_min : float
    ///     The declared lower bound ``g_min > 0`` of ``|g|`` (of
    ///     ``1/|G^-1|_1`` for several chains).
    /// n : int
    ///     The order of each chain.
    /// chains : int, default 1
    ///     The number ``m`` of chains.
    /// max_condition : float, optional
    ///     The largest accepted ``cond_1(G)`` (default ``2**42``).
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
    ///     If ``g_min`` is not positive and finite (naming ``g_min``), or ``n``,
    ///     ``chains`` or ``max_condition`` is out of range.
    ///
    /// Examples
    /// --------
    /// >>> from ptc import _ptc
    /// >>> p = _ptc.Plant.normal_form(lambda t, x: 0.0, lambda t, x: 2.0, 0.5, 2)
    /// >>> p.kind
    /// 'normal_form'
    #[staticmethod]
    #[pyo3(signature = (f, g, g_min, n, chains=1, max_condition=None))]
    fn normal_form(
        f: &Bound<'_, PyAny>,
        g: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::name::g_min)] g_min: f64,
        #[pyo3(from_py_with = crate::args::name::n)] n: usize,
        #[pyo3(from_py_with = crate::args::name::chains)] chains: usize,
        #[pyo3(from_py_with = crate::args::name::max_condition)] max_condition: Option<f64>,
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

    /// Evaluate the plant's own dynamics ``x' = F(t, x, u, delta)``.
    ///
    /// Parameters
    /// ----------
    /// t : float
    ///     The time.
    /// x : list of float
    ///     The plant's state.
    /// u : list of float
    ///     The plant's input, one value per chain.
    /// delta : float, default 0.0
    ///     The matched disturbance.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     ``x'``.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     For a state or input of the wrong length.
    ///
    /// Examples
    /// --------
    /// >>> from ptc import _ptc
    /// >>> p = _ptc.Plant.linear([[0.0, 1.0], [0.0, 0.0]], [0.0, 2.0])
    /// >>> p.dynamics(0.0, [1.0, 2.0], [3.0])
    /// array([2., 6.])
    #[pyo3(signature = (t, x, u, delta=0.0))]
    fn dynamics<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::args::name::t)] t: f64,
        #[pyo3(from_py_with = crate::args::name::x)] x: Vec<f64>,
        #[pyo3(from_py_with = crate::args::name::u)] u: Vec<f64>,
        #[pyo3(from_py_with = crate::args::name::delta)] delta: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let out = self
            .built
            .dynamics(t, &x, &u, delta)
            .map_err(|e| run_err(py, e))?;
        Ok(PyArray1::from_vec(py, out))
    }

    /// Map the plant state ``x`` to the chain coordinates ``z = Z(t, x)``.
    ///
    /// Parameters
    /// ----------
    /// t : float
    ///     The time.
    /// x : list of float
    ///     The plant's state.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     ``z``, chain-major for several chains.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     For a state of the wrong length.
    ///
    /// Examples
    /// --------
    /// >>> from ptc import _ptc
    /// >>> p = _ptc.Plant.linear([[0.0, 1.0], [0.0, 0.0]], [0.0, 2.0])
    /// >>> p.to_chain(0.0, [1.0, 2.0])
    /// array([0.5, 1. ])
    fn to_chain<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::args::name::t)] t: f64,
        #[pyo3(from_py_with = crate::args::name::x)] x: Vec<f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let out = self.built.to_chain(t, &x).map_err(|e| run_err(py, e))?;
        Ok(PyArray1::from_vec(py, out))
    }

    /// Compute the plant inputs ``u = U(t, x, v)`` that make the chains' inputs ``v``.
    ///
    /// Parameters
    /// ----------
    /// t : float
    ///     The time.
    /// x : list of float
    ///     The plant's state.
    /// v : list of float
    ///     The chain controllers' outputs, one per chain.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     ``u``, one value per chain.
    ///
    /// Raises
    /// ------
    /// RuntimeError
    ///     Where the feedback is undefined (``|g| < g_min``, a singular
    ///     decoupling matrix).
    ///
    /// Examples
    /// --------
    /// >>> from ptc import _ptc
    /// >>> p = _ptc.Plant.linear([[0.0, 1.0], [0.0, 0.0]], [0.0, 2.0])
    /// >>> p.feedback(0.0, [1.0, 2.0], [4.0])
    /// array([4.])
    fn feedback<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::args::name::t)] t: f64,
        #[pyo3(from_py_with = crate::args::name::x)] x: Vec<f64>,
        #[pyo3(from_py_with = crate::args::name::v)] v: Vec<f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let out = self.built.feedback(t, &x, &v).map_err(|e| run_err(py, e))?;
        Ok(PyArray1::from_vec(py, out))
    }

    /// Return the factor ``s`` with which a reference on ``x_1`` enters the chain, ``z_1 = s x_1``.
    ///
    /// Parameters
    /// ----------
    /// n : int
    ///     The order of the chains.
    ///
    /// Returns
    /// -------
    /// float
    ///     ``s``: 1 but for a linear plant.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     When ``x_1`` is not a flat output.
    ///
    /// Examples
    /// --------
    /// >>> from ptc import _ptc
    /// >>> _ptc.Plant.chain().reference_scale(2)
    /// 1.0
    fn reference_scale(&self, py: Python<'_>, n: usize) -> PyResult<f64> {
        self.built.reference_scale(n).map_err(|e| run_err(py, e))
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
