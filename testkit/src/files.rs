//! Configuration files: a value written as TOML and JSON and read back, and the message of a
//! file that must be rejected.

use core::fmt::Debug;

use serde::{Serialize, de::DeserializeOwned};

/// `value` written as TOML and read back; also checks JSON the same way, and returns the TOML.
///
/// # Panics
/// When either form cannot be written or read, or reads back as a different value.
pub fn round_trip<C: Serialize + DeserializeOwned + PartialEq + Debug>(value: &C) -> String {
    let toml = toml::to_string(value).expect("writes TOML");
    let from_toml: C = toml::from_str(&toml).unwrap_or_else(|e| panic!("reads {toml}: {e}"));
    assert_eq!(&from_toml, value, "TOML:\n{toml}");
    let json = serde_json::to_string(value).expect("writes JSON");
    let from_json: C = serde_json::from_str(&json).unwrap_or_else(|e| panic!("reads {json}: {e}"));
    assert_eq!(&from_json, value, "JSON: {json}");
    toml
}

/// The message of reading `toml` as a `C`, which must fail.
///
/// # Panics
/// When `toml` reads as a `C`.
pub fn rejection<C: DeserializeOwned + Debug>(toml: &str) -> String {
    toml::from_str::<C>(toml).expect_err("must be rejected").to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_comes_back_and_its_toml_is_returned() {
        let toml = round_trip(&std::collections::BTreeMap::from([("gain".to_owned(), 0.1)]));
        assert_eq!(toml.trim(), "gain = 0.1");
    }

    #[test]
    #[should_panic(expected = "reads {\"gain\":null}")]
    fn a_value_json_does_not_bring_back_fails() {
        // TOML keeps an infinity; JSON has none and writes `null`, which is no `f64`.
        round_trip(&std::collections::BTreeMap::from([("gain".to_owned(), f64::INFINITY)]));
    }

    #[test]
    fn a_rejection_is_the_reader_message() {
        assert!(
            rejection::<std::collections::BTreeMap<String, f64>>("gain = \"x\"").contains("gain")
        );
    }
}
