//! The drive train: the ideal preset is the actuator bit for bit, and each element's physics
//! (the current loop's response and bandwidth, the two-mass resonance and anti-resonance, the
//! damping and conservation of the transmission, cogging's period and detents). Each test prints
//! the numbers it checks (`cargo test -p stiction-plants --test drive -- --nocapture`).

use approx::assert_relative_eq;
use proptest::prelude::*;
use stiction_plants::*;

/// No friction, so that the linear elements can be compared with their formulas.
fn frictionless() -> Coulomb<f64> {
    CoulombConfig::new(0.0).build().unwrap()
}

/// The paper's actuator sampled at 20 kHz in one sub-step: one current-loop sample and, for the
/// resonances, one sub-step per period, so that every sample can be observed.
fn fast() -> ActuatorConfig<f64> {
    ActuatorConfig { period: Period::new(5e-5).unwrap(), substeps: 1, ..ActuatorConfig::paper() }
}

/// A drive of one element.
fn only(
    coil: Option<CoilConfig<f64>>,
    transmission: Option<TransmissionConfig<f64>>,
    cogging: Option<CoggingConfig<f64>>,
) -> DriveConfig<f64> {
    DriveConfig { coil, transmission, cogging }
}

fn bits(s: State<f64>) -> (u64, u64) {
    (s.position.to_bits(), s.velocity.to_bits())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// With the paper's drive every model of the crate steps as the actuator does, bit for bit:
    /// the state, the current and the faults, under currents that hold, slide, saturate and
    /// fault.
    #[test]
    fn the_paper_drive_is_the_actuator_bit_for_bit(
        kind in 0..FrictionKind::ALL.len(),
        coulomb in 0.05..0.8,
        currents in prop::collection::vec(
            prop_oneof![6 => -4.0..4.0, 1 => Just(f64::NAN), 1 => Just(f64::INFINITY)], 1..200),
    ) {
        let friction = FrictionKind::ALL[kind].build(coulomb).unwrap();
        // As many sub-steps as the model asks for (Karnopp's band at high levels).
        let config = match Actuator::new(ActuatorConfig::paper(), friction) {
            Err(ConfigError { kind: ErrorKind::TooSmall { minimum }, .. }) => {
                ActuatorConfig { substeps: minimum as u32, ..ActuatorConfig::paper() }
            }
            _ => ActuatorConfig::paper(),
        };
        let mut actuator = Actuator::new(config, friction).unwrap();
        let mut drive = Drive::new(config, DriveConfig::paper(), friction).unwrap();
        for &i in &currents {
            prop_assert_eq!(bits(drive.step(i)), bits(actuator.step(i)));
            prop_assert_eq!(drive.current().to_bits(), actuator.current().to_bits());
            prop_assert_eq!(drive.friction_force().to_bits(), actuator.friction_force().to_bits());
            prop_assert_eq!(drive.faults(), actuator.faults());
        }
        prop_assert_eq!(bits(drive.motor()), bits(drive.load()));
    }
}

/// A PD loop on the paper's axis with Stribeck friction tracking a 1 Hz sine for 2 s: the
/// drive of the paper's preset and the actuator give the same trajectory bit for bit.
#[test]
fn the_paper_drive_closes_the_same_loop_bit_for_bit() {
    let friction = StribeckConfig::paper(0.4).build().unwrap();
    let config = ActuatorConfig::paper();
    let mut actuator = Actuator::new(config, friction).unwrap();
    let mut drive = Drive::new(config, DriveConfig::paper(), friction).unwrap();
    let pd = |s: State<f64>, k: usize| {
        let reference = 1e-3 * (core::f64::consts::TAU * k as f64 * 1e-3).sin();
        2000.0 * (reference - s.position) - 20.0 * s.velocity
    };
    let (mut a, mut d) = (State::default(), State::default());
    for k in 0..2000 {
        a = actuator.step(pd(a, k));
        d = drive.step(pd(d, k));
        assert_eq!(bits(a), bits(d), "period {k}");
    }
    println!("after 2 s both at x = {:.9e} m, v = {:.9e} m/s", d.position, d.velocity);
    assert!(a.position != 0.0, "the loop moved");
}

