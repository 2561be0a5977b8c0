//! `AnyLaw` and `AnyCompensator` run the law or compensator they hold bit for bit as it runs
//! alone, for f32 and f64: over random references and measurements with non-finite samples among
//! them (so the PID leaves and re-enters its fast path, and the rule of the skipped sample is
//! exercised through the enums), and after a reset.

#[macro_use]
mod common;

use proptest::prelude::*;
use stiction_controllers::*;

/// One sample of input: reference position, velocity, acceleration; measured position, velocity.
type Sample = (f64, f64, f64, f64, f64);

/// Samples with, now and then, a non-finite field (NaN or an infinity in any of the five inputs).
fn samples(len: usize) -> impl Strategy<Value = Vec<Sample>> {
    let finite = -3e-3..3e-3f64;
    let value = prop_oneof![
        20 => finite.clone(),
        1 => prop::sample::select(vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY]),
    ];
    let velocity = prop_oneof![20 => -0.05..0.05f64, 1 => Just(f64::NAN)];
    prop::collection::vec((value.clone(), velocity.clone(), -2.0..2.0f64, value, velocity), 2..len)
}

/// Which law a test runs: the three plain ones and a PID plus each compensator.
#[derive(Debug, Clone, Copy)]
enum Kind {
    Pid,
    LimitedPid,
    ReversedPid,
    SlotineLi,
    Feedforward,
    Observer,
    LuGre,
    Dither,
}

const KINDS: [Kind; 8] = [
    Kind::Pid,
    Kind::LimitedPid,
    Kind::ReversedPid,
    Kind::SlotineLi,
    Kind::Feedforward,
    Kind::Observer,
    Kind::LuGre,
    Kind::Dither,
];

/// Bit patterns of an output, so that `-0.0` and `0.0` count as different.
fn bits<T: Into<f64> + Copy>(out: &Output<T>) -> ([u64; 5], bool, bool) {
    let t = &out.terms;
    let fields = [out.command, t.proportional, t.integral, t.derivative, t.feedforward];
    (fields.map(|x| x.into().to_bits()), out.saturated, out.recovered)
}

