//! Parameters -> `check()` -> checked parameters, in the manner of linfa: a parameter struct
//! implements [`Validate`], whose `check` turns it into a [`Checked`] value or into the
//! [`FieldErrors`] that say, field by field, what is out of range. Constructors that need valid
//! parameters take `Checked<T>`, so they cannot fail on them.

use std::fmt;
use std::ops::Deref;

/// A value outside its allowed range: `path` is the dotted field name (`wind.k_x`), `message`
/// what is wrong with it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldError {
    /// Dotted path of the field (`wind.k_x`, `moth.lambda_s`).
    pub path: String,
    /// What is wrong, with the value found.
    pub message: String,
}

impl FieldError {
    /// A field error for `path`.
    pub fn new(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            path: path.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "`{}`: {}", self.path, self.message)
    }
}

impl std::error::Error for FieldError {}

/// Every field error one check found, in the order found; displayed one per line.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct FieldErrors(Vec<FieldError>);

impl FieldErrors {
    /// No errors yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records an error for `path`.
    pub fn push(&mut self, path: impl Into<String>, message: impl Into<String>) {
        self.0.push(FieldError::new(path, message));
    }

    /// Records an error for `path` unless `ok`; the message is only built when needed.
    pub fn require(&mut self, ok: bool, path: &str, message: impl FnOnce() -> String) {
        if !ok {
            self.push(path, message());
        }
    }

    /// Records "must be `what`, got `value`" for `path` unless `ok`: the usual range error.
    pub fn need(&mut self, ok: bool, path: &str, what: &str, value: impl fmt::Display) {
        if !ok {
            self.push(path, format!("must be {what}, got {value}"));
        }
    }

    /// Records "must be at most `max` (`why`), got `value`" for `path` when a finite `value`
    /// exceeds `max`: the upper limits that keep the work an input asks for bounded. (A value
    /// that is not finite is the lower check's to report.)
    pub fn at_most(&mut self, path: &str, value: f64, max: f64, why: &str) {
        if value.is_finite() && value > max {
            self.push(path, format!("must be at most {max} ({why}), got {value}"));
        }
    }

    /// Validates `part` and records its errors under `prefix.` (a nested struct's fields).
    pub fn nested(&mut self, prefix: &str, part: &impl Validate) {
        let mut inner = FieldErrors::new();
        part.validate(&mut inner);
        self.0.extend(inner.prefixed(prefix).0);
    }

    /// Adds `other`'s errors after these.
    pub fn extend(&mut self, other: FieldErrors) {
        self.0.extend(other.0);
    }

    /// The same errors with `prefix.` before every path.
    pub fn prefixed(self, prefix: &str) -> Self {
        Self(
            self.0
                .into_iter()
                .map(|e| FieldError::new(format!("{prefix}.{}", e.path), e.message))
                .collect(),
        )
    }

    /// Whether no error was found.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// How many errors were found.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// The errors in the order found.
    pub fn iter(&self) -> std::slice::Iter<'_, FieldError> {
        self.0.iter()
    }

    /// `Ok(value)` when there are no errors, else the errors.
    pub fn into_result<T>(self, value: T) -> Result<T, FieldErrors> {
        if self.is_empty() {
            Ok(value)
        } else {
            Err(self)
        }
    }

    /// The errors as lines, each prefixed with `context: ` (say, the file or preset at fault).
    pub fn with_context(&self, context: &str) -> String {
        self.0
            .iter()
            .map(|e| format!("{context}: {e}"))
            .collect::<Vec<_>>()
            .join("\n")
    }
}

impl From<FieldError> for FieldErrors {
    fn from(e: FieldError) -> Self {
        Self(vec![e])
    }
}

impl From<Vec<FieldError>> for FieldErrors {
    fn from(v: Vec<FieldError>) -> Self {
        Self(v)
    }
}

impl IntoIterator for FieldErrors {
    type Item = FieldError;
    type IntoIter = std::vec::IntoIter<FieldError>;
    fn into_iter(self) -> Self::IntoIter {
        self.0.into_iter()
    }
}

impl<'a> IntoIterator for &'a FieldErrors {
    type Item = &'a FieldError;
    type IntoIter = std::slice::Iter<'a, FieldError>;
    fn into_iter(self) -> Self::IntoIter {
        self.0.iter()
    }
}

impl fmt::Display for FieldErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, e) in self.0.iter().enumerate() {
            if k > 0 {
                f.write_str("\n")?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for FieldErrors {}

/// A parameter struct whose fields have allowed ranges.
pub trait Validate: Sized {
    /// Records every range error, each path relative to `self` (`k_x`, not `wind.k_x`).
    fn validate(&self, errors: &mut FieldErrors);

    /// Every range error; empty when the value is usable.
    fn errors(&self) -> FieldErrors {
        let mut e = FieldErrors::new();
        self.validate(&mut e);
        e
    }

    /// The value as checked parameters, or every range error.
    fn check(self) -> Result<Checked<Self>, FieldErrors> {
        self.errors().into_result(Checked(self))
    }
}

/// A value that passed its [`Validate::check`]: read it through `Deref`, take it back with
/// [`Checked::into_inner`] (to change it and check it again).
#[derive(Debug, Clone, PartialEq)]
pub struct Checked<T>(T);

impl<T> Checked<T> {
    /// The value, no longer vouched for.
    pub fn into_inner(self) -> T {
        self.0
    }

    /// A part of a checked value: valid because the whole's check covers its parts.
    pub(crate) fn part<U: Clone>(&self, f: impl FnOnce(&T) -> &U) -> Checked<U> {
        Checked(f(&self.0).clone())
    }

    /// A value derived from a checked one by a transformation that keeps it valid.
    pub(crate) fn assume_valid(value: T) -> Self {
        Checked(value)
    }
}

impl<T> Deref for Checked<T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.0
    }
}

impl<T> AsRef<T> for Checked<T> {
    fn as_ref(&self) -> &T {
        &self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Debug, PartialEq)]
    struct Span {
        lo: f64,
        hi: f64,
    }

    impl Validate for Span {
        fn validate(&self, e: &mut FieldErrors) {
            e.require(self.lo.is_finite(), "lo", || {
                format!("not finite: {}", self.lo)
            });
            e.require(self.hi > self.lo, "hi", || {
                format!("must exceed lo ({})", self.lo)
            });
        }
    }

    struct Pair {
        a: Span,
        b: Span,
    }

    impl Validate for Pair {
        fn validate(&self, e: &mut FieldErrors) {
            e.nested("a", &self.a);
            e.nested("b", &self.b);
        }
    }

    #[test]
    fn nested_errors_name_their_fields() {
        let ok = Span { lo: 0.0, hi: 1.0 };
        assert_eq!(ok.clone().check().map(Checked::into_inner), Ok(ok.clone()));
        let bad = Pair {
            a: ok,
            b: Span {
                lo: f64::NAN,
                hi: 0.0,
            },
        };
        let e = bad.check().err().expect("refused");
        assert_eq!(e.len(), 2);
        assert_eq!(
            e.to_string(),
            "`b.lo`: not finite: NaN\n`b.hi`: must exceed lo (NaN)"
        );
        assert_eq!(
            e.with_context("p.ron"),
            "p.ron: `b.lo`: not finite: NaN\np.ron: `b.hi`: must exceed lo (NaN)"
        );
    }
}
