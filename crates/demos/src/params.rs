//! Typed demo parameters: the constants of a listing that a reader may tweak, declared once
//! as a plain struct with [`params!`](crate::params!) and bound to its fields, so a misspelt
//! parameter does not compile.
//!
//! ```
//! kinetica_demos::params! {
//!     /// Bouncing's constants.
//!     pub struct BounceParams {
//!         /// Velocity factor on a wall hit.
//!         pub bounce: f64 = -1.0 => live("Bounce", -1.0, 0.0, 0.05);
//!         /// Number of balls; a new count rebuilds the demo.
//!         pub count: usize = 1 => restart("Balls", 1.0, 50.0, 1.0);
//!         /// A flag a variant sets; no slider.
//!         pub trail: bool = false;
//!     }
//! }
//! use kinetica_demos::Params;
//! let mut p = BounceParams::BOOK;
//! assert_eq!(BounceParams::LIST.len(), 2);
//! (BounceParams::count().set)(&mut p, 7.0);
//! assert_eq!(p.count, 7);
//! assert_eq!((BounceParams::bounce().get)(&p), -1.0);
//! assert!(BounceParams::count().spec.check(2.5).is_err(), "a count is whole");
//! ```

use crate::registry::DemoError;

/// A field type a parameter can drive: numbers, counts and flags, read and written as `f64`.
pub trait ParamValue: Copy {
    /// Whether only whole values are allowed (counts, flags).
    const WHOLE: bool;
    /// The value as a slider number.
    fn to_param(self) -> f64;
    /// The field value for a slider number already checked against its [`ParamSpec`].
    fn from_param(v: f64) -> Self;
}

impl ParamValue for f64 {
    const WHOLE: bool = false;
    fn to_param(self) -> f64 {
        self
    }
    fn from_param(v: f64) -> Self {
        v
    }
}

macro_rules! whole_value {
    ($($t:ty),*) => {$(
        impl ParamValue for $t {
            const WHOLE: bool = true;
            fn to_param(self) -> f64 {
                self as f64
            }
            fn from_param(v: f64) -> Self {
                // Checked values are whole and in range; `as` saturates anything else.
                v.round() as $t
            }
        }
    )*};
}
whole_value!(usize, u32, i32);

impl ParamValue for bool {
    const WHOLE: bool = true;
    fn to_param(self) -> f64 {
        f64::from(u8::from(self))
    }
    fn from_param(v: f64) -> Self {
        v >= 0.5
    }
}

/// What the sandbox and the CLI know of one parameter: its name, slider and validation.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct ParamSpec {
    /// The field's name, used by the CLI's `--set NAME=VALUE`.
    pub name: &'static str,
    /// Human label for the slider.
    pub label: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Slider step (1 for counts).
    pub step: f64,
    /// Whether changing it restarts the demo (counts, start positions) instead of applying
    /// live.
    pub restarts: bool,
    /// Whether only whole numbers are allowed (the field is a count or a flag).
    pub whole: bool,
}

impl ParamSpec {
    /// A parameter applied to the running demo from the next frame.
    pub const fn live(
        name: &'static str,
        label: &'static str,
        min: f64,
        max: f64,
        step: f64,
    ) -> Self {
        ParamSpec { name, label, min, max, step, restarts: false, whole: false }
    }

    /// A parameter that takes effect by rebuilding the demo with the same seed.
    pub const fn restart(
        name: &'static str,
        label: &'static str,
        min: f64,
        max: f64,
        step: f64,
    ) -> Self {
        ParamSpec { restarts: true, ..Self::live(name, label, min, max, step) }
    }

    /// The same spec, whole numbers only when `whole`.
    #[must_use]
    pub const fn whole(mut self, whole: bool) -> Self {
        self.whole = whole;
        self
    }

