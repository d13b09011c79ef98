//! `ptc.PredefinedTimeController`: Theorem 1's controller.

use crate::controller::batch::{control, diagnostics};
use crate::controller::build::{build, predefined};
use crate::controller::z_coordinates::z_coordinates;
use crate::fmt::fmt_f;
use crate::gain::PyTimeBaseGenerator;
use crate::laws::{extract_law, is_python_law};
use ptc_sim::dynamic::DynController;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyType};
use std::sync::Arc;

/// Theorem 1's controller: ``u = kappa^n upsilon(Omega^-1 x)`` on ``[t0, t0 + Tc)``, ``post_law(x)`` outside.
///
/// ``upsilon(y) = w_L0(z) + a_n z_1 + ... + a_1 z_n`` at ``z = Q^-1 y``
/// (docs/method.md §4). Construction checks ``eta >= 1 - exp(-alpha T_f)``
/// and, for a linear law, Lemma 2's root condition. ``control`` never returns
/// NaN or inf: a non-finite state gives ``u = 0`` (flagged
/// ``non_finite_state`` in ``diagnostics``); the simulator, not ``control``,
/// rejects NaN states.
///
/// Parameters
/// ----------
/// gain : TimeBaseGenerator
///     The gain ``kappa(t)``.
/// law : LinearLaw, BasinLaw, AldanaLopezLaw, BuiltinLaw, PythonLaw or callable
///     The law ``w_L0`` redesigned on the window.
/// post_law : LinearLaw, BasinLaw, AldanaLopezLaw, BuiltinLaw, PythonLaw or callable
///     The law ``w_L`` used outside the window.
/// u_max : float, optional
///     The output limit: ``u`` is clamped to ``[-u_max, u_max]``.
/// n : int, optional
///     The plant order, needed only when both laws are Python callables of
///     undeclared order.
///
/// Raises
/// ------
/// ValueError
///     If the laws' orders differ (naming ``law`` or ``post_law``), the order
///     cannot be inferred (naming ``n``), or ``eta`` is too small for the
///     law's settling bound (ptc-core's message).
/// TypeError
///     If ``law`` or ``post_law`` is not a law or a callable, naming it.
///
/// Examples
/// --------
/// >>> import ptc
/// >>> gain = ptc.TimeBaseGenerator(tc=10.0, alpha=1.0, eta=1.0)
/// >>> ctrl = ptc.PredefinedTimeController(gain, ptc.LinearLaw([21.0, 134.75, 257.25]),
/// ...                                     ptc.LinearLaw([6.0, 11.0, 6.0]))
/// >>> ctrl.n, ctrl.switch_times
/// (3, (0.0, 10.0))
/// >>> ctrl.control(20.0, [1.0, 0.0, 0.0])
/// -6.0
#[pyclass(frozen, module = "ptc", name = "PredefinedTimeController")]
pub struct PyPredefinedTimeController {
    inner: Arc<dyn DynController>,
    gain: Py<PyTimeBaseGenerator>,
    law: Py<PyAny>,
    post_law: Py<PyAny>,
    u_max: Option<f64>,
}

impl PyPredefinedTimeController {
    /// The type-erased controller (for the simulator bindings).
    pub(crate) fn dyn_inner(&self) -> Arc<dyn DynController> {
        Arc::clone(&self.inner)
    }
    /// `true` if the law or the post-law is a Python callable.
    pub(crate) fn has_python_law(&self, py: Python<'_>) -> PyResult<bool> {
        Ok(is_python_law(self.law.bind(py))? || is_python_law(self.post_law.bind(py))?)
    }
}

