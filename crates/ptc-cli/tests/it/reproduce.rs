//! `ptc reproduce`: the figures and the summary of the paper's examples.

use crate::common::*;

#[test]
fn reproduce_writes_figures_and_a_summary_where_every_claim_holds() {
    let out = tmp("reproduce");
    let o = ptc(&["reproduce", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for ex in ["linear", "basin", "polyakov"] {
        for ext in ["png", "svg"] {
            let p = out.join(format!("fig_{ex}.{ext}"));
            assert!(std::fs::metadata(&p).unwrap().len() > 10_000, "{p:?}");
        }
    }
    let png = std::fs::read(out.join("fig_basin.png")).unwrap();
    assert_eq!(&png[..4], b"\x89PNG");
    let svg = std::fs::read_to_string(out.join("fig_linear.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("t [s]") && svg.contains("Tc = 10"));
    assert!(std::fs::read_to_string(out.join("summary.md"))
        .unwrap()
        .contains("| linear |"));

    for ex in [
        "dc_motor_linear",
        "dc_motor_basin",
        "pendulum",
        "two_link_arm",
    ] {
        let p = out.join(format!("fig_{ex}.png"));
        assert!(std::fs::metadata(&p).unwrap().len() > 10_000, "{p:?}");
    }
    let plants: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("plants.json")).unwrap()).unwrap();
    let plant_runs = plants["runs"].as_array().unwrap();
    assert_eq!(plant_runs.len(), 4);
    assert!(
        plant_runs.iter().all(|r| r["claim_holds"] == true),
        "{plants}"
    );

    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let runs = j["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 15);
    let keys = [
        "example",
        "controller",
        "x0",
        "t_settle",
        "max_abs_u",
        "max_kappa",
        "ubst",
        "rhs_evals",
        "claim_holds",
        "claim",
    ];
    let count = |ex: &str, c: &str| {
        runs.iter()
            .filter(|r| r["example"] == ex && r["controller"] == c)
            .count()
    };
    assert_eq!(count("linear", "redesigned"), 3);
    assert_eq!(count("linear", "autonomous"), 0);
    for ex in ["basin", "polyakov"] {
        assert_eq!(count(ex, "redesigned"), 3);
        assert_eq!(count(ex, "autonomous"), 3);
    }
    for r in runs {
        for k in keys {
            assert!(r.get(k).is_some(), "missing {k} in {r}");
        }
        let ts = r["t_settle"].as_object().unwrap();
        assert!(ts.contains_key("1e-3") && ts.contains_key("1e-6"));
        assert_eq!(r["claim_holds"], true, "{r}");
        let t6 = ts["1e-6"].as_f64().unwrap();
        let ubst = r["ubst"].as_f64().unwrap();
        assert!(t6 <= ubst + 1e-9);
        let expect = match (
            r["example"].as_str().unwrap(),
            r["controller"].as_str().unwrap(),
        ) {
            ("linear", _) => 10.0,
            ("basin", "redesigned") => 65.0,
            ("basin", _) => 578.38,
            _ => 10.0,
        };
        assert_eq!(ubst, expect);
        assert!(r["rhs_evals"].as_u64().unwrap() > 0);
        assert!(r["max_abs_u"].as_f64().unwrap().is_finite());
    }
}
