//! Relaxed reachability: a lower bound on how many actions it takes to make a blocked action
//! available, as planners bound the distance to a goal (h_max, Bonet and Geffner 2001), so that
//! the search for an enabling plan can stop at once when none fits in the steps left, and skip
//! the states from which none does.
//!
//! The relaxation drops what an action takes away: delete effects are ignored, and so is every
//! precondition that is not a positive atom or static (negative literals over fluents,
//! disjunctions and quantifiers over fluents count as true), and the conditions of conditional
//! effects (their additions are all made). Static preconditions hold in every state alike, so
//! they are kept. The atoms true after `k` relaxed layers are then a superset of the atoms true
//! after any `k` real actions (each real step's preconditions, in a smaller state, are among the
//! relaxed ones), so the first layer in which an unmet precondition of the target holds is a
//! lower bound on the length of every real plan that makes it true. An unmet negative literal
//! must be made false by an action that can delete it: one more than the first layer in which
//! such an action is applicable. A disjunction needs one of its literals, anything else at least
//! one action. The bound is the largest of these.
//!
//! Only actions that can matter are grounded, by backward relevance from the unmet literals: the
//! actions whose effects may give (or take away) one of them, with the parameters the literal
//! fixes, then the actions that may give a positive precondition of those, and so on. An action
//! found at distance `d` from the target can only matter in the first `cap - d` layers (`cap`,
//! the most steps a plan may take), so it is grounded only there, by the join grounder over the
//! relaxed layer. The bound is exact up to `cap`: above it, it is reported as `cap + 1`.

use super::join::{Join, Order};
use super::{AtomKey, Cond, Eff, GroundAction, Grounder, ObjectId, State, T};
use std::collections::{HashMap, HashSet};
use std::rc::Rc;

/// A predicate with some arguments fixed (`None`: any object).
type Pattern = (u32, Vec<Option<ObjectId>>);

/// A schema with some parameters fixed.
type Partial = (usize, Vec<Option<ObjectId>>);

/// What the target needs of one unmet precondition conjunct.
#[derive(Debug, Clone)]
enum Goal {
    /// The atom must become true.
    Holds(AtomKey),
    /// The atom, true now, must become false: by one of these actions (indices into the
    /// relevance's actions).
    Falsified(Vec<usize>),
    /// Any one of these.
    Any(Vec<Goal>),
    /// Something must change: at least one action.
    Changed,
}

/// The relevant actions for one set of unmet conjuncts and one cap.
#[derive(Debug)]
struct Relevance {
    goals: Vec<Goal>,
    /// Each relevant action with its distance from the target (1: it gives an unmet literal).
    actions: Vec<(Partial, usize)>,
    /// The atoms worth adding to a layer, by predicate: a positive precondition of a relevant
    /// action, or a goal.
    wanted: HashMap<u32, Vec<Vec<Option<ObjectId>>>>,
}

impl Relevance {
    fn wants(&self, key: &[u32]) -> bool {
        self.wanted.get(&key[0]).is_some_and(|patterns| {
            patterns.iter().any(|p| p.iter().zip(&key[1..]).all(|(f, o)| f.is_none_or(|f| f == *o)))
        })
    }
}

/// The lower bound of one target, over as many states as a search asks about: the relevant
/// actions are worked out once for each set of unmet preconditions and cap.
#[derive(Debug)]
pub struct RelaxedBound<'g> {
    grounder: &'g Grounder,
    target: GroundAction,
    relevance: HashMap<(Vec<usize>, usize), Rc<Relevance>>,
    /// For each schema, which conjuncts the relaxation keeps: positive atoms and static ones.
    required: Vec<Vec<bool>>,
}

impl<'g> RelaxedBound<'g> {
    pub fn new(grounder: &'g Grounder, target: &GroundAction) -> Self {
        let required = grounder
            .schemas
            .iter()
            .map(|s| {
                s.conjuncts.iter().zip(&s.static_conjunct).map(|(c, st)| *st || matches!(c, Cond::Atom(..))).collect()
            })
            .collect();
        RelaxedBound { grounder, target: target.clone(), relevance: HashMap::new(), required }
    }

