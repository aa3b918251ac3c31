//! The command line: flags, their values, and the checks that a command takes them.
//!
//! A flag given twice is refused (it used to take the last value silently), as is a flag the
//! command does not take; a value that is not what the flag expects is quoted in the message,
//! cut to [`SHOWN`] characters so that a huge token does not flood the terminal.

use super::Failure;

pub(super) const USAGE: &str = "usage: asub mask --points N --arity A | asub refine (--points N --arity A | \
--arity A MASK) --levels L [--open] [--budget P] [--level-by-level] < points.csv | asub analyze (--points N \
--arity A | --arity A MASK) [--budget-ms MS] | asub sweep --arity A MASK --param NAME=LO:HI:COUNT [--boundaries] \
| asub presets | asub table; MASK is (--mask \"p_K,...\" | --mask-file PATH) [--first K] [--param NAME=VALUE]";

/// Characters of a bad token shown in a message.
const SHOWN: usize = 40;

/// `text` quoted, cut to [`SHOWN`] characters (saying how long it really was).
pub(super) fn shown(text: &str) -> String {
    if text.chars().nth(SHOWN).is_none() {
        return format!("{text:?}");
    }
    let head: String = text.chars().take(SHOWN).collect();
    format!("{head:?}... ({} bytes)", text.len())
}

#[derive(Default)]
pub(super) struct Args {
    pub points: Option<u32>,
    pub arity: Option<u32>,
    pub levels: Option<u32>,
    pub budget: Option<u64>,
    /// Milliseconds the smoothness analysis may take.
    pub budget_ms: Option<u64>,
    /// One pass of (3) per level instead of composite passes (same points to rounding).
    pub level_by_level: bool,
    pub open: bool,
    pub mask: Option<String>,
    /// `--mask-file PATH`, read into `mask` by [`Args::read_mask_file`] once the command is known
    /// to take it.
    pub mask_file: Option<std::ffi::OsString>,
    pub first: Option<i64>,
    /// `NAME=VALUE` (or `NAME=LO:HI:COUNT` for `sweep`), as given.
    pub param: Option<String>,
    /// `sweep`: print the class boundaries instead of the rows.
    pub boundaries: bool,
    /// `--help` anywhere after the command.
    pub help: bool,
    /// The flags given, by long name, for the checks that none repeats and the command takes them.
    pub given: Vec<&'static str>,
}

/// Every flag by long name, with its short form.
const FLAGS: [(&str, Option<char>); 13] = [
    ("points", Some('n')),
    ("arity", Some('a')),
    ("levels", Some('l')),
    ("budget", None),
    ("budget-ms", None),
    ("open", None),
    ("closed", None),
    ("level-by-level", None),
    ("mask", Some('m')),
    ("mask-file", None),
    ("first", None),
    ("param", None),
    ("boundaries", None),
];