macro_rules! suite {
    ($name:ident, $t:ty) => {
        mod $name {
            use super::*;
            type T = $t;

            coil_fixtures!();

            /// The law of `kind` as itself and inside `AnyLaw` (a compensated law with its
            /// compensator inside `AnyCompensator`).
            fn twins(kind: Kind) -> (Box<dyn Controller<T>>, AnyLaw<T>) {
                fn pair<L: Controller<T> + Copy + Into<AnyLaw<T>> + 'static>(law: L) -> (Box<dyn Controller<T>>, AnyLaw<T>) {
                    (Box::new(law), law.into())
                }
                fn compensated<K: Compensator<T> + Copy + Into<AnyCompensator<T>> + 'static>(k: K) -> (Box<dyn Controller<T>>, AnyLaw<T>) {
                    (Box::new(Compensated::new(pid(), k, limits())), Compensated::new(pid(), k.into(), limits()).into())
                }
                match kind {
                    Kind::Pid => pair(pid()),
                    Kind::LimitedPid => pair(Pid::new(PidConfig { output_limits: limits(), ..config() }, h()).unwrap()),
                    Kind::ReversedPid => pair(ReversedPid::reversed(config(), VelocitySource::Measured, t(1e-4), h()).unwrap()),
                    Kind::SlotineLi => pair(SlotineLi::new(SlotineLiConfig::new(t(0.055), t(15.0), t(100.0), t(1000.0)), h()).unwrap()),
                    Kind::Feedforward => compensated(feedforward()),
                    Kind::Observer => compensated(observer()),
                    Kind::LuGre => compensated(lugre()),
                    Kind::Dither => compensated(dither()),
                }
            }

            /// The compensator of a compensated `kind`, as itself and inside `AnyCompensator`.
            fn compensators(kind: Kind) -> Option<(Box<dyn Compensator<T>>, AnyCompensator<T>)> {
                fn pair<K: Compensator<T> + Copy + Into<AnyCompensator<T>> + 'static>(k: K) -> Option<(Box<dyn Compensator<T>>, AnyCompensator<T>)> {
                    Some((Box::new(k), k.into()))
                }
                match kind {
                    Kind::Feedforward => pair(feedforward()),
                    Kind::Observer => pair(observer()),
                    Kind::LuGre => pair(lugre()),
                    Kind::Dither => pair(dither()),
                    Kind::Pid | Kind::LimitedPid | Kind::ReversedPid | Kind::SlotineLi => None,
                }
            }

            /// The inputs of each sample.
            fn inputs(samples: &[Sample]) -> Vec<(Reference<T>, Measurement<T>)> {
                samples
                    .iter()
                    .map(|s| (Reference::new(t(s.0), t(s.1), t(s.2)), Measurement::new(t(s.3), t(s.4))))
                    .collect()
            }

            fn run(law: &mut dyn Controller<T>, inputs: &[(Reference<T>, Measurement<T>)]) -> Vec<([u64; 5], bool, bool)> {
                inputs.iter().map(|(r, m)| bits(&law.step(r, m))).collect()
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(64))]

                /// Every law steps through `AnyLaw` bit for bit as alone, before and after a reset.
                #[test]
                fn any_law_steps_as_the_law_it_holds(samples in samples(200)) {
                    let inputs = inputs(&samples);
                    for kind in KINDS {
                        let (mut alone, mut any) = twins(kind);
                        prop_assert_eq!(run(&mut any, &inputs), run(alone.as_mut(), &inputs), "{:?}", kind);
                        any.reset();
                        alone.reset();
                        prop_assert_eq!(run(&mut any, &inputs), run(alone.as_mut(), &inputs), "{:?} after reset", kind);
                    }
                }

                /// Every compensator compensates through `AnyCompensator` bit for bit as alone,
                /// told the same applied command, a non-finite one now and then.
                #[test]
                fn any_compensator_compensates_as_the_one_it_holds(
                    samples in samples(200),
                    applied in prop::collection::vec(prop_oneof![20 => -3.0..3.0f64, 1 => Just(f64::NAN)], 200),
                ) {
                    let inputs = inputs(&samples);
                    for kind in KINDS {
                        let Some((mut alone, mut any)) = compensators(kind) else { continue };
                        for (k, (r, m)) in inputs.iter().enumerate() {
                            let u = t(applied[k]);
                            let expected = alone.compensate(r, m, u);
                            prop_assert_eq!(any.compensate(r, m, u).to_bits(), expected.to_bits(), "{:?}", kind);
                            prop_assert_eq!(any.compensation().to_bits(), alone.compensation().to_bits());
                            prop_assert_eq!(any.recovered(), alone.recovered());
                        }
                    }
                }

                /// Through `AnyLaw`, a sample with a non-finite input returns the previous output
                /// and leaves no trace: afterwards the outputs are those of a run without it.
                #[test]
                fn a_non_finite_sample_leaves_no_trace_through_any_law(
                    samples in samples(60),
                    at in 0usize..60,
                    field in 0usize..5,
                ) {
                    let clean: Vec<Sample> = samples.iter().filter(|s| [s.0, s.1, s.3, s.4].iter().all(|x| x.is_finite())).copied().collect();
                    let at = at % (clean.len() + 1);
                    let mut bad = clean.get(at).copied().unwrap_or((0.0, 0.0, 0.0, 0.0, 0.0));
                    match field {
                        0 => bad.0 = f64::NAN,
                        1 => bad.1 = f64::INFINITY,
                        2 => bad.2 = f64::NEG_INFINITY,
                        3 => bad.3 = f64::NAN,
                        _ => bad.4 = f64::INFINITY,
                    }
                    let mut with_bad = clean.clone();
                    with_bad.insert(at, bad);
                    for kind in KINDS {
                        let (_, mut disturbed) = twins(kind);
                        let (_, mut twin) = twins(kind);
                        let disturbed = run(&mut disturbed, &inputs(&with_bad));
                        let undisturbed = run(&mut twin, &inputs(&clean));
                        let previous = if at == 0 { bits(&Output::<T>::default()) } else { disturbed[at - 1] };
                        prop_assert_eq!(disturbed[at], previous, "{:?}", kind);
                        prop_assert_eq!(&disturbed[..at], &undisturbed[..at]);
                        prop_assert_eq!(&disturbed[at + 1..], &undisturbed[at..], "{:?}", kind);
                    }
                }
            }

            #[test]
            fn each_law_and_compensator_names_its_kind() {
                let names = KINDS.map(|kind| twins(kind).1.name());
                let compensated = "compensated";
                assert_eq!(names, ["pid", "pid", "reversed-pid", "slotine-li", compensated, compensated, compensated, compensated]);
                let compensators = KINDS.iter().filter_map(|&kind| compensators(kind)).map(|(_, k)| k.name());
                assert!(compensators.eq(["friction-feedforward", "disturbance-observer", "lugre-observer", "dither"]));
            }
        }
    };
}

suite!(f32_laws, f32);
suite!(f64_laws, f64);
