//! One coefficient as typed: a polynomial in at most one named parameter, with exact rational
//! coefficients.
//!
//! Grammar (spaces anywhere between tokens):
//!
//! ```text
//! sum     = product (("+" | "-") product)*
//! product = signed (("*" | "/") signed)*
//! signed  = ("+" | "-") signed | power
//! power   = atom ("^" integer)?
//! atom    = number | name | "(" sum ")"
//! number  = digits ["." digits] [("e" | "E") ["+" | "-"] digits]  (or "." digits ...)
//! ```
//!
//! so `-w`, `1/2+w`, `mu*(3*mu-1)`, `(1-2*t)^2/4` and `0.4829629131445341` are coefficients.
//! Decimals are read exactly (`0.1` is `1/10`); a division must be by a nonzero constant, so that
//! every coefficient stays a polynomial `c_0 + c_1 w + ... + c_d w^d`. `-w^2` is `-(w^2)`, as in
//! mathematics. The Unicode minus sign `−` (U+2212), common in text pasted from papers, reads as
//! `-`.
//!
//! Every size is bounded before the work it would cause, so that no input can take unbounded
//! time or memory: [`MAX_COEFFICIENT_CHARS`] characters, [`MAX_DIGITS`] digits in a number,
//! exponents up to [`MAX_DECIMAL_EXPONENT`] (`e` notation) and [`MAX_POWER`] (`^`), degree up to
//! [`MAX_DEGREE`], integers of at most [`MAX_BITS`] bits in any intermediate value, and
//! parentheses nested at most [`MAX_NESTING`] deep.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::fmt;

pub use super::polynomial::{rational_bits, Polynomial};

/// Most characters in one coefficient.
pub const MAX_COEFFICIENT_CHARS: usize = 256;
/// Most digits in one number (before and after the decimal point together).
pub const MAX_DIGITS: usize = 100;
/// Largest `|n|` in the `e` notation `1.5e-n`.
pub const MAX_DECIMAL_EXPONENT: u32 = 400;
/// Largest exponent after `^`.
pub const MAX_POWER: u32 = 64;
/// Largest degree of a coefficient in its parameter.
pub const MAX_DEGREE: usize = 32;
/// Most bits of the numerator or denominator of any value met while reading a coefficient.
pub const MAX_BITS: u64 = 4096;
/// Deepest nesting of parentheses and signs.
pub const MAX_NESTING: usize = 64;
/// Most characters in a parameter name.
pub const MAX_NAME_CHARS: usize = 32;

/// Why one coefficient could not be read: which character, and what was wrong there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExprError {
    /// 1-based position of the character (in characters, not bytes) where the problem is.
    pub position: usize,
    /// What is wrong, in words.
    pub reason: String,
}

impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "character {}: {}", self.position, self.reason)
    }
}

/// A coefficient read from its text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Coefficient {
    /// Its value as a polynomial in the parameter.
    pub polynomial: Polynomial,
    /// The parameter's name, when the text uses one.
    pub parameter: Option<String>,
    /// 1-based position of its first occurrence (0 when there is none).
    pub parameter_at: usize,
    /// Whether a number in the text has a decimal point or an exponent (`0.25`, `1e-3`): such
    /// coefficients may be rounded values, which [`crate::user::snap`] treats as such.
    pub decimal: bool,
}