    /// How many actions a plan from `state` needs at least before the target is available: 0
    /// when it is, `cap + 1` when the relaxation shows that no plan of at most `cap` actions
    /// exists, and otherwise a number no larger than the length of any plan.
    pub fn steps(&mut self, state: &State, cap: usize) -> usize {
        let grounder = self.grounder;
        let assessment = grounder.assess(state, &self.target);
        if assessment.is_available() {
            return 0;
        }
        if grounder.blocked_for_ever(&assessment) {
            return cap + 1;
        }
        if cap == 0 {
            return 1;
        }
        let relevance = Rc::clone(
            self.relevance
                .entry((assessment.unmet.clone(), cap))
                .or_insert_with(|| Rc::new(relevant(grounder, &self.target, &assessment.unmet, cap))),
        );
        self.layers(state, &relevance, cap)
    }

    /// Grows relaxed layers from `state` until every goal is reached, or `cap` layers.
    fn layers(&self, state: &State, relevance: &Relevance, cap: usize) -> usize {
        let grounder = self.grounder;
        // The first layer in which each relevant action is applicable.
        let mut applicable_at: Vec<Option<usize>> = vec![None; relevance.actions.len()];
        // The least number of steps each goal needs, once the layers have reached it.
        let mut reached: Vec<Option<usize>> = vec![None; relevance.goals.len()];
        let mut layer = state.clone();
        let mut binding = Vec::new();
        for k in 0..=cap {
            // Layer `k` holds what `k` relaxed steps can reach; a goal not reached by now needs
            // more than `k` steps.
            for (goal, reached) in relevance.goals.iter().zip(&mut reached) {
                if reached.is_none() {
                    *reached = goal_reached(goal, k, &layer, &applicable_at);
                }
            }
            if reached.iter().all(Option::is_some) {
                return reached.iter().flatten().copied().max().unwrap_or(0).min(cap + 1);
            }
            if k == cap {
                break;
            }
            let mut added: HashSet<AtomKey> = HashSet::new();
            let mut newly_applicable = false;
            // The actions one step from the target first: only they give a goal atom or take
            // one away, so when they reach every goal, the next layer's goals are known and the
            // farther actions (often one per object of a type: "grasp any graspable") need not
            // be grounded at all.
            for near in [true, false] {
                for (index, ((schema, fixed), distance)) in relevance.actions.iter().enumerate() {
                    // An action `distance` steps from the target matters only where that many
                    // steps are still left.
                    if (*distance == 1) != near || *distance > cap - k {
                        continue;
                    }
                    let effects = &grounder.schemas[*schema].effects;
                    let slots = grounder.schemas[*schema].var_names.len();
                    let mut any = false;
                    let required = &self.required[*schema];
                    Join::new(grounder, &layer, *schema, required, Order::Selective).run(fixed, &mut |args| {
                        any = true;
                        binding.clear();
                        binding.extend_from_slice(args);
                        binding.resize(slots.max(args.len()), 0);
                        for effect in effects {
                            relaxed_adds(grounder, effect, &mut binding, &mut |key| {
                                if relevance.wants(&key) && !layer.contains(&key) {
                                    added.insert(key);
                                }
                            });
                        }
                        true
                    });
                    if any && applicable_at[index].is_none() {
                        applicable_at[index] = Some(k);
                        newly_applicable = true;
                    }
                }
                if near {
                    let holds = |key: &AtomKey| layer.contains(key) || added.contains(key);
                    let next: Option<Vec<usize>> = relevance
                        .goals
                        .iter()
                        .zip(&reached)
                        .map(|(goal, reached)| {
                            reached.or_else(|| goal_reached_with(goal, k + 1, &holds, &applicable_at))
                        })
                        .collect();
                    if let Some(next) = next {
                        return next.into_iter().max().unwrap_or(0).min(cap + 1);
                    }
                }
            }
            if added.is_empty() && !newly_applicable {
                // The next layers are this one again: what is not reached never will be.
                break;
            }
            for key in added {
                layer.make_true(key);
            }
        }
        cap + 1
    }
}

