//! What every checked number of the core has in common (a value that can be invalid is a type
//! with a checked constructor, so an unchecked one cannot be built): [`Step`](crate::Step),
//! [`Tolerance`](crate::Tolerance), [`Scale`](crate::Scale), [`Alpha`](crate::Alpha),
//! [`Tension`](crate::Tension), [`Bias`](crate::Bias) and [`KbContinuity`](crate::KbContinuity).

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

/// A checked number from −1 to 1, 0 by default, refused with `Error::$bad` otherwise: the
/// tension, bias and continuity of the cardinal and Kochanek–Bartels splines. `$doc` is the
/// type's documentation, `$min`, `$max` and `$default` what its ends and its default mean; the
/// type gets `MIN`, `MAX`, `DEFAULT`, `new`, `get` and what [`checked_number!`] gives.
macro_rules! signed_unit {
    ($(#[doc = $doc:expr])* $ty:ident, $bad:ident, $name:literal, $min:literal, $max:literal, $default:literal) => {
        $(#[doc = $doc])*
        ///
        #[doc = concat!("In JSON it is a plain number; deserializing checks it like [`", stringify!($ty), "::new`].")]
        #[derive(Debug, Clone, Copy, PartialEq, PartialOrd, serde::Serialize, serde::Deserialize)]
        #[serde(try_from = "f64", into = "f64")]
        pub struct $ty(f64);

        impl $ty {
            #[doc = $min]
            pub const MIN: f64 = -1.0;
            #[doc = $max]
            pub const MAX: f64 = 1.0;
            #[doc = $default]
            pub const DEFAULT: Self = Self(0.0);

            #[doc = concat!("The ", $name, " `value`.")]
            ///
            /// # Errors
            #[doc = concat!("[`Error::", stringify!($bad), "`](crate::Error::", stringify!($bad), ") unless `value` is a number from −1 to 1.")]
            pub fn new(value: f64) -> $crate::Result<Self> {
                if (Self::MIN..=Self::MAX).contains(&value) {
                    // -0 is 0.
                    Ok(Self(value + 0.0))
                } else {
                    Err($crate::Error::$bad($crate::Quoted::new(&value.to_string())))
                }
            }

            #[doc = concat!("The ", $name, " as a number.")]
            pub const fn get(self) -> f64 {
                self.0
            }
        }

        $crate::checked::checked_number!($ty(f64), default $ty::DEFAULT);
    };
}

pub(crate) use checked_number;
pub(crate) use signed_unit;
