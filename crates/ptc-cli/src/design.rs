//! `ptc design`: the gain design formulas of ptc_core::design (Corollary 2,
//! Remark 3).
//!
//! The base block (eta, gain bound, UBST, slack) is for `--alpha`; when
//! `--gain-budget` or `--slack-target` finds another alpha, the eta of that
//! alpha, `eta = 1 - exp(-alpha T_f)`, is printed beside it, since the gain
//! needs the pair (alpha, eta) that belong together.
//!
//! With `--sample-period H` (and `--example` or `--config`) it runs the sampling-aware
//! design of ptc_core::design::sampled instead (docs/method.md §7.10): the
//! gain cap `K` that keeps the explicit zero-order-hold loop stable, and the
//! time by which `‖x‖∞ <= ball`.
//!
//! Every number may be negative or `-inf` on the command line (the values
//! allow a leading hyphen); ptc_core::design rejects the invalid ones with an
//! error naming the parameter.

use clap::{Args, ValueEnum};
use ptc_core::design;
use ptc_core::design::sampled::{SampledDesign, SampledSpec};
use ptc_core::examples;

/// Arguments of `ptc design`.
#[derive(Debug, Args)]
pub struct DesignArgs {
    /// The predefined time Tc (s).
    #[arg(
        long,
        allow_hyphen_values = true,
        required_unless_present = "sample_period"
    )]
    pub tc: Option<f64>,
    /// T_f: the settling-time bound of the z-system (in tau); `inf` allowed.
    #[arg(
        long = "t-f",
        allow_hyphen_values = true,
        required_unless_present = "sample_period"
    )]
    pub t_f: Option<f64>,
    /// The gain's alpha.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub alpha: f64,
    /// Find the alpha whose gain bound equals this budget.
    #[arg(long = "gain-budget", allow_hyphen_values = true)]
    pub gain_budget: Option<f64>,
    /// Find the alpha whose slack equals this target (needs --t-hat).
    #[arg(long = "slack-target", requires = "t_hat", allow_hyphen_values = true)]
    pub slack_target: Option<f64>,
    /// T_hat <= T_f: the measured supremum of the z-system's settling time (in tau).
    #[arg(long = "t-hat", allow_hyphen_values = true)]
    pub t_hat: Option<f64>,
    /// The sample period h (s): design the gain cap for the explicit
    /// zero-order-hold loop of `--example` instead.
    #[arg(long = "sample-period", allow_hyphen_values = true)]
    pub sample_period: Option<f64>,
    /// The paper example whose sampled loop is designed.
    #[arg(long, value_enum, conflicts_with = "config")]
    pub example: Option<Example>,
    /// A configuration file (as for `ptc simulate`) whose controller's
    /// sampled loop is designed (any redesigned law).
    #[arg(long)]
    pub config: Option<std::path::PathBuf>,
    /// A bound R0 on |x(t0)|_inf: the initial states the design must cover.
    #[arg(long = "initial-radius", allow_hyphen_values = true)]
    pub initial_radius: Option<f64>,
    /// Safety factor 0 < c < 1 on the critical period (K = c Delta*/h).
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub safety: f64,
    /// Measurement-noise bound a on each state component.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub noise: f64,
    /// The residual ball |x|_inf <= ball of the guarantee.
    #[arg(long, default_value_t = 1e-3, allow_hyphen_values = true)]
    pub ball: f64,
    /// A bound R on |x(t_K)|_inf when the gain reaches its cap (the probe radius).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub radius: f64,
    /// The disturbance bound L (|delta| <= L); default: the example's own
    /// (0 for a configuration file).
    #[arg(long, allow_hyphen_values = true)]
    pub disturbance: Option<f64>,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The paper examples `ptc design --sample-period` designs for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Example {
    /// Ex:Linear.
    Linear,
    /// Ex:Basin1.
    Basin,
    /// Ex:Polyakov (disturbance bound L = 1 by default).
    Polyakov,
}

