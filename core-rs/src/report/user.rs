//! The reports of user masks: what snapping changed, the parameter's value, the library of
//! presets and the smoothness sweep, as plain data for the one JSON writer.

use super::{json, AnalysisReport};
use crate::analysis::DEFAULT_ANALYSIS_MS;
use crate::error::Error;
use crate::rational::rational_to_f64;
use crate::user::{Boundary, Evaluated, ParametricMask, Preset, Snapped, SweepRow, SNAP_TOLERANCE};
use num_rational::BigRational;
use serde::Serialize;

/// `snapped` of an analysis: the sum rules imposed and the largest change of a coefficient.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SnappedReport {
    /// Sum rules the analysed mask satisfies exactly (imposed where the decimals had them only to
    /// rounding).
    pub sum_rules: u32,
    /// Sum rules of the mask exactly as typed.
    pub sum_rules_as_typed: u32,
    /// Whether the typed sum was not the arity.
    pub normalised: bool,
    /// Largest `|p_k(snapped) - p_k(typed)|`.
    pub largest_change: f64,
    /// Relative residual below which a condition counted as rounding.
    pub tolerance: f64,
    /// Whether typed zeros and interpolatory taps were kept.
    pub kept_typed_zeros: bool,
}

impl SnappedReport {
    /// One line of JSON.
    pub fn to_json(&self) -> String {
        json::compact(self)
    }

    /// The report of `snapped`.
    pub fn new(snapped: &Snapped) -> SnappedReport {
        SnappedReport {
            sum_rules: snapped.sum_rules,
            sum_rules_as_typed: snapped.sum_rules_as_typed,
            normalised: snapped.normalised,
            largest_change: snapped.largest_change_f64(),
            tolerance: SNAP_TOLERANCE,
            kept_typed_zeros: snapped.kept_typed_zeros,
        }
    }
}

/// `parameter` of an analysis: the name and the exact value substituted.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ParameterReport {
    /// The parameter's name as typed.
    pub name: String,
    /// Its value, exact (`"1/16"`).
    pub value: String,
    /// Its value as the nearest `f64`.
    pub value_f64: f64,
}

impl AnalysisReport {
    /// The analysis of a typed mask at a parameter value: as [`AnalysisReport::new`], plus
    /// `snapped` and `parameter` when they apply.
    pub fn of_typed(evaluated: &Evaluated, parameter: Option<(&str, &BigRational)>) -> AnalysisReport {
        AnalysisReport::of_typed_within(evaluated, parameter, DEFAULT_ANALYSIS_MS)
    }

    /// As [`AnalysisReport::of_typed`], with `budget_ms` milliseconds for the smoothness analysis
    /// (as [`AnalysisReport::within`]).
    pub fn of_typed_within(
        evaluated: &Evaluated,
        parameter: Option<(&str, &BigRational)>,
        budget_ms: u64,
    ) -> AnalysisReport {
        let mut report = AnalysisReport::within(&evaluated.mask, None, budget_ms);
        report.snapped = evaluated.snapped.as_ref().map(SnappedReport::new);
        report.parameter = parameter.map(|(name, value)| ParameterReport {
            name: name.to_string(),
            value: value.to_string(),
            value_f64: rational_to_f64(value),
        });
        report
    }
}

/// One preset of the library, for the app's list.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct PresetReport {
    /// Stable identifier.
    pub id: &'static str,
    /// Readable name.
    pub name: String,
    /// Arity.
    pub arity: u32,
    /// Index of the first coefficient.
    pub first: i64,
    /// The coefficients as text.
    pub mask: String,
    /// `{name, value, low, high}` of the shape parameter, or `null`.
    pub parameter: Option<PresetParameterReport>,
    /// `{authors, year, title, venue, url}`.
    pub citation: CitationReport,
    /// What the source states.
    pub property: &'static str,
    /// How the mask was checked against it.
    pub checked: &'static str,
}

/// The shape parameter of a [`PresetReport`].
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct PresetParameterReport {
    /// Name used in the mask.
    pub name: &'static str,
    /// Default value (exact text).
    pub value: &'static str,
    /// Lower end of the range worth sweeping.
    pub low: &'static str,
    /// Upper end.
    pub high: &'static str,
}

