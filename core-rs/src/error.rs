//! The one error type of the crate.
//!
//! Every public entry point that takes user input returns [`Result`]; nothing panics on bad input.
//! Each variant carries what is needed to say, in one line, what was wrong and what is allowed,
//! limits included: this module is the lowest of the crate and imports nothing from it.

use std::fmt;

/// A number as JavaScript prints it, near enough for a message: `Infinity`, `-Infinity` and `NaN`
/// (Rust's `inf` reads as a typo in a page's notice and the CLI's alike), and an exponent beyond
/// `1e21` or below `1e-6` (Rust would write `1e300` with its 300 zeros).
pub(crate) fn number_text(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 { "Infinity" } else { "-Infinity" }.into()
    } else if x != 0.0 && !(1e-6..1e21).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Convenience alias used throughout the crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Everything that can go wrong when building, refining or analysing a scheme.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Error {
    /// The number of points `N` is outside the family (odd 3..=11 or even 2..=12).
    UnsupportedPoints {
        /// The requested `N`.
        points: u32,
    },
    /// The arity is outside `2..=max`.
    UnsupportedArity {
        /// The requested arity.
        arity: u32,
        /// The largest arity accepted.
        max: u32,
    },
    /// An odd-point scheme was asked for with an even arity (the paper, Section 1).
    EvenArityOddPoints {
        /// The requested `N` (odd).
        points: u32,
        /// The requested arity (even).
        arity: u32,
    },
    /// The point dimension is outside `1..=max`.
    UnsupportedDimension {
        /// The requested dimension.
        dim: usize,
        /// The largest dimension accepted.
        max: usize,
    },
    /// The coordinate buffer length is not a multiple of the dimension.
    RaggedBuffer {
        /// Buffer length.
        len: usize,
        /// Point dimension.
        dim: usize,
    },
    /// Too few points for the topology (closed needs 3, open needs 2).
    TooFewPoints {
        /// Points given.
        got: usize,
        /// Points needed.
        needed: usize,
        /// Whether the polygon is closed.
        closed: bool,
    },
    /// A coordinate is NaN or infinite.
    NonFinite {
        /// Index of the point (0-based).
        point: usize,
        /// Index of the coordinate within the point (0-based).
        coordinate: usize,
    },
    /// The refined polygon would have more points than the budget allows.
    OverBudget {
        /// Points the request would make (`None` when it does not even fit in 128 bits).
        requested: Option<u128>,
        /// The budget in force.
        budget: u64,
    },
    /// The buffers of a refinement would take more memory than the limit allows.
    OverMemory {
        /// Bytes the request would take (`None` when it does not even fit in 128 bits).
        requested: Option<u128>,
        /// The limit in bytes.
        limit: u64,
    },
    /// The allocator could not give the buffers of a request within the limit: other objects hold
    /// the memory (32-bit wasm has 4 GiB for all of them).
    OutOfMemory {
        /// Bytes the request asked for.
        requested: u128,
    },
    /// A user mask is malformed (empty, wrong sum, unparsable coefficient, ...).
    InvalidMask {
        /// What is wrong, in words.
        reason: String,
    },
    /// One coefficient of a typed mask cannot be read: which one, and which character.
    BadCoefficient {
        /// 1-based index of the coefficient in the typed mask.
        index: usize,
        /// Its text (trimmed, at most 40 characters).
        text: String,
        /// 1-based position of the offending character within that text.
        position: usize,
        /// What is wrong there.
        reason: String,
    },
    /// An exact polynomial division left a nonzero remainder.
    NotDivisible {
        /// The power of `(1 + z + ... + z^(a-1))` that was asked for.
        power: u32,
        /// The largest power that does divide the symbol.
        divides: u32,
    },
    /// A numeric argument is out of the range the operation accepts.
    OutOfRange {
        /// Name of the argument.
        what: &'static str,
        /// What was given and what is allowed.
        detail: String,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::UnsupportedPoints { points } => {
                write!(f, "points must be an odd number from 3 to 11 or an even number from 2 to 12, got {points}")
            }
            Error::UnsupportedArity { arity, max } => {
                write!(f, "arity must be an integer from 2 to {max}, got {arity}")
            }
            Error::EvenArityOddPoints { points, arity } => write!(
                f,
                "the {points}-point scheme needs an odd arity (a >= 3), got a = {arity}: with an even \
                 arity an interpolatory {points}-point scheme cannot be symmetric (Lian, Section 1)"
            ),
            Error::UnsupportedDimension { dim, max } => write!(f, "points must have 1 to {max} coordinates, got {dim}"),
            Error::RaggedBuffer { len, dim } => {
                write!(f, "coordinate buffer of length {len} is not a whole number of {dim}-dimensional points")
            }
            Error::TooFewPoints { got, needed, closed } => write!(
                f,
                "a{} polygon needs at least {needed} points, got {got}",
                if *closed { " closed" } else { "n open" }
            ),
            Error::NonFinite { point, coordinate } => {
                write!(f, "coordinate {} of point {} is not a finite number", coordinate + 1, point + 1)
            }
            Error::OverBudget { requested, budget } => match requested {
                Some(n) => write!(f, "refusing to make {n} points: the limit is {budget} (use fewer levels or points)"),
                None => write!(
                    f,
                    "refusing to make more than 2^128 points: the limit is {budget} (use fewer levels or points)"
                ),
            },
            Error::OverMemory { requested, limit } => {
                let bytes = requested.map_or_else(|| "more than 2^128".to_string(), |b| b.to_string());
                write!(
                    f,
                    "refusing to allocate {bytes} bytes for the refined points: at most {limit} bytes are available \
                     (use fewer levels or points)"
                )
            }
            Error::OutOfMemory { requested } => write!(
                f,
                "could not allocate {requested} bytes for the refined points: the memory is held by other results \
                 (free some, or use fewer levels or points)"
            ),
            Error::InvalidMask { reason } => write!(f, "invalid mask: {reason}"),
            Error::BadCoefficient { index, text, position, reason } => {
                write!(
                    f,
                    "invalid mask: coefficient {index} ({text:?}) is not a number or a polynomial in one parameter: \
                     character {position}: {reason}"
                )
            }
            Error::NotDivisible { power, divides } => write!(
                f,
                "the symbol is not divisible by (1 + z + ... + z^(a-1))^{power}: only the power {divides} divides it"
            ),
            Error::OutOfRange { what, detail } => write!(f, "{what} out of range: {detail}"),
        }
    }
}

impl std::error::Error for Error {}

#[cfg(test)]
mod tests {
    use super::number_text;

    #[test]
    fn numbers_are_written_as_javascript_writes_them() {
        let shown: Vec<String> = [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 1e300, 1e-320, 0.5, -3.0, 0.0]
            .into_iter()
            .map(number_text)
            .collect();
        assert_eq!(shown, ["Infinity", "-Infinity", "NaN", "1e300", "1e-320", "0.5", "-3", "0"]);
    }
}
