//! The figure and the labels of a run with a plant: the plant's states, its
//! inputs and the tracking error, named in the plant's own units.

use ptc_cli::plot::{Figure, Panel, Scale, Series};
use ptc_sim::dynamic::PlantSamples;

/// The state and input labels of the plant named `plant` (`n` states, `m`
/// inputs).
pub fn labels(plant: &str, n: usize, m: usize) -> (Vec<String>, Vec<String>) {
    let own = |xs: &[&str], us: &[&str]| {
        (
            xs.iter().map(|s| s.to_string()).collect(),
            us.iter().map(|s| s.to_string()).collect(),
        )
    };
    match (plant, n, m) {
        ("dc_motor", 3, 1) => own(
            &["angle theta [rad]", "speed omega [rad/s]", "current i [A]"],
            &["voltage V [V]"],
        ),
        ("pendulum", 2, 1) => own(&["theta [rad]", "theta' [rad/s]"], &["torque [N m]"]),
        ("two_link_arm", 4, 2) => own(
            &["q1 [rad]", "q1' [rad/s]", "q2 [rad]", "q2' [rad/s]"],
            &["tau1 [N m]", "tau2 [N m]"],
        ),
        _ => (
            (1..=n).map(|i| format!("x{i}")).collect(),
            if m == 1 {
                vec!["u".into()]
            } else {
                (1..=m).map(|j| format!("u{j}")).collect()
            },
        ),
    }
}

/// Column `j` of the row-major `values` with `width` columns.
fn column(values: &[f64], width: usize, j: usize) -> Vec<f64> {
    values
        .chunks_exact(width.max(1))
        .map(|row| row.get(j).copied().unwrap_or(f64::NAN))
        .collect()
}

/// The states, inputs and error panels of `s` (three rows).
pub fn figure(
    s: &PlantSamples,
    plant: &str,
    title: &str,
    t_range: (f64, f64),
    vline: Option<(f64, String)>,
) -> Figure {
    let (xl, ul) = labels(plant, s.n, s.m);
    let series = |values: &[f64], width: usize, names: &[String]| -> Vec<Series> {
        (0..width)
            .map(|j| Series {
                label: names.get(j).cloned().unwrap_or_default(),
                t: s.t.clone(),
                y: column(values, width, j),
            })
            .collect()
    };
    let vlines: Vec<(f64, String)> = vline.into_iter().collect();
    let errors = series(
        &s.error,
        s.n,
        &xl.iter().map(|l| format!("error {l}")).collect::<Vec<_>>(),
    );
    let edata: Vec<&[f64]> = errors.iter().map(|e| e.y.as_slice()).collect();
    let panels = vec![
        Panel {
            title: "plant state".into(),
            y_label: "x".into(),
            series: series(&s.x, s.n, &xl),
            scale: Scale::Linear,
            vlines: vlines.clone(),
            t_range,
        },
        Panel {
            title: "plant input".into(),
            y_label: "u".into(),
            series: series(&s.u, s.m, &ul),
            scale: Scale::Linear,
            vlines: vlines.clone(),
            t_range,
        },
        Panel {
            title: "tracking error x - x_r (symlog)".into(),
            y_label: "error".into(),
            scale: Scale::symlog_for(&edata, 13.0, 1e-13),
            series: errors,
            vlines,
            t_range,
        },
    ];
    Figure {
        title: title.into(),
        x_label: "t [s]".into(),
        rows: 3,
        cols: 1,
        panels,
    }
}