/// The citation of a [`PresetReport`].
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct CitationReport {
    /// Authors.
    pub authors: &'static str,
    /// Year.
    pub year: u32,
    /// Title.
    pub title: &'static str,
    /// Journal, volume, pages.
    pub venue: &'static str,
    /// Link.
    pub url: &'static str,
}

impl PresetReport {
    /// The report of `preset`.
    pub fn new(preset: &Preset) -> PresetReport {
        let c = &preset.citation;
        PresetReport {
            id: preset.id,
            name: preset.name.clone(),
            arity: preset.arity,
            first: preset.first,
            mask: preset.mask.clone(),
            parameter: preset.parameter.as_ref().map(|p| PresetParameterReport {
                name: p.name,
                value: p.value,
                low: p.low,
                high: p.high,
            }),
            citation: CitationReport { authors: c.authors, year: c.year, title: c.title, venue: c.venue, url: c.url },
            property: preset.property,
            checked: preset.checked,
        }
    }

    /// One line of JSON.
    pub fn to_json(&self) -> String {
        json::compact(self)
    }

    /// The whole library as one JSON array (one line).
    pub fn library_json(presets: &[Preset]) -> String {
        json::compact(&presets.iter().map(PresetReport::new).collect::<Vec<_>>())
    }
}

/// One row of a sweep.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepRowReport {
    /// The parameter value, exact.
    pub value: String,
    /// The value as the nearest `f64`.
    pub value_f64: f64,
    /// Certified lower Hölder bound, or `null`.
    pub holder_lower: Option<f64>,
    /// Upper Hölder bound, or `null`.
    pub holder_upper: Option<f64>,
    /// Sobolev exponent estimate, or `null`.
    pub sobolev: Option<f64>,
    /// Largest `m` with `C^m` proven (`-1`: none).
    pub continuity: i32,
    /// The class in words.
    pub class: String,
    /// Whether the decimals were snapped at this value.
    pub snapped: bool,
    /// Why there is no analysis, or `null`.
    pub error: Option<String>,
    /// Smallest `j` with "not `C^j`" proven, or `null` (`0` for a mask that does not converge).
    /// The class is settled when `j = continuity + 1`; otherwise `C^(continuity + 1)` is neither
    /// proven nor refuted here.
    pub not_continuity: Option<u32>,
    /// Whether the bounds' search used its whole fixed work, leaving them apart.
    pub work_limited: bool,
    /// Whether the analysis ran out of time (the bounds hold, not tight).
    pub stopped_early: bool,
}

impl SweepRowReport {
    /// The report of `row`.
    pub fn new(row: &SweepRow) -> SweepRowReport {
        SweepRowReport {
            value: row.value.to_string(),
            value_f64: row.value_f64(),
            holder_lower: row.holder_lower,
            holder_upper: row.holder_upper,
            sobolev: row.sobolev,
            continuity: row.continuity,
            class: row.class.clone(),
            snapped: row.snapped,
            error: row.error.clone(),
            not_continuity: row.not_continuity,
            work_limited: row.work_limited,
            stopped_early: row.stopped_early,
        }
    }

    /// One line of JSON.
    pub fn to_json(&self) -> String {
        json::compact(self)
    }
}

/// A class boundary of a sweep.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BoundaryReport {
    /// Low end of the bracketing interval, exact.
    pub low: String,
    /// High end, exact.
    pub high: String,
    /// Both as `f64`.
    pub low_f64: f64,
    /// High end as `f64`.
    pub high_f64: f64,
    /// Certified continuity at `low`.
    pub below: i32,
    /// Certified continuity at `high`.
    pub above: i32,
    /// Whether `high - low` is at most 1e-4: `false` when the bisection's
    /// [`crate::MAX_BISECTION_STEPS`] ran out first (a boundary far from 0).
    pub within_tolerance: bool,
    /// Whether the class itself changes in the bracket ([`crate::Boundary::proven`]): `C^m`,
    /// `m = max(below, above)`, is proven on one side and refuted on the other. `false` when the
    /// other side leaves `C^m` open: only what the analysis can prove changes there.
    pub proven: bool,
    /// The analysis at `low` (a row of the sweep).
    pub at_low: SweepRowReport,
    /// The analysis at `high`.
    pub at_high: SweepRowReport,
}