/// Reads one coefficient (see the module documentation for the grammar).
pub fn parse_coefficient(text: &str) -> Result<Coefficient, ExprError> {
    let chars: Vec<char> = text.chars().take(MAX_COEFFICIENT_CHARS + 1).collect();
    if chars.len() > MAX_COEFFICIENT_CHARS {
        return Err(ExprError {
            position: MAX_COEFFICIENT_CHARS + 1,
            reason: format!("longer than {MAX_COEFFICIENT_CHARS} characters"),
        });
    }
    let tokens = lex(&chars)?;
    let mut parser =
        Parser { tokens: &tokens, next: 0, parameter: None, parameter_at: 0, decimal: false, end: chars.len() + 1 };
    if tokens.is_empty() {
        return Err(ExprError { position: 1, reason: "empty: expected a number or an expression".into() });
    }
    let polynomial = parser.sum(0)?;
    if let Some(token) = tokens.get(parser.next) {
        let reason = match token.kind {
            Kind::Name(_) | Kind::Number(..) | Kind::Open => {
                format!("expected an operator before {} (write * to multiply)", token.describe())
            }
            _ => format!("unexpected {}", token.describe()),
        };
        return Err(ExprError { position: token.position, reason });
    }
    Ok(Coefficient {
        polynomial,
        parameter: parser.parameter,
        parameter_at: parser.parameter_at,
        decimal: parser.decimal,
    })
}

#[derive(Clone, Debug, PartialEq)]
enum Kind {
    Number(BigRational, bool),
    Name(String),
    Plus,
    Minus,
    Times,
    Divide,
    Power,
    Open,
    Close,
}

#[derive(Clone, Debug)]
struct Token {
    kind: Kind,
    /// 1-based character position of the token's first character.
    position: usize,
    /// The token's text, for messages.
    text: String,
}

impl Token {
    fn describe(&self) -> String {
        format!("{:?}", self.text)
    }
}

fn lex(chars: &[char]) -> Result<Vec<Token>, ExprError> {
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let position = i + 1;
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        let single = match c {
            '+' => Some(Kind::Plus),
            '-' | '\u{2212}' => Some(Kind::Minus),
            '*' => Some(Kind::Times),
            '/' => Some(Kind::Divide),
            '^' => Some(Kind::Power),
            '(' => Some(Kind::Open),
            ')' => Some(Kind::Close),
            _ => None,
        };
        if let Some(kind) = single {
            tokens.push(Token { kind, position, text: c.to_string() });
            i += 1;
        } else if c.is_ascii_digit() || c == '.' {
            let (value, decimal, end) = lex_number(chars, i)?;
            tokens.push(Token { kind: Kind::Number(value, decimal), position, text: chars[i..end].iter().collect() });
            i = end;
        } else if c.is_alphabetic() || c == '_' {
            let end =
                (i..chars.len()).find(|&j| !(chars[j].is_alphanumeric() || chars[j] == '_')).unwrap_or(chars.len());
            if end - i > MAX_NAME_CHARS {
                return Err(ExprError {
                    position,
                    reason: format!("parameter name longer than {MAX_NAME_CHARS} characters"),
                });
            }
            let name: String = chars[i..end].iter().collect();
            // What a double prints for no number: read as a parameter's name, `Infinity, 2` was a
            // mask in a parameter called Infinity.
            if ["nan", "inf", "infinity"].iter().any(|n| name.eq_ignore_ascii_case(n)) {
                return Err(ExprError {
                    position,
                    reason: format!(
                        "{name:?} is not a number: a coefficient is exact (a name stands for the parameter)"
                    ),
                });
            }
            tokens.push(Token { kind: Kind::Name(name.clone()), position, text: name });
            i = end;
        } else {
            return Err(ExprError {
                position,
                reason: format!(
                    "unexpected character {c:?} (a coefficient is a number or a polynomial in one parameter)"
                ),
            });
        }
    }
    Ok(tokens)
}

