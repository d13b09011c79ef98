//! `ptc simulate`: every example config, the Bhat–Bernstein config, a
//! sampled divergence, and its output files (all or none, inside `--out`).

use crate::common::*;
use std::path::Path;

#[test]
fn simulate_runs_every_example_config() {
    let out = tmp("simulate");
    for (cfg, bound) in [
        ("linear", 10.0),
        ("basin", 65.0),
        ("basin_autonomous", 50.0),
        ("polyakov", 10.0),
        ("polyakov_sampled", 10.0),
        ("bhat_bernstein", 2.0),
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
        let j: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(out.join(format!("{cfg}.json"))).unwrap(),
        )
        .unwrap();
        let settle = j["t_settle"].as_object().unwrap();
        let last = settle
            .values()
            .filter_map(|v| v.as_f64())
            .fold(0.0, f64::max);
        assert!(last > 0.0 && last < bound, "{cfg}: {settle:?}");
        let csv = std::fs::read_to_string(out.join(format!("{cfg}.csv"))).unwrap();
        let header = csv.lines().next().unwrap();
        assert!(header.starts_with("t,x1,x2") && header.ends_with("u,kappa,tau,phase,mode"));
        assert!(csv.lines().count() > 100);
    }
}

#[test]
fn the_bhat_bernstein_config_settles_before_tc() {
    let out = tmp("bhat_bernstein");
    let o = ptc(&[
        "simulate",
        "examples/config/bhat_bernstein.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("bhat_bernstein.json")).unwrap())
            .unwrap();
    let tc_end = j["tc_end"].as_f64().unwrap();
    assert_eq!(tc_end, 2.0);
    assert_eq!(j["eta"].as_f64(), Some(1.0));
    let t6 = j["t_settle"]["1e-6"].as_f64().unwrap();
    assert!(t6 > 0.0 && t6 < tc_end, "t_settle(1e-6) = {t6}");
    let x_end: Vec<f64> = serde_json::from_value(j["x_end"].clone()).unwrap();
    assert!(x_end.iter().all(|v| v.abs() < 1e-6), "{x_end:?}");

    // The law's own checks reach the user as one line naming the law.
    let d = tmp("bhat_bernstein_bad");
    let base =
        std::fs::read_to_string(repo_root().join("examples/config/bhat_bernstein.toml")).unwrap();
    for (name, text) in [
        ("bb_a.toml", base.replace("a = 0.9 ", "a = 1.5 ")),
        (
            "bb_n.toml",
            base.replace("n = 2 ", "n = 3 ")
                .replace("x0 = [1.0, 1.0]", "x0 = [1.0, 1.0, 1.0]"),
        ),
        ("bb_eta.toml", base.replace("eta = 1.0 ", "eta = 0.5 ")),
    ] {
        assert_ne!(text, base, "{name}");
        let p = write_cfg(&d, name, &text);
        let o = ptc(&["simulate", &p, "--out", d.to_str().unwrap()]);
        assert!(!o.status.success(), "{name} succeeded");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{name}: {err}");
        assert!(
            err.starts_with("error: law: ") || err.starts_with("error: controller: "),
            "{name}: {err}"
        );
    }
}

#[test]
fn ptc_simulate_reports_a_sampled_divergence() {
    // examples/config/polyakov_sampled.toml (h = 1e-3) run on past Tc, with
    // a [mode] divergence_bound.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let cfg = std::fs::read_to_string(root.join("examples/config/polyakov_sampled.toml")).unwrap();
    assert!(cfg.contains("\nt_end = 9.99\n") && cfg.contains("\nh = 1e-3\n"));
    let cfg = cfg
        .replace("\nt_end = 9.99\n", "\nt_end = 12.0\n")
        .replace("\nh = 1e-3\n", "\nh = 1e-3\ndivergence_bound = 1e6\n")
        + "png = false\nsvg = false\n";
    let dir = std::env::temp_dir().join(format!("ptc-sampled-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("diverges.toml");
    std::fs::write(&path, cfg).unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_ptc"))
        .args([
            "simulate",
            path.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    eprintln!("{stdout}");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        stdout.contains("outcome   = the sampled loop diverged at t = 10.00"),
        "{stdout}"
    );
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("diverges.json")).unwrap()).unwrap();
    let d = &j["divergence"];
    let t = d["t"].as_f64().unwrap();
    assert!(t > 10.0 && t <= 10.003, "{d}");
    assert_eq!(d["reason"], "beyond_bound");
    assert_eq!(d["bound"].as_f64(), Some(1e6));
    assert!(
        d["component"].as_u64().is_some_and(|c| c == 1 || c == 2),
        "{d}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The names in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn simulate_writes_all_its_files_or_none() {
    let d = tmp("atomic");
    let (cfgs, out) = (d.join("cfg"), d.join("out"));
    std::fs::create_dir_all(&cfgs).unwrap();
    std::fs::create_dir_all(&out).unwrap();
    let base = std::fs::read_to_string(repo_root().join("examples/config/linear.toml")).unwrap();
    let run = |name: &str| {
        let p = write_cfg(&cfgs, &format!("{name}.toml"), &base);
        ptc(&["simulate", &p, "--out", out.to_str().unwrap()])
    };
    // Success: the four files under their final names, no temporaries.
    let o = run("ok");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(listing(&out), ["ok.csv", "ok.json", "ok.png", "ok.svg"]);
    // The PNG cannot be written (its name is a directory): the run fails,
    // names the file, and leaves neither the CSV, the JSON, the SVG nor a
    // temporary behind.
    std::fs::create_dir(out.join("bad.png")).unwrap();
    let o = run("bad");
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("cannot write") && err.contains("bad.png"),
        "{err}"
    );
    assert_eq!(
        listing(&out),
        ["bad.png", "ok.csv", "ok.json", "ok.png", "ok.svg"]
    );
    assert!(listing(&out.join("bad.png")).is_empty());
}

#[test]
fn an_output_name_with_a_directory_part_is_rejected() {
    let d = tmp("escape");
    let out = d.join("out");
    let base = std::fs::read_to_string(repo_root().join("examples/config/linear.toml")).unwrap();
    for name in ["../escape", "/tmp/escape", "sub/escape", "..", ""] {
        let p = write_cfg(
            &d,
            "e.toml",
            &format!("{base}\n[output]\nname = {name:?}\n"),
        );
        let o = ptc(&["simulate", &p, "--out", out.to_str().unwrap()]);
        assert!(!o.status.success(), "{name:?} accepted");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains("[output] name") && err.contains("plain file name"),
            "{err}"
        );
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
    assert_eq!(listing(&d), ["e.toml"], "nothing written beside --out");
    assert!(!out.exists());
}

/// `[sim] method` selects the integrator: all settle Ex:Linear at the same
/// time (to 1e-10 relative), with different work; an unknown name is a
/// one-line error naming the key.
#[test]
fn the_sim_method_key_selects_the_pair() {
    let d = tmp("method");
    let base = std::fs::read_to_string(repo_root().join("examples/config/linear.toml")).unwrap();
    let mut runs = Vec::new();
    for m in ["dopri5", "dop853", "auto", "rodas"] {
        let p = write_cfg(
            &d,
            &format!("{m}.toml"),
            &base.replace("[sim]\n", &format!("[sim]\nmethod = \"{m}\"\n")),
        );
        let o = ptc(&["simulate", &p, "--out", d.to_str().unwrap()]);
        assert!(
            o.status.success(),
            "{m}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let j: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(d.join(format!("{m}.json"))).unwrap())
                .unwrap();
        let t6 = j["t_settle"]["1e-6"].as_f64().unwrap();
        let evals = j["stats"]["rhs_evals"].as_u64().unwrap();
        runs.push((t6, evals));
    }
    let [(t5, n5), (t8, n8), (ta, na), (tr, _)] = runs[..] else {
        panic!("{runs:?}")
    };
    assert!((t5 - t8).abs() < 1e-10 * t5, "{t5} vs {t8}");
    assert!((tr - t8).abs() < 1e-10 * t8, "rodas: {tr} vs {t8}");
    assert!(n8 < n5, "{n8} vs {n5}");
    // rtol = 1e-10: auto is DOP853.
    assert_eq!((ta, na), (t8, n8));
    let p = write_cfg(
        &d,
        "bad.toml",
        &base.replace("[sim]\n", "[sim]\nmethod = \"rk4\"\n"),
    );
    assert_one_line_error(&["simulate", &p, "--out", d.to_str().unwrap()]);
    let o = ptc(&["simulate", &p, "--out", d.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("method"));
}

/// Ex:Linear with `extra` added to its `[sim]` table and `output` as its
/// `[output]` table.
fn linear_with(dir: &Path, name: &str, extra: &str, output: &str) -> String {
    let base = std::fs::read_to_string(repo_root().join("examples/config/linear.toml")).unwrap();
    let text = format!(
        "{}\n[output]\n{output}\n",
        base.replace("[sim]\n", &format!("[sim]\n{extra}\n"))
    );
    write_cfg(dir, name, &text)
}

#[test]
fn a_run_too_large_for_memory_is_refused_before_it_starts() {
    let d = tmp("budget");
    let out = d.join("out");
    // 6e7 grid points held for the figure (the CSV streams the steps):
    // refused at once, naming grid_dt and the limit, nothing written.
    let p = linear_with(&d, "fine.toml", "grid_dt = 2e-7", "");
    let start = std::time::Instant::now();
    let o = ptc(&["simulate", &p, "--out", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("grid_dt = 2e-7 needs 11.3 GiB of memory for its results (limit 2.0 GiB)"),
        "{err}"
    );
    assert!(err.contains("[output] max_memory or --max-memory"), "{err}");
    assert!(start.elapsed().as_secs_f64() < 30.0);
    assert!(!out.exists() || listing(&out).is_empty());
    assert_one_line_error(&["simulate", &p, "--out", out.to_str().unwrap()]);
    // The limit is the flag's, else the file's; a bad size names its key.
    let small = linear_with(&d, "small.toml", "", "max_memory = \"1KiB\"");
    let o = ptc(&["simulate", &small, "--out", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("max_steps = 5e6 needs") && err.contains("(limit 1.0 KiB)"),
        "{err}"
    );
    let o = ptc(&[
        "simulate",
        &small,
        "--out",
        out.to_str().unwrap(),
        "--max-memory",
        "3GiB",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = ptc(&["simulate", &p, "--max-memory", "2 parsecs"]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("--max-memory \"2 parsecs\""));
    let bad = linear_with(&d, "bad.toml", "", "max_memory = -3");
    let o = ptc(&["simulate", &bad, "--out", out.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("max_memory"));
}

#[test]
fn a_grid_csv_is_streamed_whole_within_a_limit_that_could_not_hold_it() {
    // 2e5 grid rows of n = 3 would need 38.5 MiB held; streamed, the run
    // keeps 1e5 rows for the figure and fits in 30 MiB, and the CSV still
    // has every grid row, in order and evenly spaced.
    let d = tmp("stream");
    let out = d.join("out");
    let p = linear_with(
        &d,
        "grid.toml",
        "t_end = 2.0\ngrid_dt = 1e-5\nmax_steps = 10000",
        "csv_rows = \"grid\"\nname = \"g\"",
    );
    let p_text = std::fs::read_to_string(&p)
        .unwrap()
        .replace("t_end = 12.0\n", "");
    std::fs::write(&p, p_text).unwrap();
    let o = ptc(&[
        "simulate",
        &p,
        "--out",
        out.to_str().unwrap(),
        "--max-memory",
        "30MiB",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("g.csv")).unwrap();
    let t: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(t.len(), 200_001);
    for (k, tk) in t.iter().enumerate() {
        // t_k = t_start + k dt, as the grid computes it.
        assert_eq!(*tk, 1e-5 * k as f64, "row {k}");
    }
    assert_eq!(listing(&out), ["g.csv", "g.json", "g.png", "g.svg"]);
}