impl BoundaryReport {
    /// One line of JSON.
    pub fn to_json(&self) -> String {
        json::compact(self)
    }

    /// The report of `boundary`.
    pub fn new(b: &Boundary) -> BoundaryReport {
        BoundaryReport {
            low: b.low.to_string(),
            high: b.high.to_string(),
            low_f64: rational_to_f64(&b.low),
            high_f64: rational_to_f64(&b.high),
            below: b.below,
            above: b.above,
            within_tolerance: b.within_tolerance(),
            proven: b.proven(),
            at_low: SweepRowReport::new(&b.at_low),
            at_high: SweepRowReport::new(&b.at_high),
        }
    }
}

/// A whole sweep: its rows and the class boundaries found between them.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepReport {
    /// The parameter's name.
    pub parameter: String,
    /// One row per value.
    pub rows: Vec<SweepRowReport>,
    /// The boundaries, each bracketed to 1e-4 (unless `within_tolerance` says otherwise).
    pub boundaries: Vec<BoundaryReport>,
}

impl SweepReport {
    /// One line of JSON.
    pub fn to_json(&self) -> String {
        json::compact(self)
    }
}

/// Whether a typed mask is one `new UserMask` (and the CLI's `--mask`) takes, and where it is not:
/// for editors. In JSON `{"ok": true, "parameter": name | null}` or `{"ok": false, "message",
/// "coefficient": index | null, "character": position | null}`, the fields of each always there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MaskCheckReport {
    /// Whether the mask is taken: every coefficient reads, and (without a parameter) the
    /// coefficients sum to the arity, up to the snapping of typed decimals.
    pub ok: bool,
    /// The parameter's name, when it is taken and has one.
    pub parameter: Option<String>,
    /// The error message, when it is not taken.
    pub message: Option<String>,
    /// 1-based index of the coefficient at fault (`None` for errors of the whole mask).
    pub coefficient: Option<usize>,
    /// 1-based position of the character at fault within that coefficient.
    pub character: Option<usize>,
}

/// The fields of the outcome, `null` where they do not apply: `parameter` when taken, the
/// others when not.
impl Serialize for MaskCheckReport {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut out = serializer.serialize_struct("MaskCheckReport", if self.ok { 2 } else { 4 })?;
        out.serialize_field("ok", &self.ok)?;
        if self.ok {
            out.serialize_field("parameter", &self.parameter)?;
        } else {
            out.serialize_field("message", &self.message)?;
            out.serialize_field("coefficient", &self.coefficient)?;
            out.serialize_field("character", &self.character)?;
        }
        out.end()
    }
}

impl MaskCheckReport {
    /// Whether `new UserMask(arity, texts, first)` would take the mask, without building its
    /// drawing: the texts are read, and a mask without a parameter is evaluated as the
    /// constructor evaluates it (its sum, the snapping of decimals). A mask with a parameter has a
    /// sum that depends on the value: that is checked where the value is given (the constructor,
    /// `setValue`, the CLI's `--param`).
    pub fn of_texts<S: AsRef<str>>(arity: u32, texts: &[S], first: Option<i64>) -> MaskCheckReport {
        let read = ParametricMask::from_texts(arity, texts, first).and_then(|m| {
            if m.parameter().is_none() {
                m.at(None).map(|_| m)
            } else {
                Ok(m)
            }
        });
        MaskCheckReport::new(read)
    }

    /// The report of reading a mask.
    pub fn new(read: crate::error::Result<ParametricMask>) -> MaskCheckReport {
        match read {
            Ok(m) => MaskCheckReport {
                ok: true,
                parameter: m.parameter().map(str::to_string),
                message: None,
                coefficient: None,
                character: None,
            },
            Err(e) => {
                let (coefficient, character) = match &e {
                    Error::BadCoefficient { index, position, .. } => (Some(*index), Some(*position)),
                    _ => (None, None),
                };
                MaskCheckReport { ok: false, parameter: None, message: Some(e.to_string()), coefficient, character }
            }
        }
    }

