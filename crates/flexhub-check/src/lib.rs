//! # flexhub-check
//!
//! The one place where a flexhub crate checks a real-valued parameter
//! supplied by its user, and the one shape of the error it returns (and,
//! [`word`], the one way a setting spelled as a word is read, and
//! [`toml_location`], where in a TOML text an input error sits).
//! Every check returns the value itself, so a constructor reads as a list
//! of the rules its inputs obey:
//!
//! ```
//! use flexhub_check::{non_negative, positive, ParamError, Reason};
//!
//! let length = positive("length", 2.0)?;
//! let tip_mass = non_negative("tip_mass", 0.0)?;
//! assert_eq!((length, tip_mass), (2.0, 0.0));
//!
//! let err = positive("ei", -1.0).unwrap_err();
//! assert_eq!(err, ParamError { name: "ei", value: -1.0, reason: Reason::Negative });
//! assert_eq!(err.to_string(), "invalid parameter `ei` = -1: must not be negative");
//! # Ok::<(), ParamError>(())
//! ```
//!
//! Each crate's error enum wraps [`ParamError`] in its own
//! `InvalidParameter` variant (`#[error(transparent)]`, `#[from]`), so the
//! message is the same whichever crate refused, and `?` converts.
#![deny(missing_docs)]

use thiserror::Error;

pub mod toml_location;

/// A real-valued parameter was rejected.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[error("invalid parameter `{name}` = {value}: {reason}")]
pub struct ParamError {
    /// Parameter name as the user spells it (`length`, `eta`, `dt`, ...).
    pub name: &'static str,
    /// The rejected value (counts converted to `f64`).
    pub value: f64,
    /// Which rule it broke.
    pub reason: Reason,
}

/// The rule a rejected parameter broke; its `Display` completes the
/// sentence "invalid parameter `x` = v: ...".
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[non_exhaustive]
pub enum Reason {
    /// NaN.
    #[error("must be a number")]
    NotANumber,
    /// Plus or minus infinity.
    #[error("must be finite")]
    NotFinite,
    /// Below zero where zero is the least allowed value.
    #[error("must not be negative")]
    Negative,
    /// Zero where only positive values are allowed.
    #[error("must be positive")]
    NotPositive,
    /// Outside a closed interval.
    #[error("must lie in [{min}, {max}]")]
    OutOfRange {
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A rule particular to one crate, stated in words
    /// (`"must cover at least 10 steps"`).
    #[error("{0}")]
    Rule(&'static str),
}

impl ParamError {
    /// An error for a rule particular to the caller, stated in words
    /// (it completes "invalid parameter `name` = value: ...").
    #[must_use]
    pub fn rule(name: &'static str, value: f64, rule: &'static str) -> Self {
        Self { name, value, reason: Reason::Rule(rule) }
    }
}

/// `value` must be finite (any sign).
///
/// # Errors
/// [`Reason::NotANumber`] for NaN, [`Reason::NotFinite`] for an infinity.
pub fn finite(name: &'static str, value: f64) -> Result<f64, ParamError> {
    let reason = if value.is_nan() {
        Reason::NotANumber
    } else if value.is_infinite() {
        Reason::NotFinite
    } else {
        return Ok(value);
    };
    Err(ParamError { name, value, reason })
}

/// `value` must be finite and not below zero.
///
/// # Errors
/// As [`finite`], and [`Reason::Negative`] below zero (`-0.0` passes).
pub fn non_negative(name: &'static str, value: f64) -> Result<f64, ParamError> {
    if finite(name, value)? < 0.0 {
        return Err(ParamError { name, value, reason: Reason::Negative });
    }
    Ok(value)
}

/// `value` must be finite and above zero.
///
/// # Errors
/// As [`non_negative`], and [`Reason::NotPositive`] for zero.
pub fn positive(name: &'static str, value: f64) -> Result<f64, ParamError> {
    if non_negative(name, value)? == 0.0 {
        return Err(ParamError { name, value, reason: Reason::NotPositive });
    }
    Ok(value)
}

/// `value` must be finite and in the closed interval `[min, max]`.
///
/// # Errors
/// As [`finite`], and [`Reason::OutOfRange`] outside the interval.
pub fn in_range(name: &'static str, value: f64, min: f64, max: f64) -> Result<f64, ParamError> {
    if !(min..=max).contains(&finite(name, value)?) {
        return Err(ParamError { name, value, reason: Reason::OutOfRange { min, max } });
    }
    Ok(value)
}

/// Every component of `values` must be finite; the first that is not is
/// reported under `name`.
///
/// # Errors
/// As [`finite`].
pub fn all_finite<'a>(
    name: &'static str,
    values: impl IntoIterator<Item = &'a f64>,
) -> Result<(), ParamError> {
    values.into_iter().try_for_each(|&v| finite(name, v).map(|_| ()))
}

/// Which of this crate's checks a value must pass, for [`check_all`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// [`finite`].
    Finite,
    /// [`non_negative`].
    NonNegative,
    /// [`positive`].
    Positive,
}

impl Rule {
    /// Applies the rule to `value`, returning it when it passes.
    ///
    /// # Errors
    /// As the function the rule names.
    pub fn check(self, name: &'static str, value: f64) -> Result<f64, ParamError> {
        match self {
            Self::Finite => finite(name, value),
            Self::NonNegative => non_negative(name, value),
            Self::Positive => positive(name, value),
        }
    }
}