/// How many steps a goal needs at least, if the layers so far have reached it: a goal atom
/// that holds in the current layer needs as many steps as the layer's index (the caller checks
/// every layer in turn), an atom to make false one more than the first layer in which an
/// action that can delete it is applicable.
fn goal_reached(goal: &Goal, k: usize, layer: &State, applicable_at: &[Option<usize>]) -> Option<usize> {
    goal_reached_with(goal, k, &|key| layer.contains(key), applicable_at)
}

/// [`goal_reached`] with the layer's atoms given by `holds`.
fn goal_reached_with(
    goal: &Goal,
    k: usize,
    holds: &dyn Fn(&AtomKey) -> bool,
    applicable_at: &[Option<usize>],
) -> Option<usize> {
    match goal {
        Goal::Holds(key) => holds(key).then_some(k),
        Goal::Falsified(actions) => actions.iter().filter_map(|&a| applicable_at[a]).min().map(|k| k + 1),
        Goal::Any(parts) => parts.iter().filter_map(|p| goal_reached_with(p, k, holds, applicable_at)).min(),
        Goal::Changed => Some(1),
    }
}

/// The additions of one ground action with its conditions ignored: conditional additions are
/// all made, and quantified ones for every object of the variables' types.
fn relaxed_adds(grounder: &Grounder, effect: &Eff, binding: &mut Vec<ObjectId>, out: &mut dyn FnMut(AtomKey)) {
    match effect {
        Eff::Add(p, args) => {
            out(std::iter::once(*p).chain(args.iter().map(|a| Grounder::resolve(a, binding))).collect());
        }
        Eff::Del(..) => {}
        Eff::When(_, effects) => {
            for e in effects {
                relaxed_adds(grounder, e, binding, out);
            }
        }
        Eff::Forall(vars, effects) => {
            if effects.iter().any(adds_something) {
                grounder.quantify(vars, 0, binding, &mut |g, bnd| {
                    for e in effects {
                        relaxed_adds(g, e, bnd, out);
                    }
                    false
                });
            }
        }
    }
}

fn adds_something(effect: &Eff) -> bool {
    match effect {
        Eff::Add(..) => true,
        Eff::Del(..) => false,
        Eff::When(_, effects) | Eff::Forall(_, effects) => effects.iter().any(adds_something),
    }
}

/// The goals of the unmet conjuncts and the actions relevant to them within `cap` steps.
fn relevant(grounder: &Grounder, target: &GroundAction, unmet: &[usize], cap: usize) -> Relevance {
    let schema = &grounder.schemas[target.schema];
    let binding = grounder.new_binding(target.schema, &target.args);
    let ground = |p: u32, args: &[T]| -> AtomKey {
        std::iter::once(p).chain(args.iter().map(|a| Grounder::resolve(a, &binding))).collect()
    };
    let mut search = Backward { grounder, cap, actions: Vec::new(), known: HashMap::new(), patterns: HashSet::new() };
    let mut wanted_goals: Vec<Pattern> = Vec::new();
    let mut literal = |cond: &Cond, search: &mut Backward| -> Option<Goal> {
        match cond {
            Cond::Atom(p, args) => {
                let key = ground(*p, args);
                wanted_goals.push((*p, key[1..].iter().map(|&o| Some(o)).collect()));
                Some(Goal::Holds(key))
            }
            Cond::Not(inner) => match inner.as_ref() {
                Cond::Atom(p, args) => {
                    let key = ground(*p, args);
                    let pattern = (*p, key[1..].iter().map(|&o| Some(o)).collect());
                    Some(Goal::Falsified(search.achievers(&pattern, false, 0)))
                }
                _ => None,
            },
            _ => None,
        }
    };
    let mut goals = Vec::new();
    for &c in unmet {
        let goal = match &schema.conjuncts[c] {
            Cond::Or(parts) => {
                // Every part is false now. Static parts stay false: they are left out.
                let parts: Option<Vec<Goal>> = parts
                    .iter()
                    .filter(|p| !super::only_static(p, &grounder.static_predicates))
                    .map(|p| literal(p, &mut search))
                    .collect();
                parts.map_or(Goal::Changed, Goal::Any)
            }
            cond => literal(cond, &mut search).unwrap_or(Goal::Changed),
        };
        goals.push(goal);
    }
    for pattern in &wanted_goals {
        search.achievers(pattern, true, 0);
    }
    search.run();
    let mut wanted: HashMap<u32, Vec<Vec<Option<ObjectId>>>> = HashMap::new();
    for (p, args) in search.patterns.into_iter().chain(wanted_goals) {
        wanted.entry(p).or_default().push(args);
    }
    Relevance { goals, actions: search.actions, wanted }
}