    /// One line of JSON.
    pub fn to_json(&self) -> String {
        json::compact(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snapped_and_parameter_appear_only_when_they_apply() {
        let exact = ParametricMask::parse(2, "1/2, 1, 1/2", None).unwrap().at(None).unwrap();
        let j = AnalysisReport::of_typed(&exact, None).to_json();
        assert!(!j.contains("snapped") && !j.contains("parameter"), "{j}");
        let d4 = "0.68301270189221932, 1.1830127018922193, 0.31698729810778068, -0.18301270189221932";
        let typed = ParametricMask::parse(2, d4, Some(0)).unwrap().at(None).unwrap();
        let v: serde_json::Value = serde_json::from_str(&AnalysisReport::of_typed(&typed, None).to_json()).unwrap();
        assert_eq!(v["snapped"]["sum_rules"], 2);
        assert_eq!(v["snapped"]["tolerance"], 1e-12);
        let tension = ParametricMask::parse(2, "-w, 0, 1/2+w, 1, 1/2+w, 0, -w", None).unwrap();
        let w = crate::user::parse_value("w", "1/16").unwrap();
        let at = tension.at(Some(&w)).unwrap();
        let v: serde_json::Value =
            serde_json::from_str(&AnalysisReport::of_typed(&at, Some(("w", &w))).to_json()).unwrap();
        assert_eq!(v["parameter"]["value"], "1/16");
    }

    #[test]
    fn the_library_and_mask_checks_are_json() {
        let list: serde_json::Value =
            serde_json::from_str(&PresetReport::library_json(&crate::user::presets())).unwrap();
        assert!(list.as_array().unwrap().len() >= 10);
        let bad = MaskCheckReport::new(ParametricMask::parse(2, "1, 2*, 3", None)).to_json();
        let v: serde_json::Value = serde_json::from_str(&bad).unwrap();
        assert_eq!(
            (v["ok"].as_bool(), v["coefficient"].as_u64(), v["character"].as_u64()),
            (Some(false), Some(2), Some(3))
        );
        let message = v["message"].as_str().unwrap();
        assert!(message.starts_with("invalid mask: coefficient 2 (\"2*\") is not a number") && message.contains("end"));
        let ok = MaskCheckReport::new(ParametricMask::parse(2, "w, 2-2*w, w", None)).to_json();
        assert_eq!(ok, r#"{"ok":true,"parameter":"w"}"#);
    }

    #[test]
    fn a_mask_check_says_what_the_constructor_would() {
        let check = |texts: &[&str]| MaskCheckReport::of_texts(2, texts, None).to_json();
        // It read, but the constructor refuses it: its sum is not the arity.
        let v: serde_json::Value = serde_json::from_str(&check(&["1", "2", "3"])).unwrap();
        assert_eq!(
            (v["ok"].as_bool(), v["coefficient"].is_null(), v["character"].is_null()),
            (Some(false), true, true)
        );
        let constructor = ParametricMask::parse(2, "1, 2, 3", None).unwrap().at(None).unwrap_err().to_string();
        assert_eq!(v["message"].as_str(), Some(constructor.as_str()));
        assert!(
            constructor.starts_with("invalid mask: the coefficients sum to 6, not to the arity 2"),
            "{constructor}"
        );
        // Taken: `parameter` is null without one (it was left out), named with one.
        assert_eq!(check(&["1/2", "1", "1/2"]), r#"{"ok":true,"parameter":null}"#);
        assert_eq!(check(&["-w", "0", "1/2+w", "1", "1/2+w", "0", "-w"]), r#"{"ok":true,"parameter":"w"}"#);
        // Decimals that miss the sum only by rounding are snapped, as the constructor snaps them.
        let d4 = ["0.68301270189221932", "1.1830127018922193", "0.31698729810778068", "-0.18301270189221932"];
        assert!(ParametricMask::from_texts(2, &d4, Some(0)).unwrap().at(None).unwrap().snapped.is_some());
        assert_eq!(MaskCheckReport::of_texts(2, &d4, Some(0)).to_json(), r#"{"ok":true,"parameter":null}"#);
        assert!(check(&["0.5", "1", "0.6"]).contains("sum to 21/10"));
        // A coefficient that does not read still names its character.
        let v: serde_json::Value = serde_json::from_str(&check(&["1", "2*", "3"])).unwrap();
        assert_eq!((v["coefficient"].as_u64(), v["character"].as_u64()), (Some(2), Some(3)));
    }
}