/// The current loop's step response at its samples is the first-order `1 - exp(-2 pi f_bw t)`
/// it is designed for, while the voltage stays within the supply (no back-EMF here, so that
/// the motion does not disturb the current).
#[test]
fn the_current_loop_steps_as_its_bandwidth_says() {
    let coil = CoilConfig { back_emf: 0.0, ..CoilConfig::real() };
    let mut drive = Drive::new(fast(), only(Some(coil), None, None), frictionless()).unwrap();
    assert_eq!(drive.substeps(), 1);
    for k in 1..=40 {
        drive.step(1.0);
        let t = k as f64 * 5e-5;
        let expected = 1.0 - (-core::f64::consts::TAU * 1500.0 * t).exp();
        // 1e-12: the loop's recursion is exact; only rounding differs from the formula.
        assert_relative_eq!(drive.current(), expected, max_relative = 1e-12);
        assert!(drive.voltage().abs() <= 24.0);
    }
    println!("1 A step: {:.6} A after 2 ms", drive.current());
}

/// The current's amplitude and phase against a sine reference of `hz` after 40 ms of settling,
/// by correlation over 200 whole samples-per-cycle windows (`hz` divides 20 kHz).
fn current_response(drive: &mut Drive<f64, Coulomb<f64>>, hz: f64) -> (f64, f64) {
    let (per_cycle, settle) = ((20e3 / hz).round() as usize, 800);
    let (mut re, mut im) = (0.0, 0.0);
    let total = settle + 20 * per_cycle;
    for k in 0..total {
        let phase = core::f64::consts::TAU * k as f64 / per_cycle as f64;
        drive.step(0.5 * phase.sin());
        if k >= settle {
            // The current at the end of the period answers the reference at its start.
            let i = drive.current() / 0.5;
            re += i * phase.sin();
            im += i * phase.cos();
        }
    }
    let n = (total - settle) as f64 / 2.0;
    ((re / n).hypot(im / n), (im / n).atan2(re / n))
}

/// The closed current loop's gain at the requested bandwidth is -3 dB (the coil with back-EMF on
/// the moving paper mass, whose motion at 1.5 kHz induces millivolts); an octave below it is
/// within 1 dB, an octave above it falls below -6 dB.
#[test]
fn the_current_loop_has_the_requested_bandwidth() {
    let mut gains = Vec::new();
    for hz in [750.0, 1250.0, 1500.0, 2500.0, 4000.0] {
        let mut drive =
            Drive::new(fast(), only(Some(CoilConfig::real()), None, None), frictionless()).unwrap();
        let (gain, _) = current_response(&mut drive, hz);
        gains.push((hz, 20.0 * gain.log10()));
    }
    println!("closed current loop (Hz, dB): {gains:?}");
    // The sampled first-order response at 1.5 kHz of 20 kHz is -3.01 dB to 0.2 dB; the sample
    // and hold of the period adds its own part (the current read one sample late): 0.5 dB.
    let at = |hz: f64| gains.iter().find(|g| g.0 == hz).unwrap().1;
    assert!((at(1500.0) + 3.01).abs() < 0.5, "{}", at(1500.0));
    assert!(at(750.0) > -1.0 && at(4000.0) < -6.0);
}

/// With a low supply the loop saturates: the voltage sits at the supply, the current tends to
/// supply / R, and once the command drops the integral (clamped at the supply) does not hold the
/// current up: it falls below 10 % within 1 ms.
#[test]
fn the_supply_limits_the_current_loop() {
    let coil = CoilConfig { supply: 5.0, back_emf: 0.0, ..CoilConfig::real() };
    let mut drive = Drive::new(fast(), only(Some(coil), None, None), frictionless()).unwrap();
    for _ in 0..200 {
        drive.step(3.0);
    }
    assert_eq!(drive.voltage(), 5.0);
    // 1e-6: 10 ms are 35 electrical time constants.
    assert_relative_eq!(drive.current(), 5.0 / 3.5, max_relative = 1e-6);
    for _ in 0..20 {
        drive.step(0.0);
    }
    println!("saturated at {:.4} A, 1 ms after release {:.2e} A", 5.0 / 3.5, drive.current());
    assert!(drive.current().abs() < 0.1);
}

