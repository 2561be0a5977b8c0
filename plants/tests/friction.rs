//! Friction laws on their own: energy (F v >= 0, LuGre and Dahl passive), LuGre's steady state
//! equals the Stribeck map, bristle bounds, and parameter validation.

macro_rules! friction_tests {
    ($t:ident) => {
        mod $t {
            use approx::assert_relative_eq;
            use proptest::prelude::*;
            use stiction_plants::*;

            /// Relative rounding allowance of this scalar (a few hundred ulps).
            const EPS: $t = 256.0 * <$t>::EPSILON;

            fn stribeck() -> impl Strategy<Value = StribeckConfig<$t>> {
                (0.0..2.0 as $t, 1.0..3.0 as $t, 1e-4..1e-2 as $t, 0.5..3.0 as $t, 0.0..2.0 as $t)
                    .prop_map(|(fc, ratio, vs, a, fv)| StribeckConfig {
                        coulomb: fc,
                        stiction: fc * ratio,
                        stribeck_velocity: vs,
                        exponent: a,
                        viscous: fv,
                    })
            }

            fn lugre() -> impl Strategy<Value = LuGreConfig<$t>> {
                (0.05..2.0 as $t, 1.0..3.0 as $t, 1e-4..1e-2 as $t, 0.01..1.0 as $t)
                    .prop_map(|(fc, ratio, vs, mass)| LuGreConfig {
                        stiction: fc * ratio,
                        stribeck_velocity: vs,
                        ..LuGreConfig::scaled(fc, mass)
                    })
            }

            /// Piecewise-constant velocities (m/s) and their durations (s).
            fn velocity_steps(max: $t) -> impl Strategy<Value = Vec<($t, $t)>> {
                // Drawn in f64 and rounded: proptest's own f32 range sampler can trip its
                // internal assertion (`self.low - result < self.intervals.step`) on these ranges.
                let max = f64::from(max);
                let step = (-max..max, 1e-6..1e-3_f64).prop_map(|(v, dt)| (v as $t, dt as $t));
                proptest::collection::vec(step, 1..200)
            }

            /// Drives a bristle model with `steps`; returns the work done on the contact
            /// (the sum of mean force x velocity x duration) and the sum of its magnitudes.
            fn work<F: FrictionModel<$t>>(model: &mut F, steps: &[($t, $t)]) -> ($t, $t) {
                let (mut work, mut scale) = (0.0, 0.0);
                for &(v, dt) in steps {
                    let p = model.advance(v, dt) * v * dt;
                    work += p;
                    scale += p.abs();
                }
                (work, scale)
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(128))]

                #[test]
                fn static_maps_never_add_energy(
                    config in stribeck(), v in -1.0..1.0 as $t, applied in -10.0..10.0 as $t,
                ) {
                    let stribeck = config.build().unwrap();
                    prop_assert!(stribeck.force(v, applied) * v >= 0.0);
                    let coulomb = CoulombConfig { coulomb: config.coulomb, viscous: config.viscous }
                        .build()
                        .unwrap();
                    prop_assert!(coulomb.force(v, applied) * v >= 0.0);
                    // Karnopp: outside its band, like the map; inside, bounded by F_s.
                    let karnopp = KarnoppConfig { map: config, band: 1e-3 }.build().unwrap();
                    let f = karnopp.force(v, applied);
                    if v.abs() >= 1e-3 {
                        prop_assert!(f * v >= 0.0);
                    } else {
                        prop_assert!(f.abs() <= config.stiction);
                    }
                }

                #[test]
                fn static_maps_hold_the_applied_force_at_rest(
                    config in stribeck(), applied in -10.0..10.0 as $t,
                ) {
                    let map = config.build().unwrap();
                    let expected = applied.clamp(-config.stiction, config.stiction);
                    prop_assert_eq!(map.force(0.0, applied), expected);
                }

                #[test]
                fn stribeck_level_falls_from_static_to_coulomb(config in stribeck(), v in 0.0..1.0 as $t) {
                    let map = config.build().unwrap();
                    let level = map.level(v);
                    prop_assert!(level <= config.stiction * (1.0 + EPS));
                    prop_assert!(level >= config.coulomb * (1.0 - EPS));
                    prop_assert!(map.level(v * 1.5 + 1e-6) <= level * (1.0 + EPS));
                }

                /// At constant velocity the bristle relaxes to `g(v) sgn(v) / sigma_0` and the
                /// force to the Stribeck map with exponent 2 and `F_v = sigma_2`.
                #[test]
                fn lugre_steady_state_is_the_stribeck_map(
                    config in lugre(), v in prop_oneof![-0.5..-1e-5 as $t, 1e-5..0.5 as $t],
                ) {
                    let mut model = config.build().unwrap();
                    // 60 relaxation lengths: exp(-60) is far below rounding.
                    let dt = 60.0 * config.stiction / (config.stiffness * v.abs());
                    model.advance(v, dt);
                    let map = StribeckConfig {
                        coulomb: config.coulomb,
                        stiction: config.stiction,
                        stribeck_velocity: config.stribeck_velocity,
                        exponent: 2.0,
                        viscous: config.viscous,
                    }
                    .build()
                    .unwrap();
                    let expected = map.force(v, 0.0);
                    // The bristle's damping term sigma_1 z' vanishes with z' up to rounding of
                    // z near its target (sigma_1 |v| EPS relative).
                    let tolerance = EPS * (expected.abs() + config.damping * v.abs());
                    prop_assert!((model.force(v, 0.0) - expected).abs() <= tolerance);
                    prop_assert!((model.steady_state(v) - expected).abs() <= tolerance);
                    // And the mean force of a further step is the same constant.
                    prop_assert!((model.advance(v, dt) - expected).abs() <= tolerance);
                }

                /// Dahl's contact is dissipative with storage `sigma_0 z^2 / 2` at every speed:
                /// `F v - S' = sigma_0^2 |v| z^2 / F_c >= 0`. The mean-force update makes the
                /// discrete work exactly the continuous one, so the inequality holds to rounding.
                #[test]
                fn dahl_is_passive(
                    fc in 0.05..2.0 as $t, s0 in 1e3..1e6 as $t, steps in velocity_steps(1.0),
                ) {
                    let mut model = DahlConfig { coulomb: fc, stiffness: s0 }.build().unwrap();
                    let (work, scale) = work(&mut model, &steps);
                    let stored = 0.5 * s0 * model.deflection().powi(2);
                    prop_assert!(work - stored >= -EPS * (scale + stored), "{work} < {stored}");
                }

                /// LuGre with constant `sigma_1` is passive at speeds up to
                /// `4 F_c (sigma_1 + sigma_2) / sigma_1^2` (the storage argument in the docs).
                #[test]
                fn lugre_is_passive_below_its_dissipative_speed(
                    config in lugre(), steps in velocity_steps(1.0),
                ) {
                    let bound = 4.0 * config.coulomb * (config.damping + config.viscous)
                        / config.damping.powi(2);
                    let steps: Vec<_> = steps.iter().map(|&(v, dt)| (v * bound, dt)).collect();
                    let mut model = config.build().unwrap();
                    let (work, scale) = work(&mut model, &steps);
                    let stored = 0.5 * config.stiffness * model.deflection().powi(2);
                    prop_assert!(work - stored >= -EPS * (scale + stored), "{work} < {stored}");
                }

                /// With the damping cutoff `sigma_1 v_d <= 4 F_c sqrt(2 e)` it is passive at any
                /// speed (here up to 1 m/s, 1000 Stribeck velocities).
                #[test]
                fn lugre_with_damping_cutoff_is_passive(
                    config in lugre(), steps in velocity_steps(1.0),
                ) {
                    let cutoff = 4.0 * config.coulomb * (2.0 * core::f64::consts::E as $t).sqrt()
                        / config.damping;
                    let config = LuGreConfig { damping_cutoff: Some(cutoff), ..config };
                    let mut model = config.build().unwrap();
                    let (work, scale) = work(&mut model, &steps);
                    let stored = 0.5 * config.stiffness * model.deflection().powi(2);
                    prop_assert!(work - stored >= -EPS * (scale + stored), "{work} < {stored}");
                }

                /// The exact update is a convex combination of the deflection and its target, so
                /// the bristle force never exceeds the static level.
                #[test]
                fn bristle_force_stays_below_the_static_level(
                    config in lugre(), steps in velocity_steps(1.0),
                ) {
                    let mut model = config.build().unwrap();
                    for &(v, dt) in &steps {
                        model.advance(v, dt);
                        let spring = config.stiffness * model.deflection();
                        prop_assert!(spring.abs() <= config.stiction * (1.0 + EPS));
                    }
                }
            }

            #[test]
            fn reset_relaxes_the_bristles() {
                let mut model = LuGreConfig::<$t>::paper(0.4).build().unwrap();
                model.advance(1e-3, 1e-3);
                assert!(model.deflection() != 0.0);
                model.reset();
                assert_eq!(model.deflection(), 0.0);
            }

            #[test]
            fn paper_lugre_preset_has_the_documented_values() {
                let c = LuGreConfig::<$t>::paper(0.4);
                // Relative 1e-3: the documented values are rounded to three or four digits.
                assert_relative_eq!(c.stiction, 0.6, max_relative = 1e-3);
                assert_relative_eq!(c.stiffness, 4e4, max_relative = 1e-3);
                assert_relative_eq!(c.damping, 41.9, max_relative = 1e-3);
                assert_relative_eq!(c.viscous, 0.16, max_relative = 1e-3);
                assert_relative_eq!((c.stiffness / 0.044).sqrt(), 953.0, max_relative = 1e-3);
                // The published damping ratio 316 / (2 sqrt(1e5)) is kept.
                let ratio = c.damping / (2.0 * (c.stiffness * 0.044).sqrt());
                assert_relative_eq!(ratio, 316.0 / (2.0 * (1e5 as $t).sqrt()), max_relative = 1e-5);
            }
        }
    };
}

