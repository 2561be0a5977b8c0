//! Configurations between Python and Rust through the crates' serde file forms: a dict (or any
//! Python value) deserialises straight into a configuration, so it runs the same validation and
//! gives the same messages as a file; a configuration serialises to a dict through JSON values.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde::de::value::{MapAccessDeserializer, MapDeserializer, SeqDeserializer};
use serde::de::{self, DeserializeOwned, IntoDeserializer, Visitor};
use serde::{Deserializer, Serialize};
use serde_json::Value;

use crate::errors::config_error;

/// A Python value read into the shapes serde knows: taking it out of Python first keeps the
/// deserialiser free of the interpreter.
#[derive(Debug, Clone)]
pub enum Plain {
    /// `None`.
    None,
    /// `True` or `False`.
    Bool(bool),
    /// An `int` that fits in an `i64`.
    Int(i64),
    /// A larger `int` that fits in a `u64` (a seed).
    UInt(u64),
    /// A `float` (NaN and infinities included: the configuration's validation rejects them).
    Float(f64),
    /// A `str`.
    Str(String),
    /// A `list` or `tuple`.
    Seq(Vec<Plain>),
    /// A `dict` with `str` keys.
    Map(Vec<(String, Plain)>),
}

/// The deepest nesting read: the configurations nest three levels at most, and a limit keeps a
/// pathological value (a list nested a million times) from overflowing the stack.
const MAX_DEPTH: usize = 32;

impl Plain {
    /// Reads `value`; a type no configuration has (a set, an object) is a `TypeError`.
    pub fn read(value: &Bound<'_, PyAny>) -> PyResult<Self> {
        Self::read_nested(value, 0)
    }

    /// Reads `value` found `depth` levels down.
    fn read_nested(value: &Bound<'_, PyAny>, depth: usize) -> PyResult<Self> {
        if depth > MAX_DEPTH {
            return Err(PyValueError::new_err(format!(
                "a configuration nests at most {MAX_DEPTH} levels"
            )));
        }
        if value.is_none() {
            Ok(Self::None)
        } else if let Ok(b) = value.cast::<PyBool>() {
            Ok(Self::Bool(b.is_true()))
        } else if value.is_instance_of::<PyInt>() {
            value.extract().map(Self::Int).or_else(|_| Ok(Self::UInt(value.extract()?)))
        } else if let Ok(x) = value.cast::<PyFloat>() {
            Ok(Self::Float(x.value()))
        } else if let Ok(s) = value.cast::<PyString>() {
            Ok(Self::Str(s.to_str()?.to_owned()))
        } else if let Ok(dict) = value.cast::<PyDict>() {
            let mut entries = Vec::with_capacity(dict.len());
            for (key, value) in dict.iter() {
                let key: String = key
                    .extract()
                    .map_err(|_| PyTypeError::new_err("a configuration's keys are strings"))?;
                entries.push((key, Self::read_nested(&value, depth + 1)?));
            }
            Ok(Self::Map(entries))
        } else if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
            let items = value.try_iter()?.map(|item| Self::read_nested(&item?, depth + 1));
            items.collect::<PyResult<_>>().map(Self::Seq)
        } else if let Ok(i) = value.extract::<i64>() {
            // numpy integers and other `__index__` types.
            Ok(Self::Int(i))
        } else if let Ok(x) = value.extract::<f64>() {
            // numpy floats and other `__float__` types.
            Ok(Self::Float(x))
        } else {
            let kind = value.get_type().name()?;
            Err(PyTypeError::new_err(format!("a configuration holds no `{kind}` values")))
        }
    }
}

/// Why a value did not deserialise: the wrong shape (a `TypeError` in Python) or a value that
/// the configuration's validation rejected (the `ConfigError`'s message, a `ValueError`).
#[derive(Debug)]
pub enum ReadError {
    /// A missing or unknown key, or a value of the wrong type.
    Shape(String),
    /// The configuration's own check failed: its message.
    Invalid(String),
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Shape(message) | Self::Invalid(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for ReadError {}

impl de::Error for ReadError {
    fn custom<T: std::fmt::Display>(message: T) -> Self {
        Self::Invalid(message.to_string())
    }

    fn invalid_type(unexpected: de::Unexpected<'_>, expected: &dyn de::Expected) -> Self {
        Self::Shape(format!("invalid type: {unexpected}, expected {expected}"))
    }

    fn invalid_length(len: usize, expected: &dyn de::Expected) -> Self {
        Self::Shape(format!("invalid length {len}, expected {expected}"))
    }

    fn unknown_variant(variant: &str, expected: &'static [&'static str]) -> Self {
        Self::Shape(format!("unknown variant `{variant}`, expected one of {expected:?}"))
    }

    fn unknown_field(field: &str, expected: &'static [&'static str]) -> Self {
        Self::Shape(format!("unknown field `{field}`, expected one of {expected:?}"))
    }

