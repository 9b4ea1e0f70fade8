//! The one field checker every validator uses (scenarios and rover descriptions, programs, device
//! scripts and couplings, tool parameters, render frames): a path builder over the fields being
//! checked (`c.at("tool").at("RotaryFriction")`, `c.at("waypoints").index(2)`) and the common checks.
//! Every failure is a [`FieldError`] naming where the values came from (a file, or the flags that set
//! them), the field's full path, the value and what it must be. The path is written out only when a
//! check fails, so checking good values does not allocate.
//!
//! ```
//! use coresim_core::check::Checker;
//! let c = Checker::new("bad.ron");
//! let tool = c.at("tool");
//! let e = tool.at("drill").positive("bit_mass_kg", -0.5).unwrap_err();
//! assert_eq!(e.to_string(), "bad.ron: field `tool.drill.bit_mass_kg` = -0.5: must be > 0");
//! ```

use std::fmt::{Debug, Display};

use crate::number::shown;

/// A bad field: where it came from, its full path, its value and what it must be.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{file}: field `{field}` = {value}: {reason}")]
pub struct FieldError {
    /// Where the values came from: a file, or what else gave them (`--rpm -3`, `frame`).
    pub file: String,
    /// The full path, e.g. `tool.RotaryFriction.drill.bit_mass_kg`, `waypoints[1].t_s`.
    pub field: String,
    pub value: String,
    pub reason: String,
}

#[derive(Clone, Copy)]
enum Step<'a> {
    Field(&'a str),
    Index(usize),
}

/// Checks fields at a path inside `file`. [`Checker::at`] and [`Checker::index`] go one level down;
/// the `field` every check takes is relative to this checker's path (`""` for the path itself) and may
/// hold several levels (`"impact.frequency_hz"`, `"joints[2].x"`).
#[derive(Clone, Copy)]
pub struct Checker<'a> {
    file: &'a str,
    up: Option<(&'a Checker<'a>, Step<'a>)>,
}

impl<'a> Checker<'a> {
    /// At the top of `file`.
    pub fn new(file: &'a str) -> Self {
        Self { file, up: None }
    }

    /// The file (or origin) errors name.
    pub fn file(&self) -> &'a str {
        self.file
    }

    /// The checker of field `name` below this one.
    pub fn at<'b>(&'b self, name: &'b str) -> Checker<'b> {
        Checker {
            file: self.file,
            up: Some((self, Step::Field(name))),
        }
    }

    /// The checker of item `i` of the list at this path.
    pub fn index(&self, i: usize) -> Checker<'_> {
        Checker {
            file: self.file,
            up: Some((self, Step::Index(i))),
        }
    }

    /// This checker's path, e.g. `tool.RotaryFriction` (empty at the top).
    pub fn path(&self) -> String {
        match self.up {
            None => String::new(),
            Some((parent, Step::Field(name))) => join(parent.path(), name),
            Some((parent, Step::Index(i))) => join(parent.path(), &format!("[{i}]")),
        }
    }

    /// The error at `field` (relative to this path), for a check of the caller's own.
    pub fn custom<E: From<FieldError>>(&self, field: &str, value: impl Display, reason: &str) -> E {
        E::from(FieldError {
            file: self.file.to_string(),
            field: join(self.path(), field),
            value: value.to_string(),
            reason: reason.to_string(),
        })
    }

    /// `Ok` if `ok`, else the error at `field` with `value` as `{:?}` writes it.
    pub fn ensure(
        &self,
        ok: bool,
        field: &str,
        value: impl Debug,
        reason: &str,
    ) -> Result<(), FieldError> {
        if ok {
            Ok(())
        } else {
            Err(self.custom(field, format!("{value:?}"), reason))
        }
    }

    fn fail(&self, field: &str, v: f64, reason: &str) -> FieldError {
        self.custom(field, shown(v), reason)
    }

    pub fn finite(&self, field: &str, v: f64) -> Result<f64, FieldError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be a finite number"))
        }
    }

    pub fn positive(&self, field: &str, v: f64) -> Result<f64, FieldError> {
        self.finite(field, v)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be > 0"))
        }
    }

    pub fn non_negative(&self, field: &str, v: f64) -> Result<f64, FieldError> {
        self.finite(field, v)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be >= 0"))
        }
    }

    /// `v ≥ lo`, finite.
    pub fn at_least(&self, field: &str, v: f64, lo: f64) -> Result<f64, FieldError> {
        self.finite(field, v)?;
        if v >= lo {
            Ok(v)
        } else {
            Err(self.fail(field, v, &format!("must be at least {}", shown(lo))))
        }
    }

    /// `v` in `(0, hi]`.
    pub fn positive_at_most(&self, field: &str, v: f64, hi: f64) -> Result<f64, FieldError> {
        self.finite(field, v)?;
        if v > 0.0 && v <= hi {
            Ok(v)
        } else {
            Err(self.fail(field, v, &format!("must be in (0, {}]", shown(hi))))
        }
    }

    /// `v` in `[lo, hi]`.
    pub fn in_range(&self, field: &str, v: f64, lo: f64, hi: f64) -> Result<f64, FieldError> {
        self.finite(field, v)?;
        if (lo..=hi).contains(&v) {
            Ok(v)
        } else {
            Err(self.fail(field, v, &format!("must be in [{lo}, {hi}]")))
        }
    }
}

/// `path.field`, `path[i]`, or either alone when the other is empty.
fn join(mut path: String, field: &str) -> String {
    if !path.is_empty() && !field.is_empty() && !field.starts_with('[') {
        path.push('.');
    }
    path.push_str(field);
    path
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_join_fields_and_indices() {
        let c = Checker::new("f.ron");
        assert_eq!(c.path(), "");
        let w = c.at("waypoints");
        let e = w.index(1).finite("t_s", f64::NAN).unwrap_err();
        assert_eq!(e.field, "waypoints[1].t_s");
        assert_eq!(
            e.to_string(),
            "f.ron: field `waypoints[1].t_s` = NaN: must be a finite number"
        );
        let e: FieldError = w.custom("[0]", "x", "why");
        assert_eq!(e.field, "waypoints[0]");
        let e: FieldError = w.custom("", "[]", "needs one");
        assert_eq!(e.field, "waypoints");
    }

    #[test]
    fn each_check_names_its_bound() {
        let c = Checker::new("f");
        let reason = |r: Result<f64, FieldError>| r.unwrap_err().reason;
        assert_eq!(reason(c.positive("x", 0.0)), "must be > 0");
        assert_eq!(reason(c.non_negative("x", -1.0)), "must be >= 0");
        assert_eq!(reason(c.at_least("x", 1e-9, 1e-7)), "must be at least 1e-7");
        assert_eq!(
            reason(c.positive_at_most("x", 4e3, 3e3)),
            "must be in (0, 3000]"
        );
        assert_eq!(reason(c.in_range("x", 2.0, 0.0, 1.0)), "must be in [0, 1]");
        assert_eq!(c.in_range("x", 1.0, 0.0, 1.0), Ok(1.0));
        assert!(c.ensure(true, "x", 1.0, "r").is_ok());
        assert_eq!(c.ensure(false, "x", 1.0f32, "r").unwrap_err().value, "1.0");
    }
}