friction_tests!(f32);
friction_tests!(f64);

mod validation {
    use stiction_plants::*;

    fn name<M>(result: Result<M, ConfigError>) -> &'static str {
        result.err().expect("should be rejected").parameter
    }

    #[test]
    fn every_bad_parameter_is_named() {
        let s = StribeckConfig::<f64>::paper(0.4);
        assert_eq!(name(StribeckConfig { coulomb: -0.1, ..s }.build()), "coulomb");
        assert_eq!(name(StribeckConfig { stiction: 0.3, ..s }.build()), "stiction");
        assert_eq!(name(StribeckConfig { stiction: f64::NAN, ..s }.build()), "stiction");
        assert_eq!(
            name(StribeckConfig { stribeck_velocity: 0.0, ..s }.build()),
            "stribeck_velocity"
        );
        assert_eq!(name(StribeckConfig { exponent: -2.0, ..s }.build()), "exponent");
        assert_eq!(name(StribeckConfig { viscous: f64::INFINITY, ..s }.build()), "viscous");
        assert_eq!(name(CoulombConfig { coulomb: 1.0, viscous: -1.0 }.build()), "viscous");
        let k = KarnoppConfig::<f64>::paper(0.4);
        assert_eq!(name(KarnoppConfig { band: 0.0, ..k }.build()), "band");
        assert_eq!(name(DahlConfig { coulomb: 0.0, stiffness: 1e4 }.build()), "coulomb");
        assert_eq!(name(DahlConfig { coulomb: 0.4, stiffness: -1.0 }.build()), "stiffness");
        let l = LuGreConfig::<f64>::paper(0.4);
        assert_eq!(name(LuGreConfig { coulomb: 0.0, ..l }.build()), "coulomb");
        assert_eq!(name(LuGreConfig { stiction: 0.2, ..l }.build()), "stiction");
        assert_eq!(name(LuGreConfig { stiffness: 0.0, ..l }.build()), "stiffness");
        assert_eq!(name(LuGreConfig { damping: -1.0, ..l }.build()), "damping");
        assert_eq!(name(LuGreConfig { viscous: f64::NAN, ..l }.build()), "viscous");
        assert_eq!(name(LuGreConfig { damping_cutoff: Some(0.0), ..l }.build()), "damping_cutoff");
        assert_eq!(
            name(LuGreConfig { stribeck_velocity: -1e-3, ..l }.build()),
            "stribeck_velocity"
        );
    }

    #[test]
    fn errors_say_what_is_wrong() {
        let e = StribeckConfig { stiction: 0.3, ..StribeckConfig::<f64>::paper(0.4) }.build();
        assert_eq!(e.unwrap_err().to_string(), "invalid `stiction`: must be at least `coulomb`");
        let e = DahlConfig { coulomb: 0.4, stiffness: f64::NAN }.build();
        assert_eq!(e.unwrap_err().to_string(), "invalid `stiffness`: must be a finite number");
    }

    #[test]
    fn zero_friction_is_allowed_for_static_maps() {
        let map =
            StribeckConfig { coulomb: 0.0, stiction: 0.0, ..StribeckConfig::<f64>::paper(0.0) };
        assert_eq!(map.build().unwrap().force(1.0, 0.0), 0.0);
    }
}