/// The resonance of the two masses: after a one-sample current pulse the masses' relative
/// motion rings at `sqrt(k (m_m + m_L) / (m_m m_L))`, measured from its zero crossings over 40
/// cycles.
#[test]
fn the_transmission_rings_at_the_two_mass_resonance() {
    let t = TransmissionConfig { damping_ratio: 0.0, ..TransmissionConfig::real() };
    let mut drive = Drive::new(fast(), only(None, Some(t), None), frictionless()).unwrap();
    drive.step(1.0);
    let mut crossings = Vec::new();
    let mut last = drive.motor().position - drive.load().position;
    for k in 1..10_000 {
        drive.step(0.0);
        let now = drive.motor().position - drive.load().position;
        if last < 0.0 && now >= 0.0 {
            crossings.push((k as f64 - now / (now - last)) * 5e-5);
        }
        last = now;
    }
    let cycles = (crossings.len() - 1) as f64;
    let measured = cycles / (crossings[crossings.len() - 1] - crossings[0]);
    println!("resonance: {measured:.3} Hz over {cycles} cycles (400 Hz set)");
    // 3e-3: the midpoint scheme's frequency error (omega h)^2 / 24 is 7e-4 at 20 kHz, the
    // crossings' linear interpolation adds less.
    assert_relative_eq!(measured, 400.0, max_relative = 3e-3);
}

/// The motor's velocity per newton at `hz` (which divides 20 kHz) after 0.5 s of settling, by
/// correlation over 20 cycles: the sine's drift of the rigid-body mode is a constant velocity,
/// which whole cycles cancel.
fn motor_admittance(config: TransmissionConfig<f64>, hz: f64) -> f64 {
    let mut drive = Drive::new(fast(), only(None, Some(config), None), frictionless()).unwrap();
    let per_cycle = (20e3 / hz).round() as usize;
    let (settle, total) = (10_000, 10_000 + 20 * per_cycle);
    let (mut re, mut im) = (0.0, 0.0);
    for k in 0..total {
        let phase = core::f64::consts::TAU * (k as f64 + 0.5) / per_cycle as f64;
        drive.step(phase.sin() / 0.8); // 1 N
        if k >= settle {
            re += drive.motor().velocity * phase.sin();
            im += drive.motor().velocity * phase.cos();
        }
    }
    let n = (total - settle) as f64 / 2.0;
    (re / n).hypot(im / n)
}

/// The two-mass admittance `|V_m / F| = w |k + c s - m_L w^2| / |k M s - ...|` of the motor.
fn admittance_formula(config: TransmissionConfig<f64>, mass: f64, hz: f64) -> f64 {
    let (m_l, m_m) = (config.load_mass, mass - config.load_mass);
    let mu = m_m * m_l / mass;
    let omega_r = core::f64::consts::TAU * config.resonance;
    let (k, c) = (mu * omega_r * omega_r, 2.0 * config.damping_ratio * omega_r * mu);
    let w = core::f64::consts::TAU * hz;
    let num = (k - m_l * w * w).hypot(c * w);
    let den = w * (k * mass - m_m * m_l * w * w).hypot(c * mass * w);
    num / den
}

/// Seen from the motor, the anti-resonance `sqrt(k / m_L)` is a notch and the resonance a peak:
/// with three quarters of the mass on the load, 200 Hz and 400 Hz. The measured admittance
/// follows the formula within 5 % away from the notch and lies below a tenth of the rigid
/// mass's at it.
#[test]
fn the_motor_sees_the_anti_resonance_and_the_resonance() {
    let config = TransmissionConfig { load_mass: 0.033, ..TransmissionConfig::real() };
    let anti = config.anti_resonance(0.044).unwrap();
    // 1e-12: sqrt(k / m_L) of the derived spring, up to rounding.
    assert_relative_eq!(anti, 200.0, max_relative = 1e-12);
    let mut rows = Vec::new();
    for hz in [100.0, 200.0, 400.0, 800.0] {
        let (measured, formula) =
            (motor_admittance(config, hz), admittance_formula(config, 0.044, hz));
        let rigid = 1.0 / (0.044 * core::f64::consts::TAU * hz);
        rows.push((hz, measured / rigid, formula / rigid));
        if hz == 200.0 {
            assert!(measured < 0.1 * rigid, "notch {measured} against {rigid}");
        } else {
            // 5 %: the scheme's frequency error (7e-4) moves the sharp 2 % peak by a little, and
            // the held force is half a sample late.
            assert_relative_eq!(measured, formula, max_relative = 0.05);
        }
    }
    println!("motor admittance / rigid mass's (Hz, measured, formula): {rows:?}");
}

