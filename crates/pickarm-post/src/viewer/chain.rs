//! Which joints pose which body: the viewer's sliders work by forward kinematics along
//! one serial chain, so a mechanism is read as such a chain or not at all.
use pickarm_core::mbd::{Mechanism, PartId, SimulationResults};

/// The joints of a serial chain, ground to tip, and for every moving part the index
/// (into that list) of the last joint that carries it (`-1`: fixed to ground). `None`
/// when the mechanism is not a tree whose moved parts all hang on one chain (closed
/// loops, branches): the viewer then gets no joints to pose with.
pub(super) fn serial_chain(
    mech: &Mechanism,
    results: &SimulationResults,
) -> Option<(Vec<usize>, Vec<i64>)> {
    let nparts = mech.parts().len();
    // Adjacency: part -> (joint index, other part).
    let mut adj: Vec<Vec<(usize, usize)>> = vec![Vec::new(); nparts];
    for (k, j) in mech.joints().iter().enumerate() {
        let a = mech.marker(j.i()).part().index();
        let b = mech.marker(j.j()).part().index();
        if a == b {
            continue;
        }
        adj[a].push((k, b));
        adj[b].push((k, a));
    }
    // Breadth-first from ground: each part's path of joints with a freedom.
    let mut path: Vec<Option<Vec<usize>>> = vec![None; nparts];
    path[PartId::GROUND.index()] = Some(Vec::new());
    let mut queue = std::collections::VecDeque::from([PartId::GROUND.index()]);
    let mut tree_edges = 0usize;
    while let Some(p) = queue.pop_front() {
        let here = path[p].clone().expect("visited");
        for &(k, q) in &adj[p] {
            if path[q].is_some() {
                continue;
            }
            tree_edges += 1;
            let mut next = here.clone();
            if mech.joints()[k].freedom().is_some() {
                next.push(k);
            }
            path[q] = Some(next);
            queue.push_back(q);
        }
    }
    let joined = mech
        .joints()
        .iter()
        .filter(|j| mech.marker(j.i()).part() != mech.marker(j.j()).part())
        .count();
    if joined != tree_edges {
        return None; // a closed loop
    }
    let chain = path
        .iter()
        .flatten()
        .max_by_key(|p| p.len())
        .cloned()
        .unwrap_or_default();
    let mut carried = Vec::with_capacity(results.part_names.len());
    for name in &results.part_names {
        let id = mech.part_id(name)?;
        let p = path[id.index()].as_ref()?;
        if chain.len() < p.len() || chain[..p.len()] != p[..] {
            return None; // a branch off the chain
        }
        carried.push(p.len() as i64 - 1);
    }
    Some((chain, carried))
}
