//! The tuning page's binding: the facade's simulations, exactly as the examples run them, behind
//! three functions of JSON text that `wasm-bindgen` exports to the page's Web Worker.
//!
//! - [`run`]: a [`Request`] (the page's options, with the axis file as TOML text) to a
//!   [`Response`]: the error table, the plots' series and the tuned `axis.toml`;
//! - [`settings`]: the settings of an `axis.toml`, to fill the page's fields when one is dropped;
//! - [`friction_models`]: the friction models a field can choose.
//!
//! Nothing here simulates: the circle is [`CircleScenario::run_with_design`] of
//! [`Setup::circle_scenario`] (the `circle` example's run), the sine and the moves are
//! [`Setup::run_axis`] under [`CircleScenario::design`]'s controllers (the `axis` example's), and
//! the friction map is the model's own [`steady_state`](stiction::plants::Friction::steady_state).
//! What is here: reading the options, naming the page's field for every error, and laying the
//! results out for plotting.

mod options;
mod results;

pub use options::{Field, Options, PageError, Request};
pub use results::{Response, RunRow, Series};

use wasm_bindgen::prelude::wasm_bindgen;

#[cfg(doc)]
use stiction::{CircleScenario, Setup};

/// Runs the request in `request` (a [`Request`] as JSON) and returns a [`Response`] as JSON:
/// `{"ok": ...}`, or `{"error": {"field": ..., "message": ...}}` naming the page's field at
/// fault (a [`PageError`]).
#[wasm_bindgen]
#[must_use]
pub fn run(request: &str) -> String {
    let response = serde_json::from_str::<Request>(request)
        .map_err(|e| PageError::new(Field::Request, e.to_string()))
        .and_then(|request| results::respond(&request));
    reply(response)
}

/// The settings of the `axis.toml` text `toml` as the page's [`Options`], as JSON
/// (`{"ok": ...}` or `{"error": ...}` naming the file's key).
#[wasm_bindgen]
#[must_use]
pub fn settings(toml: &str) -> String {
    reply(options::read_file(Some(toml)).map(|setup| Options::of(&setup)))
}

/// The friction models the page offers, `[{"key": "stribeck", "name": "Stribeck"}, ...]`: every
/// model of the plants crate.
#[wasm_bindgen]
#[must_use]
pub fn friction_models() -> String {
    let models: Vec<_> = stiction::plants::FrictionKind::ALL
        .iter()
        .map(|kind| serde_json::json!({ "key": kind.key(), "name": kind.name() }))
        .collect();
    serde_json::Value::from(models).to_string()
}

/// `{"ok": value}` or `{"error": error}` as JSON text.
fn reply<T: serde::Serialize>(result: Result<T, PageError>) -> String {
    let value = match result {
        Ok(value) => serde_json::json!({ "ok": value }),
        Err(error) => serde_json::json!({ "error": error }),
    };
    value.to_string()
}