/// Without damping the transmission conserves the momentum (exactly, up to rounding: the two
/// masses feel the same spring force) and the energy (within 1 %: the scheme conserves a
/// nearby energy); with 2 % damping the relative motion's peaks decay by `exp(-2 pi zeta)` a
/// cycle, the logarithmic decrement.
#[test]
fn the_transmission_conserves_and_damps() {
    let mass = 0.044;
    let energy = |drive: &Drive<f64, Coulomb<f64>>, t: TransmissionConfig<f64>| {
        let (m_l, m_m) = (t.load_mass, mass - t.load_mass);
        let omega = core::f64::consts::TAU * t.resonance;
        let k = m_m * m_l / mass * omega * omega;
        let (motor, load) = (drive.motor(), drive.load());
        let dx = motor.position - load.position;
        0.5 * (m_m * motor.velocity.powi(2) + m_l * load.velocity.powi(2) + k * dx * dx)
    };
    let undamped = TransmissionConfig { damping_ratio: 0.0, ..TransmissionConfig::real() };
    let mut drive = Drive::new(fast(), only(None, Some(undamped), None), frictionless()).unwrap();
    drive.step(1.0);
    let momentum = |d: &Drive<f64, _>| 0.014 * d.motor().velocity + 0.03 * d.load().velocity;
    let (e0, p0) = (energy(&drive, undamped), momentum(&drive));
    let mut worst: f64 = 0.0;
    for _ in 0..20_000 {
        drive.step(0.0);
        worst = worst.max((energy(&drive, undamped) / e0 - 1.0).abs());
        // 1e-12: the two velocity updates round differently.
        assert_relative_eq!(momentum(&drive), p0, max_relative = 1e-12);
    }
    println!("undamped: energy within {worst:.2e} of its start over 1 s");
    assert!(worst < 0.01);

    let damped = TransmissionConfig::real();
    let mut drive = Drive::new(fast(), only(None, Some(damped), None), frictionless()).unwrap();
    drive.step(1.0);
    let mut peaks = Vec::new();
    let (mut a, mut b) = (0.0, 0.0);
    for _ in 0..2_000 {
        drive.step(0.0);
        let c = drive.motor().position - drive.load().position;
        if b > a && b >= c {
            peaks.push(b);
        }
        (a, b) = (b, c);
    }
    let cycles = 10;
    let decrement = (peaks[1] / peaks[1 + cycles]).ln() / cycles as f64;
    let expected = core::f64::consts::TAU * 0.02 / (1.0f64 - 0.02 * 0.02).sqrt();
    println!("2 % damping: logarithmic decrement {decrement:.5} ({expected:.5} expected)");
    // 5 %: peaks are read at the samples (50 a cycle) and the damper is explicit.
    assert_relative_eq!(decrement, expected, max_relative = 0.05);
}

/// Cogging repeats with its pitch (a start a whole number of pitches on gives the same motion,
/// shifted), pulls an unpowered, damped stage into the nearest detent (a whole pitch), and a
/// static friction above its amplitude holds a stage anywhere exactly.
#[test]
fn cogging_repeats_with_its_pitch_and_has_detents() {
    let cogging = CoggingConfig::real();
    let damped = ActuatorConfig { damping: 4.0, ..ActuatorConfig::paper() };
    let build = || Drive::new(damped, only(None, None, Some(cogging)), frictionless()).unwrap();
    let (mut near, mut far) = (build(), build());
    near.reset(State { position: 0.7e-3 * 2.0, velocity: 0.0 });
    far.reset(State { position: (0.7 + 5.0) * 2e-3, velocity: 0.0 });
    for _ in 0..2000 {
        let (a, b) = (near.step(0.0), far.step(0.0));
        // 1e-12 m: the positions differ by 10 mm, whose rounding is 1e-18 m a period.
        assert!((b.position - a.position - 10e-3).abs() < 1e-12);
    }
    println!("from 1.4 mm, 2 s later at {:.9} mm", near.state().position * 1e3);
    // Settled in the detent at 2 mm (the stage's time constant m / b is 11 ms).
    assert!((near.state().position - 2e-3).abs() < 1e-9);

    let held = CoulombConfig::new(0.2).build().unwrap();
    let mut drive =
        Drive::new(ActuatorConfig::paper(), only(None, None, Some(cogging)), held).unwrap();
    let start = State { position: 0.5e-3, velocity: 0.0 };
    drive.reset(start);
    for _ in 0..100 {
        assert_eq!(bits(drive.step(0.05)), bits(start));
        // Held, the friction balances the coil's 0.04 N and the cogging's -0.12 N at a quarter
        // pitch; 1e-12: the mean of the period's equal sub-step forces rounds.
        assert_relative_eq!(drive.friction_force(), 0.04 - 0.12, max_relative = 1e-12);
    }
}