fn e(err: ptc_core::Error) -> String {
    err.to_string()
}

/// What `ptc design --sample-period` designs: a paper example or the
/// controller of a configuration file.
enum Source<'a> {
    Example(Example),
    Config(&'a std::path::Path),
}

/// `ptc design --sample-period H (--example E | --config FILE) ...`.
fn run_sampled(a: &DesignArgs, h: f64, source: Source<'_>) -> Result<(), String> {
    let spec = SampledSpec {
        safety: a.safety,
        noise: a.noise,
        ball: a.ball,
        radius: a.radius,
        disturbance: a.disturbance.unwrap_or(match source {
            Source::Example(Example::Polyakov) => examples::POLYAKOV_L,
            _ => 0.0,
        }),
        initial_radius: a.initial_radius,
        ..SampledSpec::new(h)
    };
    let d: SampledDesign = match source {
        Source::Example(Example::Linear) => {
            design::sampled::design(&examples::linear::<f64>().map_err(e)?, &spec)
        }
        Source::Example(Example::Basin) => {
            design::sampled::design(&examples::basin::<f64>().map_err(e)?, &spec)
        }
        Source::Example(Example::Polyakov) => {
            design::sampled::design(&examples::polyakov::<f64>().map_err(e)?, &spec)
        }
        Source::Config(path) => {
            let cfg = crate::config::load(path)?;
            let setup = crate::config::RunSetup::from_config(&cfg)?;
            setup.ctrl.design_sampled(&spec).ok_or_else(|| {
                format!(
                    "{}: the controller is autonomous (no gain to cap); the sampled design needs a redesigned one",
                    path.display()
                )
            })?
        }
    }
    .map_err(e)?;
    let (example, config) = match source {
        Source::Example(x) => (Some(format!("{x:?}").to_lowercase()), None),
        Source::Config(p) => (None, Some(p.display().to_string())),
    };
    if a.json {
        let v = serde_json::json!({
            "example": example,
            "config": config,
            "h": h,
            "safety": spec.safety,
            "noise": spec.noise,
            "ball": spec.ball,
            "radius": spec.radius,
            "disturbance": spec.disturbance,
            "initial_radius": spec.initial_radius,
            "radius_used": d.radius,
            "radius_at_cap": d.initial.map(|c| c.radius_at_cap),
            "delta_star": if d.delta_star.is_finite() { serde_json::json!(d.delta_star) } else { serde_json::Value::Null },
            "kappa_cap": d.kappa_cap,
            "delta": d.delta,
            "capped": d.capped,
            "t_cap": d.t_cap,
            "samples_to_ball": d.samples_to_ball,
            "time_to_ball": d.time_to_ball,
            "within_window": d.within_window,
            "proved": d.proved,
        });
        let s = serde_json::to_string_pretty(&v).map_err(|x| x.to_string())?;
        println!("{s}");
    } else {
        println!("h               = {h}");
        println!(
            "Delta*          = {:.6e}   (critical period of the base loop)",
            d.delta_star
        );
        println!(
            "kappa cap K     = {:.6e}   (K = {} Delta*/h; TimeBaseGenerator kappa_max)",
            d.kappa_cap, spec.safety
        );
        println!("Delta = K h     = {:.6e}", d.delta);
        println!("capped          = {}", d.capped);
        println!("t_K             = {:.6}   (kappa reaches K)", d.t_cap);
        println!(
            "time to ball    = {:.6}   (|x|_inf <= {} from |x(t_K)|_inf <= {}; {} samples after t_K)",
            d.time_to_ball, spec.ball, spec.radius, d.samples_to_ball
        );
        println!("within window   = {}", d.within_window);
        if let Some(c) = d.initial {
            println!(
                "initial states  = |x(t0)|_inf <= {}: |x(t_K)|_inf <= {:.6e} measured ({} samples), guarantee from R = {}",
                spec.initial_radius.unwrap_or(0.0),
                c.radius_at_cap,
                c.samples,
                d.radius
            );
        }
        println!(
            "guarantee       = {}",
            if d.proved {
                "proved (linear law: Schur-Cohn and a certified contraction)"
            } else {
                "measured (nonlinear law: probe states of the base loop)"
            }
        );
    }
    Ok(())
}