/// Checks each `(name, value, rule)` in order and returns the first
/// failure, so that a `validate` method reads as the table of its rules:
///
/// ```
/// use flexhub_check::{check_all, Reason, Rule};
///
/// let (dt, t_end) = (1e-3, -1.0);
/// let err = check_all(&[("dt", dt, Rule::Positive), ("t_end", t_end, Rule::NonNegative)])
///     .unwrap_err();
/// assert_eq!((err.name, err.reason), ("t_end", Reason::Negative));
/// ```
///
/// # Errors
/// The [`ParamError`] of the first value that breaks its rule.
pub fn check_all(checks: &[(&'static str, f64, Rule)]) -> Result<(), ParamError> {
    checks.iter().try_for_each(|&(name, value, rule)| rule.check(name, value).map(|_| ()))
}

/// Reads one word of a closed vocabulary, the one `FromStr` idiom of the
/// flexhub crates' word-valued settings (a model, a plane, a quantity):
/// the value of the first entry whose spellings include `text`, else the
/// message `unknown {what} `{text}` (expected ...)` listing each entry's
/// first spelling.
///
/// ```
/// let words: &[(&[&str], u8)] = &[(&["one", "1"], 1), (&["two"], 2), (&["three"], 3)];
/// assert_eq!(flexhub_check::word("number", "1", words), Ok(1));
/// assert_eq!(
///     flexhub_check::word("number", "four", words).unwrap_err(),
///     "unknown number `four` (expected `one`, `two` or `three`)"
/// );
/// ```
///
/// # Errors
/// The message above when no entry spells `text`.
pub fn word<T: Copy>(what: &str, text: &str, words: &[(&[&str], T)]) -> Result<T, String> {
    if let Some(&(_, value)) = words.iter().find(|(spellings, _)| spellings.contains(&text)) {
        return Ok(value);
    }
    let names: Vec<String> = words.iter().filter_map(|(s, _)| s.first()).map(|s| format!("`{s}`")).collect();
    let expected = match names.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    };
    Err(format!("unknown {what} `{text}` (expected {expected})"))
}

/// Writes `impl FromStr` for a word-valued setting through [`word`]: the
/// type, the name its error gives it, then each value after its spellings
/// (the first is the one the error lists).
///
/// ```
/// #[derive(Debug, Clone, Copy, PartialEq)]
/// pub enum Size {
///     Small,
///     Large,
/// }
///
/// flexhub_check::from_words! { Size, "size": ["small", "s"] => Size::Small, ["large"] => Size::Large }
///
/// assert_eq!("s".parse::<Size>(), Ok(Size::Small));
/// assert_eq!("huge".parse::<Size>().unwrap_err(), "unknown size `huge` (expected `small` or `large`)");
/// ```
#[macro_export]
macro_rules! from_words {
    ($ty:ty, $what:literal: $([$($spelling:literal),+] => $value:expr),+ $(,)?) => {
        impl ::std::str::FromStr for $ty {
            type Err = ::std::string::String;
            fn from_str(text: &str) -> ::std::result::Result<Self, Self::Err> {
                let words: &[(&[&str], $ty)] = &[$((&[$($spelling),+], $value)),+];
                $crate::word($what, text, words)
            }
        }
    };
}

/// Writes a builder's one-field setters, the builder idiom written once
/// for every flexhub builder: each setter takes its argument by value,
/// stores it in the field it names (a path such as `params.tip_mass`
/// reaches into a nested field) and returns the builder. Attributes and
/// docs before a line go onto its setter.
///
/// ```
/// #[derive(Debug, Default)]
/// pub struct Settings {
///     size: usize,
///     scale: f64,
/// }
///
/// impl Settings {
///     flexhub_check::setters! {
///         /// Sets the size.
///         #[must_use]
///         size: usize => size;
///         /// Sets the scale.
///         #[must_use]
///         with_scale: f64 => scale;
///     }
/// }
///
/// let s = Settings::default().size(3).with_scale(0.5);
/// assert_eq!((s.size, s.scale), (3, 0.5));
/// ```
#[macro_export]
macro_rules! setters {
    ($($(#[$attr:meta])* $name:ident: $ty:ty => $($field:ident).+;)*) => {
        $(
            $(#[$attr])*
            pub fn $name(mut self, value: $ty) -> Self {
                self.$($field).+ = value;
                self
            }
        )*
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_rule_names_its_reason() {
        assert_eq!(finite("x", f64::NAN).unwrap_err().reason, Reason::NotANumber);
        assert_eq!(finite("x", f64::NEG_INFINITY).unwrap_err().reason, Reason::NotFinite);
        assert_eq!(non_negative("x", -1e-300).unwrap_err().reason, Reason::Negative);
        assert_eq!(non_negative("x", -0.0), Ok(-0.0));
        assert_eq!(positive("x", 0.0).unwrap_err().reason, Reason::NotPositive);
        assert_eq!(positive("x", f64::INFINITY).unwrap_err().reason, Reason::NotFinite);
        assert_eq!(positive("x", f64::MIN_POSITIVE), Ok(f64::MIN_POSITIVE));
        assert_eq!(
            in_range("x", 2.0, 0.0, 1.0).unwrap_err().reason,
            Reason::OutOfRange { min: 0.0, max: 1.0 }
        );
        assert_eq!(in_range("x", 1.0, 0.0, 1.0), Ok(1.0));
        assert_eq!(all_finite("v", &[1.0, f64::NAN]).unwrap_err().reason, Reason::NotANumber);
    }

    #[test]
    fn messages_complete_one_sentence() {
        let e = ParamError::rule("t_end", 0.5, "must cover at least 10 steps");
        assert_eq!(e.to_string(), "invalid parameter `t_end` = 0.5: must cover at least 10 steps");
        let e = in_range("tol", 2.0, 0.0, 1.0).unwrap_err();
        assert_eq!(e.to_string(), "invalid parameter `tol` = 2: must lie in [0, 1]");
    }
}
