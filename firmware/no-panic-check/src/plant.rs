//! The per-sample calls of `ptc_core::plant`, proved panic-free at link
//! time: the Brunovsky transform and input of a linear plant, tracking a
//! sine and a polynomial, and the normal-form and multivariable feedbacks
//! (on the small models below, which are panic-free themselves).

use ptc_core::examples::LinearExample;
use ptc_core::nalgebra::{SMatrix, SVector};
use ptc_core::plant::{
    LinearPlant, MultiNormalForm, MultiNormalFormFeedback, NormalForm, NormalFormFeedback,
    PolynomialReference, SineReference, Tracking,
};
use ptc_core::{Controller, Real};

/// A damped pendulum in normal form: `f = −sin x_1 − x_2 / 10`,
/// `g = 2 + cos x_1` (so `|g| >= 1`).
#[derive(Debug, Clone, Copy)]
pub struct Pendulum;

impl<T: Real> NormalForm<T, 2> for Pendulum {
    fn f(&self, _t: T, x: &SVector<T, 2>) -> T {
        -x.x.sin() - x.y * T::of_f64(0.1)
    }
    fn g(&self, _t: T, x: &SVector<T, 2>) -> T {
        T::of_f64(2.0) + x.x.cos()
    }
}

/// Two coupled chains of order 2: `f = (−sin y_1 + y_2'/2, y_1 y_2 / 2)`,
/// `G = [[2 + cos(y_2)/2, 0.3], [sin(y_1)/5, 1.5]]`.
#[derive(Debug, Clone, Copy)]
pub struct Coupled;

impl<T: Real> MultiNormalForm<T, 2, 2> for Coupled {
    fn f(&self, _t: T, x: &SMatrix<T, 2, 2>) -> SVector<T, 2> {
        let half = T::of_f64(0.5);
        SVector::from([-x.m11.sin() + half * x.m22, half * x.m11 * x.m12])
    }
    fn g(&self, _t: T, x: &SMatrix<T, 2, 2>) -> SMatrix<T, 2, 2> {
        SMatrix::<T, 2, 2>::new(
            T::of_f64(2.0) + T::of_f64(0.5) * x.m12.cos(),
            T::of_f64(0.3),
            T::of_f64(0.2) * x.m11.sin(),
            T::of_f64(1.5),
        )
    }
}

/// Ex:Linear tracking a sine.
pub type TrackSine<T> = Tracking<LinearExample<T>, SineReference<T>>;
/// Ex:Linear tracking a degree-5 polynomial.
pub type TrackPoly<T> = Tracking<LinearExample<T>, PolynomialReference<T, 6>>;

macro_rules! checked_plant {
    ($($t:ty: $to:ident, $from:ident, $input:ident, $sine:ident, $poly:ident, $nf:ident, $multi:ident;)*) => {$(
        /// `LinearPlant::to_chain`, proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $to(p: &LinearPlant<$t, 3>, x: &SVector<$t, 3>) -> SVector<$t, 3> {
            p.to_chain(x)
        }

        /// `LinearPlant::from_chain`, proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $from(p: &LinearPlant<$t, 3>, z: &SVector<$t, 3>) -> SVector<$t, 3> {
            p.from_chain(z)
        }

        /// `LinearPlant::input`, proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $input(p: &LinearPlant<$t, 3>, z: &SVector<$t, 3>, v: $t) -> $t {
            p.input(z, v)
        }

        /// `Tracking::control` on a sine, proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $sine(c: &TrackSine<$t>, t: $t, x: &SVector<$t, 3>) -> $t {
            c.control(t, x)
        }

        /// `Tracking::control` on a polynomial, proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $poly(c: &TrackPoly<$t>, t: $t, x: &SVector<$t, 3>) -> $t {
            c.control(t, x)
        }

        /// `NormalFormFeedback::input`, proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $nf(fb: &NormalFormFeedback<Pendulum, $t>, t: $t, x: &SVector<$t, 2>, v: $t) -> $t {
            fb.input(t, x, v)
        }

        /// `MultiNormalFormFeedback::input`, proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $multi(
            fb: &MultiNormalFormFeedback<Coupled, $t>,
            t: $t,
            x: &SMatrix<$t, 2, 2>,
            v: &SVector<$t, 2>,
        ) -> SVector<$t, 2> {
            fb.input(t, x, v)
        }
    )*};
}

checked_plant! {
    f32: to_chain_f32, from_chain_f32, linear_input_f32, track_sine_f32, track_poly_f32,
        normal_form_f32, multi_normal_form_f32;
    f64: to_chain_f64, from_chain_f64, linear_input_f64, track_sine_f64, track_poly_f64,
        normal_form_f64, multi_normal_form_f64;
}
