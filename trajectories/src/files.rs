//! What the file forms of the moves share (feature `serde`): an error about an entry of a list,
//! worded as a [`ConfigError`](crate::ConfigError) is, and a list of exactly `N` entries.
//!
//! A `ConfigError` names its parameter with a `&'static str`, so an error about segment 2 of a
//! sequence (`segments[2].duration`) or axis 1 of a synchronised move (`end[1]`) cannot be one:
//! the reader gives the same message with the place in the file in its name.

use core::fmt;

use serde::Deserialize;
use serde::de::{Error as _, SeqAccess, Visitor};

/// A rejected value at `name[index].field` (index and field when given), with `reason`: displays
/// as ``invalid `name[index].field`: reason``, the form of a `ConfigError`'s message.
pub(crate) struct At<R> {
    pub(crate) name: &'static str,
    pub(crate) index: Option<usize>,
    pub(crate) field: Option<&'static str>,
    pub(crate) reason: R,
}

impl<R: fmt::Display> fmt::Display for At<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid `{}", self.name)?;
        if let Some(i) = self.index {
            write!(f, "[{i}]")?;
        }
        if let Some(field) = self.field {
            write!(f, ".{field}")?;
        }
        write!(f, "`: {}", self.reason)
    }
}

/// Reads a list of exactly `N` entries, one per axis, into an array (serde reads arrays of fixed sizes up to 32
/// only, and without `alloc` there is no `Vec` to read into); another length is an error naming
/// `name`.
pub(crate) struct Exactly<X, const N: usize> {
    pub(crate) name: &'static str,
    /// The value of the entries before they are read.
    pub(crate) fill: X,
}

impl<'de, X: Deserialize<'de> + Copy, const N: usize> Visitor<'de> for Exactly<X, N> {
    type Value = [X; N];

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a list of {N} entries")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[X; N], A::Error> {
        let mut entries = [self.fill; N];
        let mut len = 0;
        // Read on past `N` to say how many there were.
        while let Some(entry) = seq.next_element::<X>()? {
            if let Some(slot) = entries.get_mut(len) {
                *slot = entry;
            }
            len += 1;
        }
        if len == N {
            return Ok(entries);
        }
        let reason = Entries::<N>(len);
        Err(A::Error::custom(At { name: self.name, index: None, field: None, reason }))
    }
}

/// Why a list of this many entries is not one of `N`.
struct Entries<const N: usize>(usize);

impl<const N: usize> fmt::Display for Entries<N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "must have {N} entries (one per axis), not {}", self.0)
    }
}
