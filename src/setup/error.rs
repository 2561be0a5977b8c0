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
        Self::Syntax { line: line_of(text, error), message: error.message().to_owned() }
    }

    /// A deserialisation error of `text` at the path serde tracked.
    pub(super) fn at(text: &str, error: serde_path_to_error::Error<toml::de::Error>) -> Self {
        let key = error.path().to_string();
        let inner = error.into_inner();
        Self::Key { key, line: line_of(text, &inner), message: inner.message().to_owned() }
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
    let start = error.span()?.start;
    Some(text.get(..start)?.matches('\n').count() + 1)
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