/// `ptc design ...`.
pub fn run(a: &DesignArgs) -> Result<(), String> {
    if let Some(h) = a.sample_period {
        let source = match (a.example, &a.config) {
            (Some(x), None) => Source::Example(x),
            (None, Some(p)) => Source::Config(p),
            _ => return Err("--sample-period needs --example or --config".to_string()),
        };
        return run_sampled(a, h, source);
    }
    let (Some(tc), Some(t_f)) = (a.tc, a.t_f) else {
        return Err("--tc and --t-f are required".into());
    };
    let eta = design::eta(a.alpha, t_f).map_err(e)?;
    let bound = design::gain_bound(tc, a.alpha, t_f).map_err(e)?;
    let mut obj = serde_json::Map::new();
    obj.insert("tc".into(), tc.into());
    obj.insert(
        "t_f".into(),
        if t_f.is_finite() {
            t_f.into()
        } else {
            serde_json::Value::Null
        },
    );
    obj.insert("alpha".into(), a.alpha.into());
    obj.insert("eta".into(), eta.into());
    obj.insert("gain_bound".into(), bound.into());
    let mut lines = vec![
        format!("Tc          = {}", tc),
        format!("T_f         = {}", t_f),
        format!("alpha       = {}", a.alpha),
        format!("eta         = {eta:.17e}   (1 - exp(-alpha T_f))"),
        format!(
            "gain bound  = {}   ((exp(alpha T_f) - 1)/(alpha Tc))",
            bound
                .map(|b| format!("{b:.17e}"))
                .unwrap_or_else(|| "unbounded".into())
        ),
    ];
    if let Some(t_hat) = a.t_hat {
        let ubst = design::least_ubst(tc, a.alpha, t_f, t_hat).map_err(e)?;
        let slack = design::slack(tc, a.alpha, t_f, t_hat).map_err(e)?;
        obj.insert("t_hat".into(), t_hat.into());
        obj.insert("least_ubst".into(), ubst.into());
        obj.insert("slack".into(), slack.into());
        lines.push(format!("T_hat       = {t_hat}"));
        lines.push(format!("least UBST  = {ubst:.17e}"));
        lines.push(format!("slack       = {slack:.17e}   (Tc - least UBST)"));
    }
    if let Some(b) = a.gain_budget {
        let al = design::alpha_for_gain_budget(tc, t_f, b).map_err(e)?;
        let eta_al = design::eta(al, t_f).map_err(e)?;
        obj.insert("alpha_for_gain_budget".into(), al.into());
        obj.insert("eta_for_gain_budget".into(), eta_al.into());
        lines.push(format!("alpha for gain budget {b} = {al:.17e}"));
        lines.push(format!(
            "eta at that alpha = {eta_al:.17e}   (1 - exp(-alpha T_f))"
        ));
    }
    if let (Some(target), Some(t_hat)) = (a.slack_target, a.t_hat) {
        let al = design::alpha_for_slack(tc, t_f, t_hat, target).map_err(e)?;
        let eta_al = design::eta(al, t_f).map_err(e)?;
        obj.insert("alpha_for_slack".into(), al.into());
        obj.insert("eta_for_slack".into(), eta_al.into());
        lines.push(format!("alpha for slack {target} = {al:.17e}"));
        lines.push(format!(
            "eta at that alpha = {eta_al:.17e}   (1 - exp(-alpha T_f))"
        ));
    }
    if a.json {
        let s = serde_json::to_string_pretty(&serde_json::Value::Object(obj))
            .map_err(|x| x.to_string())?;
        println!("{s}");
    } else {
        for l in lines {
            println!("{l}");
        }
    }
    Ok(())
}
