//! [`label_modes`]: the class label of every mode of a result, and their summary.

use super::Labeller;
use crate::ModeSet;
use crate::modes::Classes;

/// Label every mode of `set` from its scene (modes keep `null` where no label can be
/// computed, or when the set has no scene) and summarize the labels in `set.classes`
/// (left `None` when no mode could be labelled).
pub fn label_modes(set: &mut ModeSet) {
    let Some(scene) = set.scene.as_ref() else {
        return;
    };
    let labeller = Labeller::new(scene);
    for mode in &mut set.modes {
        mode.class = labeller.label(&mode.states);
    }
    let labels: Vec<Option<String>> = set.modes.iter().map(|m| m.class.clone()).collect();
    set.classes = labels
        .iter()
        .any(Option::is_some)
        .then(|| Classes::of(&labels));
}
