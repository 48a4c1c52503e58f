//! Variants: an exercise's parameters drawn from a seed, so that two students see
//! different numbers and one answer key does not fit the class.
//!
//! The seed follows from the student's name and the exercise's id, so the same name
//! always gets the same variant and the teacher can recompute it. Variant 0 is the
//! exercise as written (each parameter's `default`).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::invalid;
use crate::rng::Rng;
use crate::scenario::ScenarioError;

/// Students' variants are numbered 1 to this.
pub const VARIANTS: u32 = 99;
/// Most parameters an exercise declares.
const MAX_PARAMS: usize = 16;
/// Most values a range or list offers.
const MAX_VALUES: f64 = 10_000.0;

/// One parameter: the value as written, and what the variants draw from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Param {
    /// The value the exercise as written uses.
    pub default: Value,
    /// A range: variants draw `min + step k` (k whole), at most `max`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// The range's end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    /// The range's step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<f64>,
    /// Or a list: variants draw one of these (numbers, texts or chains).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub choices: Vec<Value>,
}

/// The variant the student called `name` gets of exercise `id`: 1 to `VARIANTS`, or 0
/// (the exercise as written) for an empty name. Case and spacing do not matter.
#[must_use]
pub fn variant_of(name: &str, id: &str) -> u32 {
    let name = name
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_lowercase();
    if name.is_empty() {
        return 0;
    }
    let h = fnv1a(format!("{name}\u{0}{id}").as_bytes());
    1 + u32::try_from(h % u64::from(VARIANTS)).unwrap_or(0)
}

/// FNV-1a, 64 bits: stable across builds and machines, which `std`'s hasher is not.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

impl Param {
    fn check(&self, name: &str) -> Result<(), ScenarioError> {
        let field = format!("params.{name}");
        let name_ok = !name.is_empty()
            && name.len() <= 32
            && name.starts_with(|c: char| c.is_ascii_lowercase())
            && name
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
        if !name_ok {
            return Err(invalid(
                field,
                "a parameter's name is a-z, 0-9 and _, starting with a letter",
            ));
        }
        match (self.min, self.max, self.step, self.choices.is_empty()) {
            (None, None, None, false) => {
                if self.choices.len() as f64 > MAX_VALUES {
                    return Err(invalid(field, "too many choices"));
                }
                Ok(())
            }
            (Some(min), Some(max), Some(step), true) => {
                let ok = [min, max, step].iter().all(|v| v.is_finite())
                    && step > 0.0
                    && min <= max
                    && (max - min) / step < MAX_VALUES
                    && self.default.is_number();
                if ok {
                    Ok(())
                } else {
                    Err(invalid(
                        field,
                        "a range needs a number default and finite min <= max with a step > 0 (at most 10000 values)",
                    ))
                }
            }
            _ => Err(invalid(
                field,
                "give either min, max and step, or a list of choices",
            )),
        }
    }

    fn draw(&self, rng: &mut Rng) -> Value {
        if !self.choices.is_empty() {
            return rng.pick(&self.choices).clone();
        }
        let (Some(min), Some(max), Some(step)) = (self.min, self.max, self.step) else {
            return self.default.clone();
        };
        let count = ((max - min) / step + 1e-9).floor() as usize + 1;
        let v = min + step * rng.below(count) as f64;
        // Round away the binary noise of min + step k, so the task prints 0.3, not 0.30000000000000004.
        let v = (v * 1e9).round() / 1e9;
        serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
    }
}

/// The exercise file `template` with variant `k`'s values filled in.
pub(super) fn fill(template: &Value, k: u32) -> Result<Value, ScenarioError> {
    let raw = template
        .get("params")
        .cloned()
        .unwrap_or_else(|| Value::Object(serde_json::Map::new()));
    let params: BTreeMap<String, Param> = serde_json::from_value(raw).map_err(|e| {
        invalid(
            "params",
            crate::text::one_line(&format!("each is {{\"default\", \"min\", \"max\", \"step\"}} or {{\"default\", \"choices\"}}: {e}")),
        )
    })?;
    if params.len() > MAX_PARAMS {
        return Err(invalid(
            "params",
            format!("at most {MAX_PARAMS} parameters"),
        ));
    }
    for (name, p) in &params {
        p.check(name)?;
    }
    let id = template.get("id").and_then(Value::as_str).unwrap_or("");
    let mut rng = Rng::new(fnv1a(id.as_bytes()) ^ u64::from(k).wrapping_mul(0x9e37_79b9_7f4a_7c15));
    let values: BTreeMap<&str, Value> = params
        .iter()
        .map(|(name, p)| {
            let v = if k == 0 {
                p.default.clone()
            } else {
                p.draw(&mut rng)
            };
            (name.as_str(), v)
        })
        .collect();
    let mut out = template.clone();
    if let Value::Object(map) = &mut out {
        for (key, v) in map.iter_mut() {
            if key != "params" {
                substitute(v, &values)?;
            }
        }
    }
    if k != 0 {
        shuffle_choices(&mut out, &mut rng);
    }
    Ok(out)
}

