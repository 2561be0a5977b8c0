//! The sample period in files (feature `serde`): written as its seconds, read through
//! `Period::new`.

use proptest::prelude::*;
use stiction_core::Period;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Every valid period, subnormal-adjacent and huge ones included, comes back bit for bit.
    #[test]
    fn a_period_round_trips_through_json(
        seconds in prop::num::f64::POSITIVE | prop::num::f64::NORMAL,
    ) {
        if let Ok(period) = Period::new(seconds) {
            let json = serde_json::to_string(&period).unwrap();
            prop_assert_eq!(json.parse::<f64>().unwrap(), seconds);
            prop_assert_eq!(serde_json::from_str::<Period<f64>>(&json).unwrap(), period);
        }
    }
}

#[test]
fn an_invalid_period_is_rejected_as_period_new_rejects_it() {
    for text in ["0.0", "-1e-3", "5e-324"] {
        let message = serde_json::from_str::<Period<f64>>(text).unwrap_err().to_string();
        let expected = Period::new(text.parse::<f64>().unwrap()).unwrap_err().to_string();
        assert!(message.contains(&expected), "{text}: {message}");
    }
    let f32_period: Period<f32> = serde_json::from_str("1e-3").unwrap();
    assert_eq!(f32_period, Period::new(1e-3_f32).unwrap());
}
