//! The description's bodies by name: unique names and parents that exist and come first.

use std::collections::HashMap;

use crate::check::Checker;
use crate::scenario::{RoverDescription, ScenarioError};

/// Body names and each body's parent index, checked: unique names, parents that exist and come
/// first (so the bodies form a tree from the chassis, without loops).
pub(super) struct Names<'a> {
    pub by_name: HashMap<&'a str, usize>,
    pub parent: Vec<usize>,
}

pub(super) fn body_index<'a>(
    c: &Checker,
    d: &'a RoverDescription,
) -> Result<Names<'a>, ScenarioError> {
    if d.bodies.is_empty() {
        return Err(c.custom("rover.bodies", "[]", "a rover needs at least its chassis"));
    }
    let mut by_name = HashMap::new();
    for (i, b) in d.bodies.iter().enumerate() {
        if by_name.insert(b.name.as_str(), i).is_some() {
            return Err(c.custom(
                &format!("rover.bodies[{i}].name"),
                &b.name,
                "names a body already named: body names must be unique",
            ));
        }
    }
    let mut parent = vec![0; d.bodies.len()];
    for (i, b) in d.bodies.iter().enumerate() {
        let f = format!("rover.bodies[{i}].parent");
        match (&b.parent, i) {
            (None, 0) => {}
            (Some(p), 0) => {
                return Err(c.custom(
                    &f,
                    p,
                    "the first body is the chassis, the root: it has no parent",
                ));
            }
            (None, _) => {
                return Err(c.custom(
                    &f,
                    "None",
                    "every body but the first (the chassis) names its parent",
                ));
            }
            (Some(p), _) => {
                let Some(&k) = by_name.get(p.as_str()) else {
                    return Err(c.custom(&f, p, "names no body of the rover"));
                };
                if k >= i {
                    let looped = {
                        let mut at = k;
                        let mut steps = 0;
                        while at != i && steps <= d.bodies.len() {
                            at = match d.bodies[at].parent.as_deref().and_then(|n| by_name.get(n)) {
                                Some(&n) => n,
                                None => break,
                            };
                            steps += 1;
                        }
                        at == i
                    };
                    let why = if looped {
                        "makes a loop: following the parents leads back to this body"
                    } else {
                        "comes after this body: list every parent before its children"
                    };
                    return Err(c.custom(&f, p, why));
                }
                parent[i] = k;
            }
        }
    }
    Ok(Names { by_name, parent })
}