#[pymethods]
impl PyPredefinedTimeController {
    #[new]
    #[pyo3(signature = (gain, law, post_law, u_max = None, n = None))]
    fn new(
        gain: &Bound<'_, PyTimeBaseGenerator>,
        law: &Bound<'_, PyAny>,
        post_law: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::name::u_max)] u_max: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::n)] n: Option<i64>,
    ) -> PyResult<Self> {
        let w0 = extract_law(law, "law")?;
        let wl = extract_law(post_law, "post_law")?;
        let inner = build(&predefined(&gain.get().inner, w0, wl, u_max), n)?;
        Ok(Self {
            inner,
            gain: gain.clone().unbind(),
            law: law.clone().unbind(),
            post_law: post_law.clone().unbind(),
            u_max,
        })
    }

    /// The plant order ``n``.
    #[getter]
    fn n(&self) -> usize {
        self.inner.n()
    }
    /// The gain, a :class:`TimeBaseGenerator`.
    #[getter]
    fn gain(&self, py: Python<'_>) -> Py<PyTimeBaseGenerator> {
        self.gain.clone_ref(py)
    }
    /// The redesigned law ``w_L0``.
    #[getter]
    fn law(&self, py: Python<'_>) -> Py<PyAny> {
        self.law.clone_ref(py)
    }
    /// The post-window law ``w_L``.
    #[getter]
    fn post_law(&self, py: Python<'_>) -> Py<PyAny> {
        self.post_law.clone_ref(py)
    }
    /// The output limit, or ``None`` (unlimited).
    #[getter]
    fn u_max(&self) -> Option<f64> {
        self.u_max
    }

    /// The times ``(t0, t0 + Tc)`` where the window opens and where ``post_law`` takes over.
    #[getter]
    fn switch_times(&self, py: Python<'_>) -> (f64, f64) {
        let g = &self.gain.bind(py).get().inner;
        (g.t0(), g.t0() + g.tc())
    }

    /// Return a new controller with the window restarted at ``t0``.
    ///
    /// For a set-point change or a new manoeuvre: the same gain parameters,
    /// laws, ``u_max`` and ``n``. The classes are immutable, so ``self`` is left
    /// as it is.
    ///
    /// Parameters
    /// ----------
    /// t0 : float
    ///     The new start time of the window.
    ///
    /// Returns
    /// -------
    /// PredefinedTimeController
    ///     The rearmed controller.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If ``t0`` is not finite.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> ctrl = ptc.examples.linear()
    /// >>> ctrl.rearm(5.0).switch_times
    /// (5.0, 15.0)
    /// >>> ctrl.switch_times
    /// (0.0, 10.0)
    fn rearm(slf: &Bound<'_, Self>, t0: f64) -> PyResult<Self> {
        let py = slf.py();
        let s = slf.get();
        let gain = Bound::new(py, s.gain.bind(py).get().rearmed(t0)?)?;
        Self::new(
            &gain,
            s.law.bind(py),
            s.post_law.bind(py),
            s.u_max,
            i64::try_from(s.inner.n()).ok(),
        )
    }

    /// Compute the coordinates ``z`` in which the law is evaluated.
    ///
    /// ``z = Q^-1 Omega(t)^-1 x`` inside the window ``[t0, t0 + Tc)`` (with
    /// ``Omega^-1 x = (x_1, x_2/kappa, ..., x_n/kappa^(n-1))`` and ``Q^-1`` as
    /// :func:`q_inverse` gives it), ``z = x`` outside it.
    ///
    /// Parameters
    /// ----------
    /// t : float or array_like
    ///     A time, or times of shape ``(m,)``.
    /// x : array_like
    ///     A state of shape ``(n,)``, or states of shape ``(m, n)``.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     Shape ``(n,)`` for one ``t`` and one ``x``, else ``(m, n)`` (a length-1
    ///     side broadcasts).
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If a shape does not fit, naming ``t`` or ``x``.
    /// TypeError
    ///     If ``t`` or ``x`` is not real, naming it.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> ctrl = ptc.examples.linear()
    /// >>> ctrl.z_coordinates(20.0, [1.0, 2.0, 3.0]).tolist()
    /// [1.0, 2.0, 3.0]
    fn z_coordinates<'py>(
        &self,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let g = &self.gain.bind(t.py()).get().inner;
        z_coordinates(g, self.inner.n(), t, x)
    }

    /// Compute the control ``u(t, x)``.
    ///
    /// A batch of 4096 or more rows with native laws releases the GIL (other
    /// Python threads run meanwhile) and is computed in chunks of 65536, checking
    /// for Ctrl-C between them.
    ///
    /// Parameters
    /// ----------
    /// t : float or array_like
    ///     A time, or times of shape ``(m,)``.
    /// x : array_like
    ///     A state of shape ``(n,)``, or states of shape ``(m, n)``.
    ///
    /// Returns
    /// -------
    /// float or numpy.ndarray
    ///     A float for one ``t`` and one ``x``, else an array of shape ``(m,)``
    ///     (a length-1 side broadcasts).
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If a shape does not fit, naming ``t`` or ``x``.
    /// TypeError
    ///     If ``t`` or ``x`` is not real, naming it.
    /// KeyboardInterrupt
    ///     On Ctrl-C during a long batch.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> ctrl = ptc.examples.linear()
    /// >>> ctrl.control([20.0, 30.0], [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]).tolist()
    /// [-6.0, -11.0]
    fn control<'py>(
        &self,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        control(self.inner.as_ref(), t, x, || self.has_python_law(t.py()))
    }

    /// Compute ``u(t, x)`` together with what led to it.
    ///
    /// Parameters
    /// ----------
    /// t : float or array_like
    ///     A time, or times of shape ``(m,)``.
    /// x : array_like
    ///     A state of shape ``(n,)``, or states of shape ``(m, n)``.
    ///
    /// Returns
    /// -------
    /// dict
    ///     Keys ``u``, ``phase``, ``kappa``, ``tau``, ``upsilon``,
    ///     ``kappa_saturated``, ``output_saturated``, ``nan_fallback`` and
    ///     ``non_finite_state``: floats, str and bools for one sample, arrays for
    ///     a batch.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If a shape does not fit, naming ``t`` or ``x``.
    /// TypeError
    ///     If ``t`` or ``x`` is not real, naming it.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> d = ptc.examples.linear().diagnostics(20.0, [1.0, 0.0, 0.0])
    /// >>> d["phase"], d["u"], d["kappa"]
    /// ('after', -6.0, 1.0)
    fn diagnostics<'py>(
        &self,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        diagnostics(self.inner.as_ref(), t, x, || self.has_python_law(t.py()))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let mut s = format!(
            "PredefinedTimeController(gain={}, law={}, post_law={}",
            self.gain.bind(py).repr()?,
            self.law.bind(py).repr()?,
            self.post_law.bind(py).repr()?
        );
        if let Some(u) = self.u_max {
            s.push_str(&format!(", u_max={}", fmt_f(u)));
        }
        s.push_str(&format!(", n={})", self.inner.n()));
        Ok(s)
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> (
        Bound<'py, PyType>,
        (
            Py<PyTimeBaseGenerator>,
            Py<PyAny>,
            Py<PyAny>,
            Option<f64>,
            usize,
        ),
    ) {
        let s = slf.get();
        let py = slf.py();
        (
            slf.get_type(),
            (
                s.gain.clone_ref(py),
                s.law.clone_ref(py),
                s.post_law.clone_ref(py),
                s.u_max,
                s.inner.n(),
            ),
        )
    }
}
