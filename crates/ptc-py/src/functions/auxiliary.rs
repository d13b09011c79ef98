//! The auxiliary system's matrices: `aux_coefficients`, `q_matrix`,
//! `q_inverse`.

use crate::arrays::array_out;
use crate::errors::core_err;
use crate::order::{check_order, with_n};
use ptc_core::AuxiliarySystem;
use pyo3::prelude::*;

/// Compute the auxiliary system's coefficients ``(a_1, ..., a_n)``.
///
/// ``prod_{i=1..n} (s + alpha (i-1)) = s^n + a_1 s^(n-1) + ... + a_n``
/// (docs/method.md §3).
///
/// Parameters
/// ----------
/// n : int
///     The plant order, from 1 to ``N_MAX``.
/// alpha : float
///     ``alpha > 0``.
///
/// Returns
/// -------
/// numpy.ndarray
///     ``(a_1, ..., a_n)``, shape ``(n,)``.
///
/// Raises
/// ------
/// ValueError
///     If ``n`` is outside ``1..=N_MAX`` or ``alpha`` is invalid.
///
/// Examples
/// --------
/// >>> import ptc
/// >>> ptc.aux_coefficients(3, 1.0).tolist()
/// [3.0, 2.0, 0.0]
#[pyfunction]
#[pyo3(signature = (n, alpha))]
fn aux_coefficients<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = crate::args::name::n)] n: i64,
    #[pyo3(from_py_with = crate::args::name::alpha)] alpha: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let n = check_order(n)?;
    let v: Vec<f64> = with_n!(n, N => {
        let aux = AuxiliarySystem::<f64, N>::new(alpha).map_err(core_err)?;
        Ok(aux.coefficients().iter().copied().collect())
    })?;
    array_out(py, v, &[n])
}

/// Row-major entries of an `n x n` nalgebra matrix.
fn row_major<const N: usize>(m: &ptc_core::nalgebra::SMatrix<f64, N, N>) -> Vec<f64> {
    m.transpose().iter().copied().collect()
}

/// Compute the transform ``Q = C V`` of the auxiliary system (``y = Q z``).
///
/// ``C`` is the controllability matrix of the auxiliary system and ``V`` the
/// Hankel matrix of its coefficients (docs/method.md §3).
///
/// Parameters
/// ----------
/// n : int
///     The plant order, from 1 to ``N_MAX``.
/// alpha : float
///     ``alpha > 0``.
///
/// Returns
/// -------
/// numpy.ndarray
///     ``Q``, shape ``(n, n)``.
///
/// Raises
/// ------
/// ValueError
///     If ``n`` is outside ``1..=N_MAX`` or ``alpha`` is invalid.
///
/// Examples
/// --------
/// >>> import numpy as np, ptc
/// >>> q = ptc.q_matrix(3, 1.0)
/// >>> bool(np.allclose(q @ ptc.q_inverse(3, 1.0), np.eye(3)))
/// True
#[pyfunction]
#[pyo3(signature = (n, alpha))]
fn q_matrix<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = crate::args::name::n)] n: i64,
    #[pyo3(from_py_with = crate::args::name::alpha)] alpha: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let n = check_order(n)?;
    let v: Vec<f64> = with_n!(n, N => {
        let aux = AuxiliarySystem::<f64, N>::new(alpha).map_err(core_err)?;
        Ok(row_major(aux.q()))
    })?;
    array_out(py, v, &[n, n])
}

/// Compute ``Q^-1`` (``z = Q^-1 y``).
///
/// Parameters
/// ----------
/// n : int
///     The plant order, from 1 to ``N_MAX``.
/// alpha : float
///     ``alpha > 0``.
///
/// Returns
/// -------
/// numpy.ndarray
///     ``Q^-1``, shape ``(n, n)``.
///
/// Raises
/// ------
/// ValueError
///     If ``n`` is outside ``1..=N_MAX`` or ``alpha`` is invalid.
///
/// Examples
/// --------
/// >>> import ptc
/// >>> ptc.q_inverse(1, 1.0).tolist()
/// [[1.0]]
#[pyfunction]
#[pyo3(signature = (n, alpha))]
fn q_inverse<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = crate::args::name::n)] n: i64,
    #[pyo3(from_py_with = crate::args::name::alpha)] alpha: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let n = check_order(n)?;
    let v: Vec<f64> = with_n!(n, N => {
        let aux = AuxiliarySystem::<f64, N>::new(alpha).map_err(core_err)?;
        Ok(row_major(aux.q_inv()))
    })?;
    array_out(py, v, &[n, n])
}

/// Adds the auxiliary-system functions to `m`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(aux_coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(q_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(q_inverse, m)?)?;
    Ok(())
}
