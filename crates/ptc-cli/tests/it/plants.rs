//! `ptc simulate`, `ptc sweep` and `ptc reproduce` with a `[plant]` and a
//! `[reference]`: the worked-example configs, their output files, and the
//! named errors of bad plant tables.

use crate::common::*;

#[test]
fn the_worked_example_configs_settle_before_tc() {
    let out = tmp("plants");
    for (cfg, tc, header) in [
        (
            "dc_motor_linear",
            10.0,
            "t,x1,x2,x3,u,v,error1,error2,error3",
        ),
        (
            "dc_motor_basin",
            10.0,
            "t,x1,x2,x3,u,v,error1,error2,error3",
        ),
        ("pendulum", 10.0, "t,x1,x2,u,v,error1,error2"),
        (
            "two_link_arm",
            2.0,
            "t,x1,x2,x3,x4,u1,u2,v1,v2,error1,error2,error3,error4",
        ),
    ] {
        let path = format!("examples/config/{cfg}.toml");
        let o = ptc(&["simulate", &path, "--out", out.to_str().unwrap()]);
        assert!(
            o.status.success(),
            "{cfg}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        for ext in ["csv", "json", "png", "svg"] {
            assert!(out.join(format!("{cfg}.{ext}")).exists(), "{cfg}.{ext}");
        }
        let csv = std::fs::read_to_string(out.join(format!("{cfg}.csv"))).unwrap();
        assert_eq!(csv.lines().next().unwrap(), header, "{cfg}");
        let j: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(out.join(format!("{cfg}.json"))).unwrap(),
        )
        .unwrap();
        // A law that arrives at Tc itself is within 1e-6 from the first
        // grid point after it (grid t_end/2000 <= Tc/1000 here).
        let t6 = j["t_settle"]["1e-6"].as_f64().unwrap();
        assert!(t6 <= tc * 1.001, "{cfg}: {t6}");
        assert!(j["max_abs_u"].as_f64().unwrap().is_finite());
    }
}

#[test]
fn a_plant_sweep_runs_and_bad_plant_tables_are_named() {
    let dir = tmp("plant_errors");
    let o = ptc(&[
        "sweep",
        "examples/config/pendulum.toml",
        "--box",
        "-1,1,-1,1",
        "--grid",
        "3",
        "--eps",
        "1e-6",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("states      = 9"), "{text}");
    // Several chains: the box is over the arm's state (4 values), and the
    // CSV has a column for each.
    let arm_out = dir.join("arm_sweep");
    let o = ptc(&[
        "sweep",
        "examples/config/two_link_arm.toml",
        "--box",
        "-0.5,0.5,0,0,0.5,1.5,0,0",
        "--grid",
        "2",
        "--eps",
        "1e-3",
        "--out",
        arm_out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("states      = 16"), "{text}");
    assert!(text.contains("unsettled   = 0"), "{text}");
    assert!(!text.contains("failures    ="), "{text}");
    let head = std::fs::read_to_string(arm_out.join("sweep.csv")).unwrap();
    assert!(
        head.lines()
            .next()
            .unwrap()
            .starts_with("run,scenario,x1,x2,x3,x4,"),
        "{head}"
    );
    assert_eq!(head.lines().count(), 17);
    let o = ptc(&[
        "sweep",
        "examples/config/two_link_arm.toml",
        "--box",
        "-1,1,-1,1",
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("2n = 8"));
    let base =
        std::fs::read_to_string(repo_root().join("examples/config/dc_motor_linear.toml")).unwrap();
    for (name, from, to, says) in [
        (
            "order",
            "kind = \"dc_motor\"",
            "kind = \"pendulum\"",
            "plant",
        ),
        ("x0", "x0 = [0.0, 0.0, 0.0]", "x0 = [0.0, 0.0]", "x0"),
        (
            "param",
            "inductance = 0.5",
            "inductance = -0.5",
            "inductance",
        ),
        ("unknown", "friction = 0.1", "frictoin = 0.1", "frictoin"),
        (
            "coeffs",
            "coeffs = [1.0]",
            "coeffs = []",
            "reference.coeffs",
        ),
    ] {
        assert!(base.contains(from), "{from}");
        let p = write_cfg(&dir, &format!("{name}.toml"), &base.replace(from, to));
        let o = ptc(&["simulate", &p, "--out", dir.to_str().unwrap()]);
        assert!(!o.status.success(), "{name}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(says), "{name}: {err}");
        assert_one_line_error(&["simulate", &p, "--out", dir.to_str().unwrap()]);
    }
}