/// The sensor reads the side it is set on; a rigid drive's motor and load are one mass.
#[test]
fn the_sensor_reads_its_side() {
    for sensor in [SensorSide::Motor, SensorSide::Load] {
        let t = TransmissionConfig { sensor, ..TransmissionConfig::real() };
        let mut drive = Drive::new(fast(), only(None, Some(t), None), frictionless()).unwrap();
        drive.step(1.0);
        let state = drive.step(0.0);
        let side = if sensor == SensorSide::Motor { drive.motor() } else { drive.load() };
        assert_eq!(bits(state), bits(side));
        assert_ne!(bits(drive.motor()), bits(drive.load()));
    }
}

/// The real drive on the paper's axis (1 ms, 10 sub-steps): 20 current-loop samples of one
/// sub-step each (the resonance needs 0.25 / (2 pi 400 Hz) = 99 us at most).
#[test]
fn the_real_drive_divides_the_period_for_its_elements() {
    let friction = StribeckConfig::paper(0.4).build().unwrap();
    let drive = Drive::new(ActuatorConfig::paper(), DriveConfig::real(), friction).unwrap();
    assert_eq!(drive.substeps(), 20);
    let many = ActuatorConfig { substeps: 50, ..ActuatorConfig::paper() };
    assert_eq!(Drive::new(many, DriveConfig::real(), friction).unwrap().substeps(), 60);
    let stiff = TransmissionConfig { resonance: 4000.0, ..TransmissionConfig::real() };
    let config = only(None, Some(stiff), None);
    // 2 pi 4 kHz * 1 ms / 0.25 = 100.5: 101 sub-steps.
    assert_eq!(Drive::new(ActuatorConfig::paper(), config, friction).unwrap().substeps(), 101);
}

/// Each invalid parameter of the drive is named, with its kind.
#[test]
fn invalid_parameters_are_named() {
    let paper = ActuatorConfig::paper();
    let (coil, t, cog) = (CoilConfig::real(), TransmissionConfig::real(), CoggingConfig::real());
    let cases: [(DriveConfig<f64>, &str); 16] = [
        (only(Some(CoilConfig { resistance: 0.0, ..coil }), None, None), "resistance"),
        (only(Some(CoilConfig { inductance: f64::NAN, ..coil }), None, None), "inductance"),
        (only(Some(CoilConfig { back_emf: -0.8, ..coil }), None, None), "back_emf"),
        (only(Some(CoilConfig { supply: f64::INFINITY, ..coil }), None, None), "supply"),
        (only(Some(CoilConfig { bandwidth: 0.0, ..coil }), None, None), "bandwidth"),
        (only(Some(CoilConfig { bandwidth: 10_001.0, ..coil }), None, None), "bandwidth"),
        (only(Some(CoilConfig { loop_rate: 100.0, ..coil }), None, None), "loop_rate"),
        (only(Some(CoilConfig { loop_rate: 1e12, ..coil }), None, None), "loop_rate"),
        (only(None, Some(TransmissionConfig { load_mass: 0.0, ..t }), None), "load_mass"),
        (only(None, Some(TransmissionConfig { load_mass: 0.05, ..t }), None), "load_mass"),
        (only(None, Some(TransmissionConfig { resonance: -1.0, ..t }), None), "resonance"),
        (only(None, Some(TransmissionConfig { resonance: 1e200, ..t }), None), "resonance"),
        (only(None, Some(TransmissionConfig { damping_ratio: 1.5, ..t }), None), "damping_ratio"),
        (only(None, None, Some(CoggingConfig { amplitude: -0.1, ..cog })), "amplitude"),
        (only(None, None, Some(CoggingConfig { pitch: 0.0, ..cog })), "pitch"),
        (only(None, None, Some(CoggingConfig { pitch: 1e-310, ..cog })), "pitch"),
    ];
    for (config, parameter) in cases {
        let err = Drive::new(paper, config, frictionless()).unwrap_err();
        println!("{parameter}: {err}");
        assert_eq!(err.parameter, parameter, "{config:?}");
    }
    // The actuator's own errors come first, as `Actuator::new` gives them.
    let massless = ActuatorConfig { mass: 0.0, ..paper };
    assert_eq!(
        Drive::new(massless, DriveConfig::real(), frictionless()).unwrap_err().parameter,
        "mass"
    );
    // A friction too stiff for the drive's sub-step asks for more sub-steps.
    let lugre = LuGreConfig { stiffness: 4e9, ..LuGreConfig::paper(0.4) }.build().unwrap();
    let err = Drive::new(paper, DriveConfig::real(), lugre).unwrap_err();
    assert!(matches!(err.kind, ErrorKind::TooSmall { .. } | ErrorKind::TooStiff { .. }), "{err}");
}

