//! What goes wrong reading a configuration file, with the key's path.

use core::fmt;

use stiction_core::ConfigError;

/// A configuration file that cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub enum SetupError {
    /// The file cannot be read.
    Io {
        /// The file.
        path: String,
        /// Why.
        message: String,
    },
    /// Not TOML.
    Syntax {
        /// The line (1-based), when known.
        line: Option<usize>,
        /// The parser's message.
        message: String,
    },
    /// A key that is unknown, missing or of the wrong type, or a value a crate's configuration
    /// rejects (its message names the parameter, as in code).
    Key {
        /// The key's path, `section.key`.
        key: String,
        /// The line (1-based), when known.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// A value of the facade's own sections that is out of range.
    Invalid {
        /// The key's path, `section.key`.
        key: String,
        /// What is wrong.
        error: ConfigError,
    },
}

impl SetupError {
    /// A syntax error of `text`.
    pub(super) fn syntax(text: &str, error: &toml::de::Error) -> Self {
        Self::Syntax { line: line_of(text, error), message: shorten(error.message()) }
    }

    /// A deserialisation error of `text` at the path serde tracked.
    ///
    /// A leaf crate's configuration checks itself as a whole once its section is read, so serde
    /// places a bad value at the section (`actuator`, its header's line); the message names the
    /// parameter (``invalid `mass`: ...``), and the section's key for it (`mass_kg`, the
    /// parameter and its unit) is named instead, with its own line.
    pub(super) fn at(text: &str, error: serde_path_to_error::Error<toml::de::Error>) -> Self {
        let path = error.path().to_string();
        let inner = error.into_inner();
        let message = shorten(inner.message());
        let (key, line) = match parameter(&message).and_then(|p| key_of(text, &path, p)) {
            Some((key, line)) => (format!("{path}.{key}"), Some(line)),
            None => (path, line_of(text, &inner)),
        };
        Self::Key { key: shorten_key(&key), line, message }
    }

    /// The key's path, when the error has one.
    #[must_use]
    pub fn key(&self) -> Option<&str> {
        match self {
            Self::Key { key, .. } | Self::Invalid { key, .. } => Some(key),
            Self::Io { .. } | Self::Syntax { .. } => None,
        }
    }
}

/// The 1-based line of the error's span in `text`.
fn line_of(text: &str, error: &toml::de::Error) -> Option<usize> {
    line_at(text, error.span()?.start)
}

/// The 1-based line of byte `offset` of `text`.
fn line_at(text: &str, offset: usize) -> Option<usize> {
    Some(text.get(..offset)?.matches('\n').count() + 1)
}

/// The parameter a crate's [`ConfigError`] message names: ``invalid `mass`: ...`` gives `mass`.
fn parameter(message: &str) -> Option<&str> {
    message.strip_prefix("invalid `")?.split('`').next()
}

/// The key of table `section` (dotted when nested) in `text` that holds `parameter`, and its line: the key named
/// `parameter`, or the one key named `parameter` and a unit suffix (`mass` in `mass_kg`).
fn key_of(text: &str, section: &str, parameter: &str) -> Option<(String, usize)> {
    let document = toml::de::DeTable::parse(text).ok()?;
    // A nested section (`drive.coil`) table by table.
    let mut table = document.get_ref();
    for name in section.split('.') {
        let (_, value) = table.iter().find(|(k, _)| k.get_ref() == name)?;
        let toml::de::DeValue::Table(inner) = value.get_ref() else { return None };
        table = inner;
    }
    let holds = |key: &str| {
        key == parameter || key.strip_prefix(parameter).is_some_and(|unit| unit.starts_with('_'))
    };
    let mut keys = table.keys().filter(|k| holds(k.get_ref()));
    let key = keys.next()?;
    if keys.next().is_some() {
        return None; // ambiguous: leave the section named
    }
    Some((key.get_ref().to_string(), line_at(text, key.span().start)?))
}

/// The longest quoted value or key segment a message repeats, in characters.
const MAX_QUOTED: usize = 40;