/// The speed bound of constant-`sigma_1` LuGre is real, not an artefact of the proof: load the
/// bristle slowly to `F_s / sigma_0`, then slide fast. The bristle relaxes toward the lower
/// `F_c / sigma_0` and its damping term `sigma_1 z'` pushes along the motion, so the contact does
/// net work on the mass, starting from rest. The damping cutoff removes it.
mod passivity_limits {
    use stiction_plants::*;

    /// Net work (J) done on the contact: 1 s at 0.1 mm/s, then 20 us at `fast` (m/s).
    fn net_work(config: LuGreConfig<f64>, fast: f64) -> f64 {
        let mut model = config.build().unwrap();
        let slow: f64 = (0..1000).map(|_| model.advance(1e-4, 1e-3) * 1e-4 * 1e-3).sum();
        slow + (0..200).map(|_| model.advance(fast, 1e-7) * fast * 1e-7).sum::<f64>()
    }

    #[test]
    fn constant_damping_lugre_returns_energy_at_high_speed() {
        let paper = LuGreConfig::paper(0.4);
        // The loading phase stores and dissipates about 5.1e-5 J; at 1 m/s the contact gives
        // back more than twice that (about -1.1e-4 J net).
        assert!(net_work(paper, 1.0) < -5e-5);
        // Within the dissipative speed (38 mm/s) nothing is returned beyond the stored energy.
        assert!(net_work(paper, 0.03) > 0.0);
    }

