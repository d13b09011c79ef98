//! `ptc design`: the values of ptc-core's design helpers.

use crate::common::*;

#[test]
fn design_prints_the_values_of_ptc_core_design() {
    let o = ptc(&[
        "design",
        "--tc",
        "65",
        "--t-f",
        "15",
        "--alpha",
        "1",
        "--t-hat",
        "10",
        "--gain-budget",
        "1000",
        "--slack-target",
        "5",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    use ptc_core::design;
    let close = |k: &str, v: f64| {
        let got = j[k].as_f64().unwrap();
        assert!(
            (got - v).abs() <= 1e-12 * v.abs().max(1.0),
            "{k}: {got} vs {v}"
        );
    };
    close("eta", design::eta(1.0, 15.0).unwrap());
    close(
        "gain_bound",
        design::gain_bound(65.0, 1.0, 15.0).unwrap().unwrap(),
    );
    close(
        "least_ubst",
        design::least_ubst(65.0, 1.0, 15.0, 10.0).unwrap(),
    );
    close("slack", design::slack(65.0, 1.0, 15.0, 10.0).unwrap());
    close(
        "alpha_for_gain_budget",
        design::alpha_for_gain_budget(65.0, 15.0, 1000.0).unwrap(),
    );
    close(
        "alpha_for_slack",
        design::alpha_for_slack(65.0, 15.0, 10.0, 5.0).unwrap(),
    );
}

#[test]
fn design_prints_the_eta_of_the_alpha_it_found() {
    use ptc_core::design;
    let args = [
        "design",
        "--tc",
        "65",
        "--t-f",
        "15",
        "--t-hat",
        "10",
        "--gain-budget",
        "1000",
        "--slack-target",
        "5",
    ];
    let o = ptc(&[&args[..], &["--json"]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let a_b = design::alpha_for_gain_budget(65.0, 15.0, 1000.0).unwrap();
    let a_s = design::alpha_for_slack(65.0, 15.0, 10.0, 5.0).unwrap();
    assert!((a_b - 1.0).abs() > 1e-3 && (a_s - 1.0).abs() > 1e-3);
    for (k, al) in [("eta_for_gain_budget", a_b), ("eta_for_slack", a_s)] {
        let want = 1.0 - (-al * 15.0f64).exp();
        let got = j[k].as_f64().unwrap_or(f64::NAN);
        assert!((got - want).abs() <= 1e-12, "{k}: {got} vs {want}");
    }
    let o = ptc(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = String::from_utf8_lossy(&o.stdout);
    let eta_b = 1.0 - (-a_b * 15.0f64).exp();
    assert!(
        s.contains(&format!("eta at that alpha = {eta_b:.17e}")),
        "{s}"
    );
}

#[test]
fn sample_period_prints_the_sampled_design_of_ptc_core() {
    let o = ptc(&[
        "design",
        "--sample-period",
        "1e-3",
        "--example",
        "linear",
        "--ball",
        "1e-2",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    use ptc_core::design::sampled::{design, SampledSpec};
    let spec = SampledSpec {
        ball: 1e-2,
        ..SampledSpec::new(1e-3)
    };
    let d = design(&ptc_core::examples::linear::<f64>().unwrap(), &spec).unwrap();
    assert_eq!(j["kappa_cap"].as_f64().unwrap(), d.kappa_cap);
    assert_eq!(j["delta_star"].as_f64().unwrap(), d.delta_star);
    assert_eq!(j["time_to_ball"].as_f64().unwrap(), d.time_to_ball);
    assert!(j["proved"].as_bool().unwrap());
}

#[test]
fn sample_period_needs_an_example_and_rejects_bad_values() {
    let o = ptc(&["design", "--sample-period", "1e-3"]);
    assert!(!o.status.success());
    let o = ptc(&["design", "--sample-period", "-1", "--example", "linear"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("`h`"));
}

#[test]
fn sample_period_designs_the_controller_of_a_config() {
    let cfg = |name: &str| {
        format!(
            "{}/../../examples/config/{name}",
            env!("CARGO_MANIFEST_DIR")
        )
    };
    let run = |source: &[&str]| {
        let mut args = vec![
            "design",
            "--sample-period",
            "1e-3",
            "--ball",
            "1e-2",
            "--json",
        ];
        args.extend_from_slice(source);
        let o = ptc(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()
    };
    let linear = cfg("linear.toml");
    let from_config = run(&["--config", &linear]);
    let from_example = run(&["--example", "linear"]);
    for k in ["kappa_cap", "delta_star", "t_cap", "time_to_ball", "proved"] {
        assert_eq!(from_config[k], from_example[k], "{k}");
    }
    assert_eq!(from_config["config"].as_str(), Some(linear.as_str()));
    // The initial states of the config (x0 = (50, 50, 50)) are covered.
    let j = run(&["--config", &linear, "--initial-radius", "50"]);
    assert!(j["radius_at_cap"].as_f64().unwrap() <= j["radius_used"].as_f64().unwrap());
    // An autonomous controller has no gain to cap.
    let o = ptc(&[
        "design",
        "--sample-period",
        "1e-3",
        "--config",
        &cfg("basin_autonomous.toml"),
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("autonomous"));
    // One source only.
    let o = ptc(&[
        "design",
        "--sample-period",
        "1e-3",
        "--example",
        "linear",
        "--config",
        &linear,
    ]);
    assert!(!o.status.success());
}
