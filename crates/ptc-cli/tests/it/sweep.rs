//! `ptc sweep`: the empirical UBST, failures, and the sampled mode.

use crate::common::*;

#[test]
fn sweep_reports_the_empirical_ubst() {
    let p = repo_root().join("examples/config/basin.toml");
    let o = ptc(&[
        "sweep",
        p.to_str().unwrap(),
        "--box",
        "0,5,0,10,-10,0",
        "--random",
        "50",
        "--seed",
        "3",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(
        s.contains("max t_settle") && s.contains("slack") && s.contains("states/s"),
        "{s}"
    );
    assert!(s.contains("unsettled   = 0"), "{s}");
}

#[test]
fn sweep_counts_every_failure_and_fails_when_every_run_failed() {
    let d = tmp("failures");
    let base = std::fs::read_to_string(repo_root().join("examples/config/linear.toml")).unwrap();
    // Too few steps to reach t_end: every run fails.
    let p = write_cfg(
        &d,
        "fail.toml",
        &base.replace("[sim]\n", "[sim]\nmax_steps = 2\n"),
    );
    let o = ptc(&[
        "sweep",
        &p,
        "--box=1,2,1,2,1,2",
        "--random",
        "14",
        "--seed",
        "1",
    ]);
    let out = String::from_utf8_lossy(&o.stdout);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{out}\n{err}");
    assert!(out.contains("failures    = 14"), "{out}");
    assert!(out.contains("... and 11 more"), "{out}");
    assert!(err.contains("every one of the 14 runs failed"), "{err}");
}

#[test]
fn sweep_honours_the_sampled_mode_and_its_discretization() {
    let d = tmp("sampled-sweep");
    let base =
        std::fs::read_to_string(repo_root().join("examples/config/polyakov_sampled.toml")).unwrap();
    assert!(base.contains("\nt_end = 9.99\n") && base.contains("\nh = 1e-3\n"));
    let past_tc = base.replace("\nt_end = 9.99\n", "\nt_end = 12.0\n");
    let run = |name: &str, discretization: &str| {
        let cfg = past_tc.replace(
            "\nh = 1e-3\n",
            &format!("\nh = 1e-3\ndiscretization = \"{discretization}\"\n"),
        );
        let p = write_cfg(&d, name, &cfg);
        let o = ptc(&[
            "sweep",
            &p,
            "--box=0.5,1.5,0.5,1.5",
            "--grid",
            "2",
            "--eps",
            "2e-2",
            "--threads",
            "2",
        ]);
        let out = String::from_utf8_lossy(&o.stdout).into_owned();
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        (o.status.success(), out, err)
    };
    let (ok, out, err) = run("implicit.toml", "implicit");
    assert!(ok, "{out}\n{err}");
    assert!(out.contains("unsettled   = 0"), "{out}");
    assert!(!out.contains("failures"), "{out}");
    assert!(out.contains("slack"), "{out}");
    assert!(!err.contains("ignored"), "{err}");
    let (_, out, err) = run("explicit.toml", "explicit");
    assert!(out.contains("failures    = "), "{out}\n{err}");
    assert!(out.contains("diverged at t = "), "{out}\n{err}");
}

#[test]
fn sweep_takes_the_landing_switch_of_the_mode_table() {
    let d = tmp("landing-sweep");
    let base =
        std::fs::read_to_string(repo_root().join("examples/config/polyakov_sampled.toml")).unwrap();
    assert!(base.contains("\nh = 1e-3\n"));
    let run = |name: &str, table: &str| {
        let cfg = base.replace("\nh = 1e-3\n", &format!("\nh = 1e-3\n{table}\n"));
        let p = write_cfg(&d, name, &cfg);
        let o = ptc(&["sweep", &p, "--box=0.5,1.5,0.5,1.5", "--grid", "2"]);
        let out = String::from_utf8_lossy(&o.stdout).into_owned();
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        (o.status.success(), out, err)
    };
    let (ok, out, err) = run("off.toml", "discretization = \"implicit\"\nlanding = false");
    assert!(ok, "{out}\n{err}");
    assert!(!err.contains("ignored"), "{err}");
    let (ok, out, err) = run("explicit.toml", "landing = false");
    assert!(!ok, "{out}\n{err}");
    assert!(err.contains("landing"), "{err}");
}

#[test]
fn sweep_out_streams_every_run_and_every_failure_reason() {
    let d = tmp("sweep-out");
    let base = std::fs::read_to_string(repo_root().join("examples/config/linear.toml")).unwrap();
    let p = write_cfg(
        &d,
        "fail.toml",
        &base.replace("[sim]\n", "[sim]\nmax_steps = 2\n"),
    );
    let out = d.join("out");
    let o = ptc(&[
        "sweep",
        &p,
        "--box=1,2,1,2,1,2",
        "--random",
        "14",
        "--seed",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(1), "{stdout}");
    assert!(stdout.contains("by reason: too_many_steps: 14"), "{stdout}");
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "run,scenario,x1,x2,x3,settle@1e-6,max_abs_u,max_kappa,final_norm,failure"
    );
    assert_eq!(lines.len(), 15);
    assert!(
        lines[1..]
            .iter()
            .all(|l| l.ends_with(",,,,,too_many_steps")),
        "{csv}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(json["n_failed"], 14);
    assert_eq!(json["failure_counts"]["too_many_steps"], 14);
    assert_eq!(json["failures_file"], "sweep-failures.csv");
    // Every failure is a row of the failures CSV (streamed, not in the JSON).
    assert!(json.get("failures").is_none());
    let failures = std::fs::read_to_string(out.join("sweep-failures.csv")).unwrap();
    let rows: Vec<Vec<&str>> = failures.lines().map(|l| l.split(',').collect()).collect();
    assert_eq!(rows[0], ["run", "scenario", "reason", "t"]);
    assert_eq!(rows.len(), 15);
    for (i, r) in rows[1..].iter().enumerate() {
        assert_eq!(r[0], i.to_string());
        assert_eq!(r[1], "0");
        assert_eq!(r[2], "too_many_steps");
        assert!(r[3].parse::<f64>().unwrap() >= 0.0, "{r:?}");
    }
}

#[test]
fn sweep_runs_every_state_under_every_family_member() {
    let d = tmp("sweep-family");
    let p = repo_root().join("examples/config/polyakov.toml");
    let out = d.join("out");
    let o = ptc(&[
        "sweep",
        p.to_str().unwrap(),
        "--box=-2,2,-2,2",
        "--grid",
        "2",
        "--eps",
        "1e-3",
        "--settle-eps",
        "1e-2",
        "--family",
        "sines",
        "--family-range",
        "0.1,1",
        "--members",
        "3",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        stdout.contains("scenarios   = 3 disturbances x 4 states"),
        "{stdout}"
    );
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 12);
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r[0], i.to_string());
        assert_eq!(r[1], (i / 4).to_string());
        // settle@1e-2 <= settle@1e-3 <= Tc = 10, under every member.
        let (a, b): (f64, f64) = (r[4].parse().unwrap(), r[5].parse().unwrap());
        assert!(a <= b && b <= 10.0, "{r:?}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(json["disturbances"].as_array().unwrap().len(), 3);
    assert_eq!(json["disturbances"][0]["kind"], "sine");
}

#[test]
fn worst_case_finds_a_case_at_least_as_slow_as_the_random_sample() {
    let p = repo_root().join("examples/config/linear.toml");
    let o = ptc(&[
        "worst-case",
        p.to_str().unwrap(),
        "--box=-1,1,-1,1,-1,1",
        "--budget",
        "120",
        "--seed",
        "2",
    ]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{out}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let value = |key: &str| -> f64 {
        let line = out.lines().find(|l| l.starts_with(key)).unwrap();
        let v = line.split('=').nth(1).unwrap().trim();
        v.trim_end_matches(" s")
            .split(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    let worst = value("worst t_settle");
    assert!(worst >= value("random best") && worst <= 10.0, "{out}");
    assert!(
        out.contains("slack = ") && out.contains("evaluations = "),
        "{out}"
    );
    let bad = ptc(&[
        "worst-case",
        p.to_str().unwrap(),
        "--box=-1,1,-1,1,-1,1",
        "--budget",
        "5",
    ]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("budget = 5"));
}

#[test]
fn threads_zero_means_all_cores_as_in_python() {
    // `--threads 0` runs (on all cores, as no --threads does) and gives the
    // same sweep as one thread.
    let p = repo_root().join("examples/config/linear.toml");
    let run = |threads: &str| {
        let o = ptc(&[
            "sweep",
            p.to_str().unwrap(),
            "--box=-1,1,-1,1,-1,1",
            "--grid",
            "2",
            "--threads",
            threads,
        ]);
        let out = String::from_utf8_lossy(&o.stdout).into_owned();
        assert!(
            o.status.success(),
            "--threads {threads}: {out}\n{}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(!out.contains("capped"), "{out}");
        out.lines()
            .find(|l| l.starts_with("max t_settle"))
            .map(str::to_string)
    };
    let zero = run("0");
    assert!(zero.is_some());
    assert_eq!(zero, run("1"));
}

#[test]
fn sweep_runs_every_state_under_every_sample_period_noise_and_saturation() {
    // The sampled-mode dimensions, as ptc.sweep(..., h=[...], noise=[...],
    // u_sat=[...]): every state under every combination, h outermost.
    let d = tmp("sweep-sampled");
    let p = repo_root().join("examples/config/polyakov_sampled.toml");
    let base = std::fs::read_to_string(&p).unwrap();
    let cfg = write_cfg(
        &d,
        "s.toml",
        &base.replace("\nt_end = 9.99\n", "\nt_end = 9.0\n"),
    );
    let out = d.join("out");
    let o = ptc(&[
        "sweep",
        &cfg,
        "--box=0.5,1.5,0.5,1.5",
        "--grid",
        "2",
        "--eps",
        "5e-2",
        "--h",
        "1e-3,5e-4",
        "--noise",
        "0,1e-6",
        "--u-sat",
        "inf,50",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(stdout.contains("states      = 32"), "{stdout}");
    assert!(
        stdout.contains("1 disturbances x 8 samplings x 4 states"),
        "{stdout}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    let sc = json["scenarios"].as_array().unwrap();
    assert_eq!(sc.len(), 8);
    assert_eq!(sc[0]["h"], 1e-3);
    assert_eq!(sc[0]["noise"], serde_json::Value::Null);
    assert_eq!(sc[0]["u_sat"], serde_json::Value::Null);
    assert_eq!(sc[3]["noise"], 1e-6);
    assert_eq!(sc[3]["u_sat"], 50.0);
    assert_eq!(sc[4]["h"], 5e-4);
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 33);
    // The first scenario is the config's own [mode]: the same rows as a
    // sweep without the dimensions.
    let plain = d.join("plain");
    let o = ptc(&[
        "sweep",
        &cfg,
        "--box=0.5,1.5,0.5,1.5",
        "--grid",
        "2",
        "--eps",
        "5e-2",
        "--out",
        plain.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let plain_csv = std::fs::read_to_string(plain.join("sweep.csv")).unwrap();
    let first: Vec<&str> = csv.lines().take(5).collect();
    assert_eq!(first, plain_csv.lines().collect::<Vec<_>>());
    // The dimensions need a sampled [mode].
    let cont = repo_root().join("examples/config/polyakov.toml");
    let o = ptc(&[
        "sweep",
        cont.to_str().unwrap(),
        "--box=0,1,0,1",
        "--grid",
        "2",
        "--h",
        "1e-3",
    ]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("sampled"));
    assert_one_line_error(&[
        "sweep",
        &cfg,
        "--box=0,1,0,1",
        "--grid",
        "2",
        "--u-sat",
        "-1",
    ]);
}
