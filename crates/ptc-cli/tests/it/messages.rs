//! Error messages name the key as the file writes it, say what was
//! expected, and fit on one line of at most 200 characters: the cases of a
//! misplaced blame (a span never set, `NaN` as the time, an internal type
//! name, a table header instead of its key, a step-size hint for an
//! overflowing right-hand side, a time in 300 digits).

use crate::common::*;

/// `(file, replaced text, its replacement, what the message must contain,
/// what it must not)`.
type Case = (
    &'static str,
    &'static str,
    &'static str,
    &'static [&'static str],
    &'static [&'static str],
);

const CASES: &[Case] = &[
    (
        "span.toml",
        "t_end = 12.0",
        "t_start = -1e308\nt_end = 1e308",
        &["sim: t_end - t_start", "overflows"],
        &["grid_dt"],
    ),
    (
        "max_steps.toml",
        "t_end = 12.0",
        "t_end = 12.0\nmax_steps = 0",
        &["sim: max_steps = 0: must be >= 1"],
        &["NaN"],
    ),
    (
        "eta.toml",
        "eta = 1.0 ",
        "eta = [1.0] ",
        &["gain.eta", "expected a number in (0, 1] or \"auto\""],
        &["untagged", "EtaRepr"],
    ),
    (
        "w_l.toml",
        "w_l = [6.0, 11.0, 6.0]",
        "w_l = 1.0",
        &["w_l", "expected a list of gains or \"same\""],
        &["untagged", "PostLawRepr"],
    ),
    (
        "law_k.toml",
        "k = [21.0, 134.75, 257.25]",
        "k = \"abc\"",
        &["line 12, law.k: invalid type: string \"abc\""],
        &["in [law]"],
    ),
    (
        "law_field.toml",
        "kind = \"linear\"",
        "kind = \"linear\"\nfoo = 2",
        &["line 12, law.foo: unknown field `foo`"],
        &["in [law]"],
    ),
    (
        "mode_h.toml",
        "kind = \"continuous\"",
        "kind = \"sampled\"\nh = \"x\"",
        &["mode.h: invalid type: string \"x\""],
        &["in [mode]"],
    ),
    (
        "rtol.toml",
        "rtol = 1e-10",
        "rtol = -1.0",
        &["sim: rtol = -1: must be finite and > 0"],
        &["atol"],
    ),
    (
        "overflow.toml",
        "kind = \"zero\"",
        "kind = \"constant\"\nvalue = 1e308",
        &["the disturbance returned 1e308", "x = [50, 50, 50]"],
        &["underflow", "origin_cutoff"],
    ),
    (
        "far_time.toml",
        "t_end = 12.0",
        "t_start = -1e300\nt_end = -9e299",
        &["t = -1e300"],
        &["000000000000"],
    ),
];

#[test]
fn messages_name_the_key_say_what_was_expected_and_fit_on_a_line() {
    let d = tmp("messages");
    let base = std::fs::read_to_string(repo_root().join("examples/config/linear.toml")).unwrap();
    // The far-away run also overflows (the time alone is not an error).
    let far = base.replace("kind = \"zero\"", "kind = \"constant\"\nvalue = 1e308");
    for &(name, from, to, want, not) in CASES {
        let text = if name == "far_time.toml" { &far } else { &base };
        assert!(text.contains(from), "{name}: {from:?} not in the base file");
        let p = write_cfg(&d, name, &text.replacen(from, to, 1));
        let o = ptc(&["simulate", &p, "--out", d.to_str().unwrap()]);
        assert!(!o.status.success(), "{name} succeeded");
        let err = String::from_utf8_lossy(&o.stderr);
        let line = err.trim_end();
        // The file's path is the scratch directory's, not the user's.
        let msg = line.replace(&p, "FILE");
        eprintln!("{name}: {msg}");
        assert_eq!(line.lines().count(), 1, "{name}: {err}");
        assert!(
            msg.chars().count() <= 200,
            "{name}: {} chars: {msg}",
            msg.chars().count()
        );
        for w in want {
            assert!(msg.contains(w), "{name}: {w:?} not in {msg}");
        }
        for n in not {
            assert!(!msg.contains(n), "{name}: {n:?} in {msg}");
        }
    }
}