/// Backward relevance: actions by distance, and the patterns of atoms they need.
struct Backward<'g> {
    grounder: &'g Grounder,
    cap: usize,
    actions: Vec<(Partial, usize)>,
    known: HashMap<Partial, usize>,
    /// The positive preconditions of the actions found (all but those at distance `cap`, whose
    /// preconditions are only ever looked up in the state itself).
    patterns: HashSet<Pattern>,
}

impl Backward<'_> {
    /// Records the actions whose effects may make an atom of `pattern` true (`add`) or false,
    /// at `distance + 1`; returns their indices.
    fn achievers(&mut self, pattern: &Pattern, add: bool, distance: usize) -> Vec<usize> {
        let mut found = Vec::new();
        if distance >= self.cap {
            return found;
        }
        let grounder = self.grounder;
        for (index, schema) in grounder.schemas.iter().enumerate() {
            let arity = schema.params.len();
            for effect in &schema.effects {
                leaves(effect, add, &mut |p, args| {
                    if p != pattern.0 {
                        return;
                    }
                    let mut fixed: Vec<Option<ObjectId>> = vec![None; arity];
                    let unifies = args.iter().zip(&pattern.1).all(|(t, want)| match (t, want) {
                        (_, None) => true,
                        (T::Obj(o), Some(w)) => o == w,
                        (T::Var(v), Some(w)) if *v < arity => match fixed[*v] {
                            Some(existing) => existing == *w,
                            None => {
                                fixed[*v] = Some(*w);
                                true
                            }
                        },
                        // A quantified variable of the effect: any object.
                        (T::Var(_), Some(_)) => true,
                    });
                    if unifies
                        && fixed.iter().enumerate().all(|(i, f)| f.is_none_or(|o| grounder.fits(o, &schema.params[i])))
                    {
                        found.push(self.record((index, fixed), distance + 1));
                    }
                });
            }
        }
        found.sort_unstable();
        found.dedup();
        found
    }

    fn record(&mut self, partial: Partial, distance: usize) -> usize {
        if let Some(&index) = self.known.get(&partial) {
            return index;
        }
        let index = self.actions.len();
        self.known.insert(partial.clone(), index);
        self.actions.push((partial, distance));
        index
    }

    /// Follows the positive preconditions of the actions found, breadth first, so that each
    /// action is found at its least distance.
    fn run(&mut self) {
        let mut next = 0;
        while next < self.actions.len() {
            let ((schema, fixed), distance) = self.actions[next].clone();
            next += 1;
            if distance >= self.cap {
                continue;
            }
            let s = &self.grounder.schemas[schema];
            for (c, cond) in s.conjuncts.iter().enumerate() {
                let Cond::Atom(p, args) = cond else { continue };
                if s.static_conjunct[c] {
                    continue;
                }
                let pattern: Pattern = (
                    *p,
                    args.iter()
                        .map(|a| match a {
                            T::Obj(o) => Some(*o),
                            T::Var(v) => fixed.get(*v).copied().flatten(),
                        })
                        .collect(),
                );
                if self.patterns.insert(pattern.clone()) {
                    self.achievers(&pattern, true, distance);
                }
            }
        }
    }
}

/// Calls `visit` with the predicate and arguments of every addition (`add`) or deletion in an
/// effect, conditional and quantified ones included.
fn leaves(effect: &Eff, add: bool, visit: &mut dyn FnMut(u32, &[T])) {
    match effect {
        Eff::Add(p, args) if add => visit(*p, args),
        Eff::Del(p, args) if !add => visit(*p, args),
        Eff::Add(..) | Eff::Del(..) => {}
        Eff::When(_, effects) | Eff::Forall(_, effects) => effects.iter().for_each(|e| leaves(e, add, visit)),
    }
}
