use super::*;

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(n.into(), d.into())
}

fn poly(text: &str) -> Vec<BigRational> {
    parse_coefficient(text).unwrap().polynomial.coefficients().to_vec()
}

fn error(text: &str) -> ExprError {
    parse_coefficient(text).unwrap_err()
}

#[test]
fn numbers_are_exact_as_typed() {
    assert_eq!(poly("3"), [q(3, 1)]);
    assert_eq!(poly(" -7/243 "), [q(-7, 243)]);
    assert_eq!(poly("0.1"), [q(1, 10)]);
    assert_eq!(poly(".5"), [q(1, 2)]);
    assert_eq!(poly("1e-3"), [q(1, 1000)]);
    assert_eq!(poly("2.5E2"), [q(250, 1)]);
    assert_eq!(poly("\u{2212}0.25"), [q(-1, 4)]);
    assert_eq!(poly("0"), []);
    let d4 = parse_coefficient("0.4829629131445341").unwrap();
    assert!(d4.decimal && d4.parameter.is_none());
    assert_eq!(d4.polynomial.as_constant(), Some(BigRational::new(4829629131445341u64.into(), 10u64.pow(16).into())));
    assert!(!parse_coefficient("1/16").unwrap().decimal);
}

#[test]
fn polynomials_in_one_parameter() {
    assert_eq!(poly("-w"), [q(0, 1), q(-1, 1)]);
    assert_eq!(poly("1/2+w"), [q(1, 2), q(1, 1)]);
    assert_eq!(poly("mu*(3*mu-1)"), [q(0, 1), q(-1, 1), q(3, 1)]);
    assert_eq!(poly("(1-2*t)^2/4"), [q(1, 4), q(-1, 1), q(1, 1)]);
    assert_eq!(poly("-w^2"), [q(0, 1), q(0, 1), q(-1, 1)]);
    assert_eq!(poly("2*-w"), [q(0, 1), q(-2, 1)]);
    assert_eq!(poly("-1/18 - mu/6"), [q(-1, 18), q(-1, 6)]);
    assert_eq!(poly("w - w"), []);
    let c = parse_coefficient("μ/2 + 13/18").unwrap();
    assert_eq!(c.parameter.as_deref(), Some("μ"));
    // Exact substitution.
    let p = parse_coefficient("(1-2*t)^2/4").unwrap().polynomial;
    assert_eq!(p.at(&q(1, 3)), q(1, 36));
}

#[test]
fn errors_name_the_character() {
    let e = error("1/2+*w");
    assert_eq!(e.position, 5, "{e}");
    assert!(e.reason.contains("found \"*\""), "{e}");
    assert_eq!(error("2w").position, 2);
    assert!(error("2w").reason.contains("write *"));
    assert_eq!(error("(1+w").position, 5);
    assert_eq!(error("1/0").position, 3);
    assert!(error("1/w").reason.contains("division by an expression"));
    assert_eq!(error("w+v").position, 3);
    assert!(error("w+v").reason.contains("second parameter"));
    assert_eq!(error("1,5").position, 2);
    assert_eq!(error("").position, 1);
    assert_eq!(error("  ").position, 1);
    assert_eq!(error("w^1.5").position, 3);
    assert_eq!(error("w^-1").position, 3);
    assert_eq!(error(".").position, 1);
    assert_eq!(error("1)").position, 2);
    for bad in ["NaN?", "inf#", "0x10", "1e", "--", "3 4"] {
        assert!(parse_coefficient(bad).is_err(), "{bad}");
    }
    for bad in ["NaN", "-Infinity", "1/2 + inf", "INF*w"] {
        assert!(error(bad).reason.contains("is not a number"), "{bad}");
    }
    assert_eq!(error("1/2 + inf").position, 7);
    assert!(parse_coefficient("info").is_ok(), "a name that only begins like one is a name");
    // `1e` is 1 followed by a parameter named e: refused for want of an operator.
    assert!(error("1e").reason.contains("operator"));
}

#[test]
fn sizes_are_bounded_before_the_work() {
    assert!(error(&"1".repeat(MAX_COEFFICIENT_CHARS + 1)).reason.contains("longer"));
    assert!(error(&"9".repeat(MAX_DIGITS + 1)).reason.contains("digits"));
    assert!(error("1e401").reason.contains("exponent"));
    assert!(error("w^65").reason.contains("exponent"));
    assert!(error("w^33").reason.contains("degree"));
    assert!(error("(w^8)^8").reason.contains("degree"));
    assert!(error("(w^20)*(w^20)").reason.contains("degree"));
    // 2^64 has 65 bits; (2^64)^64 would have 4097: refused before it is computed.
    assert!(error("18446744073709551616^64").reason.contains("bits"));
    assert!(error("((9^60)^60)^60").reason.contains("bits"));
    assert!(error(&format!("{}1{}", "(".repeat(100), ")".repeat(100))).reason.contains("nested"));
    assert!(error(&"-".repeat(100)).reason.contains("nested"));
    assert!(parse_coefficient(&format!("{}1{}", "(".repeat(30), ")".repeat(30))).is_ok());
    assert!(parse_coefficient("(1+w)^32").is_ok());
    assert!(parse_coefficient(&format!("{}x", "a".repeat(40))).unwrap_err().reason.contains("name"));
}
