//! The setup as a commented TOML file: what `--print-config` writes.

use stiction_plants::FrictionKind;

use super::Setup;

/// What each section is, by its TOML name.
const SECTIONS: [(&str, &str); 13] = [
    (
        "actuator",
        "The voice-coil actuator: m x'' = K_t clamp(i, -i_max, i_max) + F_load - b x' - F_friction",
    ),
    ("friction", "Friction, opposing motion: the model and its parameters"),
    ("friction.map", "Karnopp's sliding map, used outside the stick band"),
    (
        "friction.elements",
        "A GMS element (1 to 8): a spring that sticks until its share of the Stribeck level, then slips",
    ),
    (
        "drive.coil",
        "The drive's coil: L di/dt = V - R i - K_e v under a PI current loop (leave out: an ideal current source)",
    ),
    (
        "drive.transmission",
        "The drive's compliant transmission: motor and load masses on a spring and damper (leave out: rigid)",
    ),
    (
        "drive.cogging",
        "The drive's cogging: -amplitude sin(2 pi x / pitch) on the motor (leave out: none)",
    ),
    ("sensor", "The position sensor (the manipulator's joint i seeds its noise with seed + i)"),
    (
        "velocity_estimate",
        "The velocity estimate: backward difference through a first-order low-pass",
    ),
    (
        "controller",
        "The controller design: every method's gains by pole placement at this bandwidth",
    ),
    (
        "controller.gains",
        "The PID's own gains (PID and reversed integral), instead of the pole placement's",
    ),
    ("circle", "The 3-PRPS circle (circle, compare examples)"),
    ("path", "The single-axis path (axis example)"),
];

/// What each key means, with its unit and range: by `section.key` where the name alone is
/// ambiguous, else by the key.
const KEYS: [(&str, &str); 46] = [
    ("mass_kg", "moving mass, kg, > 0"),
    ("force_constant_n_per_a", "force constant K_t, N/A, > 0"),
    ("actuator.damping_n_s_per_m", "viscous damping b, N s/m, >= 0"),
    ("friction.damping_n_s_per_m", "bristle damping sigma_1, N s/m, >= 0"),
    ("friction.elements.damping_n_s_per_m", "the element's micro-damping, N s/m, >= 0"),
    ("current_limit_a", "current limit, A, > 0 (leave out for none)"),
    ("load_n", "constant external force, N (e.g. -m g on a vertical axis)"),
    ("actuator.period_s", "control period, s, > 0"),
    ("substeps", "integration sub-steps per control period, 1 to 262144"),
    ("coulomb_n", "Coulomb (sliding) level F_c, N, >= 0"),
    ("stiction_n", "static level F_s (breakaway), N, >= coulomb_n"),
    ("stribeck_velocity_m_s", "Stribeck velocity v_s, m/s, > 0"),
    ("exponent", "Stribeck exponent, > 0 (2 is usual)"),
    ("viscous_n_s_per_m", "viscous coefficient F_v, N s/m, >= 0"),
    ("stiffness_n_per_m", "bristle stiffness sigma_0, N/m, > 0"),
    ("attraction_n_per_s", "GMS attraction C: how fast a slipping element follows s(v), N/s, >= 0"),
    ("weight", "the element's share of the Stribeck level, > 0; the shares sum to 1"),
    ("damping_cutoff_m_s", "speed above which the bristle damping fades, m/s, > 0 (optional)"),
    ("band_m_s", "Karnopp's stick band half-width, m/s, > 0"),
    ("resistance_ohm", "winding resistance R, ohm, > 0"),
    ("inductance_h", "winding inductance L, H, > 0"),
    ("back_emf_v_s_per_m", "back-EMF constant K_e, V s/m, >= 0 (in SI units the force constant)"),
    ("supply_v", "supply voltage, V, > 0: the loop's voltage limit"),
    (
        "drive.coil.bandwidth_hz",
        "current loop's closed-loop bandwidth, Hz, > 0, at most loop_rate_hz / 2",
    ),
    ("loop_rate_hz", "current loop's sample rate, Hz, > 0 (a whole number of samples a period)"),
    ("load_mass_kg", "load's mass (with the friction), kg, > 0 and below the actuator's mass"),
    ("resonance_hz", "resonance of the two masses, Hz, > 0"),
    ("damping_ratio", "resonance's damping ratio, 0 to 1"),
    ("sensor", "the mass the position sensor reads: motor | load"),
    ("amplitude_n", "cogging amplitude, N, >= 0"),
    ("pitch_m", "cogging period in position, m, > 0"),
    ("resolution_m", "quantization step, m, >= 0 (0: none)"),
    ("noise_std_m", "standard deviation of Gaussian noise, m, >= 0"),
    ("delayed", "whether a reading is one sample old"),
    ("seed", "seed of the noise"),
    ("time_constant_s", "filter time constant, s, > 0"),
    ("bandwidth_hz", "closed-loop bandwidth, Hz, > 0 (at most a twentieth of the sample rate)"),
    ("kp_a_per_m", "proportional gain, A/m, >= 0"),
    ("ki_a_per_m_s", "integral gain, A/(m s), >= 0"),
    ("kd_a_s_per_m", "derivative gain, A s/m, >= 0"),
    ("circle.period_s", "one revolution, s, > 0"),
    ("warmup_revolutions", "revolutions before measuring, after the ramp-in, >= 0"),
    ("measured_revolutions", "revolutions measured, > 0"),
    ("shape", "sine | moves (to +amplitude, -amplitude and back, each with a dwell)"),
    ("amplitude_m", "amplitude, m"),
    ("path.period_s", "sine period or each move's duration, s, > 0"),
];