    #[test]
    fn damping_cutoff_restores_passivity() {
        let paper = LuGreConfig::paper(0.4);
        let cutoff = 4.0 * paper.coulomb * (2.0 * core::f64::consts::E).sqrt() / paper.damping;
        let config = LuGreConfig { damping_cutoff: Some(cutoff), ..paper };
        for fast in [0.03, 0.1, 1.0, 3.0] {
            assert!(net_work(config, fast) > 0.0, "at {fast} m/s");
        }
    }
}

/// The behaviour of the `Friction` enum that the layers above use (kind, name, level, scaling,
/// steady state, bristles), per variant.
mod behaviour {
    use stiction_plants::*;

    /// A configuration of every model off its preset (so that copying a preset's parameter
    /// instead of the model's would show), with Karnopp's band and LuGre's cutoff set.
    fn models() -> [Friction<f64>; 6] {
        let map =
            StribeckConfig { stribeck_velocity: 2e-3, exponent: 1.5, ..StribeckConfig::paper(0.3) };
        [
            CoulombConfig { coulomb: 0.3, viscous: 0.2 }.build().unwrap().into(),
            map.build().unwrap().into(),
            KarnoppConfig { map, band: 3e-3 }.build().unwrap().into(),
            DahlConfig { coulomb: 0.3, stiffness: 7e4 }.build().unwrap().into(),
            LuGreConfig { damping_cutoff: Some(0.05), stiffness: 5e4, ..LuGreConfig::paper(0.3) }
                .build()
                .unwrap()
                .into(),
            gms().build().unwrap().into(),
        ]
    }

    /// Two GMS elements off the preset, with unequal time constants.
    fn gms() -> GmsConfig<f64> {
        let mut config =
            GmsConfig { exponent: 1.5, attraction: 25.0, count: 2, ..GmsConfig::paper(0.3) };
        config.elements[0] = GmsElement { stiffness: 2e4, damping: 30.0, weight: 0.25 };
        config.elements[1] = GmsElement { stiffness: 6e3, damping: 2.0, weight: 0.75 };
        config.elements[2] = GmsElement::default();
        config.elements[3] = GmsElement::default();
        config
    }

    #[test]
    fn every_kind_builds_its_preset_and_reports_itself() {
        let presets: [Friction<f64>; 6] = [
            CoulombConfig::paper(0.4).build().unwrap().into(),
            StribeckConfig::paper(0.4).build().unwrap().into(),
            KarnoppConfig::paper(0.4).build().unwrap().into(),
            DahlConfig::paper(0.4).build().unwrap().into(),
            LuGreConfig::paper(0.4).build().unwrap().into(),
            GmsConfig::paper(0.4).build().unwrap().into(),
        ];
        let names = ["Coulomb", "Stribeck", "Karnopp", "Dahl", "LuGre", "GMS"];
        let keys = ["coulomb", "stribeck", "karnopp", "dahl", "lugre", "gms"];
        for (i, kind) in FrictionKind::ALL.into_iter().enumerate() {
            let friction = kind.build(0.4).unwrap();
            assert_eq!(friction, presets[i], "{kind}");
            assert_eq!(friction.kind(), kind);
            assert_eq!(models()[i].kind(), kind);
            assert_eq!((kind.name(), friction.name()), (names[i], names[i]));
            assert_eq!((kind.key(), kind.to_string().as_str()), (keys[i], keys[i]));
            assert_eq!(keys[i].parse(), Ok(kind));
            assert_eq!(friction.coulomb(), 0.4, "{kind}");
            assert_eq!(kind.build(f64::NAN).unwrap_err().parameter, "coulomb", "{kind}");
            assert_eq!(kind.build(-0.4).unwrap_err().parameter, "coulomb", "{kind}");
        }
    }