fn flag_name(arg: &lexopt::Arg<'_>) -> Option<&'static str> {
    FLAGS.iter().find_map(|&(long, short)| match arg {
        lexopt::Arg::Long(name) if *name == long => Some(long),
        lexopt::Arg::Short(c) if Some(*c) == short => Some(long),
        _ => None,
    })
}

fn text_of(value: std::ffi::OsString) -> String {
    value.to_string_lossy().into_owned()
}

/// What a numeric flag accepts, said when its value cannot be read (a value read but refused,
/// such as `--points 13`, is refused by the core with the same range).
fn allowed(flag: &str) -> String {
    match flag {
        "points" => "an odd number from 3 to 11 or an even number from 2 to 12".into(),
        "arity" => format!("from 2 to {}", asub::MAX_ARITY),
        "levels" => format!("from 0 to {}", u32::MAX),
        _ => format!("from 0 to {}", u64::MAX),
    }
}

fn parse_number<T: std::str::FromStr>(flag: &str, value: std::ffi::OsString) -> Result<T, Failure> {
    let text = text_of(value);
    text.trim().parse().map_err(|_| {
        Failure::Input(format!("--{flag} expects a non-negative integer ({}), got {}", allowed(flag), shown(&text)))
    })
}

/// The farthest `--first` may be from 0 either way (as the core checks it).
const MAX_FIRST: u64 = 2 * asub::MAX_MASK_LEN as u64;

/// The message of a command-line error, its tokens cut like [`shown`].
pub(super) fn lexopt_message(error: lexopt::Error) -> String {
    use lexopt::Error::*;
    let cut = |s: &str| {
        let head: String = s.chars().take(SHOWN).collect();
        if head.len() < s.len() {
            format!("{head}...")
        } else {
            head
        }
    };
    match error {
        MissingValue { option: None } => "missing argument".into(),
        MissingValue { option: Some(option) } => format!("missing argument for option '{}'", cut(&option)),
        UnexpectedOption(option) => format!("invalid option '{}'", cut(&option)),
        UnexpectedArgument(value) => format!("unexpected argument {}", shown(&text_of(value))),
        UnexpectedValue { option, value } => {
            format!("unexpected argument for option '{}': {}", cut(&option), shown(&text_of(value)))
        }
        NonUnicodeValue(value) => format!("argument is invalid unicode: {}", shown(&text_of(value))),
        ParsingFailed { value, error } => format!("cannot parse argument {}: {error}", shown(&value)),
        Custom(error) => cut(&error.to_string()),
    }
}

pub(super) fn parse_args(parser: &mut lexopt::Parser) -> Result<Args, Failure> {
    use lexopt::prelude::*;
    let mut args = Args::default();
    while let Some(arg) = parser.next().map_err(|e| Failure::Input(lexopt_message(e)))? {
        if let Some(name) = flag_name(&arg) {
            if args.given.contains(&name) {
                return Err(Failure::Input(format!("--{name} is given twice; give each flag once")));
            }
            args.given.push(name);
        }
        let value = |parser: &mut lexopt::Parser| parser.value().map_err(|e| Failure::Input(lexopt_message(e)));
        match arg {
            Long("help") | Short('h') => args.help = true,
            Long("points") | Short('n') => args.points = Some(parse_number("points", value(parser)?)?),
            Long("arity") | Short('a') => args.arity = Some(parse_number("arity", value(parser)?)?),
            Long("levels") | Short('l') => args.levels = Some(parse_number("levels", value(parser)?)?),
            Long("budget") => args.budget = Some(parse_number("budget", value(parser)?)?),
            Long("budget-ms") => args.budget_ms = Some(parse_number("budget-ms", value(parser)?)?),
            Long("open") => args.open = true,
            Long("closed") => args.open = false,
            Long("level-by-level") => args.level_by_level = true,
            Long("mask") | Short('m') => args.mask = Some(text_of(value(parser)?)),
            Long("mask-file") => args.mask_file = Some(value(parser)?),
            Long("first") => {
                let text = text_of(value(parser)?);
                let first = text.trim().parse();
                args.first = Some(first.map_err(|_| {
                    let range = format!("from -{MAX_FIRST} to {MAX_FIRST}");
                    Failure::Input(format!("--first expects an integer ({range}), got {}", shown(&text)))
                })?);
            }
            Long("param") => args.param = Some(text_of(value(parser)?)),
            Long("boundaries") => args.boundaries = true,
            _ => return Err(Failure::Input(lexopt_message(arg.unexpected()))),
        }
    }
    if args.given.contains(&"mask") && args.given.contains(&"mask-file") {
        return Err(Failure::Input("give either --mask or --mask-file, not both".into()));
    }
    Ok(args)
}

impl Args {
    /// Reads `--mask-file` into `mask`, after [`check_flags`] (a command that does not take the
    /// flag refuses it before any file is read).
    pub(super) fn read_mask_file(&mut self) -> Result<(), Failure> {
        if let Some(path) = self.mask_file.take() {
            self.mask = Some(mask_file(std::path::Path::new(&path))?);
        }
        Ok(())
    }
}

/// The mask text of `--mask-file PATH`: a mask of thousands of coefficients does not fit in one
/// argument (Linux takes 128 KiB), and `refine` reads its points from standard input. The path is
/// used as given (not necessarily UTF-8).
fn mask_file(path: &std::path::Path) -> Result<String, Failure> {
    use std::io::Read;
    let shown_path = shown(&path.to_string_lossy());
    let cannot = |why: String| Failure::Input(format!("cannot read --mask-file {shown_path}: {why}"));
    let file = std::fs::File::open(path).map_err(|e| cannot(e.to_string()))?;
    let mut bytes = Vec::new();
    // One byte more than a mask may have, so that a longer file is refused without reading it all.
    file.take(asub::MAX_MASK_TEXT as u64 + 1).read_to_end(&mut bytes).map_err(|e| cannot(e.to_string()))?;
    if bytes.len() > asub::MAX_MASK_TEXT {
        return Err(cannot(format!("more than {} bytes, the most a mask may have", asub::MAX_MASK_TEXT)));
    }
    String::from_utf8(bytes).map_err(|e| cannot(format!("not UTF-8 (byte {})", e.utf8_error().valid_up_to())))
}

/// The flags `command` takes, by long name (none for a command without flags or that does not
/// exist).
pub(super) fn takes(command: &str) -> &'static [&'static str] {
    match command {
        "mask" => &["points", "arity"],
        "refine" => &[
            "points",
            "arity",
            "levels",
            "budget",
            "open",
            "closed",
            "level-by-level",
            "mask",
            "mask-file",
            "first",
            "param",
        ],
        "analyze" => &["points", "arity", "mask", "mask-file", "first", "param", "budget-ms"],
        "sweep" => &["arity", "mask", "mask-file", "first", "param", "boundaries"],
        _ => &[],
    }
}

/// The short form of the flag `long`, if it has one.
pub(super) fn short_of(long: &str) -> Option<char> {
    FLAGS.iter().find(|(name, _)| *name == long).and_then(|&(_, short)| short)
}

/// Refuses a flag that `command` does not take (rather than ignoring it).
pub(super) fn check_flags(command: &str, args: &Args) -> Result<(), Failure> {
    let takes = takes(command);
    match args.given.iter().find(|flag| !takes.contains(flag)) {
        Some(flag) => Err(Failure::Input(format!("asub {command} does not take --{flag}; {USAGE}"))),
        None => Ok(()),
    }
}