    fn missing_field(field: &'static str) -> Self {
        Self::Shape(format!("missing field `{field}`"))
    }
}

impl From<ReadError> for PyErr {
    fn from(error: ReadError) -> Self {
        match error {
            ReadError::Shape(message) => PyTypeError::new_err(message),
            ReadError::Invalid(message) => config_error(&message),
        }
    }
}

impl<'de> IntoDeserializer<'de, ReadError> for Plain {
    type Deserializer = Self;

    fn into_deserializer(self) -> Self {
        self
    }
}

impl<'de> Deserializer<'de> for Plain {
    type Error = ReadError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, ReadError> {
        match self {
            Self::None => visitor.visit_unit(),
            Self::Bool(b) => visitor.visit_bool(b),
            Self::Int(i) => visitor.visit_i64(i),
            Self::UInt(u) => visitor.visit_u64(u),
            Self::Float(x) => visitor.visit_f64(x),
            Self::Str(s) => visitor.visit_string(s),
            // `end` refuses what the visitor left: a list longer than a fixed-size value.
            Self::Seq(items) => {
                let mut seq = SeqDeserializer::new(items.into_iter());
                let value = visitor.visit_seq(&mut seq)?;
                seq.end()?;
                Ok(value)
            }
            Self::Map(entries) => {
                let mut map = MapDeserializer::new(entries.into_iter());
                let value = visitor.visit_map(&mut map)?;
                map.end()?;
                Ok(value)
            }
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, ReadError> {
        match self {
            Self::None => visitor.visit_none(),
            other => visitor.visit_some(other),
        }
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, ReadError> {
        // Externally tagged, as in the files: a unit variant by its name, any other as a table
        // of one entry (serde's map access reads the first entry and would drop the others).
        match self {
            Self::Str(s) => visitor.visit_enum(s.into_deserializer()),
            Self::Map(entries) if entries.len() != 1 => {
                Err(de::Error::invalid_length(entries.len(), &"a table of one entry, the variant"))
            }
            Self::Map(entries) => visitor
                .visit_enum(MapAccessDeserializer::new(MapDeserializer::new(entries.into_iter()))),
            other => other.deserialize_any(visitor),
        }
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf unit
        unit_struct newtype_struct seq tuple tuple_struct map struct identifier ignored_any
    }
}

/// Reads a configuration (or a model, built as it is read) from a Python value.
pub fn from_py<T: DeserializeOwned>(value: &Bound<'_, PyAny>) -> PyResult<T> {
    Ok(T::deserialize(Plain::read(value)?)?)
}

/// Reads a configuration from an optional dict and keyword arguments: the dict, or the keywords,
/// not both (a sweep passes dicts, a notebook keywords). Neither reads an empty table, so the
/// error names the first missing key.
pub fn from_args<T: DeserializeOwned>(
    config: Option<&Bound<'_, PyAny>>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<T> {
    let kwargs = kwargs.filter(|k| !k.is_empty());
    match (config, kwargs) {
        (Some(config), None) => from_py(config),
        (None, Some(kwargs)) => from_py(kwargs.as_any()),
        (None, None) => Ok(T::deserialize(Plain::Map(Vec::new()))?),
        (Some(_), Some(_)) => {
            Err(PyTypeError::new_err("give the configuration as a dict or as keywords, not both"))
        }
    }
}

/// Writes a configuration as a Python dict (or the value its file form is), as in its files:
/// infinite bounds left out.
pub fn to_py<'py, T: Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    let json = serde_json::to_value(value).map_err(|e| PyValueError::new_err(e.to_string()))?;
    json_to_py(py, &json)
}

/// A JSON value as the Python value `json.loads` would give.
pub fn json_to_py<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        // An integer stays exact (a seed beyond 2^53); any other number is an f64.
        Value::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u)) => u.into_pyobject(py)?.into_any(),
            (None, None) => PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any(),
        },
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(items) => {
            let items = items.iter().map(|v| json_to_py(py, v)).collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Object(entries) => {
            let dict = PyDict::new(py);
            for (key, v) in entries {
                dict.set_item(key, json_to_py(py, v)?)?;
            }
            dict.into_any()
        }
    })
}
