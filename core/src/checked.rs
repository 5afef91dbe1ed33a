//! What every checked number of the core has in common (a value that can be invalid is a type
//! with a checked constructor, so an unchecked one cannot be built): [`Step`](crate::Step),
//! [`Tolerance`](crate::Tolerance), [`Scale`](crate::Scale), [`Alpha`](crate::Alpha) and
//! [`Tension`](crate::Tension).

/// For a checked number `$ty($raw)` with a constructor `new($raw) -> Result<Self>`: `TryFrom`
/// (through `new`, which is how serde's `try_from` checks a number read from JSON), the plain
/// number back (`From<$ty> for $raw`, serde's `into`) and its `Default`.
macro_rules! checked_number {
    ($ty:ident($raw:ty), default $default:expr) => {
        impl TryFrom<$raw> for $ty {
            type Error = $crate::Error;
            fn try_from(value: $raw) -> $crate::Result<Self> {
                Self::new(value)
            }
        }

        impl From<$ty> for $raw {
            fn from(value: $ty) -> Self {
                value.0
            }
        }

        impl Default for $ty {
            fn default() -> Self {
                $default
            }
        }
    };
}

pub(crate) use checked_number;
