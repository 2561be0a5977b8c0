//! The permanent robustness suite of the controllers crate, for f32 and f64.
//!
//! Every public constructor and configuration is fed edge values (NaN, ±inf, ±MAX,
//! ±MIN_POSITIVE, ±subnormal, ±0, huge, tiny, negatives), first one parameter at a time around
//! a nominal configuration, then in random combinations (proptest). For each attempt:
//! - nothing panics;
//! - a rejected value gives a `ConfigError` naming the parameter that was changed (or, for a
//!   derived quantity, the parameter the docs name for it);
//! - an accepted configuration, stepped with finite inputs (extreme ones included) at normal and
//!   extreme periods, never commands a non-finite value nor reports a NaN term;
//! - a sample with a non-finite input leaves the state exactly as a twin's that never saw it;
//! - after extreme samples the law still works: finite commands on normal samples, and a reset
//!   brings it back to a freshly built twin's behaviour.
//!
//! That an overflowed law returns to normal control (rather than holding a finite but stuck
//! state) is shown case by case in `reliability.rs`.
//!
//! Each test prints how many configurations and steps it ran (`--nocapture`).

use core::fmt::Debug;
use core::sync::atomic::{AtomicUsize, Ordering};

use nalgebra::{SVector, Vector2};
use proptest::prelude::*;
use stiction_controllers::*;

/// Configurations attempted and steps run, over the whole suite.
static CONFIGS: AtomicUsize = AtomicUsize::new(0);
static STEPS: AtomicUsize = AtomicUsize::new(0);

fn count(configs: usize, steps: usize) {
    CONFIGS.fetch_add(configs, Ordering::Relaxed);
    STEPS.fetch_add(steps, Ordering::Relaxed);
}

fn report(test: &str) {
    println!(
        "robustness {test}: {} configurations, {} steps so far (suite-wide)",
        CONFIGS.load(Ordering::Relaxed),
        STEPS.load(Ordering::Relaxed)
    );
}

/// A coupled regressor over all four signals, shaped like a two-link arm's (inertia coupled
/// through `cos q1`, Coriolis products `sin q1 q' q_r'`, gravity, Coulomb and viscous friction):
/// with extreme finite samples its products overflow, which the law must survive.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Coupled;

impl<T: Real> Regressor<T, 2, 6> for Coupled {
    fn regressor(&self, x: &RegressorSignals<T, 2>) -> nalgebra::SMatrix<T, 2, 6> {
        let (q, v, vr, ar) =
            (x.position, x.velocity, x.reference_velocity, x.reference_acceleration);
        let (c, s1) = (q[1].cos(), q[1].sin());
        let two = T::one() + T::one();
        let inertia0 = c * (two * ar[0] + ar[1]) - s1 * (v[1] * vr[0] + (v[0] + v[1]) * vr[1]);
        let inertia1 = c * ar[0] + s1 * v[0] * vr[0];
        let sign = |v: T| SignShape::Hard.sign(v);
        let zero = T::zero();
        #[rustfmt::skip]
        let y = nalgebra::SMatrix::<T, 2, 6>::from_row_slice(&[
            ar[0], ar[1],         inertia0, q[0].cos(), sign(v[0]), v[0],
            zero,  ar[0] + ar[1], inertia1, zero,       sign(v[1]), v[1],
        ]);
        y
    }
}

/// A `Field` that stores the value in `c.$place`; an error names `$name` or one of `$related`.
macro_rules! field {
    ($name:literal $(, $related:literal)* => $($place:ident).+) => {
        ($name, &[$($related),*], |c, v| {
            c.$($place).+ = v;
            Ok(())
        })
    };
}

/// A `Field` that sets the lower end of the `Limits` in `c.$limits`, keeping the upper one.
macro_rules! min_of {
    ($limits:ident $(, $related:literal)*) => {
        ("min", &[$($related),*], |c, v| {
            c.$limits = Limits::new(v, c.$limits.max())?;
            Ok(())
        })
    };
}

