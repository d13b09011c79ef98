//! Links the `#[no_panic]` wrappers of `ptc_core::plant` (a link error if any
//! could panic) and runs them on ordinary and hostile inputs: every output
//! is finite.

use ptc_core::examples;
use ptc_core::nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use ptc_core::plant::{
    LinearPlant, MultiNormalFormFeedback, NormalFormFeedback, PolynomialReference, SineReference,
    Tracking,
};
use ptc_no_panic_check::plant::*;

const VALUES: [f64; 9] = [
    0.0,
    1.0,
    -3.5,
    1e-310,
    1e30,
    -1e300,
    f64::MAX,
    f64::INFINITY,
    f64::NAN,
];
const TIMES: [f64; 6] = [0.0, 1.0, 9.999_999, 10.0, 1e30, f64::NAN];

#[test]
fn every_plant_call_links_without_a_panic_path_and_is_finite() {
    // the classroom DC motor
    let a = Matrix3::new(0.0, 1.0, 0.0, 0.0, -10.0, 1.0, 0.0, -0.02, -2.0);
    let b = Vector3::new(0.0, 0.0, 2.0);
    let pd = LinearPlant::new(a, b).unwrap();
    let ps = LinearPlant::<f32, 3>::new(a.map(|v| v as f32), b.map(|v| v as f32)).unwrap();
    let sine_d = Tracking::new(
        examples::linear::<f64>().unwrap(),
        SineReference::new(2.0, 1.0, 0.3).unwrap(),
    );
    let sine_s = Tracking::new(
        examples::linear::<f32>().unwrap(),
        SineReference::new(2.0, 1.0, 0.3).unwrap(),
    );
    let coeffs = [0.5, -2.0, 0.0, 10.0, -15.0, 6.0];
    let poly_d = Tracking::new(
        examples::linear::<f64>().unwrap(),
        PolynomialReference::new(coeffs).unwrap(),
    );
    let poly_s = Tracking::new(
        examples::linear::<f32>().unwrap(),
        PolynomialReference::new(coeffs.map(|v| v as f32)).unwrap(),
    );
    let nf_d = NormalFormFeedback::new(Pendulum, 1.0).unwrap();
    let nf_s = NormalFormFeedback::new(Pendulum, 1.0f32).unwrap();
    let mf_d = MultiNormalFormFeedback::<Coupled, f64>::new(Coupled);
    let mf_s = MultiNormalFormFeedback::<Coupled, f32>::new(Coupled);
    let mut n = 0usize;
    for &t in &TIMES {
        for &p in &VALUES {
            for &q in &VALUES {
                let xd = SVector::from([p, q, 2.0]);
                let xs = xd.map(|v| v as f32);
                let (x2d, x2s) = (SVector::from([p, q]), SVector::from([p as f32, q as f32]));
                let md = SMatrix::<f64, 2, 2>::new(p, 0.5, q, -1.0);
                let ms = md.map(|v| v as f32);
                let ts = t as f32;
                let ctx = format!("t={t} p={p} q={q}");
                let v32 = [
                    linear_input_f32(&ps, &xs, q as f32),
                    track_sine_f32(&sine_s, ts, &xs),
                    track_poly_f32(&poly_s, ts, &xs),
                    normal_form_f32(&nf_s, ts, &x2s, q as f32),
                ];
                let v64 = [
                    linear_input_f64(&pd, &xd, q),
                    track_sine_f64(&sine_d, t, &xd),
                    track_poly_f64(&poly_d, t, &xd),
                    normal_form_f64(&nf_d, t, &x2d, q),
                ];
                assert!(v32.iter().all(|u| u.is_finite()), "{ctx} {v32:?}");
                assert!(v64.iter().all(|u| u.is_finite()), "{ctx} {v64:?}");
                let vecs32 = [to_chain_f32(&ps, &xs), from_chain_f32(&ps, &xs)];
                let vecs64 = [to_chain_f64(&pd, &xd), from_chain_f64(&pd, &xd)];
                assert!(
                    vecs32.iter().all(|z| z.iter().all(|c| c.is_finite())),
                    "{ctx}"
                );
                assert!(
                    vecs64.iter().all(|z| z.iter().all(|c| c.is_finite())),
                    "{ctx}"
                );
                let us = multi_normal_form_f32(&mf_s, ts, &ms, &x2s);
                let ud = multi_normal_form_f64(&mf_d, t, &md, &x2d);
                assert!(us.iter().all(|c| c.is_finite()), "{ctx} {us}");
                assert!(ud.iter().all(|c| c.is_finite()), "{ctx} {ud}");
                n += 1;
            }
        }
    }
    assert_eq!(n, TIMES.len() * VALUES.len() * VALUES.len());
}
