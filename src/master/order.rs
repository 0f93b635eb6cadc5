//! The Gauss–Seidel order of a system derived from its connections and the components' declared
//! output dependencies (FMI 2.0 section 2.2.8, `<ModelStructure><Outputs>`).
//!
//! In a Gauss–Seidel step a component sees the new (t_{n+1}) outputs of the components stepped
//! before it and the old (t_n) outputs of those after it. The order therefore follows the data
//! flow: a component steps after every component that feeds it. Where connections form a loop,
//! one component of the loop must take held inputs; the one chosen is the first (in SSD order)
//! whose connected outputs do not depend on its inputs at the same instant (no direct
//! feedthrough: a state such as a position): its outputs at t_{n+1} are then exact after its own
//! step, and the components that depend on them directly (a force computed from that position)
//! step after it and give outputs consistent with it. A loop of direct-feedthrough components
//! only (an algebraic loop) is opened at its first component in SSD order.
//!
//! An output whose `<Unknown>` has no `dependencies` attribute, or that is not listed, depends on
//! every input (the FMI 2.0 default); `dependencies=""` means it depends on none.

use super::model_description::{Causality, ModelDescription};

/// Whether output `name` of `md` depends on an input of the same model at the same instant.
pub(crate) fn output_has_feedthrough(md: &ModelDescription, name: &str) -> bool {
    let Some(position) = md.variables.iter().position(|v| v.name == name) else {
        return true;
    };
    let inputs = md
        .variables
        .iter()
        .any(|v| v.class.causality == Causality::Input);
    let declared = md
        .model_structure
        .outputs
        .iter()
        .find(|u| u.index == position + 1);
    match declared.and_then(|u| u.dependencies.as_ref()) {
        None => inputs,
        Some(dependencies) => dependencies.iter().any(|&i| {
            i >= 1
                && md
                    .variables
                    .get(i - 1)
                    .is_some_and(|v| v.class.causality == Causality::Input)
        }),
    }
}

/// The order (indices into the `count` components, which are in SSD order) from the component
/// edges `(source, target)` of the connections and, per component, whether one of its connected
/// outputs has direct feedthrough (see the module documentation).
pub(crate) fn gauss_seidel_order(
    count: usize,
    edges: &[(usize, usize)],
    feedthrough: &[bool],
) -> Vec<usize> {
    let mut placed = vec![false; count];
    let mut order = Vec::with_capacity(count);
    let sources = |i: usize, placed: &[bool]| -> Vec<usize> {
        edges
            .iter()
            .filter(|(s, t)| *t == i && *s != i && !placed[*s])
            .map(|(s, _)| *s)
            .collect()
    };
    while order.len() < count {
        let ready = (0..count).find(|&i| !placed[i] && sources(i, &placed).is_empty());
        let next = ready.unwrap_or_else(|| {
            // Every unplaced component waits for another: open a loop that nothing outside it
            // feeds (each unplaced source of the candidate is reachable from it).
            let reach = |i: usize| -> Vec<bool> {
                let mut seen = vec![false; count];
                let mut stack = vec![i];
                while let Some(k) = stack.pop() {
                    for &(s, t) in edges {
                        if s == k && !placed[t] && !seen[t] {
                            seen[t] = true;
                            stack.push(t);
                        }
                    }
                }
                seen
            };
            let candidates: Vec<usize> = (0..count)
                .filter(|&i| !placed[i])
                .filter(|&i| {
                    let seen = reach(i);
                    sources(i, &placed).iter().all(|&s| seen[s])
                })
                .collect();
            candidates
                .iter()
                .copied()
                .find(|&i| !feedthrough[i])
                .or_else(|| candidates.first().copied())
                .unwrap_or_else(|| (0..count).find(|&i| !placed[i]).unwrap_or(0))
        });
        placed[next] = true;
        order.push(next);
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chain_is_stepped_in_data_flow_order() {
        // 2 -> 0 -> 1 listed as 0, 1, 2.
        assert_eq!(
            gauss_seidel_order(3, &[(2, 0), (0, 1)], &[true, true, true]),
            [2, 0, 1]
        );
    }

    #[test]
    fn a_loop_opens_at_the_component_without_feedthrough() {
        // The locomotive: the track (no feedthrough) and two drives (feedthrough), listed with a
        // drive first; the track comes first, then the drives.
        let edges = [(1, 0), (0, 1), (1, 2), (2, 1)];
        assert_eq!(
            gauss_seidel_order(3, &edges, &[true, false, true]),
            [1, 0, 2]
        );
        // An algebraic loop: SSD order.
        assert_eq!(
            gauss_seidel_order(2, &[(0, 1), (1, 0)], &[true, true]),
            [0, 1]
        );
    }

    #[test]
    fn a_downstream_component_waits_for_the_loop_that_feeds_it() {
        // 0 <-> 1 (both feedthrough) feed 2 (no feedthrough): the loop first.
        let edges = [(0, 1), (1, 0), (1, 2)];
        assert_eq!(
            gauss_seidel_order(3, &edges, &[true, true, false]),
            [0, 1, 2]
        );
    }
}
