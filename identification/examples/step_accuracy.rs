//! The step experiment's accuracy over `--seeds` noise seeds (default 20) on the paper's axis
//! at 1 kHz, through the paper's 5 um sensor with 1 um noise and through a 1 um sensor with
//! 1 um noise: mean, rms and worst relative error of `v_s` and the exponent.
//!
//! `cargo run --release -p stiction-identification --example step_accuracy`

#[path = "../tests/step_suite/mod.rs"]
mod steps;

use std::process::ExitCode;

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let seeds: u64 = match (args.next().as_deref(), args.next()) {
        (None, _) => 20,
        (Some("--seeds"), Some(n)) => match n.parse() {
            Ok(n) if n > 0 => n,
            _ => {
                eprintln!("error: --seeds: `{n}` is not a positive whole number");
                return ExitCode::FAILURE;
            }
        },
        (Some("--seeds"), None) => {
            eprintln!("error: --seeds: needs a number of seeds");
            return ExitCode::FAILURE;
        }
        (Some(other), _) => {
            eprintln!("error: `{other}`: the only option is `--seeds N`");
            return ExitCode::FAILURE;
        }
    };
    if let Some(extra) = args.next() {
        eprintln!("error: `{extra}`: the only option is `--seeds N`");
        return ExitCode::FAILURE;
    }
    println!(
        "sensor        | v_s mean  rms    worst  | exponent mean  rms    worst  | steady v_s worst"
    );
    for (name, resolution) in [("5 um, 1 um   ", 5e-6), ("1 um, 1 um   ", 1e-6)] {
        let mut v = Vec::new();
        let mut a = Vec::new();
        let mut start = Vec::new();
        let mut z = Vec::new();
        for seed in 0..seeds {
            let outcome = steps::run(seed, resolution, 1e-6);
            let (ev, ea) = steps::errors(&outcome);
            v.push(ev);
            a.push(ea);
            let s = outcome.start.stribeck_velocity.map_or(f64::NAN, |e| e.value);
            start.push(s / steps::truth().stribeck_velocity - 1.0);
            let fit = &outcome.fit;
            z.push((
                ev * steps::truth().stribeck_velocity / fit.stribeck_velocity.std_error,
                ea * steps::truth().exponent / fit.exponent.std_error,
            ));
            eprintln!(
                "seed {seed}: v_s {:+.4} (se {:.4}) a {:+.4} (se {:.4}) m {:.5} Fc {:.4}/{:.4} Fs {:.4} Fv {:.4} rms {:.2e}",
                ev,
                fit.stribeck_velocity.relative_error(),
                ea,
                fit.exponent.relative_error(),
                fit.mass.value,
                fit.coulomb.positive.map_or(f64::NAN, |e| e.value),
                fit.coulomb.negative.map_or(f64::NAN, |e| e.value),
                fit.stiction.value,
                fit.viscous.value,
                fit.rms_residual
            );
        }
        let (vm, vr, vw) = steps::summary(&v);
        let (am, ar, aw) = steps::summary(&a);
        let (_, _, sw) = steps::summary(&start);
        println!(
            "{name} | {:+6.2}% {:5.2}% {:+6.2}% | {:+6.2}% {:5.2}% {:+6.2}%        | {:+7.1}%",
            vm * 100.0,
            vr * 100.0,
            vw * 100.0,
            am * 100.0,
            ar * 100.0,
            aw * 100.0,
            sw * 100.0
        );
        let within =
            |k: f64, f: fn(&(f64, f64)) -> f64| z.iter().filter(|q| f(q).abs() <= k).count();
        println!(
            "              | within 2 / 3 se: v_s {}/{} {}/{}, exponent {}/{} {}/{}",
            within(2.0, |q| q.0),
            seeds,
            within(3.0, |q| q.0),
            seeds,
            within(2.0, |q| q.1),
            seeds,
            within(3.0, |q| q.1),
            seeds
        );
    }
    ExitCode::SUCCESS
}