/// Replaces `{"param": NAME, "scale": a, "offset": b}` by `b + a value`, and `{NAME}`
/// in texts by the value as written.
fn substitute(v: &mut Value, values: &BTreeMap<&str, Value>) -> Result<(), ScenarioError> {
    match v {
        Value::Object(map) if map.contains_key("param") => {
            let name = map.get("param").and_then(Value::as_str).unwrap_or("");
            let value = values
                .get(name)
                .ok_or_else(|| invalid("params", format!("'{name}' is used but not declared")))?;
            if map
                .keys()
                .any(|k| !["param", "field", "scale", "offset"].contains(&k.as_str()))
            {
                return Err(invalid(
                    "params",
                    format!(
                        "a use of '{name}' may only have \"field\", \"scale\" and \"offset\" beside it"
                    ),
                ));
            }
            let value = match map.get("field").and_then(Value::as_str) {
                Some(f) => value
                    .get(f)
                    .ok_or_else(|| invalid("params", format!("'{name}' has no field '{f}'")))?,
                None => value,
            };
            let scale = map.get("scale").and_then(Value::as_f64);
            let offset = map.get("offset").and_then(Value::as_f64);
            *v = if scale.is_none() && offset.is_none() {
                value.clone()
            } else {
                let x = value.as_f64().ok_or_else(|| {
                    invalid(
                        "params",
                        format!("'{name}' is not a number, so it cannot be scaled"),
                    )
                })?;
                let y = offset.unwrap_or(0.0) + scale.unwrap_or(1.0) * x;
                serde_json::Number::from_f64(y).map_or(Value::Null, Value::Number)
            };
            Ok(())
        }
        Value::Object(map) => map.values_mut().try_for_each(|x| substitute(x, values)),
        Value::Array(items) => items.iter_mut().try_for_each(|x| substitute(x, values)),
        Value::String(s) if s.contains('{') => {
            for (name, value) in values {
                let mark = format!("{{{name}}}");
                if s.contains(&mark) {
                    *s = s.replace(&mark, &shown(value));
                }
                if let Value::Object(fields) = value {
                    for (f, v) in fields {
                        let mark = format!("{{{name}.{f}}}");
                        if s.contains(&mark) {
                            *s = s.replace(&mark, &shown(v));
                        }
                    }
                }
            }
            Ok(())
        }
        _ => Ok(()),
    }
}

/// A value as a task prints it: numbers shortly, chains as `I-II`.
fn shown(v: &Value) -> String {
    match v {
        Value::Number(n) => n
            .as_f64()
            .map_or_else(|| n.to_string(), crate::text::short_number),
        Value::String(s) => s.clone(),
        // A chain reads I-II; a list of numbers 1.2, -3.4.
        Value::Array(items) if items.iter().all(Value::is_string) => {
            items.iter().map(shown).collect::<Vec<_>>().join("-")
        }
        Value::Array(items) => items.iter().map(shown).collect::<Vec<_>>().join(", "),
        other => other.to_string(),
    }
}

/// A variant lists a choice question's choices in its own order, so that "the answer
/// is 2" does not pass from one student to the next; the file's own attempts (the
/// solution and the wrong ones) follow their choices to the new numbers.
fn shuffle_choices(exercise: &mut Value, rng: &mut Rng) {
    let Some(Value::Array(choices)) = exercise.pointer_mut("/goal/question/choice/choices") else {
        return;
    };
    let n = choices.len();
    let mut order: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        order.swap(i, rng.below(i + 1));
    }
    let old = std::mem::take(choices);
    *choices = order.iter().filter_map(|&i| old.get(i).cloned()).collect();
    // order[new] = old, so an old choice's new number is its place in `order`.
    let renumber = |answer: &mut Value| {
        let Some(k) = answer.as_u64().and_then(|k| usize::try_from(k).ok()) else {
            return;
        };
        if let Some(new) = order.iter().position(|&o| o + 1 == k) {
            *answer = Value::from(new + 1);
        }
    };
    if let Some(a) = exercise.pointer_mut("/solution/answer") {
        renumber(a);
    }
    if let Some(Value::Array(wrong)) = exercise.get_mut("wrong") {
        for w in wrong {
            if let Some(a) = w.get_mut("answer") {
                renumber(a);
            }
        }
    }
}
