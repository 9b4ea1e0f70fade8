//! Field checks for scenario values: each failure names the field path and the value.

use crate::scenario::ScenarioError;

/// Collects the first failing field of a scenario file.
pub struct Checker<'a> {
    pub file: &'a str,
}

impl Checker<'_> {
    fn fail(&self, field: &str, value: f64, reason: &str) -> ScenarioError {
        ScenarioError::Invalid {
            file: self.file.to_string(),
            field: field.to_string(),
            value: crate::number::shown(value),
            reason: reason.to_string(),
        }
    }

    pub fn finite(&self, field: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be a finite number"))
        }
    }

    pub fn positive(&self, field: &str, v: f64) -> Result<f64, ScenarioError> {
        self.finite(field, v)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be > 0"))
        }
    }

    pub fn non_negative(&self, field: &str, v: f64) -> Result<f64, ScenarioError> {
        self.finite(field, v)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.fail(field, v, "must be >= 0"))
        }
    }

    /// `v` in `(0, hi]`.
    pub fn positive_at_most(&self, field: &str, v: f64, hi: f64) -> Result<f64, ScenarioError> {
        self.finite(field, v)?;
        if v > 0.0 && v <= hi {
            Ok(v)
        } else {
            Err(self.fail(
                field,
                v,
                &format!("must be in (0, {}]", crate::number::shown(hi)),
            ))
        }
    }

    pub fn in_range(&self, field: &str, v: f64, lo: f64, hi: f64) -> Result<f64, ScenarioError> {
        self.finite(field, v)?;
        if (lo..=hi).contains(&v) {
            Ok(v)
        } else {
            Err(self.fail(field, v, &format!("must be in [{lo}, {hi}]")))
        }
    }

    pub fn custom(
        &self,
        field: &str,
        value: impl std::fmt::Display,
        reason: &str,
    ) -> ScenarioError {
        ScenarioError::Invalid {
            file: self.file.to_string(),
            field: field.to_string(),
            value: value.to_string(),
            reason: reason.to_string(),
        }
    }
}
