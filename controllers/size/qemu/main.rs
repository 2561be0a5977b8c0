//! Emulated instructions per controller step on a Cortex-M4F, for `../qemu.sh`: runs on
//! `qemu-system-arm -machine mps2-an386 -icount shift=0` and prints over semihosting.
//!
//! QEMU does not model the M4's timing: with `-icount shift=0` its virtual clock advances one
//! nanosecond per guest instruction executed, and SysTick, clocked from the core clock (25 MHz
//! on the AN386), counts down one tick per 40 ns of that clock. So the SysTick ticks of a loop
//! are its emulated instructions / 40: the count of instructions, not of cycles (the DWT cycle
//! counter reads 0 in QEMU). The instructions per tick are calibrated here against
//! `cortex_m::asm::delay`, whose loop is two instructions per iteration.
//!
//! Each law runs the batch of `controllers/benches/common/mod.rs::batch` (a 1 Hz sine reference
//! of 1.5 mm and a measurement lagging it by 2 ms, f32) `ROUNDS` times, through the loop of
//! `common::run` (`black_box` on the inputs, the commands summed), as `examples/step_counts.rs`
//! does on the host; the configurations are those of `common/baselines.rs`. Built with
//! `--features trace` (one round per law), it is what `mix.py` traces instruction by
//! instruction, for the dynamic instruction mix and the M4 cycles it implies.
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m::peripheral::{SYST, syst::SystClkSource};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use stiction_controllers::{
    AntiWindup, Controller, Limits, Measurement, Period, Pid, PidConfig, Reference, ReversedPid,
    VelocitySource,
};

/// Samples per batch, as in `common::SAMPLES`.
const SAMPLES: usize = 1024;
/// Sample time, s, as in `common::H`.
const H: f64 = 1e-3;
/// Batches per law (one under `--features trace`, whose instruction trace is long).
const ROUNDS: u32 = if cfg!(feature = "trace") { 1 } else { 10 };
/// SysTick's counter is 24 bits wide.
const SYSTICK_MASK: u32 = 0x00ff_ffff;

type Batch = [(Reference<f32>, Measurement<f32>); SAMPLES];

/// `common::batch::<f32>()`: computed in `f64` (libm), rounded to `f32`.
fn batch() -> Batch {
    core::array::from_fn(|k| {
        let w = 2.0 * core::f64::consts::PI;
        let t = k as f64 * H;
        let lag = t - 2e-3;
        let reference = Reference::new(
            (1.5e-3 * libm::sin(w * t)) as f32,
            (1.5e-3 * w * libm::cos(w * t)) as f32,
            (-1.5e-3 * w * w * libm::sin(w * t)) as f32,
        );
        let measured = Measurement::new(
            (1.5e-3 * libm::sin(w * lag) + 1e-6) as f32,
            (1.5e-3 * w * libm::cos(w * lag)) as f32,
        );
        (reference, measured)
    })
}

/// `baselines::plain_pid_config`: the gains, no filter or limits.
fn plain_pid_config() -> PidConfig<f32> {
    PidConfig::new(2000.0, 2.0e5, 20.0)
}

/// `baselines::full_pid_config`: filtered derivative, output and integrator limits,
/// back-calculation.
fn full_pid_config() -> PidConfig<f32> {
    PidConfig {
        derivative_filter: 0.5e-3,
        output_limits: Limits::new(-2.0, 2.5).unwrap(),
        integrator_limits: Limits::symmetric(1.5).unwrap(),
        anti_windup: AntiWindup::BackCalculation { tracking_gain: 200.0 },
        ..plain_pid_config()
    }
}

/// `common::run`: steps `law` through `batch`; the summed commands keep the work observable.
/// `name`, through `black_box` once a round, keeps the compiler from merging two rounds of the
/// same law into one function.
#[inline(always)]
fn run<C: Controller<f32>>(name: &str, law: &mut C, batch: &Batch) -> f32 {
    black_box(name);
    let mut sum = 0.0;
    for (reference, measured) in batch {
        sum += law.step(black_box(reference), black_box(measured)).command;
    }
    sum
}

// One function per law, out of line, so that an instruction trace can tell them apart.

/// A round of the reversed PID, full configuration.
#[inline(never)]
fn run_reversed_full(law: &mut ReversedPid<f32>, batch: &Batch) -> f32 {
    run("reversed_full", law, batch)
}

