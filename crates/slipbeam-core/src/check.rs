//! The collector of field problems ([`Checker`]: every issue with its path and the range checks
//! shared by all fields), the number format of messages ([`short`]) and the position tolerance
//! ([`tol`]). A base module like `error.rs`: every floor that checks its input fields while it
//! converts them (the model builders, the laws' specs) uses it, and it uses nothing but
//! [`crate::error::Issue`].

use crate::error::Issue;

/// Longest length of a span, of the whole beam, of a section dimension or lever arm h [mm]
/// (10 km). Beyond it positions merge (they are matched to 1e-9 of the beam length, so supports
/// 5 m apart are one point on a 1e20 mm beam) and the rigid-body check loses its lever arms h/L.
pub const MAX_LENGTH: f64 = 1e7;

/// Collects issues with their paths, and notes: how a valid input was read where a reader could
/// expect otherwise (they go to the model's notes).
#[derive(Default)]
pub(crate) struct Checker {
    pub issues: Vec<Issue>,
    pub notes: Vec<String>,
}

impl Checker {
    pub(crate) fn push(&mut self, path: impl Into<String>, message: impl Into<String>) {
        self.issues.push(Issue::new(path, message));
    }

    /// A note on the field at `path`: "`path`: `message`".
    pub(crate) fn note(&mut self, path: &str, message: impl std::fmt::Display) {
        self.notes.push(format!("{path}: {message}"));
    }

    pub(crate) fn positive(&mut self, path: &str, v: f64, unit: &str) {
        if !(v.is_finite() && v > 0.0) {
            self.push(path, format!("must be a finite number > 0 {unit}, got {}", short(v)));
        }
    }

    pub(crate) fn non_negative(&mut self, path: &str, v: f64, unit: &str) {
        if !(v.is_finite() && v >= 0.0) {
            self.push(path, format!("must be a finite number ≥ 0 {unit}, got {}", short(v)));
        }
    }

    /// A length [mm] that must lie in [min, [`MAX_LENGTH`]]; only finite values are checked here
    /// (non-finite and non-positive ones are reported by [`Checker::positive`] and
    /// [`Checker::non_negative`]), so a value gets one message.
    pub(crate) fn length(&mut self, path: &str, v: f64, min: f64) {
        if v.is_finite() && v > 0.0 && !(min..=MAX_LENGTH).contains(&v) {
            self.push(
                path,
                format!(
                    "must be a length between {min} and {MAX_LENGTH:e} mm (10 km; lengths are in mm), got {}",
                    short(v)
                ),
            );
        }
    }

    /// A coordinate [mm] within ±[`MAX_LENGTH`] (finite values; others are reported by
    /// [`Checker::finite`]).
    pub(crate) fn coordinate(&mut self, path: &str, v: f64) {
        if v.is_finite() && v.abs() > MAX_LENGTH {
            self.push(
                path,
                format!(
                    "must lie within ±{MAX_LENGTH:e} mm (10 km; lengths are in mm), got {}",
                    short(v)
                ),
            );
        }
    }

    pub(crate) fn finite(&mut self, path: &str, v: f64) {
        if !v.is_finite() {
            self.push(path, format!("must be a finite number, got {}", short(v)));
        }
    }

    pub(crate) fn count(&mut self, path: &str, n: usize, min: usize, max: usize) {
        if n < min || n > max {
            self.push(path, format!("must be between {min} and {max}, got {n}"));
        }
    }

    /// A post-yield slope: 0 ≤ v < e.
    pub(crate) fn slope_below(&mut self, path: &str, v: f64, e: f64) {
        if !(v.is_finite() && v >= 0.0 && v < e) {
            self.push(
                path,
                format!("must satisfy 0 ≤ slope < the elastic modulus {e}, got {v}"),
            );
        }
    }

    /// Backbone points [x, y]: increasing x > 0, first y > 0, y ≥ 0, every slope a stiffness the
    /// program can use (below 1e12); whether they are valid. Any such curve is a valid law (the
    /// backbone law takes its steepest slope as its stiffness).
    pub(crate) fn backbone(&mut self, path: &str, pts: &[[f64; 2]]) -> bool {
        if pts.is_empty() {
            self.push(path, "must list at least one point [strain, stress]");
            return false;
        }
        if !(pts[0][0] > 0.0 && pts[0][1] > 0.0 && pts[0][0].is_finite()) {
            self.push(
                format!("{path}[0]"),
                format!("the first point must have x > 0 and y > 0, got {:?}", pts[0]),
            );
            return false;
        }
        let usable = |k: f64| k.is_finite() && k.abs() < 1e12;
        let k0 = pts[0][1] / pts[0][0];
        if !(usable(k0) && k0 > 0.0) {
            self.push(
                format!("{path}[0]"),
                format!(
                    "the initial slope y/x = {k0:e} is not a stiffness the program can use (above 0, below 1e12), got {:?}",
                    pts[0]
                ),
            );
            return false;
        }
        let before = self.issues.len();
        for i in 1..pts.len() {
            let (a, b) = (pts[i - 1], pts[i]);
            if b[0] <= a[0] || !b[0].is_finite() {
                self.push(
                    format!("{path}[{i}]"),
                    format!("x must increase (finite): {} after {}", b[0], a[0]),
                );
                return false;
            }
            if !(b[1] >= 0.0 && b[1].is_finite()) {
                self.push(format!("{path}[{i}]"), format!("y must be ≥ 0, got {}", b[1]));
                continue;
            }
            let slope = (b[1] - a[1]) / (b[0] - a[0]);
            if !usable(slope) {
                self.push(
                    format!("{path}[{i}]"),
                    format!("the slope {slope:.3e} from the point before is not a stiffness the program can use (below 1e12 in magnitude)"),
                );
            }
        }
        if self.issues.len() > before {
            return false;
        }
        true
    }

    pub(crate) fn on_beam(&mut self, path: &str, x: f64, length: f64) {
        if length.is_nan() {
            return;
        }
        if !x.is_finite() || x < -tol(length) || x > length + tol(length) {
            self.push(
                path,
                format!("must lie on the beam (0 ≤ x ≤ {} mm), got {}", short(length), short(x)),
            );
        }
    }
}

/// `v` to 4 significant digits, for messages and notes (`40.39`, `0.3145`).
pub(crate) fn significant(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let scale = 10f64.powi(3 - v.abs().log10().floor() as i32);
    format!("{}", (v * scale).round() / scale)
}

/// A number for a message: as given within 1e-3 ≤ |v| < 1e7, else in exponent form (1e308 would
/// print 309 digits, 5e-324 330); NaN and infinities as Rust prints them.
pub(crate) fn short(v: f64) -> String {
    if v == 0.0 || (1e-3..1e7).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Positions closer than this are the same point [mm].
pub fn tol(length: f64) -> f64 {
    1e-9 * length.abs().max(1.0)
}
