//! The designs a scenario names: its own `designs` table, the gallery and the
//! paper's two types, and writing them back.

use super::ScenarioError;
use super::validate::invalid;
use crate::chain::Chain;
use crate::design::{Design, GALLERY, ModuleKind, designs_of, kind_named};
use crate::geometry::Geometry;
use crate::module::ModuleType;
use crate::text::one_line_within;

/// Most designs a scenario may carry.
pub const MAX_DESIGNS: usize = 32;

/// Checks the `designs` table: each design admissible, each name its own and none
/// the paper's `I` or `II`.
pub(super) fn check(designs: &[Design]) -> Result<(), ScenarioError> {
    if designs.len() > MAX_DESIGNS {
        return Err(invalid(
            "designs",
            format!(
                "a scenario carries at most {MAX_DESIGNS} designs, got {}",
                designs.len()
            ),
        ));
    }
    for (i, d) in designs.iter().enumerate() {
        let at = format!("designs[{i}]");
        d.validate().map_err(|e| {
            // "wheels[1].gamma: ..." becomes "designs[0].wheels[1].gamma: ...".
            let message = e.to_string();
            match message.split_once(": ") {
                Some((field, problem)) if !field.contains(' ') => {
                    invalid(format!("{at}.{field}"), problem.to_owned())
                }
                _ => invalid(at.clone(), message),
            }
        })?;
        if ModuleType::parse(&d.name).is_some() {
            return Err(invalid(
                format!("{at}.name"),
                format!(
                    "{:?} is the paper's module; give the design another name",
                    d.name
                ),
            ));
        }
        if designs[..i].iter().any(|e| e.name == d.name) {
            return Err(invalid(
                format!("{at}.name"),
                format!("two designs are called {:?}", d.name),
            ));
        }
    }
    Ok(())
}

/// What a chain entry names: the paper's type, a design of the table, or the gallery's.
pub(super) fn resolve(
    name: &str,
    designs: &[Design],
    g: &Geometry,
    at: &str,
) -> Result<ModuleKind, ScenarioError> {
    kind_named(name, designs, g).ok_or_else(|| {
        invalid(
            at,
            format!(
                "no module called {:?}: use I, II, a design of the gallery ({}) or one in \"designs\"",
                one_line_within(name, 40),
                GALLERY[2..].join(", ")
            ),
        )
    })
}

/// A chain of named modules at geometry `g`.
pub(super) fn chain(
    names: &[String],
    designs: &[Design],
    g: Geometry,
    at: &str,
) -> Result<Chain, ScenarioError> {
    let kinds = names
        .iter()
        .enumerate()
        .map(|(i, n)| resolve(n, designs, &g, &format!("{at}[{i}]")))
        .collect::<Result<Vec<_>, _>>()?;
    Chain::new(kinds, g).map_err(|e| invalid(at, e.to_string()))
}

/// The designs `chains` use that are not the paper's, each once, for the file.
pub(super) fn used<'a>(chains: impl IntoIterator<Item = &'a Chain>) -> Vec<Design> {
    designs_of(chains.into_iter().flat_map(Chain::modules))
}

/// Each module's name, as the file writes a chain.
pub(super) fn names(chain: &Chain) -> Vec<String> {
    chain
        .modules()
        .iter()
        .map(|m| m.name().to_owned())
        .collect()
}
