//! Edge values into every public constructor and step of the plants: no panic; a
//! rejected value is a `ConfigError` naming the parameter; an accepted configuration stepped with
//! finite inputs stays finite; faults are counted and the state recovers. Each test prints its
//! number of cases (`cargo test -p stiction-plants --test robustness -- --nocapture`).

use stiction_plants::*;
use stiction_testkit::{each_field, edges};

macro_rules! robustness {
    ($t:ident) => {
        mod $t {
            use super::*;

            type T = $t;

            /// The edge values, the negative smallest normal and subnormal, and ordinary values.
            const EDGES: [T; 18] =
                edges![T; -T::MIN_POSITIVE, -T::MIN_POSITIVE / 4.0, 0.4, 1.0, 1e-3, 2.5];

            /// Currents: ordinary, beyond the limit and faulty.
            const CURRENTS: [T; 8] = [0.0, 0.5, -1.0, 3.0, -1e30, T::NAN, T::INFINITY, 0.7];

            /// Builds the actuator and steps it: every state and force finite, every
            /// non-finite current counted as a fault. Returns the cases run.
            fn exercise<F: FrictionModel<T>>(config: ActuatorConfig<T>, friction: F) -> usize {
                let Ok(mut coil) = Actuator::new(config, friction) else {
                    return 1;
                };
                let mut faults = 0;
                for k in 0..40 {
                    let i = CURRENTS[k % CURRENTS.len()];
                    faults += u64::from(!i.is_finite());
                    let s = coil.step(i);
                    assert!(s.position.is_finite() && s.velocity.is_finite(), "{config:?} {i}");
                    assert!(coil.friction_force().is_finite(), "{config:?} {i}");
                }
                assert!(coil.faults() >= faults, "every non-finite current is a fault");
                41
            }

            /// A configuration error names one of `names`.
            fn named<V>(result: &Result<V, ConfigError>, names: &[&str]) {
                if let Err(e) = result {
                    assert!(names.contains(&e.parameter), "{e} not among {names:?}");
                }
            }

            /// Every friction parameter through the model's build and an actuator. The names an
            /// actuator may give: sub-steps, or a parameter that sets the sub-step limit.
            const LIMITS: [&str; 5] = ["substeps", "viscous", "damping", "stiffness", "band"];

            /// A model through an actuator: an error names one of `LIMITS`, and the actuator is
            /// exercised. Returns the cases run.
            fn actuated<F: FrictionModel<T> + Copy>(base: ActuatorConfig<T>, model: F) -> usize {
                named(&Actuator::new(base, model), &LIMITS);
                exercise(base, model)
            }

            /// A model's build: an error names one of `names`, an accepted model is `actuated`.
            /// Returns the cases run, the build counted as one.
            fn built<F: FrictionModel<T> + Copy>(
                base: ActuatorConfig<T>,
                result: Result<F, ConfigError>,
                names: &[&str],
            ) -> usize {
                named(&result, names);
                1 + result.map_or(0, |model| actuated(base, model))
            }

            #[test]
            fn friction_configs() {
                let mut cases = 0;
                let base = ActuatorConfig::<T>::paper();
                for x in EDGES {
                    let c = CoulombConfig::<T>::paper(0.4);
                    for (name, config) in each_field!(c, x => coulomb, viscous) {
                        cases += built(base, config.build(), &[name]);
                    }
                    let s = StribeckConfig::<T>::paper(0.4);
                    let fields = each_field!(s, x => coulomb, stiction, stribeck_velocity, exponent, viscous);
                    for (name, config) in fields {
                        let built = config.build();
                        // A Coulomb level above the unchanged stiction is `stiction`'s fault.
                        named(&built, &[name, "stiction"]);
                        if let Ok(model) = built {
                            cases += actuated(base, model);
                            let k = KarnoppConfig { map: config, band: 2e-3 }.build().unwrap();
                            cases += actuated(base, k);
                        }
                        let band = KarnoppConfig { map: s, band: x }.build();
                        named(&band, &["band"]);
                        if let Ok(model) = band {
                            cases += exercise(base, model);
                        }
                        cases += 2;
                    }
                    let d = DahlConfig::<T>::paper(0.4);
                    for (name, config) in each_field!(d, x => coulomb, stiffness) {
                        cases += built(base, config.build(), &[name]);
                    }
                    let l = LuGreConfig::<T>::paper(0.4);
                    let fields = each_field!(l, x => coulomb, stiction, stribeck_velocity, stiffness, damping, viscous);
                    let cutoff = ("damping_cutoff", LuGreConfig { damping_cutoff: Some(x), ..l });
                    for (name, config) in fields.into_iter().chain([cutoff]) {
                        cases += built(base, config.build(), &[name, "stiction"]);
                    }
                }
                println!("{}: friction_configs ran {cases} cases", stringify!($t));
            }

            #[test]
            fn actuator_configs() {
                let mut cases = 0;
                let p = ActuatorConfig::<T>::paper();
                let models: [Friction<T>; 3] = [
                    CoulombConfig { coulomb: 0.4, viscous: 0.0 }.build().unwrap().into(),
                    KarnoppConfig::paper(0.4).build().unwrap().into(),
                    LuGreConfig::paper(0.4).build().unwrap().into(),
                ];
                for x in EDGES {
                    let period = Period::new(x);
                    named(&period, &["period"]);
                    let fields = each_field!(p, x => mass, force_constant, damping, current_limit, load);
                    let period = ("period", ActuatorConfig { period: period.unwrap_or(p.period), ..p });
                    for (name, config) in fields.into_iter().chain([period]) {
                        for model in models {
                            // A derived force overflowing names the input out of scale: the
                            // one changed.
                            let names = [&[name][..], &LIMITS].concat();
                            named(&Actuator::new(config, model), &names);
                            cases += exercise(config, model);
                        }
                    }
                }
                let most = ActuatorConfig::<T>::MAX_SUBSTEPS;
                for substeps in [0, 1, 2, 7, 1000, most, most + 1, u32::MAX] {
                    let config = ActuatorConfig { substeps, ..p };
                    for model in models {
                        let built = Actuator::new(config, model);
                        named(&built, &["substeps"]);
                        // Out of 1..=MAX_SUBSTEPS always rejected; from 11 (Karnopp at 0.4 N needs
                        // 7) up to the bound always accepted.
                        if substeps == 0 || substeps > most {
                            assert!(built.is_err(), "{substeps}");
                        } else if substeps >= 11 {
                            assert!(built.is_ok(), "{substeps}");
                        }
                        // Stepping 2^18 sub-steps 40 times is the cost bound itself: once.
                        if substeps < 1000 {
                            cases += exercise(config, model);
                        }
                        cases += 1;
                    }
                }
                println!("{}: actuator_configs ran {cases} cases", stringify!($t));
            }

            /// Two actuator parameters at edge values at once (every pair, each parameter
            /// with itself too): an error names one of the two (or a sub-step limit), and an
            /// accepted actuator stays finite, its mean friction too, through faults and
            /// refused periods (a load of the float range's scale on a mass of that scale, an
            /// unlimited current with a load).
            #[test]
            fn pairs_of_actuator_edges() {
                let mut cases = 0;
                let p = ActuatorConfig::<T>::paper();
                let models: [Friction<T>; 3] = [
                    StribeckConfig::paper(0.4).build().unwrap().into(),
                    KarnoppConfig::paper(0.4).build().unwrap().into(),
                    DahlConfig::paper(0.4).build().unwrap().into(),
                ];
                for x in EDGES {
                    for y in EDGES {
                        let firsts = each_field!(p, x => mass, force_constant, damping, current_limit, load);
                        for (first, config) in firsts {
                            let seconds = each_field!(config, y => mass, force_constant, damping, current_limit, load);
                            for (second, config) in seconds {
                                for model in models {
                                    let names = [&[first, second][..], &LIMITS].concat();
                                    named(&Actuator::new(config, model), &names);
                                    cases += exercise(config, model);
                                }
                            }
                        }
                    }
                }
                println!("{}: pairs_of_actuator_edges ran {cases} cases", stringify!($t));
            }

            /// A quantity derived from two inputs that overflows names the one out of scale,
            /// the larger: `K_t i_max`, the largest applied force `K_t i_max + |F_load|` and its
            /// acceleration, an actuator's and a coupled joint's; a load that an unlimited
            /// current's largest finite force cannot carry; a bristle's presliding length.
            #[test]
            fn overflows_name_the_input_out_of_scale() {
                let p = ActuatorConfig::<T>::paper();
                let coulomb = CoulombConfig { coulomb: 0.4, viscous: 0.0 }.build().unwrap();
                let actuator = |c: ActuatorConfig<T>| Actuator::new(c, coulomb).err();
                let overflow = |name| Some(ConfigError::new(name, ErrorKind::Overflow));
                let unlimited = ActuatorConfig { current_limit: T::INFINITY, ..p };
                let cases = [
                    (ActuatorConfig { force_constant: T::MAX, ..p }, "force_constant"),
                    (ActuatorConfig { force_constant: 2.0, current_limit: T::MAX, ..p }, "current_limit"),
                    // 2.4 N + MAX rounds to MAX, whose acceleration on 44 g does not.
                    (ActuatorConfig { load: T::MAX, ..p }, "load"),
                    (ActuatorConfig { current_limit: T::MAX / 2.0, load: T::MAX, ..p }, "load"),
                    (ActuatorConfig { force_constant: T::MAX / 4.0, load: T::MAX, ..p }, "load"),
                    (ActuatorConfig { mass: T::MIN_POSITIVE, load: 1e10, ..p }, "mass"),
                    (ActuatorConfig { load: T::MAX, ..unlimited }, "load"),
                    (ActuatorConfig { load: T::MAX * T::EPSILON, ..unlimited }, "load"),
                ];
                for (config, name) in cases {
                    assert_eq!(actuator(config), overflow(name), "{config:?}");
                }
                // Half of the largest number's last unit (`2^970` in f64, `2^103` in f32:
                // exactly `EPSILON / MIN_POSITIVE`) is the first load that makes a finite force
                // overflow: at it an unlimited current is refused, just below it accepted.
                let half_unit = T::EPSILON / T::MIN_POSITIVE;
                assert_eq!(actuator(ActuatorConfig { load: half_unit, ..unlimited }), overflow("load"));
                let below = half_unit * (1.0 - T::EPSILON);
                assert_eq!(actuator(ActuatorConfig { load: below, ..unlimited }), None);
                // Twice the largest applied force must be finite, for the momentum balance of
                // the mean friction force (the rate of momentum of a mass that scale needs the
                // same headroom): 0.6 MAX N is refused, 0.4 MAX N steps with a finite friction.
                let heavy = ActuatorConfig { mass: 1e30, load: T::MAX * 0.6, ..p };
                assert_eq!(actuator(heavy), overflow("load"));
                let mut coil = Actuator::new(ActuatorConfig { load: T::MAX * 0.4, ..heavy }, coulomb).unwrap();
                for _ in 0..20 {
                    coil.step(3.0);
                    assert!(coil.friction_force().is_finite());
                }
                // A load set later is checked the same way; the old one stays.
                let mut coil = Actuator::new(p, coulomb).unwrap();
                assert_eq!(coil.set_load(T::MAX).err(), overflow("load"));
                assert_eq!(coil.config().load, 0.0);
                // A coupled joint's force.
                let body = IndependentMasses::new([0.044; 2]).unwrap();
                let joint = |force_constant, current_limit| {
                    let mut config = CoupledConfig::<T, 2>::paper();
                    config.joints[1] = JointConfig { force_constant, current_limit };
                    CoupledPlant::new(config, body, [coulomb; 2]).err()
                };
                assert_eq!(joint(T::MAX, 3.0), overflow("force_constant"));
                assert_eq!(joint(2.0, T::MAX), overflow("current_limit"));
                // The presliding length `F / sigma_0` of the bristle models.
                let dahl = |coulomb, stiffness| DahlConfig { coulomb, stiffness }.build().err();
                assert_eq!(dahl(T::MAX, 0.5), overflow("coulomb"));
                assert_eq!(dahl(1e10, T::MIN_POSITIVE), overflow("stiffness"));
                let l = LuGreConfig::<T>::paper(0.4);
                let lugre = |stiction, stiffness| LuGreConfig { stiction, stiffness, ..l }.build().err();
                assert_eq!(lugre(T::MAX, 0.5), overflow("stiction"));
                assert_eq!(lugre(1e10, T::MIN_POSITIVE), overflow("stiffness"));
                println!("{}: overflows_name_the_input_out_of_scale ran 39 cases", stringify!($t));
            }

            /// The bristle models' force at every finite edge velocity and a relaxed, a slightly
            /// and a fully loaded bristle (either way) is never NaN and opposes fast motion; at
            /// speeds where `sigma_0 |v|` overflows it is what the force is: finite where that
            /// is (a bristle barely loaded along the motion, `sigma_1 v`), infinite, of the
            /// motion's sign, where it lies beyond the range.
            #[test]
            fn bristle_forces_at_the_range_s_end() {
                let mut cases = 0;
                let lugre = LuGreConfig::<T>::paper(0.4).build().unwrap();
                let dahl = DahlConfig::<T>::paper(0.4).build().unwrap();
                for load in [0.0, 1e-12, -1e-12, 1.0, -1.0] {
                    let (mut l, mut d) = (lugre, dahl);
                    // 1 m/s over 1 ms loads the bristle fully (presliding is 10 um).
                    l.advance(load, 1e-3);
                    d.advance(load, 1e-3);
                    for v in EDGES.into_iter().filter(|v| v.is_finite()) {
                        for f in [l.force(v, 0.0), d.force(v, 0.0)] {
                            assert!(!f.is_nan(), "{v} after {load}");
                            cases += 1;
                        }
                    }
                    for v in [T::MAX, -T::MAX, 1e30, -1e30] {
                        assert!(l.force(v, 0.0) * v.signum() > 0.0, "{v} after {load}");
                        cases += 1;
                    }
                }
                // LuGre's example: NaN before (`inf * 0` on the relaxed bristle).
                assert_eq!(lugre.force(T::MAX / 2.0, 0.0), T::INFINITY);
                // Barely loaded along the motion: about `sigma_1 v = 41.9 v`, finite.
                let mut barely = lugre;
                barely.advance(1e-12, 1e-3);
                let v = T::MAX / 100.0;
                approx::assert_relative_eq!(barely.force(v, 0.0), 42.06 * v, max_relative = 1e-3);
                println!("{}: bristle_forces_at_the_range_s_end ran {} cases", stringify!($t), cases + 2);
            }

            #[test]
            fn sensors() {
                let mut cases = 0;
                let positions: [T; 9] =
                    [0.0, 1e-3, -2.0, 1e30, -1e30, T::MAX, -T::MAX, T::NAN, 5e-6];
                for x in EDGES {
                    let ideal = PositionSensorConfig::<T>::ideal();
                    for (name, config) in [
                        ("resolution", PositionSensorConfig { resolution: x, ..ideal }),
                        ("noise_std", PositionSensorConfig { noise_std: x, ..ideal }),
                        (
                            "noise_std",
                            PositionSensorConfig {
                                noise_std: x,
                                delayed: true,
                                ..PositionSensorConfig::paper()
                            },
                        ),
                    ] {
                        let built = config.build();
                        named(&built, &[name]);
                        if let Ok(mut sensor) = built {
                            for p in positions {
                                let y = sensor.measure(p);
                                assert!(y.is_finite(), "{config:?} measured {p} as {y}");
                                cases += 1;
                            }
                        }
                        cases += 1;
                    }
                    // Each estimate with the period it is built for (s).
                    for (name, config, period) in [
                        ("period", VelocityEstimatorConfig { filter: VelocityFilter::Difference }, x),
                        (
                            "period",
                            VelocityEstimatorConfig {
                                filter: VelocityFilter::FirstOrder { time_constant: 5e-3 },
                            },
                            x,
                        ),
                        (
                            "time_constant",
                            VelocityEstimatorConfig {
                                filter: VelocityFilter::FirstOrder { time_constant: x },
                            },
                            1e-3,
                        ),
                    ] {
                        let built = Period::new(period).and_then(|p| VelocityEstimator::new(config, p));
                        named(&built, &[name]);
                        if let Ok(mut estimator) = built {
                            for p in positions.iter().chain(&positions) {
                                assert!(estimator.update(*p).is_finite(), "{config:?} at {p}");
                                cases += 1;
                            }
                            // Recovery: at rest again, the estimate returns to zero (or, with a slow
                            // low-pass, decays toward it: 20 000 samples are 20 s at 1 kHz).
                            let first = estimator.update(1.0);
                            let mut v = T::NAN;
                            for _ in 0..20_000 {
                                v = estimator.update(1.0);
                            }
                            let decaying = v.abs() < first.abs() * 0.99;
                            assert!(v.abs() < 1e-6 || decaying, "{config:?} stays at {v}");
                            cases += 1;
                        }
                        cases += 1;
                    }
                }
                println!("{}: sensors ran {cases} cases", stringify!($t));
            }

            #[test]
            fn axes_and_recovery_after_faults() {
                let lugre = LuGreConfig::<T>::paper(0.4).build().unwrap();
                let mut axes = Axes::paper_manipulator(lugre, lugre).unwrap();
                let mut faults = 0;
                for k in 0..200 {
                    let bad = [T::NAN, T::INFINITY, T::NEG_INFINITY][k % 3];
                    let mut currents = [0.5; 6];
                    if k % 4 == 0 {
                        currents[k % 6] = bad;
                        faults += 1;
                    }
                    for s in axes.step(&currents) {
                        assert!(s.position.is_finite() && s.velocity.is_finite());
                    }
                }
                let counted: u64 = axes.axes().iter().map(Actuator::faults).sum();
                assert_eq!(counted, faults);
                // After the faults, ordinary currents move every axis again.
                let before = axes.positions();
                for _ in 0..50 {
                    axes.step(&[1.0; 6]);
                }
                assert!((axes.positions() - before).iter().all(|d| *d > 0.0));
                println!("{}: axes_and_recovery_after_faults ran 251 cases", stringify!($t));
            }

            /// A drive, stepped with the currents (and, if it was built, with the actuator's
            /// unlimited current): the states, current and voltage stay finite and every
            /// non-finite current is a fault. Returns the cases run.
            fn drive<F: FrictionModel<T> + Copy>(
                actuator: ActuatorConfig<T>,
                config: DriveConfig<T>,
                friction: F,
            ) -> usize {
                let Ok(mut drive) = Drive::new(actuator, config, friction) else {
                    return 1;
                };
                let mut faults = 0;
                for k in 0..40 {
                    let i = CURRENTS[k % CURRENTS.len()];
                    faults += u64::from(!i.is_finite());
                    let s = drive.step(i);
                    let (m, l) = (drive.motor(), drive.load());
                    for x in [s.position, s.velocity, m.position, m.velocity, l.position, l.velocity] {
                        assert!(x.is_finite(), "{config:?} {i}");
                    }
                    assert!(drive.current().is_finite() && drive.voltage().is_finite());
                }
                assert!(drive.faults() >= faults, "every non-finite current is a fault");
                41
            }

            /// Every parameter of every drive element at each edge, in the real drive on the
            /// paper's actuator (with and without a current limit) and with LuGre friction: an
            /// error names the parameter (or, as for the actuator, one of `LIMITS`), an accepted drive
            /// stays finite.
            #[test]
            fn drive_configs() {
                let mut cases = 0;
                let coulomb: Friction<T> = CoulombConfig::new(0.4).build().unwrap().into();
                let lugre: Friction<T> = LuGreConfig::paper(0.4).build().unwrap().into();
                let paper = ActuatorConfig::<T>::paper();
                let unlimited = ActuatorConfig { current_limit: T::INFINITY, ..paper };
                let real = DriveConfig::<T>::real();
                let (coil, t, cog) = (CoilConfig::real(), TransmissionConfig::real(), CoggingConfig::real());
                for x in EDGES {
                    let coils = each_field!(coil, x => resistance, inductance, back_emf, supply, bandwidth, loop_rate)
                        .map(|(name, c)| (name, DriveConfig { coil: Some(c), ..real }));
                    let transmissions = each_field!(t, x => load_mass, resonance, damping_ratio)
                        .map(|(name, c)| (name, DriveConfig { transmission: Some(c), ..real }));
                    let coggings = each_field!(cog, x => amplitude, pitch)
                        .map(|(name, c)| (name, DriveConfig { cogging: Some(c), ..real }));
                    let configs = coils.into_iter().chain(transmissions).chain(coggings);
                    for (name, config) in configs {
                        for actuator in [paper, unlimited] {
                            for friction in [coulomb, lugre] {
                                // As `Actuator::new`, a mass too light for the friction names the limit.
                                let names = [name, LIMITS[0], LIMITS[1], LIMITS[2], LIMITS[3]];
                                named(&Drive::new(actuator, config, friction), &names);
                                cases += drive(actuator, config, friction);
                            }
                        }
                    }
                }
                println!("{}: drive_configs ran {cases} cases", stringify!($t));
            }
        }
    };
}

robustness!(f32);
robustness!(f64);
