//! The specs as the `ptc` command reads them (TOML), the order the laws
//! agree on, and the errors of a build.

use super::*;

#[test]
fn the_order_comes_from_the_laws_or_from_n() {
    let spec = linear_spec();
    assert_eq!(spec.order(Some(3)), Ok(3));
    assert_eq!(
        spec.order(Some(2)),
        Err(BuildError::OrderMismatch {
            name: "law",
            order: 3,
            other: "n",
            other_order: 2
        })
    );
    assert_eq!(spec.order(Some(9)), Err(BuildError::UnsupportedOrder(9)));
    // The Aldana-López law's order is fixed: a disagreement is its
    // dimension error for the other order.
    let mut mixed = polyakov_spec();
    mixed.kind = ControllerKind::Predefined {
        gain: GainSpec {
            tc: 10.0,
            alpha: 1.0,
            eta: EtaSpec::Auto,
            t0: 0.0,
            kappa_max: None,
        },
        post_law: PostLaw::Law(
            LawSpec::Linear {
                k: vec![6.0, 11.0, 6.0],
            }
            .into(),
        ),
    };
    assert_eq!(
        mixed.order(None),
        Err(BuildError::Law {
            part: Part::Law,
            error: LawError::Core(Error::UnsupportedDimension {
                n: 3,
                supported: "n = 2 (Aldana-López law)"
            })
        })
    );
    // The same rule for every fixed-order law, with the law's own message.
    let mut bhat = mixed.clone();
    bhat.law = LawSpec::BhatBernstein { a: 0.5 }.into();
    assert!(matches!(
        bhat.order(None),
        Err(BuildError::Law {
            part: Part::Law,
            error: LawError::Core(Error::UnsupportedDimension { n: 3, .. })
        })
    ));
    // A user law of any order needs n.
    struct Zero;
    impl SliceLaw for Zero {
        fn eval(&self, _z: &[f64], _kappa: f64) -> f64 {
            0.0
        }
    }
    let user = ControllerSpec {
        law: LawSource::Slice(Arc::new(Zero)),
        kind: ControllerKind::Autonomous,
        u_max: Some(5.0),
    };
    assert_eq!(user.order(None), Err(BuildError::OrderUnknown));
    assert_eq!(user.order(Some(4)), Ok(4));
    let c = user.build(4).unwrap();
    assert_eq!((c.n(), c.control(0.0, &[1.0; 4])), (4, 0.0));
    assert!(matches!(
        user.build(0),
        Err(BuildError::UnsupportedOrder(0))
    ));
}

#[test]
fn build_errors_name_the_part() {
    let mut spec = linear_spec();
    if let ControllerKind::Predefined { gain, .. } = &mut spec.kind {
        gain.tc = -1.0;
    }
    let e = spec.build(3).err().unwrap();
    assert!(matches!(
        e,
        BuildError::Core {
            part: Part::Gain,
            ..
        }
    ));
    assert_eq!(e.to_string(), "gain: parameter `tc` must be > 0");
    let e = ControllerSpec::from_tables(
        true,
        LawSpec::Linear { k: vec![1.0] },
        None,
        Some(PostLawSpec::Same),
    )
    .err()
    .unwrap();
    assert_eq!(
        e.to_string(),
        "autonomous = true takes no [gain] and no w_l"
    );
    // Lemma 2: the linear law's roots must lie left of -alpha n.
    let slow = ControllerSpec::from_tables(
        false,
        LawSpec::Linear {
            k: vec![6.0, 11.0, 6.0],
        },
        Some(GainSpec {
            tc: 10.0,
            alpha: 1.0,
            eta: EtaSpec::Value(1.0),
            t0: 0.0,
            kappa_max: None,
        }),
        Some(PostLawSpec::Same),
    )
    .unwrap();
    assert!(matches!(
        slow.build(3),
        Err(BuildError::Core {
            part: Part::Controller,
            error: Error::RootCondition { .. }
        })
    ));
}

#[test]
fn gain_spec_rebuilds_a_generator_exactly() {
    let g = ptc_core::TimeBaseGenerator::<f64>::new(7.0, 0.5, 0.9)
        .unwrap()
        .with_t0(1.5)
        .unwrap();
    let (back, eta) = GainSpec::from_generator(&g).build(None).unwrap();
    assert_eq!((back, eta), (g, 0.9));
}

#[test]
fn specs_read_the_command_tables() {
    let law: LawSpec =
        toml::from_str("kind = \"basin\"\nk = [3, 3, 1]\neps1 = 0.1\neps2 = 0.2").unwrap();
    assert_eq!(
        law,
        LawSpec::Basin {
            k: vec![3.0, 3.0, 1.0],
            eps1: 0.1,
            eps2: 0.2,
            rho: 1.0,
            t_bbf: None
        }
    );
    let cases = [
        LawSpec::Linear { k: vec![1.0, 2.0] },
        law,
        LawSpec::AldanaLopez(polyakov_params()),
        LawSpec::BhatBernstein { a: 0.5 },
    ];
    for spec in cases {
        let text = toml::to_string(&spec).unwrap();
        assert_eq!(toml::from_str::<LawSpec>(&text).unwrap(), spec, "{text}");
    }
    for bad in [
        "kind = \"linear\"\nk = [1.0]\nrho = 2.0",
        "kind = \"aldana_lopez\"\nalpha1 = 4\nbeta1 = 0.25\nalpha2 = 4\nbeta2 = 0.25\np = 0.5\nq = 3\nk = 1.5\ntc1 = 5\ntc2 = 5\nl = 1\nm = 2",
        "kind = \"aldana_lopez\"\nalpha1 = 4",
        "kind = \"bhat\"\nk = [1.0]",
    ] {
        assert!(toml::from_str::<LawSpec>(bad).is_err(), "{bad}");
    }
    let e = toml::from_str::<LawSpec>("kind = \"linear\"\nk = [1.0]\nrho = 2.0").unwrap_err();
    assert!(e.to_string().contains("unknown field"), "{e}");
    let gain: GainSpec = toml::from_str("tc = 10").unwrap();
    assert_eq!(
        (gain.alpha, gain.eta, gain.t0, gain.kappa_max),
        (1.0, EtaSpec::Auto, 0.0, None)
    );
    let gain: GainSpec = toml::from_str("tc = 10\neta = 0.5\nkappa_max = 1e6").unwrap();
    assert_eq!(
        toml::from_str::<GainSpec>(&toml::to_string(&gain).unwrap()).unwrap(),
        gain
    );
    assert!(toml::from_str::<GainSpec>("tc = 10\neta = \"some\"").is_err());
    assert!(toml::from_str::<GainSpec>("tc = 10\ntau = 1").is_err());
}