/// `message` with every value quoted in it (between backticks or double quotes) longer than
/// [`MAX_QUOTED`] characters cut to that many and an ellipsis: a bad value a million characters
/// long is not echoed whole.
fn shorten(message: &str) -> String {
    let mut out = String::new();
    let mut rest = message;
    while let Some(open) = rest.find(['`', '"']) {
        let quote = &rest[open..=open];
        out.push_str(&rest[..=open]);
        let quoted = &rest[open + 1..];
        let close = quoted.find(quote).unwrap_or(quoted.len());
        out.push_str(&cut(&quoted[..close]));
        out.push_str(quoted.get(close..=close).unwrap_or_default());
        rest = quoted.get(close + 1..).unwrap_or_default();
    }
    out.push_str(rest);
    out
}

/// A key path with every segment cut as [`shorten`] cuts quoted values.
fn shorten_key(key: &str) -> String {
    key.split('.').map(cut).collect::<Vec<_>>().join(".")
}

/// `text` cut to [`MAX_QUOTED`] characters and an ellipsis, when longer.
fn cut(text: &str) -> String {
    match text.char_indices().nth(MAX_QUOTED) {
        Some((end, _)) => format!("{}…", &text[..end]),
        None => text.to_owned(),
    }
}

impl fmt::Display for SetupError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let at = |line: &Option<usize>| line.map(|l| format!(" (line {l})")).unwrap_or_default();
        match self {
            Self::Io { path, message } => write!(f, "{path}: {message}"),
            Self::Syntax { line, message } => write!(f, "not TOML{}: {message}", at(line)),
            Self::Key { key, line, message } => write!(f, "{key}: {message}{}", at(line)),
            Self::Invalid { key, error } => write!(f, "{key}: {}", error.kind),
        }
    }
}

impl std::error::Error for SetupError {}

#[cfg(test)]
mod tests {
    use crate::Setup;

    #[test]
    fn a_leaf_sections_bad_value_is_named_by_its_key_and_line() {
        let text = "# a comment\n[actuator]\nforce_constant_n_per_a = 0.8\nmass_kg = nan\n\
                    damping_n_s_per_m = 0.0\ncurrent_limit_a = 3.0\nload_n = 0.0\n\
                    period_s = 0.001\nsubsteps = 10\n";
        let error = Setup::from_toml(text).unwrap_err();
        assert_eq!(error.key(), Some("actuator.mass_kg"));
        let message = error.to_string();
        assert!(message.ends_with("(line 4)"), "{message}");
        assert!(message.contains("invalid `mass`: must be a finite number"), "{message}");
    }

    #[test]
    fn quoted_values_are_cut() {
        let long = "x".repeat(100);
        assert_eq!(
            super::shorten(&format!("bad `{long}` here")),
            format!("bad `{}…` here", &long[..40])
        );
        assert_eq!(super::shorten("unterminated `abc"), "unterminated `abc");
        assert_eq!(super::shorten("short \"ok\" and `fine`"), "short \"ok\" and `fine`");
        assert_eq!(
            super::shorten_key(&format!("actuator.{long}")),
            format!("actuator.{}…", &long[..40])
        );
    }

    #[test]
    fn a_design_that_overflows_is_the_files_error() {
        let error = Setup::from_toml("[controller]\nbandwidth_hz = 1e300\n").unwrap_err();
        assert_eq!(error.key(), Some("controller.bandwidth_hz"));
        let setup = Setup::paper();
        let text = setup.to_commented_toml().replace("mass_kg = 0.044", "mass_kg = 5e-324");
        // The actuator refuses that mass itself (its reciprocal), under the key.
        assert_eq!(Setup::from_toml(&text).unwrap_err().key(), Some("actuator.mass_kg"));
    }

    #[test]
    fn the_changed_keys_are_listed_as_a_file_writes_them() {
        let paper = Setup::paper();
        assert!(paper.changed_keys(&paper).is_empty());
        let mut changed = paper;
        changed.actuator.load = 1e300;
        changed.actuator.current_limit = f64::INFINITY;
        assert_eq!(
            changed.changed_keys(&paper),
            ["actuator.load_n = 1e300", "actuator.current_limit_a left out"]
        );
    }
}
