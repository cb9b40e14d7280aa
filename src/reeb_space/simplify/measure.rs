//! How important a sheet is, and when to stop (THEORY §9.4; docs/REEB_SPACE.md,
//! "Simplification").
//!
//! The range area of a sheet is exact: the sum of its faces' areas with
//! multiplicity, a rational ([`super::super::Sheet::area`]); the threshold is read
//! as an exact rational too (`0.01` is `1/100`), so that which sheets are below it
//! never depends on rounding. TTK (Tierny–Carr 2016) measures a sheet by sums of
//! per-tetrahedron bounding boxes instead, which over-estimates the area of every
//! sheet crossing a tetrahedron's image diagonally and counts overlaps twice.

use num_bigint::BigInt;
use num_traits::{One, Zero};

use crate::bivariate::exact::Rational;
use crate::error::{Error, Result};
use crate::reeb_space::Sheet;

/// A measure of a sheet.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    /// The exact area of the range region it covers, faces counted with
    /// multiplicity.
    Area,
    /// The exact volume of its domain region (the segmentation's,
    /// [`crate::reeb_space::segmentation`]).
    Volume,
}

impl Measure {
    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Measure::Area => "area",
            Measure::Volume => "volume",
        }
    }

    /// The measure of a sheet.
    pub fn of(self, s: &Sheet) -> Result<Rational> {
        match self {
            Measure::Area => Ok(s.area.clone()),
            Measure::Volume => s.volume.clone().ok_or_else(|| {
                Error::Input("the volume measure needs the domain segmentation (the mesh's vertex positions; reeb-space computes it for --simplify volume:T)".into())
            }),
        }
    }

    fn parse(text: &str) -> Result<Measure> {
        match text {
            "area" => Ok(Measure::Area),
            "volume" => Ok(Measure::Volume),
            _ => Err(Error::Input(format!("measure '{text}': expected area or volume"))),
        }
    }
}

/// When simplification stops.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Goal {
    /// Remove sheets whose measure is below the threshold (strictly).
    Below { measure: Measure, threshold: Rational },
    /// Remove the least important sheets until this many are left.
    Keep { measure: Measure, sheets: usize },
}

impl Goal {
    /// `MEASURE:THRESHOLD` as `--simplify` takes it, e.g. `area:0.01` or `area:1/3`.
    pub fn parse(text: &str) -> Result<Goal> {
        let (m, t) = text
            .split_once(':')
            .ok_or_else(|| Error::Input(format!("--simplify '{text}': expected MEASURE:THRESHOLD, e.g. area:0.01")))?;
        let measure = Measure::parse(m.trim())?;
        let threshold = exact_number(t.trim())
            .ok_or_else(|| Error::Input(format!("--simplify '{text}': '{t}' is no number (decimal like 0.01 or 2.5e-3, or a fraction like 1/3)")))?;
        if threshold < Rational::zero() {
            return Err(Error::Input(format!("--simplify '{text}': the threshold is negative")));
        }
        Ok(Goal::Below { measure, threshold })
    }

    /// The measure it orders sheets by.
    pub fn measure(&self) -> Measure {
        match self {
            Goal::Below { measure, .. } | Goal::Keep { measure, .. } => *measure,
        }
    }

    /// Whether a sheet of measure `m` is to be removed while `alive` sheets are left.
    pub fn wants(&self, m: &Rational, alive: usize) -> bool {
        match self {
            Goal::Below { threshold, .. } => m < threshold,
            Goal::Keep { sheets, .. } => alive > *sheets,
        }
    }

    /// As the command line and the JSON name it.
    pub fn describe(&self) -> String {
        match self {
            Goal::Below { measure, threshold } => format!("{}:{threshold}", measure.name()),
            Goal::Keep { measure, sheets } => format!("keep {sheets} sheets by {}", measure.name()),
        }
    }
}

/// An exact rational from a decimal (`-0.25`, `1.5e-3`, `2E4`) or a fraction
/// (`1/3`); `None` for anything else.
pub fn exact_number(text: &str) -> Option<Rational> {
    if let Some((n, d)) = text.split_once('/') {
        let (n, d) = (n.trim().parse::<BigInt>().ok()?, d.trim().parse::<BigInt>().ok()?);
        return (!d.is_zero()).then(|| Rational::new(n, d));
    }
    let (mantissa, exp) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], text[i + 1..].parse::<i32>().ok()?),
        None => (text, 0),
    };
    let (sign, digits) = match mantissa.strip_prefix('-') {
        Some(rest) => (-1, rest),
        None => (1, mantissa.strip_prefix('+').unwrap_or(mantissa)),
    };
    let (int, frac) = digits.split_once('.').unwrap_or((digits, ""));
    if int.is_empty() && frac.is_empty() || !int.chars().chain(frac.chars()).all(|c| c.is_ascii_digit()) || exp.unsigned_abs() > 4096 {
        return None;
    }
    let all: BigInt = format!("{int}{frac}").parse().ok()?;
    let shift = exp - frac.len() as i32;
    let ten = BigInt::from(10);
    let scale = num_traits::pow(ten, shift.unsigned_abs() as usize);
    let value = if shift >= 0 { Rational::from_integer(all * scale) } else { Rational::new(all, scale) };
    Some(if sign < 0 { -value } else { value } * Rational::one())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_numbers_are_the_fractions_they_name() {
        let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
        assert_eq!(exact_number("0.01"), Some(q(1, 100)));
        assert_eq!(exact_number("-2.5e-3"), Some(q(-1, 400)));
        assert_eq!(exact_number("3E2"), Some(q(300, 1)));
        assert_eq!(exact_number(".5"), Some(q(1, 2)));
        assert_eq!(exact_number("1/3"), Some(q(1, 3)));
        for bad in ["", ".", "1/0", "abc", "1e", "1.2.3", "1e99999"] {
            assert_eq!(exact_number(bad), None, "{bad}");
        }
    }
}