/// Sliding through the real drive at a steady speed, the friction the momentum balance reports
/// is the Coulomb level: the coil, the spring and the cogging average out of it.
#[test]
fn the_friction_force_of_a_sliding_real_drive_is_the_coulomb_level() {
    let friction = CoulombConfig::new(0.3).build().unwrap();
    let mut drive = Drive::new(ActuatorConfig::paper(), DriveConfig::real(), friction).unwrap();
    drive.reset(State { position: 0.0, velocity: 0.05 });
    let mut mean = 0.0;
    for k in 0..400 {
        // A speed loop holds about 50 mm/s.
        let command = 0.375 + 20.0 * (0.05 - drive.state().velocity);
        drive.step(command);
        if k >= 200 {
            mean += drive.friction_force() / 200.0;
        }
    }
    println!("mean friction while sliding: {mean:.6} N (0.3 N set)");
    assert!(drive.load().velocity > 0.0);
    // 1e-3 relative: the mean over 200 periods of a force that is exactly 0.3 N while sliding,
    // but for the momentum left in the ringing of the masses.
    assert_relative_eq!(mean, 0.3, max_relative = 1e-3);
}

/// The largest position difference (m) between the `f32` and the `f64` drive of `config` with
/// `friction` (its Coulomb and viscous levels) over 1 s of a 0.8 A, 2 Hz current sine, and the
/// `f64` drive's final position.
fn f32_against_f64(
    config: DriveConfig<f64>,
    narrow: DriveConfig<f32>,
    (coulomb, viscous): (f32, f32),
) -> (f64, f64) {
    let friction = CoulombConfig::<f32> { coulomb, viscous }.build().unwrap();
    let mut single = Drive::new(ActuatorConfig::paper(), narrow, friction).unwrap();
    let (coulomb, viscous) = (f64::from(coulomb), f64::from(viscous));
    let friction = CoulombConfig::<f64> { coulomb, viscous }.build().unwrap();
    let mut double = Drive::new(ActuatorConfig::paper(), config, friction).unwrap();
    let mut worst: f64 = 0.0;
    for k in 0..1000 {
        let i = 0.8 * (core::f64::consts::TAU * 2.0 * k as f64 * 1e-3).sin();
        let (a, b) = (single.step(i as f32), double.step(i));
        worst = worst.max((f64::from(a.position) - b.position).abs());
    }
    (worst, double.state().position)
}

/// The real drive in `f32` follows the `f64` one. Without cogging, with viscous friction,
/// within 1 um: f32 rounding (1e-7 relative) on centimetres of motion over 20 000 sub-steps, as
/// the ideal drive. Cogging is a force of the absolute position, which `f32` resolves to 1 nm
/// at centimetres: each sub-step's rounding perturbs the force, and the driven motion through
/// the detents amplifies perturbations (a 1e-12 m offset of the start grows 300-fold in 1 s in
/// `f64`), so the two precisions part by micrometres (30 um bound); through stick-slip, where a
/// stop that happens in one precision and not in the other adds to it, by a tenth of a
/// millimetre (0.2 mm bound).
#[test]
fn the_real_drive_in_f32_follows_f64() {
    let (real, real32) = (DriveConfig::real(), DriveConfig::real());
    let smooth = DriveConfig { cogging: None, ..real };
    let smooth32 = DriveConfig { cogging: None, ..real32 };
    let (viscous, position) = f32_against_f64(smooth, smooth32, (0.0, 1.0));
    let (cogging, _) = f32_against_f64(real, real32, (0.0, 1.0));
    let (ideal, _) = f32_against_f64(DriveConfig::paper(), DriveConfig::paper(), (0.3, 0.0));
    let (sticking, _) = f32_against_f64(real, real32, (0.3, 0.0));
    println!(
        "f32 against f64 over 1 s, viscous: no cogging {viscous:.3e} m, real {cogging:.3e} m; \
         0.3 N Coulomb: ideal {ideal:.3e} m, real {sticking:.3e} m"
    );
    assert!(viscous < 1e-6 && position.abs() > 1e-3, "{viscous}");
    assert!(cogging < 3e-5 && ideal < 1e-6 && sticking < 2e-4, "{cogging} {ideal} {sticking}");
}