/// A `Field` that sets the upper end of the `Limits` in `c.$limits`, keeping the lower one: an
/// upper end below the lower one is reported on `min`.
macro_rules! max_of {
    ($limits:ident $(, $related:literal)*) => {
        ("max", &["min", $($related),*], |c, v| {
            c.$limits = Limits::new(c.$limits.min(), v)?;
            Ok(())
        })
    };
}

macro_rules! suite {
    ($name:ident, $t:ty, subnormal: $sub:expr, huge: $huge:expr, tiny: $tiny:expr) => {
        mod $name {
            use super::*;
            type T = $t;

            /// The edge values every parameter is tried with.
            const EDGES: [T; 17] = [
                T::NAN,
                T::INFINITY,
                T::NEG_INFINITY,
                T::MAX,
                -T::MAX,
                T::MIN_POSITIVE,
                -T::MIN_POSITIVE,
                $sub,
                -$sub,
                0.0,
                -0.0,
                $huge,
                -$huge,
                $tiny,
                -1.0,
                1.0,
                0.5,
            ];

            fn finite_edges() -> impl Iterator<Item = T> {
                EDGES.into_iter().filter(|x| x.is_finite())
            }

            /// Periods: the usual one, and the extremes `Period` accepts.
            fn periods() -> Vec<Period<T>> {
                let mut periods = vec![Period::new(1e-3).unwrap()];
                periods.extend(EDGES.iter().filter_map(|&x| Period::new(x).ok()));
                periods
            }

            /// Normal samples: a slow sine with its velocity, measured lagging.
            fn normal(k: usize) -> (Reference<T>, Measurement<T>) {
                let phase = k as T * 0.2;
                let reference = Reference::new(1e-3 * phase.sin(), 1e-2 * phase.cos(), -0.1 * phase.sin());
                (reference, Measurement::new(0.9e-3 * phase.sin(), 0.9e-2 * phase.cos()))
            }

            /// Extreme but finite samples: every finite edge, in every field, in both signs.
            fn extreme() -> Vec<(Reference<T>, Measurement<T>)> {
                let mut samples = Vec::new();
                for x in finite_edges() {
                    samples.push((Reference::new(x, x, x), Measurement::new(-x, -x)));
                    samples.push((Reference::new(x, -x, 0.0), Measurement::new(0.0, x)));
                    samples.push((Reference::setpoint(0.0), Measurement::new(x, 0.0)));
                }
                samples
            }

            /// Samples with one non-finite field each.
            fn non_finite() -> Vec<(Reference<T>, Measurement<T>)> {
                let mut samples = Vec::new();
                for bad in [T::NAN, T::INFINITY, T::NEG_INFINITY] {
                    let (r, m) = normal(3);
                    samples.push((Reference { position: bad, ..r }, m));
                    samples.push((Reference { velocity: bad, ..r }, m));
                    samples.push((Reference { acceleration: bad, ..r }, m));
                    samples.push((r, Measurement { position: bad, ..m }));
                    samples.push((r, Measurement { velocity: bad, ..m }));
                }
                samples
            }

            /// Whether no term of `out` is NaN (an overflowed term may be infinite).
            fn no_nan_term(out: &Output<T>) -> bool {
                let t = out.terms;
                [t.proportional, t.integral, t.derivative, t.feedforward].iter().all(|x| !x.is_nan())
            }

            /// The period of the nominal configurations: 1 ms.
            fn h() -> Period<T> {
                Period::new(1e-3).unwrap()
            }

            /// The stepping checks for a law `build` makes of an accepted configuration, built
            /// for each of the [`periods`]; returns the number of steps run.
            fn check<C: Controller<T> + Clone + PartialEq + Debug>(
                build: impl Fn(Period<T>) -> Result<C, ConfigError>,
            ) -> usize {
                let mut steps = 0;
                for period in periods() {
                    let built = build(period).unwrap_or_else(|e| panic!("{period:?}: {e}"));
                    let mut law = built.clone();
                    for k in 0..5 {
                        let (r, m) = normal(k);
                        assert!(law.step(&r, &m).command.is_finite(), "{law:?}");
                        steps += 1;
                    }
                    for (r, m) in extreme() {
                        let out = law.step(&r, &m);
                        assert!(out.command.is_finite(), "{r:?} {m:?} {period:?}: {out:?}\n{law:?}");
                        assert!(no_nan_term(&out), "{r:?} {m:?} {period:?}: {out:?}\n{law:?}");
                        steps += 1;
                    }
                    // Back to normal samples: the law keeps commanding finite values.
                    for k in 0..5 {
                        let (r, m) = normal(k);
                        assert!(law.step(&r, &m).command.is_finite(), "{law:?}");
                        steps += 1;
                    }
                    // Non-finite samples are ignored without a trace.
                    let twin = law.clone();
                    let last = law.step(&normal(0).0, &normal(0).1);
                    let mut twin_after = twin.clone();
                    twin_after.step(&normal(0).0, &normal(0).1);
                    for (r, m) in non_finite() {
                        assert_eq!(law.step(&r, &m), last);
                        assert_eq!(law, twin_after);
                        steps += 1;
                    }
                    // A reset behaves like the freshly built law.
                    law.reset();
                    let mut fresh = built.clone();
                    for k in 0..5 {
                        let (r, m) = normal(k);
                        assert_eq!(law.step(&r, &m), fresh.step(&r, &m));
                        steps += 2;
                    }
                }
                count(0, steps);
                steps
            }

            /// A parameter to vary: its name, the names an error for it may carry, and how to set
            /// it (a setter may itself fail, as a `Limits` does).
            type Field<C> = (&'static str, &'static [&'static str], fn(&mut C, T) -> Result<(), ConfigError>);

            /// Tries every edge value in every field of `nominal`, one at a time; `build` turns a
            /// configuration into a checked law for a period. Returns the number of
            /// configurations tried.
            fn one_at_a_time<C: Copy + Debug, L: Controller<T> + Clone + PartialEq + Debug>(
                nominal: C,
                fields: &[Field<C>],
                build: impl Fn(C, Period<T>) -> Result<L, ConfigError>,
            ) -> usize {
                build(nominal, h()).unwrap_or_else(|e| panic!("nominal {nominal:?}: {e}"));
                check(|period| build(nominal, period));
                let mut tried = 1;
                for &(name, related, set) in fields {
                    for value in EDGES {
                        tried += 1;
                        let mut config = nominal;
                        let result = set(&mut config, value).and_then(|()| build(config, h()));
                        match result {
                            Err(e) => assert!(
                                e.parameter == name || related.contains(&e.parameter),
                                "{name} = {value:e}: error names {}",
                                e.parameter
                            ),
                            Ok(_) => {
                                check(|period| build(config, period));
                            }
                        }
                    }
                }
                count(tried, 0);
                tried
            }

            /// Random combinations of edge and nominal values in all fields at once.
            fn combined<C: Copy + Debug, L: Controller<T> + Clone + PartialEq + Debug>(
                nominal: C,
                fields: &[Field<C>],
                choice: &[usize],
                build: impl Fn(C, Period<T>) -> Result<L, ConfigError>,
            ) {
                let mut config = nominal;
                let mut names: Vec<&str> = Vec::new();
                for (&(name, related, set), &i) in fields.iter().zip(choice) {
                    names.push(name);
                    names.extend(related.iter().copied());
                    if let Some(&value) = EDGES.get(i) {
                        if let Err(e) = set(&mut config, value) {
                            assert!(e.parameter == name || related.contains(&e.parameter));
                            count(1, 0);
                            return;
                        }
                    }
                }
                count(1, 0);
                match build(config, h()) {
                    Err(e) => assert!(names.contains(&e.parameter), "{config:?}: {e}"),
                    Ok(_) => {
                        check(|period| build(config, period));
                    }
                }
            }

            // --- PID ---------------------------------------------------------------------------

            fn pid_nominal() -> PidConfig<T> {
                PidConfig {
                    output_limits: Limits::symmetric(3.0).unwrap(),
                    integrator_limits: Limits::symmetric(2.0).unwrap(),
                    derivative_filter: 1e-3,
                    velocity_feedforward: 1.0,
                    acceleration_feedforward: 0.05,
                    proportional_weight: 0.5,
                    derivative_weight: 0.5,
                    anti_windup: AntiWindup::BackCalculation { tracking_gain: 3000.0 },
                    ..PidConfig::new(2606.0, 1.09e5, 20.7)
                }
            }

            const PID_FIELDS: [Field<PidConfig<T>>; 14] = [
                field!("kp" => gains.kp),
                field!("ki" => gains.ki),
                field!("kd" => gains.kd),
                field!("proportional_weight" => proportional_weight),
                field!("derivative_weight" => derivative_weight),
                field!("derivative_filter" => derivative_filter),
                field!("velocity_feedforward" => velocity_feedforward),
                field!("acceleration_feedforward" => acceleration_feedforward),
                ("tracking_gain", &[], |c, v| { c.anti_windup = AntiWindup::BackCalculation { tracking_gain: v }; Ok(()) }),
                min_of!(output_limits),
                max_of!(output_limits),
                min_of!(integrator_limits),
                max_of!(integrator_limits),
                ("bound", &[], |c, v| { c.output_limits = Limits::symmetric(v)?; Ok(()) }),
            ];

            #[test]
            fn pid_and_reversed_pid_one_at_a_time() {
                let mut tried = 0;
                for source in [DerivativeSource::Differenced, DerivativeSource::Velocities] {
                    for anti_windup in [AntiWindup::None, AntiWindup::Clamping, AntiWindup::BackCalculation { tracking_gain: 3000.0 }] {
                        let nominal = PidConfig { derivative_source: source, anti_windup, ..pid_nominal() };
                        tried += one_at_a_time(nominal, &PID_FIELDS, Pid::new);
                        tried += one_at_a_time(nominal, &PID_FIELDS, |c, p| ReversedPid::reversed(c, VelocitySource::Measured, 0.0, p));
                    }
                }
                // The sign sources' bands.
                for band in EDGES {
                    for velocity in [VelocitySource::Command, VelocitySource::Measured] {
                        tried += 1;
                        match ReversedPid::reversed(pid_nominal(), velocity, band, h()) {
                            Err(e) => assert_eq!(e.parameter, "hysteresis"),
                            Ok(_) => {
                                check(|p| ReversedPid::reversed(pid_nominal(), velocity, band, p));
                            }
                        }
                    }
                }
                count(2 * EDGES.len(), 0);
                assert!(tried > 1000);
                report("pid");
            }

            // --- The dwell-aware reversed integral ------------------------------------------------

            fn dwell_nominal(pid: PidConfig<T>) -> DwellConfig<T> {
                DwellConfig { in_position_band: 1e-5, initial_friction: 0.5, ..DwellConfig::new(pid, 1e-6, 0.02) }
            }

            const DWELL_FIELDS: [Field<DwellConfig<T>>; 4] = [
                field!("standstill_band" => standstill_band),
                field!("bleed_time_constant" => bleed_time_constant),
                field!("in_position_band" => in_position_band),
                field!("initial_friction" => initial_friction),
            ];

            #[test]
            fn dwell_reversed_pid_one_at_a_time() {
                let mut tried = 0;
                for anti_windup in [AntiWindup::None, AntiWindup::Clamping, AntiWindup::BackCalculation { tracking_gain: 3000.0 }] {
                    let pid = PidConfig { anti_windup, ..pid_nominal() };
                    tried += one_at_a_time(pid, &PID_FIELDS, |c, h| DwellReversedPid::new(dwell_nominal(c), h));
                    tried += one_at_a_time(dwell_nominal(pid), &DWELL_FIELDS, DwellReversedPid::new);
                }
                assert!(tried > 500);
                report("dwell");
            }

            #[test]
            fn set_gains_and_manual_mode_never_store_non_finite_state() {
                let h = Period::new(1e-3).unwrap();
                let mut steps = 0;
                for setpoint in finite_edges() {
                    for value in EDGES {
                        for which in 0..3 {
                            let mut pid = Pid::new(pid_nominal(), h).unwrap();
                            pid.step(&Reference::setpoint(setpoint), &Measurement::new(0.0, 0.0));
                            pid.step(&Reference::setpoint(-setpoint), &Measurement::new(0.0, 0.0));
                            let before = pid;
                            let mut gains = pid.config().gains;
                            match which {
                                0 => gains.kp = value,
                                1 => gains.ki = value,
                                _ => gains.kd = value,
                            }
                            match pid.set_gains(gains) {
                                Err(e) => {
                                    assert!(["kp", "ki", "kd"].contains(&e.parameter));
                                    assert_eq!(pid, before);
                                }
                                Ok(()) => assert!(pid.integral().is_finite()),
                            }
                            pid.set_mode(Mode::Manual(value));
                            let out = pid.step(&Reference::setpoint(setpoint), &Measurement::new(0.0, 0.0));
                            assert!(out.command.is_finite() && pid.integral().is_finite());
                            pid.set_mode(Mode::Automatic);
                            let out = pid.step(&normal(1).0, &normal(1).1);
                            assert!(out.command.is_finite());
                            steps += 4;
                        }
                    }
                }
                count(3 * EDGES.len() * finite_edges().count(), steps);
                report("set_gains");
            }

            // --- Limits, Period, BoundaryLayer, SignSource --------------------------------------

            #[test]
            fn limits_period_boundary_layer_and_sign_bands() {
                let mut tried = 0;
                for min in EDGES {
                    for max in EDGES {
                        tried += 1;
                        match Limits::new(min, max) {
                            Err(e) => assert!(["min", "max"].contains(&e.parameter)),
                            Ok(limits) => {
                                // Contains a finite value: clamping any finite value is finite.
                                for x in finite_edges() {
                                    assert!(limits.clamp(x).is_finite(), "{limits:?} {x}");
                                }
                            }
                        }
                    }
                    tried += 4;
                    match Limits::symmetric(min) {
                        Err(e) => assert_eq!(e.parameter, "bound"),
                        Ok(limits) => assert!(limits.clamp(1.0).is_finite()),
                    }
                    match Period::new(min) {
                        Err(e) => assert_eq!(e.parameter, "period"),
                        Ok(p) => assert!(p.seconds() > 0.0 && p.rate().is_finite()),
                    }
                    match (SignShape::BoundaryLayer { width: min }).validate() {
                        Err(e) => assert_eq!(e.parameter, "width"),
                        Ok(layer) => {
                            for x in finite_edges() {
                                assert!(layer.sign(x).abs() <= 1.0);
                            }
                        }
                    }
                    match DirectionLatch::new(VelocitySource::Measured, min) {
                        Err(e) => assert_eq!(e.parameter, "hysteresis"),
                        Ok(mut latch) => {
                            for (r, m) in extreme() {
                                latch.update(&r, &m);
                            }
                        }
                    }
                }
                count(tried, 0);
                report("limits");
            }

            // --- Slotine-Li ---------------------------------------------------------------------

            fn slotine_nominal() -> SlotineLiConfig<T> {
                SlotineLiConfig {
                    projection: Limits::new(-2.0, 2.0).unwrap(),
                    output_limits: Limits::symmetric(3.0).unwrap(),
                    leakage: 0.1,
                    dead_zone: 1e-6,
                    sign: Some(SignShape::BoundaryLayer { width: 1e-3 }),
                    ..SlotineLiConfig::new(0.055, 20.7, 100.0, 1000.0)
                }
            }

            const SLOTINE_FIELDS: [Field<SlotineLiConfig<T>>; 13] = [
                field!("mass" => mass),
                field!("kd" => kd),
                // K_D Λ overflowing names the extreme factor: the one changed here.
                field!("lambda" => lambda),
                field!("gamma" => gamma),
                field!("initial_estimate" => initial_estimate),
                ("hysteresis", &[], |c, v| { c.velocity = VelocitySource::Measured; c.hysteresis = v; Ok(()) }),
                ("width", &[], |c, v| { c.sign = Some(SignShape::BoundaryLayer { width: v }); Ok(()) }),
                // A projection that excludes the initial estimate names the estimate.
                min_of!(projection, "initial_estimate"),
                max_of!(projection, "initial_estimate"),
                field!("leakage" => leakage),
                field!("dead_zone" => dead_zone),
                min_of!(output_limits),
                max_of!(output_limits),
            ];

            #[test]
            fn slotine_li_one_at_a_time() {
                let mut tried = one_at_a_time(slotine_nominal(), &SLOTINE_FIELDS, SlotineLi::new);
                let unbounded = SlotineLiConfig { sign: None, projection: Limits::unbounded(), output_limits: Limits::unbounded(), ..slotine_nominal() };
                tried += one_at_a_time(unbounded, &SLOTINE_FIELDS, SlotineLi::new);
                assert!(tried > 400);
                report("slotine_li");
            }

            // --- Compensators, alone and added to a PID ---------------------------------------

            /// `compensator` added to the nominal PID built for `period`.
            fn with_pid<K: Compensator<T> + Clone + PartialEq + Debug>(compensator: K, period: Period<T>) -> Compensated<T, Pid<T>, K> {
                Compensated::new(Pid::new(pid_nominal(), period).unwrap(), compensator, Limits::symmetric(3.0).unwrap())
            }

            fn map() -> FrictionMap<T> {
                FrictionMap::stribeck(0.4, 0.6, 1e-3, 0.16)
            }

            const FEEDFORWARD_FIELDS: [Field<FeedforwardConfig<T>>; 8] = [
                // `stiction >= coulomb` is reported on `stiction`.
                field!("coulomb", "stiction" => friction.coulomb),
                field!("stiction" => friction.stiction),
                field!("stribeck_velocity" => friction.stribeck_velocity),
                field!("viscous" => friction.viscous),
                field!("mass" => mass),
                field!("force_constant" => force_constant),
                ("width", &[], |c, v| { c.sign = SignShape::Tanh { width: v }; Ok(()) }),
                ("width", &[], |c, v| { c.sign = SignShape::DeadBand { width: v }; Ok(()) }),
            ];

            const OBSERVER_FIELDS: [Field<DisturbanceObserverConfig<T>>; 5] = [
                field!("mass" => mass),
                field!("force_constant" => force_constant),
                field!("bandwidth" => bandwidth),
                min_of!(estimate_limits),
                max_of!(estimate_limits),
            ];

            const LUGRE_FIELDS: [Field<LuGreObserverConfig<T>>; 8] = [
                // `stiction >= coulomb` is reported on `stiction`; F_c also divides the stiffness
                // (the relaxation rate), whose overflow names the extreme one of the two.
                field!("coulomb", "stiction" => friction.coulomb),
                field!("stiction" => friction.stiction),
                field!("stribeck_velocity" => friction.stribeck_velocity),
                field!("viscous" => friction.viscous),
                field!("stiffness" => stiffness),
                field!("damping" => damping),
                field!("gain" => gain),
                field!("force_constant" => force_constant),
            ];

            const DITHER_FIELDS: [Field<DitherConfig<T>>; 3] = [
                field!("amplitude" => amplitude),
                field!("frequency" => frequency),
                field!("phase" => phase),
            ];

            fn feedforward_nominal() -> FeedforwardConfig<T> {
                FeedforwardConfig { mass: 0.044, ..FeedforwardConfig::new(map(), 0.8) }
            }
            fn observer_nominal() -> DisturbanceObserverConfig<T> {
                DisturbanceObserverConfig { estimate_limits: Limits::symmetric(2.0).unwrap(), ..DisturbanceObserverConfig::new(0.044, 0.8, 300.0) }
            }
            fn lugre_nominal() -> LuGreObserverConfig<T> {
                LuGreObserverConfig::new(map(), 4e4, 41.9, 100.0, 0.8)
            }
            fn dither_nominal() -> DitherConfig<T> {
                DitherConfig::new(0.5, 250.0)
            }

            #[test]
            fn compensators_one_at_a_time() {
                let mut tried = 0;
                for velocity in [VelocitySource::Command, VelocitySource::Measured] {
                    let ff = FeedforwardConfig { velocity, ..feedforward_nominal() };
                    tried += one_at_a_time(ff, &FEEDFORWARD_FIELDS, |c, _| FrictionFeedforward::new(c).map(Compensated::alone));
                    tried += one_at_a_time(ff, &FEEDFORWARD_FIELDS, |c, p| FrictionFeedforward::new(c).map(|k| with_pid(k, p)));
                    let lugre = LuGreObserverConfig { velocity, ..lugre_nominal() };
                    tried += one_at_a_time(lugre, &LUGRE_FIELDS, |c, p| LuGreObserver::new(c, p).map(Compensated::alone));
                    tried += one_at_a_time(lugre, &LUGRE_FIELDS, |c, p| LuGreObserver::new(c, p).map(|k| with_pid(k, p)));
                }
                tried += one_at_a_time(observer_nominal(), &OBSERVER_FIELDS, |c, p| DisturbanceObserver::new(c, p).map(Compensated::alone));
                tried += one_at_a_time(observer_nominal(), &OBSERVER_FIELDS, |c, p| DisturbanceObserver::new(c, p).map(|k| with_pid(k, p)));
                tried += one_at_a_time(dither_nominal(), &DITHER_FIELDS, |c, p| Dither::new(c, p).map(Compensated::alone));
                tried += one_at_a_time(dither_nominal(), &DITHER_FIELDS, |c, p| Dither::new(c, p).map(|k| with_pid(k, p)));
                // The wrapper's own limits.
                let fields: [Field<Limits<T>>; 3] = [
                    ("min", &[], |c, v| { *c = Limits::new(v, c.max())?; Ok(()) }),
                    ("max", &["min"], |c, v| { *c = Limits::new(c.min(), v)?; Ok(()) }),
                    ("bound", &[], |c, v| { *c = Limits::symmetric(v)?; Ok(()) }),
                ];
                tried += one_at_a_time(Limits::symmetric(3.0).unwrap(), &fields, |limits, p| {
                    let dither = Dither::new(dither_nominal(), p)?;
                    Ok(Compensated::new(Pid::new(PidConfig::new(2606.0, 1.09e5, 20.7), p)?, dither, limits))
                });
                assert!(tried > 800);
                report("compensators");
            }

            // --- Multi-axis Slotine-Li ----------------------------------------------------------

            /// [`check`] for the multi-axis law `build` makes for a period.
            fn multi_check<R: Regressor<T, 2, 6> + Copy + PartialEq + Debug>(
                build: impl Fn(Period<T>) -> MultiAxisSlotineLi<T, R, 2, 6>,
            ) -> usize {
                let vector = |(r, m): (Reference<T>, Measurement<T>)| {
                    (
                        Reference { position: Vector2::repeat(r.position), velocity: Vector2::repeat(r.velocity), acceleration: Vector2::repeat(r.acceleration) },
                        Measurement { position: Vector2::new(m.position, -m.position), velocity: Vector2::new(m.velocity, 0.0) },
                    )
                };
                let mut steps = 0;
                for period in periods() {
                    let mut law = build(period);
                    for sample in (0..5).map(normal).chain(extreme()).chain((0..5).map(normal)) {
                        let (r, m) = vector(sample);
                        let out = law.step(&r, &m);
                        assert!(out.command.iter().all(|x| x.is_finite()), "{out:?}");
                        steps += 1;
                    }
                    let (r, m) = vector(normal(1));
                    let mut twin = law;
                    let last = law.step(&r, &m);
                    twin.step(&r, &m);
                    for sample in non_finite() {
                        let (r, m) = vector(sample);
                        assert_eq!(law.step(&r, &m), last);
                        assert_eq!(law, twin);
                        steps += 1;
                    }
                }
                count(1, steps);
                steps
            }

            #[test]
            fn multi_axis_one_at_a_time() {
                type Config = MultiAxisConfig<T, 2, 6>;
                let nominal = Config { lower: SVector::repeat(-2.0), upper: SVector::repeat(2.0), leakage: 0.1, ..Config::uniform(20.7, 100.0, 10.0) };
                let fields: [(&str, fn(&mut Config, T)); 8] = [
                    ("kd", |c, v| c.kd[0] = v),
                    ("lambda", |c, v| c.lambda[1] = v),
                    ("gamma", |c, v| c.gamma[2] = v),
                    ("initial_estimate", |c, v| c.initial_estimate[3] = v),
                    ("lower", |c, v| c.lower[4] = v),
                    ("upper", |c, v| c.upper[5] = v),
                    ("leakage", |c, v| c.leakage = v),
                    ("dead_zone", |c, v| c.dead_zone = v),
                ];
                let mut tried = 0;
                for width in EDGES {
                    let regressor = match MassCoulombViscous::new(VelocitySource::Measured, SignShape::BoundaryLayer { width }) {
                        Ok(regressor) => regressor,
                        Err(e) => {
                            assert_eq!(e.parameter, "width");
                            MassCoulombViscous::new(VelocitySource::Measured, SignShape::Hard).unwrap()
                        }
                    };
                    for &(name, set) in &fields {
                        for value in EDGES {
                            tried += 1;
                            let mut config = nominal;
                            set(&mut config, value);
                            match MultiAxisSlotineLi::new(config, regressor, h()) {
                                // Bounds that exclude the initial estimate name the estimate; an
                                // upper bound below the lower one names the lower one.
                                Err(e) => assert!(e.parameter == name || (["initial_estimate", "lower"].contains(&e.parameter) && ["lower", "upper"].contains(&name)), "{name}: {e}"),
                                Ok(_) => {
                                    let build = |regressor| move |p| MultiAxisSlotineLi::new(config, regressor, p).unwrap();
                                    // Stepped for one boundary layer, and for every layer
                                    // at one value: enough to cover both, in a tenth the time.
                                    if width == 1.0 || value == 0.5 {
                                        multi_check(build(regressor));
                                    }
                                    // The coupled regressor, once per configuration.
                                    if width == 1.0 {
                                        multi_check(move |p| MultiAxisSlotineLi::new(config, Coupled, p).unwrap());
                                    }
                                }
                            }
                        }
                    }
                }
                count(tried, 0);
                report("multi_axis");
            }

            // --- Random combinations ------------------------------------------------------------

            /// An index per field: below `EDGES.len()` an edge value, otherwise the nominal one.
            fn choices(fields: usize) -> impl Strategy<Value = Vec<usize>> {
                prop::collection::vec(0..(2 * EDGES.len()), fields)
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(48))]

                #[test]
                fn pid_combinations(choice in choices(PID_FIELDS.len())) {
                    combined(pid_nominal(), &PID_FIELDS, &choice, Pid::new);
                    combined(pid_nominal(), &PID_FIELDS, &choice, |c, p| ReversedPid::reversed(c, VelocitySource::Command, 0.0, p));
                }

                #[test]
                fn slotine_li_combinations(choice in choices(SLOTINE_FIELDS.len())) {
                    combined(slotine_nominal(), &SLOTINE_FIELDS, &choice, SlotineLi::new);
                }

                #[test]
                fn compensator_combinations(choice in choices(8)) {
                    combined(feedforward_nominal(), &FEEDFORWARD_FIELDS, &choice, |c, p| FrictionFeedforward::new(c).map(|k| with_pid(k, p)));
                    combined(observer_nominal(), &OBSERVER_FIELDS, &choice, |c, p| DisturbanceObserver::new(c, p).map(|k| with_pid(k, p)));
                    combined(lugre_nominal(), &LUGRE_FIELDS, &choice, |c, p| LuGreObserver::new(c, p).map(|k| with_pid(k, p)));
                    combined(dither_nominal(), &DITHER_FIELDS, &choice, |c, p| Dither::new(c, p).map(|k| with_pid(k, p)));
                }
            }
        }
    };
}

suite!(f32_suite, f32, subnormal: 1e-45, huge: 1e30, tiny: 1e-30);
suite!(f64_suite, f64, subnormal: 5e-324, huge: 1e300, tiny: 1e-300);