    #[test]
    fn an_unknown_key_names_the_accepted_ones() {
        for key in ["LuGre", "Coulomb", "GMS", "", "gms ", "maxwell"] {
            let err = key.parse::<FrictionKind>().unwrap_err();
            assert_eq!(err, UnknownFriction(key.into()));
            let message = err.to_string();
            assert!(message.contains(&format!("{key:?}")), "{message}");
            for kind in FrictionKind::ALL {
                assert!(message.contains(kind.key()), "{message}");
            }
        }
    }

    /// The scaling the comparison's friction conditions were computed with, written out.
    fn old_scaled(friction: &Friction<f64>, scale: f64) -> Friction<f64> {
        let map = |s: StribeckConfig<f64>| StribeckConfig {
            coulomb: s.coulomb * scale,
            stiction: s.stiction * scale,
            viscous: s.viscous * scale,
            ..s
        };
        match friction {
            Friction::Coulomb(m) => {
                let c = m.config();
                CoulombConfig { coulomb: c.coulomb * scale, viscous: c.viscous * scale }
                    .build()
                    .unwrap()
                    .into()
            }
            Friction::Stribeck(m) => map(m.config()).build().unwrap().into(),
            Friction::Karnopp(m) => {
                let k = m.config();
                KarnoppConfig { map: map(k.map), ..k }.build().unwrap().into()
            }
            Friction::Dahl(m) => {
                let d = m.config();
                DahlConfig { coulomb: d.coulomb * scale, stiffness: d.stiffness * scale }
                    .build()
                    .unwrap()
                    .into()
            }
            Friction::LuGre(m) => {
                let l = m.config();
                LuGreConfig {
                    coulomb: l.coulomb * scale,
                    stiction: l.stiction * scale,
                    stiffness: l.stiffness * scale,
                    damping: l.damping * scale,
                    viscous: l.viscous * scale,
                    ..l
                }
                .build()
                .unwrap()
                .into()
            }
            Friction::Gms(_) => unreachable!("the comparison has no GMS row"),
        }
    }

    #[test]
    fn scaled_is_bit_identical_to_the_old_arithmetic() {
        let presets = FrictionKind::ALL.map(|kind| kind.build(0.4).unwrap());
        let old = |f: &&Friction<f64>| f.kind() != FrictionKind::Gms;
        for friction in models().iter().chain(&presets).filter(old) {
            for scale in [0.0625, 0.5, 1.0, 1.5, 3.0, 0.1, 1e3] {
                assert_eq!(friction.scaled(scale).unwrap(), old_scaled(friction, scale));
            }
        }
    }

    #[test]
    fn scaled_gms_scales_its_forces_and_keeps_its_weights() {
        let scaled = |scale: f64| {
            let mut expected = GmsConfig {
                coulomb: 0.3 * scale,
                stiction: 0.3 * 1.5 * scale,
                attraction: 25.0 * scale,
                viscous: 0.3 * 0.4 * scale,
                ..gms()
            };
            expected.elements[0] =
                GmsElement { stiffness: 2e4 * scale, damping: 30.0 * scale, weight: 0.25 };
            expected.elements[1] =
                GmsElement { stiffness: 6e3 * scale, damping: 2.0 * scale, weight: 0.75 };
            Friction::from(expected.build().unwrap())
        };
        for scale in [0.0625, 0.5, 1.0, 1.5, 3.0, 0.1, 1e3] {
            assert_eq!(models()[5].scaled(scale).unwrap(), scaled(scale), "at {scale}");
        }
        let preset = FrictionKind::Gms.build(0.4).unwrap().scaled(2.5).unwrap();
        let Friction::Gms(preset) = preset else { unreachable!() };
        // The preset's stiffnesses scale with its level, up to rounding (its damping, which
        // keeps a damping ratio on the mass, does not).
        let at = GmsConfig::paper(0.4 * 2.5);
        for (scaled, preset) in preset.config().elements.iter().zip(at.elements) {
            approx::assert_relative_eq!(scaled.stiffness, preset.stiffness, max_relative = 1e-15);
            assert_eq!(scaled.weight, preset.weight);
        }
    }