/// The example configurations' controller and disturbance tables.
#[derive(Deserialize)]
struct Tables {
    n: usize,
    #[serde(default)]
    autonomous: bool,
    law: LawSpec,
    gain: Option<GainSpec>,
    w_l: Option<PostLawSpec>,
    #[serde(default)]
    disturbance: BuiltinDisturbance,
    #[serde(default)]
    mode: ModeSpec,
}

#[test]
fn the_example_configs_build() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/config");
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let t: Tables = toml::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let spec = ControllerSpec::from_tables(t.autonomous, t.law, t.gain, t.w_l).unwrap();
        let n = spec.order(Some(t.n)).unwrap();
        assert_eq!(spec.build(n).unwrap().n(), t.n, "{}", path.display());
        t.disturbance.validate().unwrap();
        let mut opts = SimOptions::new(0.0, 10.0);
        t.mode.to_mode(&mut opts).unwrap();
        seen += 1;
    }
    assert!(seen >= 5);
}

#[test]
fn mode_spec_reads_the_mode_table() {
    let mut opts = SimOptions::new(0.0, 1.0);
    let m: ModeSpec =
        toml::from_str("kind = \"sampled\"\nh = 1e-3\nnoise = 1e-6\ndivergence_bound = 1e9")
            .unwrap();
    assert_eq!(
        toml::from_str::<ModeSpec>(&toml::to_string(&m).unwrap()).unwrap(),
        m
    );
    let mode = m.to_mode(&mut opts).unwrap();
    assert_eq!(
        mode,
        SimMode::Sampled(SampledOptions {
            h: 1e-3,
            noise: Some((1e-6, 0)),
            u_sat: None,
            ..SampledOptions::new(1e-3)
        })
    );
    assert_eq!(opts.divergence_bound, Some(1e9));
    assert_eq!(
        ModeSpec::default().to_mode(&mut opts),
        Ok(SimMode::Continuous)
    );
    assert!(toml::from_str::<ModeSpec>("kind = \"sampled\"\nh = 1e-3\nhh = 1").is_err());
    let implicit: ModeSpec =
        toml::from_str("kind = \"sampled\"\nh = 1e-3\ndiscretization = \"implicit\"").unwrap();
    match implicit.to_mode(&mut opts).unwrap() {
        SimMode::Sampled(s) => assert_eq!(s.discretization, Discretization::Implicit),
        other => panic!("{other:?}"),
    }
    assert!(toml::from_str::<ModeSpec>(
        "kind = \"sampled\"\nh = 1e-3\ndiscretization = \"trapezoid\""
    )
    .is_err());
    let bad: ModeSpec = toml::from_str("kind = \"sampled\"\nh = -1").unwrap();
    assert!(bad.to_mode(&mut opts).is_err());
}

#[test]
fn mode_spec_reads_the_landing_switch() {
    let mut opts = SimOptions::new(0.0, 1.0);
    let text = "kind = \"sampled\"\nh = 1e-3\ndiscretization = \"implicit\"\nlanding = false";
    let off: ModeSpec = toml::from_str(text).unwrap();
    let written = toml::to_string(&off).unwrap();
    assert!(written.contains("landing = false"), "{written}");
    assert_eq!(toml::from_str::<ModeSpec>(&written).unwrap(), off);
    assert_eq!(
        off.to_mode(&mut opts).unwrap(),
        SimMode::Sampled(SampledOptions {
            discretization: Discretization::Implicit,
            landing: false,
            ..SampledOptions::new(1e-3)
        })
    );
    // Omitted, the landing is on (as in `SampledOptions::new`), and the
    // written table reads back the same.
    let on: ModeSpec =
        toml::from_str("kind = \"sampled\"\nh = 1e-3\ndiscretization = \"implicit\"").unwrap();
    assert_ne!(on, off);
    assert_eq!(
        toml::from_str::<ModeSpec>(&toml::to_string(&on).unwrap()).unwrap(),
        on
    );
    match on.to_mode(&mut opts).unwrap() {
        SimMode::Sampled(s) => assert!(s.landing),
        other => panic!("{other:?}"),
    }
    // Not with the explicit discretization, nor as anything but a bool.
    let explicit: ModeSpec =
        toml::from_str("kind = \"sampled\"\nh = 1e-3\nlanding = false").unwrap();
    let msg = explicit.to_mode(&mut opts).unwrap_err();
    assert!(msg.contains("landing"), "{msg}");
    assert!(toml::from_str::<ModeSpec>("kind = \"sampled\"\nh = 1e-3\nlanding = 0").is_err());
    assert!(toml::from_str::<ModeSpec>("kind = \"sampled\"\nh = 1e-3\nlandings = true").is_err());
}
