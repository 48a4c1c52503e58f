//! Command-line parsing with std alone, so the CLI adds no dependency to the library.

use std::collections::BTreeMap;

use omnimod_sim::{Chain, Geometry, ModuleType, MotorLimit, Twist};

/// A parsed command line: the subcommand and its `--flag value` pairs.
#[derive(Debug)]
pub struct Args {
    pub command: String,
    values: BTreeMap<String, String>,
}

/// Flags that take no value: present means on.
const SWITCHES: &[&str] = &["compare"];

/// Most characters of one argument; a longer one is a pasting accident.
const MAX_ARG_LEN: usize = 1 << 16;

impl Args {
    /// Splits `args` (without the program name) into a subcommand and flags,
    /// refusing flags `allowed` does not list for that subcommand.
    pub fn parse(
        args: &[String],
        allowed: impl Fn(&str) -> Option<&'static [&'static str]>,
    ) -> Result<Self, String> {
        let Some((command, rest)) = args.split_first() else {
            return Err("no command given; try `omnimod-sim help`".to_owned());
        };
        let Some(known) = allowed(command) else {
            return Err(format!(
                "unknown command '{}'; try `omnimod-sim help`",
                shorten(command)
            ));
        };
        let mut values = BTreeMap::new();
        let mut it = rest.iter();
        while let Some(flag) = it.next() {
            if flag.len() > MAX_ARG_LEN {
                return Err(format!(
                    "an argument is {} characters long; at most {MAX_ARG_LEN}",
                    flag.len()
                ));
            }
            let Some(name) = flag.strip_prefix("--") else {
                return Err(format!(
                    "unexpected argument '{}'; flags start with --",
                    shorten(flag)
                ));
            };
            let (name, inline) = match name.split_once('=') {
                Some((n, v)) => (n, Some(v.to_owned())),
                None => (name, None),
            };
            if !known.contains(&name) {
                return Err(format!("'{command}' takes no flag --{}", shorten(name)));
            }
            let value = match inline {
                Some(_) if SWITCHES.contains(&name) => {
                    return Err(format!("--{name} takes no value"));
                }
                Some(v) => v,
                None if SWITCHES.contains(&name) => "on".to_owned(),
                None => it
                    .next()
                    .cloned()
                    .ok_or_else(|| format!("--{name} needs a value"))?,
            };
            if value.len() > MAX_ARG_LEN {
                return Err(format!(
                    "--{name} is {} characters long; at most {MAX_ARG_LEN}",
                    value.len()
                ));
            }
            if values.insert(name.to_owned(), value).is_some() {
                return Err(format!("--{name} is given twice"));
            }
        }
        Ok(Self {
            command: command.clone(),
            values,
        })
    }

    /// Whether a switch (a flag without a value) is given.
    pub fn switch(&self, name: &str) -> bool {
        self.values.contains_key(name)
    }

    pub fn get(&self, name: &str) -> Option<&str> {
        self.values.get(name).map(String::as_str)
    }

    pub fn require(&self, name: &str) -> Result<&str, String> {
        self.get(name)
            .ok_or_else(|| format!("'{}' needs --{name}", self.command))
    }

    /// A finite number, if the flag is given.
    pub fn number(&self, name: &str) -> Result<Option<f64>, String> {
        self.get(name).map(|v| parse_number(name, v)).transpose()
    }

    /// A comma-separated list of finite numbers.
    pub fn numbers(&self, name: &str) -> Result<Vec<f64>, String> {
        let raw = self.require(name)?;
        raw.split(',').map(|v| parse_number(name, v)).collect()
    }

    /// The geometry: defaults, overridden by `--r`, `--w`, `--p`.
    pub fn geometry(&self, base: Geometry) -> Result<Geometry, String> {
        let g = Geometry {
            r: self.number("r")?.unwrap_or(base.r),
            w: self.number("w")?.unwrap_or(base.w),
            p: self.number("p")?.unwrap_or(base.p),
        };
        g.validate().map_err(|e| e.to_string())?;
        Ok(g)
    }

    /// `--chain I,II,...` with the geometry flags.
    pub fn chain(&self) -> Result<Chain, String> {
        let raw = self.require("chain")?;
        let types = raw
            .split(',')
            .map(|t| {
                ModuleType::parse(t).ok_or_else(|| {
                    format!(
                        "--chain: unknown module type '{}' (use I or II)",
                        shorten(t.trim())
                    )
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Chain::new(types, self.geometry(Geometry::default())?).map_err(|e| format!("--chain: {e}"))
    }

    /// `--twist VX,VY,OMEGA`.
    pub fn twist(&self) -> Result<Twist, String> {
        match self.numbers("twist")?.as_slice() {
            [vx, vy, omega] => Ok(Twist::new(*vx, *vy, *omega)),
            other => Err(format!(
                "--twist needs 3 numbers VX,VY,OMEGA, got {}",
                other.len()
            )),
        }
    }

    /// `--max-rpm R` as an enforced limit, if given.
    pub fn max_rpm(&self) -> Result<Option<MotorLimit>, String> {
        self.number("max-rpm")?
            .map(|rpm| MotorLimit::new(rpm, true).map_err(|e| format!("--max-rpm: {e}")))
            .transpose()
    }
}

fn parse_number(name: &str, raw: &str) -> Result<f64, String> {
    let v: f64 = raw
        .trim()
        .parse()
        .map_err(|_| format!("--{name}: '{}' is not a number", shorten(raw.trim())))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("--{name}: {v} is not a finite number"))
    }
}

/// Echoes user text in an error without flooding the terminal or breaking the
/// one-line rule (control characters are escaped).
pub fn shorten(s: &str) -> String {
    const MAX: usize = 40;
    let escaped: String = s.chars().take(MAX).flat_map(char::escape_debug).collect();
    if s.chars().count() > MAX {
        format!("{escaped}...")
    } else {
        escaped
    }
}