    #[test]
    fn scaled_keeps_velocities_and_rejects_an_invalid_scale() {
        let Friction::LuGre(lugre) = models()[4].scaled(2.0).unwrap() else { unreachable!() };
        assert_eq!(lugre.config().damping_cutoff, Some(0.05));
        assert_eq!(lugre.config().stribeck_velocity, 1e-3);
        let Friction::Karnopp(karnopp) = models()[2].scaled(2.0).unwrap() else { unreachable!() };
        assert_eq!((karnopp.config().band, karnopp.config().map.exponent), (3e-3, 1.5));
        for friction in models() {
            for scale in [-1.0, f64::NAN, f64::INFINITY] {
                let err = friction.scaled(scale).unwrap_err();
                assert_eq!(err.parameter, "coulomb", "{} at {scale}", friction.name());
            }
        }
    }

    #[test]
    fn steady_state_is_the_map_a_compensator_assumes() {
        let steady = |coulomb, stiction, stribeck_velocity, exponent, viscous| SteadyState {
            coulomb,
            stiction,
            stribeck_velocity,
            exponent,
            viscous,
        };
        let expected = [
            steady(0.3, 0.3, 1.0, 2.0, 0.2),
            steady(0.3, 0.3 * 1.5, 2e-3, 1.5, 0.3 * 0.4),
            steady(0.3, 0.3 * 1.5, 2e-3, 1.5, 0.3 * 0.4),
            steady(0.3, 0.3, 1.0, 2.0, 0.0),
            steady(0.3, 0.3 * 1.5, 1e-3, 2.0, 0.3 * 0.4),
            steady(0.3, 0.3 * 1.5, 1e-3, 1.5, 0.3 * 0.4),
        ];
        for (friction, expected) in models().iter().zip(expected) {
            assert_eq!(friction.steady_state(), expected, "{}", friction.name());
        }
    }

    #[test]
    fn steady_state_is_the_sliding_force_of_the_static_maps_and_of_lugre() {
        let Friction::LuGre(lugre) = models()[4] else { unreachable!() };
        let Friction::Gms(gms) = models()[5] else { unreachable!() };
        for (i, friction) in models().iter().enumerate().filter(|(i, _)| *i != 3) {
            let s = friction.steady_state();
            // Outside Karnopp's band (3 mm/s), inside which it holds the mass.
            for v in [-0.1, -5e-3, 4e-3, 0.05] {
                let r: f64 = (v / s.stribeck_velocity).abs();
                let level = s.coulomb + (s.stiction - s.coulomb) * (-r.powf(s.exponent)).exp();
                let map = level * v.signum() + s.viscous * v;
                let force = match i {
                    4 => lugre.steady_state(v),
                    5 => gms.steady_state(v),
                    _ => friction.force(v, 0.0),
                };
                // The same formula, evaluated in another order: a few roundings.
                approx::assert_relative_eq!(force, map, max_relative = 1e-14);
            }
        }
    }

    #[test]
    fn bristles_are_those_of_the_presliding_models() {
        for friction in &models()[..3] {
            assert_eq!(friction.bristles(), None, "{}", friction.name());
        }
        let dahl = models()[3].bristles().unwrap();
        let preset = LuGreConfig::paper(0.3);
        assert_eq!(dahl, Bristles { stiffness: 7e4, damping: preset.damping });
        let lugre = models()[4].bristles().unwrap();
        assert_eq!(lugre, Bristles { stiffness: 5e4, damping: preset.damping });
        assert_eq!(
            Bristles::paper(0.3),
            Bristles { stiffness: preset.stiffness, damping: preset.damping }
        );
        // GMS's elements as one bristle.
        let gms = models()[5].bristles().unwrap();
        assert_eq!(gms, Bristles { stiffness: 2e4 + 6e3, damping: 30.0 + 2.0 });
        // The Dahl preset's bristles are the LuGre preset's.
        let dahl = FrictionKind::Dahl.build(0.4).unwrap().bristles();
        assert_eq!(dahl, FrictionKind::LuGre.build(0.4).unwrap().bristles());
    }
}