/// A round of the conventional PID, full configuration.
#[inline(never)]
fn run_pid_full(law: &mut Pid<f32>, batch: &Batch) -> f32 {
    run("pid_full", law, batch)
}

/// A round of the conventional PID, plain configuration.
#[inline(never)]
fn run_pid_plain(law: &mut Pid<f32>, batch: &Batch) -> f32 {
    run("pid_plain", law, batch)
}

/// The loop of `run` without a law: its inputs through `black_box`, their positions summed.
#[inline(never)]
fn run_loop_only(batch: &Batch) -> f32 {
    let mut sum = 0.0;
    for (reference, measured) in batch {
        sum += black_box(reference).position - black_box(measured).position;
    }
    sum
}

/// SysTick ticks from `start` to now (it counts down; one wrap at most between two reads).
fn ticks_since(start: u32) -> u32 {
    start.wrapping_sub(SYST::get_current()) & SYSTICK_MASK
}

/// SysTick ticks of `round`, run `ROUNDS` times, each timed on its own so that no interval
/// wraps the 24-bit counter more than once.
#[inline(always)]
fn ticks(mut round: impl FnMut() -> f32) -> u32 {
    let mut ticks = 0;
    let mut sum = 0.0;
    for _ in 0..ROUNDS {
        let start = SYST::get_current();
        sum += round();
        ticks += ticks_since(start);
    }
    black_box(sum);
    ticks
}

/// Emulated instructions per SysTick tick: the ticks of two `delay` loops of different lengths
/// (two instructions per iteration), whose difference leaves out the call and the reads. Out of
/// line, so that an instruction trace of `main` leaves out its loops.
#[inline(never)]
fn instructions_per_tick() -> f32 {
    let delay_ticks = |cycles: u32| {
        let start = SYST::get_current();
        cortex_m::asm::delay(cycles);
        ticks_since(start)
    };
    let (short, long) = (100_000, 1_100_000);
    let (short_ticks, long_ticks) = (delay_ticks(short), delay_ticks(long));
    2.0 * (long - short) as f32 / (long_ticks - short_ticks) as f32
}

#[entry]
fn main() -> ! {
    let mut peripherals = cortex_m::Peripherals::take().unwrap();
    // cortex-m-rt's reset handler enables the FPU (CP10 and CP11, full access) on an `-eabihf`
    // target: check it did, before the first floating-point instruction runs.
    let cpacr = peripherals.SCB.cpacr.read();
    if cpacr & (0xf << 20) != 0xf << 20 {
        hprintln!("FPU not enabled: CPACR {:#010x}", cpacr);
        debug::exit(debug::EXIT_FAILURE);
    }
    let syst = &mut peripherals.SYST;
    syst.set_clock_source(SystClkSource::Core);
    syst.set_reload(SYSTICK_MASK);
    syst.clear_current();
    syst.enable_counter();

    let per_tick = instructions_per_tick();
    hprintln!("SysTick: {} emulated instructions per tick (CPACR {:#010x})", per_tick, cpacr);
    let batch = batch();
    let steps = (ROUNDS as usize * SAMPLES) as f32;
    let report = |name: &str, ticks: u32| {
        let per_step = ticks as f32 * per_tick / steps;
        hprintln!("{:<24} {:8.1} instructions per step ({} ticks)", name, per_step, ticks);
    };

    let period = Period::new(H as f32).unwrap();
    let mut reversed =
        ReversedPid::reversed(full_pid_config(), VelocitySource::Command, 0.0, period).unwrap();
    report("reversed_pid_full_f32", ticks(|| run_reversed_full(&mut reversed, &batch)));
    let mut full = Pid::new(full_pid_config(), period).unwrap();
    report("pid_full_f32", ticks(|| run_pid_full(&mut full, &batch)));
    let mut plain = Pid::new(plain_pid_config(), period).unwrap();
    report("pid_plain_f32", ticks(|| run_pid_plain(&mut plain, &batch)));
    report("loop_only_f32", ticks(|| run_loop_only(&batch)));
    hprintln!("{} rounds of {} samples per law", ROUNDS, SAMPLES);
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        cortex_m::asm::wfi();
    }
}

/// Reports the panic and ends QEMU with a failure.
#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("panic: {}", info);
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