    /// Checks `value` against this spec.
    ///
    /// # Errors
    /// [`DemoError::NotFinite`], [`DemoError::OutOfRange`] or [`DemoError::NotWhole`].
    pub fn check(&self, value: f64) -> Result<(), DemoError> {
        if !value.is_finite() {
            return Err(DemoError::NotFinite { name: self.name, value });
        }
        if value < self.min || value > self.max {
            return Err(DemoError::OutOfRange {
                name: self.name,
                value,
                min: self.min,
                max: self.max,
            });
        }
        if self.whole && value.fract() != 0.0 {
            return Err(DemoError::NotWhole { name: self.name, value });
        }
        Ok(())
    }
}

/// One parameter bound to a field of the parameter struct `P`.
pub struct Param<P> {
    /// Its name, slider and validation.
    pub spec: ParamSpec,
    /// Reads the field.
    pub get: fn(&P) -> f64,
    /// Writes the field (the value already checked).
    pub set: fn(&mut P, f64),
}

impl<P> Clone for Param<P> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<P> Copy for Param<P> {}

impl<P> std::fmt::Debug for Param<P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Param").field("spec", &self.spec).finish_non_exhaustive()
    }
}

/// A demo's parameter struct, as [`params!`](crate::params!) declares it: the book's values
/// and a binding per tweakable field. `()` is the struct of a demo without parameters.
pub trait Params: Copy + std::fmt::Debug + Send + Sync + 'static {
    /// The book's values.
    const BOOK: Self;
    /// The tweakable fields, in slider order.
    const LIST: &'static [Param<Self>];

    /// The index in [`LIST`](Self::LIST) of the parameter called `name`.
    fn index(name: &str) -> Option<usize> {
        Self::LIST.iter().position(|p| p.spec.name == name)
    }
}

impl Params for () {
    const BOOK: Self = ();
    const LIST: &'static [Param<Self>] = &[];
}

/// Declares a demo's parameter struct: each field with the book's value and, after `=>`, how
/// a reader tweaks it, `live(label, min, max, step)` or `restart(label, min, max, step)`. A
/// field without `=>` is a plain constant that variants may set. Generates the struct, its
/// `BOOK` constant and `Default`, one binding function per tweakable field (named like the
/// field, returning its [`Param`]) and the [`Params`] impl. See the [module docs](self).
#[macro_export]
macro_rules! params {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident {
            $(
                $(#[$fmeta:meta])*
                $fvis:vis $field:ident : $ty:ty = $value:expr
                $( => $kind:ident ($label:expr, $min:expr, $max:expr, $step:expr) )? ;
            )*
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq)]
        $vis struct $name {
            $( $(#[$fmeta])* $fvis $field: $ty, )*
        }

        impl $name {
            /// The book's values.
            pub const BOOK: Self = Self { $( $field: $value, )* };
            $($(
                #[doc = concat!("The binding of the `", stringify!($field), "` parameter.")]
                #[allow(dead_code)]
                pub const fn $field() -> $crate::Param<Self> {
                    $crate::Param {
                        spec: $crate::ParamSpec::$kind(stringify!($field), $label, $min, $max, $step)
                            .whole(<$ty as $crate::ParamValue>::WHOLE),
                        get: |p: &Self| $crate::ParamValue::to_param(p.$field),
                        set: |p: &mut Self, v: f64| p.$field = $crate::ParamValue::from_param(v),
                    }
                }
            )?)*
        }

        impl Default for $name {
            fn default() -> Self {
                Self::BOOK
            }
        }

        impl $crate::Params for $name {
            const BOOK: Self = Self::BOOK;
            const LIST: &'static [$crate::Param<Self>] =
                &[ $( $( $crate::__param_binding!($kind, Self::$field()), )? )* ];
        }
    };
}

/// Expands to the binding; `$kind` only selects which fields have one.
#[doc(hidden)]
#[macro_export]
macro_rules! __param_binding {
    ($kind:ident, $binding:expr) => {
        $binding
    };
}
