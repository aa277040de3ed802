//! The validation context shared by the loader ([`super::load`]) and the geometric
//! and size checks ([`super::checks`]): the file and the key locator, and the
//! primitive rules (finite, positive, 3-vectors, required keys) that build a
//! [`SceneError`] naming the file, the key and the line. It depends on neither of
//! its users, so the modules form no cycle: `load` → `checks` → `checker` →
//! `locate`.

use std::path::PathBuf;

use super::locate::Locator;
use super::raw::ScalarOrVector;
use super::{SceneError, Vec3};

/// Validation context: builds the errors with file, key and line.
pub(crate) struct Checker<'a> {
    pub(crate) file: PathBuf,
    pub(crate) locator: Locator<'a>,
}

/// A result whose error names file, key and line.
pub(crate) type R<T> = Result<T, SceneError>;

impl Checker<'_> {
    pub(crate) fn invalid(&self, key: &str, message: impl Into<String>) -> SceneError {
        SceneError::Invalid {
            file: self.file.clone(),
            line: self.locator.line(key),
            key: key.to_string(),
            message: message.into(),
        }
    }

    pub(crate) fn finite(&self, key: &str, x: f64) -> R<f64> {
        if x.is_finite() {
            Ok(x)
        } else {
            Err(self.invalid(key, format!("must be a finite number, got {x}")))
        }
    }

    pub(crate) fn positive(&self, key: &str, x: f64) -> R<f64> {
        self.finite(key, x)?;
        if x > 0.0 {
            Ok(x)
        } else {
            Err(self.invalid(key, format!("must be positive, got {x}")))
        }
    }

    pub(crate) fn non_negative(&self, key: &str, x: f64) -> R<f64> {
        self.finite(key, x)?;
        if x >= 0.0 {
            Ok(x)
        } else {
            Err(self.invalid(key, format!("must be >= 0, got {x}")))
        }
    }

    pub(crate) fn vec3(&self, key: &str, v: &[f64]) -> R<Vec3> {
        if v.len() != 3 {
            return Err(self.invalid(key, format!("must have exactly 3 numbers, got {}", v.len())));
        }
        for (i, x) in v.iter().enumerate() {
            if !x.is_finite() {
                return Err(self.invalid(
                    key,
                    format!("component {i} must be a finite number, got {x}"),
                ));
            }
        }
        Ok([v[0], v[1], v[2]])
    }

    pub(crate) fn positive_vec3(&self, key: &str, v: &[f64]) -> R<Vec3> {
        let v = self.vec3(key, v)?;
        if let Some(i) = v.iter().position(|x| *x <= 0.0) {
            return Err(self.invalid(key, format!("component {i} must be positive, got {}", v[i])));
        }
        Ok(v)
    }

    pub(crate) fn required<T>(&self, key: &str, v: Option<T>) -> R<T> {
        v.ok_or_else(|| self.invalid(key, "is required"))
    }

    pub(crate) fn scalar_or_vector(
        &self,
        key: &str,
        v: Option<ScalarOrVector>,
        default: f64,
    ) -> R<Vec3> {
        match v {
            None => Ok([default; 3]),
            Some(ScalarOrVector::Scalar(x)) => Ok([self.positive(key, x)?; 3]),
            Some(ScalarOrVector::Vector(v)) => self.positive_vec3(key, &v),
        }
    }
}