/// `digits [. digits] [e [+-] digits]` starting at `start`; returns the exact value, whether it
/// was written as a decimal, and the index after it.
fn lex_number(chars: &[char], start: usize) -> Result<(BigRational, bool, usize), ExprError> {
    let digits_from = |from: usize| (from..chars.len()).find(|&j| !chars[j].is_ascii_digit()).unwrap_or(chars.len());
    let int_end = digits_from(start);
    let mut end = int_end;
    let mut fraction = "".to_string();
    let mut decimal = false;
    if end < chars.len() && chars[end] == '.' {
        let frac_end = digits_from(end + 1);
        fraction = chars[end + 1..frac_end].iter().collect();
        decimal = true;
        end = frac_end;
    }
    let integer: String = chars[start..int_end].iter().collect();
    if integer.is_empty() && fraction.is_empty() {
        return Err(ExprError { position: start + 1, reason: "a lone \".\" is not a number".into() });
    }
    if integer.len() + fraction.len() > MAX_DIGITS {
        return Err(ExprError { position: start + 1, reason: format!("a number has more than {MAX_DIGITS} digits") });
    }
    // An exponent only when `e` is followed by digits (so that `2e` is 2 then a parameter `e`).
    let mut exponent: i64 = 0;
    if end < chars.len() && (chars[end] == 'e' || chars[end] == 'E') {
        let sign_at = end + 1;
        let (negative, digits_at) = match chars.get(sign_at) {
            Some('+') => (false, sign_at + 1),
            Some('-') | Some('\u{2212}') => (true, sign_at + 1),
            _ => (false, sign_at),
        };
        let exp_end = digits_from(digits_at);
        if exp_end > digits_at {
            let text: String = chars[digits_at..exp_end].iter().collect();
            let value: u32 = text.parse().ok().filter(|&v| v <= MAX_DECIMAL_EXPONENT).ok_or_else(|| ExprError {
                position: end + 1,
                reason: format!("exponent beyond {MAX_DECIMAL_EXPONENT} in e notation"),
            })?;
            exponent = if negative { -i64::from(value) } else { i64::from(value) };
            decimal = true;
            end = exp_end;
        }
    }
    let mantissa: BigInt = format!("{integer}{fraction}").parse().unwrap_or_else(|_| BigInt::zero());
    let scale = exponent - fraction.len() as i64;
    let ten = BigInt::from(10);
    let value = if scale >= 0 {
        BigRational::from_integer(mantissa * ten.pow(scale as u32))
    } else {
        BigRational::new(mantissa, ten.pow((-scale) as u32))
    };
    Ok((value, decimal, end))
}