/// The one key whose meaning depends on the section and that is not listed by `section.key`
/// above: the path's duration.
const DURATION: (&str, &str) =
    ("duration_s", "simulated time, s, > 0; errors over its second half");

/// `setup` as TOML with a comment line before every section and a comment after every key.
pub(super) fn commented(setup: &Setup) -> String {
    let plain = toml::to_string(setup).expect("a setup is plain data with string keys");
    let mut out = String::from(
        "# stiction configuration: one axis, its controller design and the experiments' paths.\n\
         # Every section and key is optional; what is left out keeps the paper's value.\n\
         # Names carry their SI unit (mass_kg, period_s, ...).\n",
    );
    let mut section = String::new();
    for line in plain.lines() {
        if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            // An array of tables, `[[friction.elements]]`, is named like a table.
            let name = name.trim_start_matches('[').trim_end_matches(']');
            section = name.to_owned();
            out.push('\n');
            if let Some(comment) = lookup(&SECTIONS, name) {
                out.push_str(&format!("# {comment}\n"));
            }
            out.push_str(line);
        } else if let Some((key, _)) = line.split_once(" = ") {
            out.push_str(line);
            if let Some(comment) = key_comment(&section, key) {
                out.push_str(&format!("  # {comment}"));
            }
        } else if line.is_empty() {
            continue;
        } else {
            out.push_str(line);
        }
        out.push('\n');
    }
    out
}

/// The comment of `key` in `section`: the friction models' names come from the plants crate's
/// list of them, so that a model added there is listed here.
pub(super) fn key_comment(section: &str, key: &str) -> Option<String> {
    if section == "friction" && key == "model" {
        let keys: Vec<&str> = FrictionKind::ALL.iter().map(|kind| kind.key()).collect();
        return Some(keys.join(" | "));
    }
    lookup(&KEYS, &format!("{section}.{key}"))
        .or_else(|| lookup(&KEYS, key))
        .or_else(|| (key == DURATION.0).then_some(DURATION.1))
        .map(str::to_owned)
}

fn lookup(table: &[(&str, &'static str)], name: &str) -> Option<&'static str> {
    table.iter().find(|(n, _)| *n == name).map(|&(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use stiction_controllers::Gains;
    use stiction_plants::Friction;

    /// Every model the plants crate has, at its preset.
    fn every_model() -> Vec<Friction<f64>> {
        FrictionKind::ALL.iter().map(|kind| kind.build(0.4).unwrap()).collect()
    }

    #[test]
    fn every_section_and_key_is_commented_and_the_file_reads_back() {
        let gains = Some(Gains { kp: 1.0, ki: 2.0, kd: 3.0 });
        for friction in every_model() {
            let drive = stiction_plants::DriveConfig::real();
            let mut setup = Setup { friction, drive, ..Setup::paper() };
            setup.controller.gains = gains;
            let text = commented(&setup);
            for line in text.lines().filter(|l| !l.starts_with('#') && !l.is_empty()) {
                if line.starts_with('[') {
                    continue;
                }
                assert!(line.contains("  # "), "no comment: {line}\n{text}");
            }
            for line in text.lines().filter(|l| l.starts_with('[')) {
                let at = text.find(line).unwrap();
                assert!(text[..at].trim_end().lines().last().unwrap().starts_with("# "), "{line}");
            }
            assert_eq!(Setup::from_toml(&text).unwrap(), setup, "{text}");
        }
    }
}