struct Parser<'t> {
    tokens: &'t [Token],
    next: usize,
    parameter: Option<String>,
    parameter_at: usize,
    decimal: bool,
    /// Position just past the text, for "expected ... at the end" messages.
    end: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Kind> {
        self.tokens.get(self.next).map(|t| &t.kind)
    }

    fn position(&self) -> usize {
        self.tokens.get(self.next).map_or(self.end, |t| t.position)
    }

    fn error(&self, reason: String) -> ExprError {
        ExprError { position: self.position(), reason }
    }

    /// Refuses a value whose integers exceed [`MAX_BITS`] or whose degree exceeds [`MAX_DEGREE`].
    fn bounded(&self, p: Polynomial, at: usize) -> Result<Polynomial, ExprError> {
        if p.degree() > MAX_DEGREE {
            return Err(ExprError { position: at, reason: format!("degree beyond {MAX_DEGREE} in the parameter") });
        }
        if p.bits() > MAX_BITS {
            return Err(ExprError { position: at, reason: format!("numbers beyond {MAX_BITS} bits") });
        }
        Ok(p)
    }

    fn sum(&mut self, depth: usize) -> Result<Polynomial, ExprError> {
        let mut value = self.product(depth)?;
        while let Some(sign) = match self.peek() {
            Some(Kind::Plus) => Some(1),
            Some(Kind::Minus) => Some(-1),
            _ => None,
        } {
            let at = self.position();
            self.next += 1;
            let rhs = self.product(depth)?;
            value = self.bounded(value.add(&rhs, sign), at)?;
        }
        Ok(value)
    }

    fn product(&mut self, depth: usize) -> Result<Polynomial, ExprError> {
        let mut value = self.signed(depth)?;
        loop {
            let at = self.position();
            match self.peek() {
                Some(Kind::Times) => {
                    self.next += 1;
                    let rhs = self.signed(depth)?;
                    if value.degree() + rhs.degree() > MAX_DEGREE {
                        return Err(ExprError { position: at, reason: format!("degree beyond {MAX_DEGREE}") });
                    }
                    value = self.bounded(value.mul(&rhs), at)?;
                }
                Some(Kind::Divide) => {
                    self.next += 1;
                    let divisor_at = self.position();
                    let rhs = self.signed(depth)?;
                    let Some(d) = rhs.as_constant() else {
                        return Err(ExprError {
                            position: divisor_at,
                            reason: "division by an expression in the parameter (a coefficient must be a polynomial)"
                                .into(),
                        });
                    };
                    if d.is_zero() {
                        return Err(ExprError { position: divisor_at, reason: "division by zero".into() });
                    }
                    value = self.bounded(value.scale(&d.recip()), at)?;
                }
                _ => return Ok(value),
            }
        }
    }

    fn signed(&mut self, depth: usize) -> Result<Polynomial, ExprError> {
        if depth > MAX_NESTING {
            return Err(self.error(format!("nested deeper than {MAX_NESTING}")));
        }
        match self.peek() {
            Some(Kind::Plus) => {
                self.next += 1;
                self.signed(depth + 1)
            }
            Some(Kind::Minus) => {
                self.next += 1;
                Ok(self.signed(depth + 1)?.scale(&-BigRational::one()))
            }
            _ => self.power(depth),
        }
    }

    fn power(&mut self, depth: usize) -> Result<Polynomial, ExprError> {
        let base = self.atom(depth)?;
        if self.peek() != Some(&Kind::Power) {
            return Ok(base);
        }
        let at = self.position();
        self.next += 1;
        let exponent = match self.tokens.get(self.next) {
            Some(Token { kind: Kind::Number(value, false), .. }) if value.is_integer() && !value.is_negative() => {
                value.to_integer()
            }
            _ => return Err(self.error("expected a whole number after ^".into())),
        };
        let exponent = u32::try_from(&exponent)
            .ok()
            .filter(|&e| e <= MAX_POWER)
            .ok_or_else(|| ExprError { position: self.position(), reason: format!("exponent beyond {MAX_POWER}") })?;
        self.next += 1;
        if base.degree() * exponent as usize > MAX_DEGREE {
            return Err(ExprError { position: at, reason: format!("degree beyond {MAX_DEGREE}") });
        }
        // Integers grow about linearly in the exponent: refuse before multiplying.
        if base.bits().saturating_mul(u64::from(exponent)) > MAX_BITS {
            return Err(ExprError { position: at, reason: format!("numbers beyond {MAX_BITS} bits") });
        }
        let mut value = Polynomial::constant(BigRational::one());
        for _ in 0..exponent {
            value = self.bounded(value.mul(&base), at)?;
        }
        Ok(value)
    }

    fn atom(&mut self, depth: usize) -> Result<Polynomial, ExprError> {
        let Some(token) = self.tokens.get(self.next) else {
            return Err(self.error("unexpected end: expected a number, a parameter or \"(\"".into()));
        };
        match &token.kind {
            Kind::Number(value, decimal) => {
                self.decimal |= decimal;
                self.next += 1;
                self.bounded(Polynomial::constant(value.clone()), token.position)
            }
            Kind::Name(name) => {
                match &self.parameter {
                    Some(known) if known != name => {
                        return Err(ExprError {
                            position: token.position,
                            reason: format!("a second parameter {name:?} (this coefficient already uses {known:?})"),
                        })
                    }
                    Some(_) => {}
                    None => (self.parameter, self.parameter_at) = (Some(name.clone()), token.position),
                }
                self.next += 1;
                Ok(Polynomial::parameter())
            }
            Kind::Open => {
                self.next += 1;
                let inner = self.sum(depth + 1)?;
                if self.peek() != Some(&Kind::Close) {
                    return Err(self.error("expected \")\"".into()));
                }
                self.next += 1;
                Ok(inner)
            }
            _ => Err(ExprError {
                position: token.position,
                reason: format!("expected a number, a parameter or \"(\", found {}", token.describe()),
            }),
        }
    }
}

#[cfg(test)]
mod tests;
