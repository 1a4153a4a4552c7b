//! The explanation pipeline of the paper (section IV, Fig. 3): four searches in the robot's
//! models, in the flowchart's order, ending in one of five divergences.
//!
//! 1. object database: is the object's class known?            no -> `D_GO`
//! 2. action graph, available actions: can it be done now?      yes -> `FD`
//! 3. world model: is an instance of the class observed?        no -> `D_SO`
//! 4. action graph, blocked actions: is it blocked?             yes -> `D_SA`, no -> `D_GA`
//!
//! Language is matched to symbols by an [`Oracle`]; every index it returns is checked. When the
//! oracle fails, the pipeline runs again on the embedded lexical oracle and says so
//! (`degraded`). Beyond the paper: a reference that fits several classes or instances equally
//! well gets a clarifying question (also when several instances are each blocked by their own
//! state), a place the person names ("the book on the armchair", "the glass by the kettle")
//! picks the instance by the world model's relations and the twin's positions, and a blocked
//! action comes with what would enable it.

use crate::graph::{Assessment, GroundAction, ObjectId};
use crate::lexical::{LexicalOracle, place_of, result_descriptions};
use crate::naming::{Namer, capitalise, join_and};
use crate::oracle::{Candidate, Choice, MatchKind, ObjectPhrase, Oracle, OracleError, checked, choose_checked};
use crate::pddl::{EffectItem, Term};
use crate::plan::{already_done, enabling_actions};
use crate::scene::Scene;
use crate::wire::{Divergence, Explanation, TraceStep};
use std::ops::ControlFlow;
use thiserror::Error;

/// The longest query the pipeline reads, in characters.
pub const MAX_QUERY_CHARS: usize = 2000;

/// How the pipeline runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ExplainOptions {
    /// Offer the scene's dictionary of uncommon symbols to the oracle and use it for names
    /// (`false` is experiment B2's ablation).
    pub use_dictionary: bool,
    /// The longest enabling sequence searched for a blocked action.
    pub max_enabling_steps: usize,
}

impl Default for ExplainOptions {
    fn default() -> Self {
        ExplainOptions { use_dictionary: true, max_enabling_steps: 3 }
    }
}

/// A query the pipeline refuses to read.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum QueryError {
    #[error("the query is empty")]
    Empty,
    #[error("the query is {length} characters long; at most {MAX_QUERY_CHARS} are accepted")]
    TooLong { length: usize },
    #[error("{count} answers were given; at most {MAX_ANSWERS} are accepted")]
    TooManyAnswers { count: usize },
    #[error("an answer is {length} characters long; at most {MAX_PHRASE_CHARS} are accepted")]
    AnswerTooLong { length: usize },
}

/// Checks the answers of a continued turn before any work is done on them.
pub fn check_answers(answers: &[String]) -> Result<(), QueryError> {
    if answers.len() > MAX_ANSWERS {
        return Err(QueryError::TooManyAnswers { count: answers.len() });
    }
    if let Some(long) = answers.iter().map(|a| a.chars().count()).find(|&n| n > MAX_PHRASE_CHARS) {
        return Err(QueryError::AnswerTooLong { length: long });
    }
    Ok(())
}

/// Checks a query's size before any work is done on it.
pub fn check_query(query: &str) -> Result<(), QueryError> {
    if query.trim().is_empty() {
        return Err(QueryError::Empty);
    }
    let length = query.chars().count();
    if length > MAX_QUERY_CHARS {
        return Err(QueryError::TooLong { length });
    }
    Ok(())
}

/// Explains why the robot does not offer what the query asks about. When `oracle` fails, the
/// embedded lexical oracle answers and the result is marked `degraded`.
pub fn explain(
    scene: &Scene,
    query: &str,
    oracle: &mut dyn Oracle,
    options: ExplainOptions,
) -> Result<Explanation, QueryError> {
    explain_answered(scene, query, &[], oracle, options)
}

/// The most answers to clarifying questions one turn may carry.
pub const MAX_ANSWERS: usize = 8;

/// [`explain`], continuing a turn in which the robot asked back: `answers` are the person's
/// choices, in the order the questions were asked, each one of the `candidates` offered (a
/// class, an instance id, a ground action). A question takes the first answer among its own
/// candidates; an answer that fits no question is ignored and the trace says so, so a stale or
/// forged answer can only ever pick something the question itself offered.
pub fn explain_answered(
    scene: &Scene,
    query: &str,
    answers: &[String],
    oracle: &mut dyn Oracle,
    options: ExplainOptions,
) -> Result<Explanation, QueryError> {
    check_query(query)?;
    check_answers(answers)?;
    match Pipeline::new(scene, oracle, options, answers).run(query) {
        Ok(explanation) => Ok(explanation),
        Err(failure) => {
            let mut lexical = LexicalOracle::new();
            let mut explanation = match Pipeline::new(scene, &mut lexical, options, answers).run(query) {
                Ok(e) => e,
                Err(second) => unanswerable(&second),
            };
            explanation.degraded = true;
            explanation.degraded_reason = Some(failure.to_string());
            Ok(explanation)
        }
    }
}

fn unanswerable(error: &OracleError) -> Explanation {
    Explanation {
        divergence: None,
        query_action: None,
        query_object: None,
        action: None,
        object_class: None,
        object_instance: None,
        blocked_action: None,
        unmet_preconditions: Vec::new(),
        explanation: format!("I could not read the question: {error}"),
        oracle: "lexical".into(),
        degraded: true,
        degraded_reason: None,
        available_action: None,
        enabling_actions: Vec::new(),
        candidates: Vec::new(),
        trace: Vec::new(),
    }
}

/// What step 1 found for one object phrase.
#[derive(Debug, Clone)]
enum Class {
    Known(String),
    Unknown,
    /// Several classes fit equally well and none (or several) of them has an instance.
    Ambiguous {
        classes: Vec<String>,
        observed: bool,
    },
}

struct Object {
    phrase: ObjectPhrase,
    class: Class,
}

/// What the query is about once its classes and skills are known.
struct Target {
    /// The primary phrase's class, when it is known.
    class: Option<String>,
    /// Its instances, narrowed to the place the person named.
    instances: Option<Vec<ObjectId>>,
    /// The instances of the other phrases that a skill's parameters take.
    secondary: Vec<Vec<ObjectId>>,
    /// Whether the query names an object at all.
    has_object: bool,
}

/// The twin's nearest instance is clearly the nearest when the next one is this many times
/// farther, and this many metres.
const CLEARLY_NEARER: f64 = 1.3;
const NEARER_BY_M: f64 = 0.15;

struct Pipeline<'a> {
    scene: &'a Scene,
    oracle: &'a mut dyn Oracle,
    options: ExplainOptions,
    namer: Namer<'a>,
    trace: Vec<TraceStep>,
    /// The person's answers to questions asked earlier in this turn, and which were taken.
    answers: &'a [String],
    taken: Vec<bool>,
    /// Phrases beside the object that name nothing known ("on standby", "to Grandma"): words of
    /// the action, offered with it to the skills.
    left_out: Vec<ObjectPhrase>,
    /// The query's words as the sentence reader sees them.
    query_words: Vec<String>,
    /// The skills of the object that name a part or content of it the person named ("the pins"
    /// for `unpin`): the action is one of them.
    part_skills: Vec<String>,
    /// That part's head, and whether the query takes it out or puts it in.
    part_word: String,
    part_removed: Option<bool>,
    /// "Turn the suction off" for `stop_suction`: the skills without parameters that the
    /// object phrase names, when it names no class (a device the domain models only as a state
    /// of the room).
    device_skills: Vec<String>,
}

/// A skill chosen with less confidence than this is a guess by meaning alone (no word of the
/// phrase names it): taken only when no narrower or wider tier of skills has one named.
const GUESS_CONFIDENCE: f32 = 0.4;

/// Phrases longer than this are cut before they reach an oracle.
const MAX_PHRASE_CHARS: usize = 120;

impl<'a> Pipeline<'a> {
    fn new(scene: &'a Scene, oracle: &'a mut dyn Oracle, options: ExplainOptions, answers: &'a [String]) -> Self {
        Pipeline {
            scene,
            oracle,
            options,
            namer: Namer::new(scene, options.use_dictionary),
            trace: Vec::new(),
            answers,
            taken: vec![false; answers.len()],
            left_out: Vec::new(),
            query_words: Vec::new(),
            part_skills: Vec::new(),
            part_word: String::new(),
            part_removed: None,
            device_skills: Vec::new(),
        }
    }

    /// The first answer not yet taken that is one of `options` (a question's candidates).
    fn answer_among(&mut self, options: &[String]) -> Option<String> {
        let index = (0..self.answers.len()).find(|&i| !self.taken[i] && options.contains(&self.answers[i]))?;
        self.taken[index] = true;
        Some(self.answers[index].clone())
    }

    fn note(&mut self, step: u8, model: &str, finding: String) {
        self.trace.push(TraceStep { step, model: model.to_owned(), finding });
    }

    fn blank(&self, query_action: Option<String>, query_object: Option<String>) -> Explanation {
        Explanation {
            divergence: None,
            query_action,
            query_object,
            action: None,
            object_class: None,
            object_instance: None,
            blocked_action: None,
            unmet_preconditions: Vec::new(),
            explanation: String::new(),
            oracle: self.oracle.name().to_owned(),
            degraded: false,
            degraded_reason: None,
            available_action: None,
            enabling_actions: Vec::new(),
            candidates: Vec::new(),
            trace: Vec::new(),
        }
    }

    fn choose(&mut self, kind: MatchKind, phrase: &str, candidates: &[Candidate]) -> Result<Vec<usize>, OracleError> {
        let phrase: String = phrase.chars().take(MAX_PHRASE_CHARS).collect();
        choose_checked(self.oracle, kind, &phrase, candidates)
    }

    fn class_candidates(&self) -> Vec<Candidate> {
        class_candidates(self.scene, self.options.use_dictionary)
    }

    /// The skills, each also described by what it changes (its effects), so that a skill named
    /// in a room's own words is found by its result ("inflate" for `pump_up`).
    fn action_candidates(&self) -> Vec<Candidate> {
        let mut candidates = action_candidates(self.scene, self.options.use_dictionary);
        for (candidate, schema) in candidates.iter_mut().zip(&self.scene.domain.actions) {
            candidate.descriptions.extend(result_descriptions(schema));
            if self.oracle.reads_word_by_word() && crate::lexical::changes_whole_state(schema, &self.scene.domain.types)
            {
                candidate.descriptions.push(crate::lexical::WHOLE_STATE.to_owned());
            }
        }
        candidates
    }

    /// Whether the skill named `symbol` takes one of `instances` as a parameter.
    fn takes_any(&self, symbol: &str, instances: &[ObjectId]) -> bool {
        let grounder = &self.scene.grounder;
        grounder
            .schema(symbol)
            .is_some_and(|s| instances.iter().any(|&i| !grounder.parameters_accepting(s, i).is_empty()))
    }

    /// Whether `phrase` names one of `offered` skills surely (not by a guess).
    fn surely_named(&mut self, phrase: &str, offered: &[Candidate]) -> Result<bool, OracleError> {
        if offered.is_empty() {
            return Ok(false);
        }
        let phrase: String = phrase.chars().take(MAX_PHRASE_CHARS).collect();
        Ok(match self.oracle.choose(MatchKind::Action, &phrase, offered)? {
            Choice::One { confidence, .. } => confidence >= GUESS_CONFIDENCE,
            Choice::Several(_) => true,
            Choice::NoMatch => false,
        })
    }

    fn has_instances(&self, class: &str) -> bool {
        self.scene.instances_of(class).next().is_some()
    }

    fn instances(&self, class: &str) -> Vec<ObjectId> {
        self.scene.instances_of(class).filter_map(|i| self.scene.grounder.object(&i.id)).collect()
    }

    /// Step 1 for one phrase.
    fn match_class(&mut self, phrase: &ObjectPhrase, candidates: &[Candidate]) -> Result<Class, OracleError> {
        let chosen = self.choose(MatchKind::ObjectClass, &phrase.text, candidates)?;
        let classes: Vec<String> = chosen.iter().map(|&i| candidates[i].symbol.clone()).collect();
        Ok(match classes.as_slice() {
            [] => Class::Unknown,
            [one] => Class::Known(one.clone()),
            _ => {
                // A person saying "the grow light" among lights means the class of that very
                // name (`grow_light`), not another light (`festoon_lights`).
                let said: Vec<String> = phrase.text.split_whitespace().map(str::to_lowercase).collect();
                let named: Vec<&String> =
                    classes.iter().filter(|c| said.len() > 1 && crate::lexical::tokens(c) == said).collect();
                if let [one] = named.as_slice() {
                    return Ok(Class::Known((*one).clone()));
                }
                // A person saying "the mug" where one kind of mug is in sight means that one.
                let observed: Vec<String> = classes.iter().filter(|c| self.has_instances(c)).cloned().collect();
                match observed.as_slice() {
                    [one] => Class::Known(one.clone()),
                    [] => Class::Ambiguous { classes, observed: false },
                    // The question this asks may have been answered already.
                    _ => match self.answer_among(&observed) {
                        Some(answer) => {
                            self.note(
                                1,
                                "object_database",
                                format!("the person chose {answer} for \"{}\"", phrase.text),
                            );
                            Class::Known(answer)
                        }
                        None => Class::Ambiguous { classes: observed, observed: true },
                    },
                }
            }
        })
    }

    /// The paper's flowchart, one step a method: the query read (step 0), the object database
    /// (step 1), the skill the action phrase names, the available actions (step 2), the world
    /// model (step 3) and the blocked actions (step 4).
    fn run(mut self, query: &str) -> Result<Explanation, OracleError> {
        self.query_words = crate::lexical::text_words(query);
        let (action_phrase, phrases) = self.read(query)?;
        let mut out = self.blank(action_phrase.clone(), phrases.first().map(|p| p.text.clone()));
        let objects = match self.object_database(&out, phrases)? {
            ControlFlow::Break(answer) => return Ok(answer),
            ControlFlow::Continue(objects) => objects,
        };
        let Some(action_phrase) = action_phrase else {
            // Nothing to ask about an object the robot has not seen: say so first.
            if let Some(unseen) = self.not_observed(&mut out, &objects) {
                return Ok(unseen);
            }
            return Ok(self.ask_for_action(out, &objects));
        };
        let schemas = self.skills(&mut out, &action_phrase, &objects)?;
        let target = self.target(&mut out, &objects, &schemas)?;
        let searches = self.searches(&schemas, &target);
        if let Some(available) = self.available(&out, &searches, &target) {
            return Ok(available);
        }
        if let Some(unseen) = self.not_observed(&mut out, &objects) {
            return Ok(unseen);
        }
        if let (Some(class), Some(instances)) = (&target.class, &target.instances) {
            self.note(3, "world_model", format!("{} instance(s) of {class}", instances.len()));
        }
        Ok(self.blocked(out, &searches, &schemas, &action_phrase, &target))
    }

    /// Step 0: the query's action phrase and object phrases, the object the question is about
    /// first (the first one not introduced as a source or a tool).
    fn read(&mut self, query: &str) -> Result<(Option<String>, Vec<ObjectPhrase>), OracleError> {
        let parts = self.oracle.read_query(query)?;
        let mut action_phrase = parts.action.map(|a| a.chars().take(MAX_PHRASE_CHARS).collect::<String>());
        let mut phrases = parts.objects;
        phrases.iter_mut().for_each(|p| p.text = p.text.chars().take(MAX_PHRASE_CHARS).collect());
        phrases.retain(|p| !p.text.trim().is_empty());
        // The embedded reader may take a verb it knows only from the wide vocabulary for an
        // object ("latch the gate", "press play on the keyboard"): a first phrase of one such
        // word that names no class, before another phrase, belongs to the action when the query
        // has none or the word is in a skill's name.
        let in_skill_name =
            |w: &str| self.scene.domain.actions.iter().any(|a| a.name.split(['_', '-']).any(|x| x == w));
        if self.oracle.reads_word_by_word()
            && phrases.len() >= 2
            && phrases[0].role.is_none()
            && let [word] = phrases[0].text.split_whitespace().collect::<Vec<_>>().as_slice()
            && (action_phrase.is_none() || in_skill_name(word))
            && crate::lexical::Lexicon::embedded().is_any_verb(word)
        {
            let word = (*word).to_owned();
            let candidates = self.class_candidates();
            if self.choose(MatchKind::ObjectClass, &word, &candidates)?.is_empty() {
                action_phrase = Some(match action_phrase {
                    Some(a) => format!("{a} {word}"),
                    None => word,
                });
                phrases.remove(0);
            }
        }
        if let Some(primary) =
            phrases.iter().position(|p| !matches!(p.role.as_deref(), Some("from" | "with" | "using" | "by")))
        {
            let p = phrases.remove(primary);
            phrases.insert(0, p);
        }
        self.note(
            0,
            "query",
            format!(
                "action {}, object{} {}",
                action_phrase.as_deref().map_or("none".into(), |a| format!("\"{a}\"")),
                if phrases.len() > 1 { "s" } else { "" },
                if phrases.is_empty() {
                    "none".to_owned()
                } else {
                    phrases.iter().map(|p| format!("\"{}\"", p.text)).collect::<Vec<_>>().join(", ")
                }
            ),
        );
        Ok((action_phrase, phrases))
    }

    /// Step 1: each phrase's class in the object database; `D_GO` for one that matches none, a
    /// question back when several observed classes fit equally well.
    fn object_database(
        &mut self,
        out: &Explanation,
        phrases: Vec<ObjectPhrase>,
    ) -> Result<ControlFlow<Explanation, Vec<Object>>, OracleError> {
        let class_candidates = self.class_candidates();
        let mut objects = Vec::new();
        for phrase in phrases {
            if self.oracle.reads_word_by_word() && self.persons_body(&phrase.text) {
                self.note(1, "object_database", format!("\"{}\" is the person's own: no object of mine", phrase.text));
                self.left_out.push(phrase);
                continue;
            }
            let class = self.match_class(&phrase, &class_candidates)?;
            let class = self.placed_class(&phrase, class)?;
            let finding = match &class {
                Class::Known(c) => format!("\"{}\" is the known class {c}", phrase.text),
                Class::Unknown => format!("\"{}\" matches no class", phrase.text),
                Class::Ambiguous { classes, .. } => format!("\"{}\" may be any of {}", phrase.text, classes.join(", ")),
            };
            self.note(1, "object_database", finding);
            objects.push(Object { phrase, class });
        }
        if self.oracle.reads_word_by_word() {
            self.contents_named(&mut objects, &class_candidates)?;
            self.part_owner(&mut objects, &class_candidates, out.query_action.clone())?;
            self.aspect_owner(&mut objects, &class_candidates)?;
        }
        // Another phrase than the one the question is about that names no object the robot knows
        // ("give the teddy *to Mia*", "move the chair *into the sun*", "dust the rolling pin
        // *with flour*", "seal the scaler up *in its pouch*") is a person, a place, a purpose, a
        // supply or a part the models do not tell apart: the question is about the object it
        // knows, and the phrase is left out as words of the action. Only the object the question
        // is about makes the answer `D_GO`.
        let lexicon = crate::lexical::Lexicon::embedded();
        if self.oracle.reads_word_by_word() && objects.first().is_some_and(|o| !matches!(o.class, Class::Unknown)) {
            let primary_class = match objects.first().map(|o| &o.class) {
                Some(Class::Known(c)) => c.clone(),
                _ => String::new(),
            };
            let primary_instances = self.instances(&primary_class);
            let mut kept = Vec::new();
            for (i, mut o) in objects.into_iter().enumerate() {
                // "Get the screenwash out of *the boot*": a place that names no class, whose head
                // the predicates or skills of one other thing name, is that thing.
                if i > 0 && matches!(o.class, Class::Unknown) && o.phrase.role.is_some() {
                    let head = o.phrase.text.split_whitespace().next_back().unwrap_or("").to_lowercase();
                    let head =
                        lexicon.base_form(&head, crate::lexical::Pos::Noun).unwrap_or_else(|| lexicon.lemma(&head));
                    if let Some(c) = (head.len() >= 3).then(|| self.owner_named_by_symbols(&head)).flatten()
                        && c != primary_class
                    {
                        self.note(
                            1,
                            "object_database",
                            format!("\"{}\" is a part of {c}: my models name it for {c}", o.phrase.text),
                        );
                        o.class = Class::Known(c);
                    }
                }
                // "Put the mug *into the kitchen cabinet*", "lift the bailer *onto the shelf*",
                // "why isn't the peg bag *on the line*?": a household thing the object is moved
                // into or onto by a verb of moving things or when a skill relates the object to
                // another thing (or that is put in or on) is an object the action needs; unknown,
                // it makes the answer `D_GO` (the paper's dictionary ablation). Otherwise ("slice
                // the lemon *into wedges*") it is a result or a state, words of the action.
                // Whether a skill relates the primary object to another thing (a second
                // parameter); asked only of a phrase moved into or onto.
                let relates_primary = |p: &Self| {
                    p.scene
                        .domain
                        .actions
                        .iter()
                        .any(|a| a.parameters.len() >= 2 && p.takes_any(&a.name, &primary_instances))
                };
                let destination = || {
                    let verb = out.query_action.as_deref().and_then(|a| a.split_whitespace().next()).unwrap_or("");
                    let verb = lexicon.base_form(verb, crate::lexical::Pos::Verb).unwrap_or_else(|| verb.to_owned());
                    let head = o.phrase.text.split_whitespace().next_back().unwrap_or("");
                    let role = o.phrase.role.as_deref().unwrap_or("");
                    let putting = verb.is_empty() || lexicon.needs_place(&verb);
                    // A verb that moves a thing, said as such (not one WordNet only relates).
                    let moving = lexicon
                        .concepts(&verb)
                        .iter()
                        .any(|(c, w)| *w >= 1.0 && ["grasp", "place", "insert", "move"].contains(c));
                    lexicon.is_noun(&lexicon.lemma(head))
                        && ((["into", "onto"].contains(&role) && (moving || relates_primary(self)))
                            || (putting && ["in", "inside", "on"].contains(&role)))
                };
                if i > 0 && matches!(o.class, Class::Unknown) && !destination() {
                    self.note(1, "object_database", format!("\"{}\" is no object I know: left out", o.phrase.text));
                    self.left_out.push(o.phrase);
                } else {
                    kept.push(o);
                }
            }
            objects = kept;
        }
        if self.oracle.reads_word_by_word()
            && let Some(first) = objects.first()
            && matches!(first.class, Class::Unknown)
        {
            let skills = self.device_skills_named(&first.phrase.text);
            if !skills.is_empty() && self.action_names_one_of(out.query_action.as_deref(), &skills)? {
                let device = objects.remove(0);
                self.note(
                    1,
                    "object_database",
                    format!(
                        "\"{}\" is no object of mine: my models know it only through {}",
                        device.phrase.text,
                        skills.join(", ")
                    ),
                );
                self.device_skills = skills;
            }
        }
        if let Some(unknown) = objects.iter().find(|o| matches!(o.class, Class::Unknown)) {
            let mut answer = out.clone();
            answer.divergence = Some(Divergence::GeneralObject);
            answer.explanation = unknown_object_words(&unknown.phrase.text, out.query_action.as_deref());
            return Ok(ControlFlow::Break(self.finish(answer)));
        }
        // Only the object the question is about is asked about; another phrase that fits several
        // observed classes ("off the hook") stands for all of them, and the skills' parameters
        // choose.
        if let Some((phrase, classes)) = objects.first().and_then(|o| match &o.class {
            Class::Ambiguous { classes, observed: true } => Some((o.phrase.text.clone(), classes.clone())),
            _ => None,
        }) {
            // "Mist my hair with the empty bottle": of the classes the phrase fits, the one
            // thing the action's verb names a skill of is meant.
            if let Some(class) = self.class_the_verb_takes(out.query_action.as_deref(), &classes)? {
                self.note(
                    1,
                    "object_database",
                    format!("\"{phrase}\" is {class}: the only one of them the action is a skill of"),
                );
                objects[0].class = Class::Known(class);
                return Ok(ControlFlow::Continue(objects));
            }
            let names: Vec<String> = classes.iter().map(|c| format!("the {}", self.namer.class(c))).collect();
            let mut answer = out.clone();
            answer.explanation = format!("Which {phrase} do you mean: {}?", join_or(&names));
            answer.candidates = classes;
            self.note(1, "object_database", "several classes fit equally well: asking".into());
            return Ok(ControlFlow::Break(self.finish(answer)));
        }
        Ok(ControlFlow::Continue(objects))
    }

    /// "The tin *of sardines*", "the pot *of basil*": a first phrase that fits several classes
    /// alike, followed by a phrase introduced by "of" that names one of them, means that one.
    fn contents_named(&mut self, objects: &mut Vec<Object>, candidates: &[Candidate]) -> Result<(), OracleError> {
        let [first, second, ..] = objects.as_slice() else { return Ok(()) };
        let Class::Known(named) = second.class.clone() else { return Ok(()) };
        if second.phrase.role.as_deref() != Some("of") || matches!(first.class, Class::Unknown) {
            return Ok(());
        }
        let text = first.phrase.text.clone();
        let fits = self.choose(MatchKind::ObjectClass, &text, candidates)?;
        if fits.len() < 2 || !fits.iter().any(|&i| candidates[i].symbol == named) {
            return Ok(());
        }
        let mut contents = objects.remove(1);
        self.note(1, "object_database", format!("\"{text} of {}\" is {named}", contents.phrase.text));
        contents.phrase =
            ObjectPhrase { text: format!("{text} of {}", contents.phrase.text), role: objects[0].phrase.role.take() };
        objects[0] = contents;
        Ok(())
    }

    /// Whether the action phrase names one of `skills` surely (not by a guess): "turn the
    /// suction off" names `stop_suction`, "pass me the suction" none.
    fn action_names_one_of(&mut self, action: Option<&str>, skills: &[String]) -> Result<bool, OracleError> {
        let Some(action) = action else { return Ok(false) };
        // The verb alone: the device's word is in every one of its skills.
        let offered: Vec<Candidate> =
            self.action_candidates().into_iter().filter(|c| skills.contains(&c.symbol)).collect();
        self.surely_named(action, &offered)
    }

    /// The one class among `classes` that a skill the action phrase names (surely, not by a
    /// guess) takes as a parameter. Embedded matcher only.
    fn class_the_verb_takes(
        &mut self,
        action: Option<&str>,
        classes: &[String],
    ) -> Result<Option<String>, OracleError> {
        let Some(action) = action.filter(|_| self.oracle.reads_word_by_word()) else { return Ok(None) };
        let candidates = self.action_candidates();
        let mut taking = Vec::new();
        for class in classes {
            let instances = self.instances(class);
            let offered: Vec<Candidate> =
                candidates.iter().filter(|c| self.takes_any(&c.symbol, &instances)).cloned().collect();
            if self.surely_named(action, &offered)? {
                taking.push(class.clone());
            }
        }
        Ok(match taking.as_slice() {
            [one] => Some(one.clone()),
            _ => None,
        })
    }

    /// "Blow dry *my hair*", "spritz *her fringe*": a part of the body said with a possessive
    /// is the person's, not a thing the robot acts on as an object of its own.
    fn persons_body(&self, phrase: &str) -> bool {
        let lexicon = crate::lexical::Lexicon::embedded();
        let words: Vec<String> = phrase.split_whitespace().map(str::to_lowercase).collect();
        let (Some(first), Some(head)) = (words.first(), words.last()) else { return false };
        if !lexicon.has_class(head, crate::lexical::WordClass::Body) {
            return false;
        }
        self.query_words.windows(2).any(|pair| {
            pair[1] == *first && matches!(pair[0].as_str(), "my" | "her" | "his" | "your" | "their" | "our")
        })
    }

    /// The skills without parameters whose name, or a predicate without arguments they
    /// need or change, has a noun of the phrase among its words ("the suction" for
    /// `stop_suction` and `(suction_on)`, "the dehumidifier" for `dehumidifier_off`).
    fn device_skills_named(&self, phrase: &str) -> Vec<String> {
        let lexicon = crate::lexical::Lexicon::embedded();
        let forms = |w: &str| {
            let w = w.to_lowercase();
            let base = lexicon.base_form(&w, crate::lexical::Pos::Noun).unwrap_or_else(|| lexicon.lemma(&w));
            [w, base]
        };
        // The thing itself, not where it is ("the darts *behind the bar*").
        let said: Vec<&str> = phrase
            .split_whitespace()
            .take_while(|w| !lexicon.is_preposition(w) && !lexicon.has_class(w, crate::lexical::WordClass::Locative))
            .collect();
        let Some((head, modifiers)) = said.split_last() else { return Vec::new() };
        let head = forms(head);
        // A modifier names the device only before a head that is a device ("the *extractor*
        // fan"), not before a thing of its own ("the *bar* stool").
        let device_head =
            head.iter().any(|h| ["device", "machine", "appliance"].iter().any(|g| lexicon.is_kind_of(h, g)));
        let mut words: Vec<String> = head.into_iter().filter(|w| w.len() >= 3).collect();
        if device_head {
            words.extend(modifiers.iter().filter(|w| w.len() >= 3 && !lexicon.is_modifier(w)).flat_map(|w| forms(w)));
        }
        if words.is_empty() {
            return Vec::new();
        }
        let named = |symbol: &str| symbol.split(['_', '-']).any(|part| words.iter().any(|w| w == part));
        let nullary: Vec<&str> =
            self.scene.domain.predicates.iter().filter(|p| p.parameters.is_empty()).map(|p| p.name.as_str()).collect();
        self.scene
            .domain
            .actions
            .iter()
            .filter(|a| a.parameters.is_empty())
            .filter(|a| named(&a.name) || predicates_of(a).into_iter().any(|p| nullary.contains(&p) && named(p)))
            .map(|a| a.name.clone())
            .collect()
    }

    /// The skills that take an instance of `class` and whose name has `word` among its words,
    /// alone or after a prefix of two letters (`unpin` for "pin", `raise_cot_side` for
    /// "side").
    fn skills_naming(&self, class: &str, word: &str) -> Vec<String> {
        let instances = self.instances(class);
        let kinds = KindsOf::new(word);
        self.scene
            .domain
            .actions
            .iter()
            .filter(|a| {
                crate::lexical::tokens(&a.name).iter().any(|t| names_word(t, word) || kinds.names(t))
                    && self.takes_any(&a.name, &instances)
            })
            .map(|a| a.name.clone())
            .collect()
    }

    /// The one class whose observed instances a predicate or a skill of one parameter takes,
    /// when the predicate's or skill's name has `word` among its words (as [`names_word`]
    /// reads them): "the boot" of the car for `(boot_open ?c - car)` and `open_boot`, "the
    /// subtitles" of the television for `(subtitles_on ?v)`. `None` when no such symbol is
    /// declared or the things they take are of several classes.
    fn owner_named_by_symbols(&self, word: &str) -> Option<String> {
        let domain = &self.scene.domain;
        let grounder = &self.scene.grounder;
        let types: Vec<&str> = domain
            .predicates
            .iter()
            .map(|p| (&p.name, &p.parameters))
            .chain(domain.actions.iter().map(|a| (&a.name, &a.parameters)))
            .filter(|(name, parameters)| {
                parameters.len() == 1 && crate::lexical::tokens(name).iter().any(|t| names_word(t, word))
            })
            .flat_map(|(_, parameters)| parameters.iter().flat_map(|p| p.types.iter().map(String::as_str)))
            .collect();
        if types.is_empty() {
            return None;
        }
        let mut classes: Vec<&str> = self
            .scene
            .instances
            .iter()
            .filter(|i| grounder.object(&i.id).is_some_and(|o| types.iter().any(|t| grounder.object_has_type(o, t))))
            .map(|i| i.class.as_str())
            .collect();
        classes.sort_unstable();
        classes.dedup();
        match classes.as_slice() {
            [one] => Some((*one).to_owned()),
            _ => None,
        }
    }

    /// Whether the action phrase or the role of the thing says the part is taken out (`Some(true)`)
    /// or put in (`Some(false)`).
    fn part_direction(action_phrase: Option<&str>, role: Option<&str>) -> Option<bool> {
        let lexicon = crate::lexical::Lexicon::embedded();
        let words: Vec<&str> = action_phrase.unwrap_or("").split_whitespace().collect();
        let particles = words.get(1..).unwrap_or(&[]);
        // "*Un*do the lock", "*un*fasten the strap": a verb that reverses another verb.
        let reversing = words.first().and_then(|v| v.strip_prefix("un")).is_some_and(|v| {
            v.len() >= 2
                && lexicon.is_any_verb(&lexicon.base_form(v, crate::lexical::Pos::Verb).unwrap_or_else(|| v.to_owned()))
        });
        if reversing
            || role.is_some_and(|r| SOURCE_ROLES.contains(&r))
            || particles.iter().any(|p| matches!(*p, "out" | "off"))
        {
            Some(true)
        } else if role.is_some_and(|r| matches!(r, "in" | "into" | "inside" | "onto")) {
            Some(false)
        } else if role == Some("on")
            && (particles.contains(&"back")
                || words.first().is_some_and(|v| {
                    lexicon.needs_place(
                        &lexicon.base_form(v, crate::lexical::Pos::Verb).unwrap_or_else(|| (*v).to_owned()),
                    )
                }))
        {
            // "Put the lid back *on* the bin": put on, not the lid where it is ("the drawer on
            // the chest").
            Some(false)
        } else {
            None
        }
    }

    /// "Take the *pins* out of the cotton", "open the *drawer* on the sewing chest", "put the *cot
    /// side* back up": a first phrase that names no class, attached to a known thing (a later
    /// phrase, or the noun before its head), when a skill of that thing names the phrase's head
    /// (`unpin`, `open_drawer`, `raise_cot_side`): the thing is the object, and the part or
    /// content goes with the action, which is one of those skills. Embedded matcher only.
    fn part_owner(
        &mut self,
        objects: &mut Vec<Object>,
        candidates: &[Candidate],
        action: Option<String>,
    ) -> Result<(), OracleError> {
        let lexicon = crate::lexical::Lexicon::embedded();
        let Some(first) = objects.first() else { return Ok(()) };
        let words: Vec<String> = first.phrase.text.split_whitespace().map(str::to_lowercase).collect();
        let Some((head, before)) = words.split_last() else { return Ok(()) };
        let head = lexicon.base_form(head, crate::lexical::Pos::Noun).unwrap_or_else(|| lexicon.lemma(head));
        if head.len() < 3 {
            return Ok(());
        }
        // A known class only by what it has ("the padlock" of a "bench with a padlock") or by
        // a relation of its head alone ("bolt" for a roll of bags): no word of its own names it.
        let named_by_relation = |class: &str| {
            candidates.iter().find(|c| c.symbol == class).is_some_and(|c| {
                // A description's words up to its first preposition: what the thing has
                // ("cold frame *with a glass lid*") is no name of it.
                let own = crate::lexical::tokens(class).into_iter().chain(c.descriptions.iter().flat_map(|d| {
                    d.split_whitespace()
                        .map(str::to_lowercase)
                        .take_while(|w| !lexicon.is_preposition(w))
                        .collect::<Vec<_>>()
                }));
                !own.map(|w| lexicon.base_form(&w, crate::lexical::Pos::Noun).unwrap_or_else(|| lexicon.lemma(&w)))
                    .any(|w| w == head)
            })
        };
        // "Stick some paper in the printer": a phrase that fits several classes none of which
        // is in sight is a content of a later thing whose skill names it (`load_paper`).
        let unseen_kinds = matches!(first.class, Class::Ambiguous { observed: false, .. });
        let loose = match &first.class {
            Class::Unknown | Class::Ambiguous { observed: false, .. } => None,
            Class::Known(c) => Some(c.clone()),
            Class::Ambiguous { .. } => return Ok(()),
        };
        // "Oil the chain on the bike" with a spare chain in the database but none in the world:
        // a class with no instance gives way to a present thing whose skill names the part.
        let absent = loose.as_deref().is_some_and(|l| !self.has_instances(l));
        // "Wipe the paint off the knife", "wash the mud off the bike": a verb of cleaning acts on
        // the thing what it removes is taken from (Levin's "wipe" verbs), so that thing is the
        // object.
        let verb = action.as_deref().and_then(|a| a.split_whitespace().next()).unwrap_or("");
        let verb = lexicon.base_form(verb, crate::lexical::Pos::Verb).unwrap_or_else(|| verb.to_owned());
        let cleaning = lexicon.concepts(&verb).iter().any(|(c, w)| *c == CLEANING && *w >= 1.0);
        let owner = objects.iter().enumerate().skip(1).find_map(|(k, o)| match &o.class {
            Class::Known(c)
                if o.phrase.role.as_deref().is_none_or(|r| ATTACHED_ROLES.contains(&r))
                    && loose.as_deref().is_none_or(|l| l == c || named_by_relation(l) || absent) =>
            {
                let skills = self.skills_naming(c, &head);
                // "The glass doors on the bookcase": a part (`part` in the lexicon) that names no
                // class stands for the thing it is on, whether or not a skill names it.
                // A part word that names a known class only by a relation ("straps" of a strip
                // light) is the part too.
                let part =
                    loose.as_deref().is_none_or(named_by_relation) && o.phrase.role.is_some() && lexicon.is_part(&head);
                // An absent class gives way only to a skill that names the part, or to a part
                // word that names that class only by a relation ("the lens on the enlarger" is
                // no contact printing frame).
                if absent && skills.is_empty() && !part {
                    return None;
                }
                let wiped = loose.is_none()
                    && cleaning
                    && o.phrase.role.as_deref().is_some_and(|r| SOURCE_ROLES.contains(&r))
                    && self.has_instances(c);
                (!skills.is_empty() || ((part || wiped) && !unseen_kinds)).then_some((k, skills))
            }
            _ => None,
        });
        let (owner, skills) = match owner {
            Some((k, skills)) => {
                let mut owner = objects.remove(k);
                self.part_removed = Self::part_direction(action.as_deref(), owner.phrase.role.as_deref());
                owner.phrase.role = None;
                (owner, skills)
            }
            None if unseen_kinds => return Ok(()),
            None => {
                // "the cot side": the noun before the head names the thing.
                let mut found = None;
                if !before.is_empty() && (loose.is_none() || absent) {
                    let phrase = ObjectPhrase { text: before.join(" "), role: first.phrase.role.clone() };
                    if let Class::Known(c) = self.match_class(&phrase, candidates)? {
                        let skills = self.skills_naming(&c, &head);
                        // "the kiln door": a part the lexicon knows stands for the thing before it.
                        let part = loose.is_none() && lexicon.is_part(&head) && self.has_instances(&c);
                        if !skills.is_empty() || part {
                            found = Some((Object { phrase, class: Class::Known(c) }, skills));
                        }
                    }
                }
                // "Open the boot", "turn the subtitles off": the one thing whose predicates or
                // skills name the part.
                // A noun before the head makes a thing of its own ("the *pressure* washer"), not
                // the part ("the *front* tyres").
                let kind_of_its_own =
                    before.iter().any(|w| !lexicon.is_modifier(w) && !lexicon.is_adjective(&lexicon.lemma(w)));
                if found.is_none()
                    && loose.is_none()
                    && !kind_of_its_own
                    && let Some(c) = self.owner_named_by_symbols(&head)
                {
                    let skills = self.skills_naming(&c, &head);
                    let phrase = ObjectPhrase { text: self.namer.class(&c), role: first.phrase.role.clone() };
                    found = Some((Object { phrase, class: Class::Known(c) }, skills));
                }
                let Some(found) = found else { return Ok(()) };
                self.part_removed = Self::part_direction(action.as_deref(), None);
                found
            }
        };
        self.part_word = head;
        let part = objects.remove(0);
        let named =
            if skills.is_empty() { String::new() } else { format!(" that my skill {} names", skills.join(" or ")) };
        self.note(
            1,
            "object_database",
            format!(
                "\"{}\" is a part or content of \"{}\"{named}: the question is about it",
                part.phrase.text, owner.phrase.text
            ),
        );
        self.left_out.push(ObjectPhrase { text: part.phrase.text, role: None });
        self.part_skills = skills;
        objects.insert(0, owner);
        Ok(())
    }

    /// "Change the *channel* on the TV", "turn the *treadmill speed* up", "read a *chapter* of the
    /// book": a first phrase that matches no class (or several) and is headed by a noun of a
    /// setting, a measure or a content (`aspect` in the lexicon) is about the thing it belongs
    /// to: a later phrase that names a known class, else (when it matched none) the words before
    /// its head. The aspect's words go
    /// with the action, for a skill that names them ("change_channel").
    fn aspect_owner(&mut self, objects: &mut Vec<Object>, candidates: &[Candidate]) -> Result<(), OracleError> {
        let lexicon = crate::lexical::Lexicon::embedded();
        // A noun of a setting that also names a thing ("volume", a book) among several classes
        // is a setting too when a later phrase names a known thing.
        let Some(first) = objects.first().filter(|o| matches!(o.class, Class::Unknown | Class::Ambiguous { .. }))
        else {
            return Ok(());
        };
        let unknown = matches!(first.class, Class::Unknown);
        let words: Vec<&str> = first.phrase.text.split_whitespace().collect();
        let Some((head, before)) = words.split_last() else { return Ok(()) };
        if !lexicon.is_aspect(head) {
            return Ok(());
        }
        let (head, before) = (head.to_string(), before.join(" "));
        if let Some(owner) = objects.iter().skip(1).position(|o| matches!(o.class, Class::Known(_))) {
            let aspect = objects.remove(0);
            // "The channel *on* the TV": the preposition says whose setting it is, not where
            // the action puts anything.
            let mut owner = objects.remove(owner);
            owner.phrase.role = None;
            self.note(
                1,
                "object_database",
                format!(
                    "\"{}\" is a setting or a part of \"{}\": the question is about it",
                    aspect.phrase.text, owner.phrase.text
                ),
            );
            self.left_out.push(aspect.phrase);
            objects.insert(0, owner);
            return Ok(());
        }
        if before.is_empty() || !unknown {
            return Ok(());
        }
        let phrase = ObjectPhrase { text: before, role: first.phrase.role.clone() };
        let class = self.match_class(&phrase, candidates)?;
        if matches!(class, Class::Known(_)) {
            self.note(
                1,
                "object_database",
                format!("\"{}\" is a setting of \"{}\": the question is about it", first.phrase.text, phrase.text),
            );
            self.left_out.push(ObjectPhrase { text: head, role: None });
            objects[0] = Object { phrase, class };
        }
        Ok(())
    }

    /// "The cabinet by the crate", when an oak and a pine cabinet both fit "cabinet": the
    /// place the phrase names picks the class whose instance is there (by the world model's
    /// relations or the twin's positions), when it is one class only.
    fn placed_class(&mut self, phrase: &ObjectPhrase, class: Class) -> Result<Class, OracleError> {
        let Class::Ambiguous { classes, observed: true } = &class else { return Ok(class) };
        let Some(place) = place_of(&phrase.text) else { return Ok(class) };
        let landmarks = self.landmarks(&place.landmark)?;
        if landmarks.is_empty() {
            return Ok(class);
        }
        let all: Vec<ObjectId> = classes.iter().flat_map(|c| self.instances(c)).collect();
        let (placed, how) = self.placed(&all, &landmarks, place.nearby);
        if placed.is_empty() || placed.len() == all.len() {
            return Ok(class);
        }
        let mut of: Vec<&String> = classes
            .iter()
            .filter(|c| {
                self.scene.instances_of(c).any(|i| placed.iter().any(|&p| self.scene.grounder.object_name(p) == i.id))
            })
            .collect();
        of.dedup();
        match of.as_slice() {
            [one] => {
                let one = (*one).clone();
                self.note(1, "object_database", format!("\"{}\" is {one} by {how}", phrase.text));
                Ok(Class::Known(one))
            }
            _ => Ok(class),
        }
    }

    /// Which skills the action phrase names. The prepositions of the objects belong to the verb
    /// too: "take ... out of" is `take_out`, "put ... in" is `place_in`, "put ... on" is `place`.
    fn skills(
        &mut self,
        out: &mut Explanation,
        action_phrase: &str,
        objects: &[Object],
    ) -> Result<Vec<usize>, OracleError> {
        let action_candidates = self.action_candidates();
        let switched = self.switching(action_phrase, objects);
        let mut with_roles = switched.clone().unwrap_or_else(|| action_phrase.to_owned());
        for role in objects.iter().filter_map(|o| o.phrase.role.as_deref()) {
            if !with_roles.split_whitespace().any(|w| w == role) {
                with_roles.push(' ');
                with_roles.push_str(role);
            }
        }
        for p in &self.left_out {
            with_roles.push(' ');
            if let Some(role) = &p.role {
                with_roles.push_str(role);
                with_roles.push(' ');
            }
            with_roles.push_str(&p.text);
        }
        // The narrowest tier whose skill a word names; a guess by meaning alone among the skills
        // that take the object before a named skill that cannot take it.
        let mut chosen = Vec::new();
        let mut guess = None;
        let tiers = self.skill_tiers(&action_candidates, objects);
        let transfer = self.transfer_skill(&action_candidates, &tiers, objects, action_phrase);
        let last = tiers.len().saturating_sub(1);
        for (k, tier) in tiers.into_iter().enumerate() {
            if k == last && k > 0 && guess.is_some() {
                break;
            }
            let offered: Vec<Candidate> = tier.iter().map(|&i| action_candidates[i].clone()).collect();
            let phrase: String = with_roles.chars().take(MAX_PHRASE_CHARS).collect();
            // One question per tier: the choice is checked here, not asked again.
            match self.oracle.choose(MatchKind::Action, &phrase, &offered)? {
                Choice::One { index, confidence } if confidence < GUESS_CONFIDENCE => {
                    guess = guess.or_else(|| tier.get(index).copied());
                }
                choice => {
                    chosen = checked(choice, offered.len())?.into_iter().map(|i| tier[i]).collect();
                }
            }
            // "pop the trowel in the crate", "take the trowel out of the crate": a verb of
            // putting or taking that names no skill relating the two things means the one skill
            // that does.
            if k == 0 && chosen.is_empty() && transfer.is_some() {
                chosen.extend(transfer);
                break;
            }
            if !chosen.is_empty() {
                break;
            }
        }
        if chosen.is_empty()
            && let Some(g) = guess
        {
            chosen.push(g);
        }
        // "Turn the whirlpool *off*": of a device's skills, the ones that leave its state of the
        // room as the particle says (made true for "on", false for "off").
        if chosen.len() > 1 && !self.device_skills.is_empty() {
            let on = action_phrase.split_whitespace().any(|w| w == "on");
            let off = action_phrase.split_whitespace().any(|w| w == "off");
            if on != off {
                let actions = &self.scene.domain.actions;
                let agrees = |i: &usize| {
                    actions.iter().find(|a| a.name == action_candidates[*i].symbol).is_some_and(|a| {
                        a.effects.iter().any(|e| match e {
                            EffectItem::Add(atom) => atom.args.is_empty() && on,
                            EffectItem::Del(atom) => atom.args.is_empty() && off,
                            _ => false,
                        })
                    })
                };
                let kept: Vec<usize> = chosen.iter().copied().filter(agrees).collect();
                if !kept.is_empty() {
                    chosen = kept;
                }
            }
        }
        // "Why won't the printer print?" between `start_print` and `cancel_print`: a skill
        // whose name undoes or ends what the others do, when the person says no such word, is
        // not what they ask for.
        if chosen.len() > 1 && self.oracle.reads_word_by_word() {
            let lexicon = crate::lexical::Lexicon::embedded();
            let reversal = |w: &str| lexicon.has_class(w, crate::lexical::WordClass::Reversal);
            let said_reversal = self
                .query_words
                .iter()
                .any(|w| reversal(w) || lexicon.base_form(w, crate::lexical::Pos::Verb).is_some_and(|b| reversal(&b)));
            if !said_reversal {
                let kept: Vec<usize> = chosen
                    .iter()
                    .copied()
                    .filter(|&i| !crate::lexical::tokens(&action_candidates[i].symbol).iter().any(|w| reversal(w)))
                    .collect();
                if !kept.is_empty() && kept.len() < chosen.len() {
                    chosen = kept;
                }
            }
        }
        let said = switched.as_deref().unwrap_or(action_phrase);
        if let Some(own) = self.own_skill(&action_candidates, objects, said, &chosen) {
            chosen = vec![own];
        }
        if !self.part_skills.is_empty() {
            chosen = self.part_skill(&action_candidates, action_phrase, chosen)?;
        }
        if let [only] = chosen.as_slice()
            && let Some(inverse) = self.undoing_skill(&action_candidates, objects, *only)
        {
            self.note(
                2,
                "action_graph",
                format!(
                    "\"{action_phrase}\" takes off or undoes: {} rather than {}",
                    action_candidates[inverse].symbol, action_candidates[*only].symbol
                ),
            );
            chosen = vec![inverse];
        }
        // "Set the alarm clock for seven": a verb of putting said with no place and no particle
        // names no skill that puts the thing somewhere (one of two parameters or more).
        if self.place_unsaid(action_phrase, objects) {
            let actions = &self.scene.domain.actions;
            chosen.retain(|&i| {
                actions.iter().find(|a| a.name == action_candidates[i].symbol).is_none_or(|a| a.parameters.len() < 2)
            });
        }
        let schemas: Vec<usize> =
            chosen.into_iter().filter_map(|i| self.scene.grounder.schema(&action_candidates[i].symbol)).collect();
        let schema_names: Vec<String> =
            schemas.iter().map(|&s| self.scene.grounder.schema_name(s).to_owned()).collect();
        self.note(
            2,
            "action_graph",
            if schemas.is_empty() {
                format!("\"{action_phrase}\" matches none of my skills")
            } else {
                format!("\"{action_phrase}\" is my skill {}", schema_names.join(" or "))
            },
        );
        if let [only] = schema_names.as_slice() {
            out.action = Some(only.clone());
        }
        Ok(schemas)
    }

    /// "Take the padlock *off*", "*unscrew* the cap", "*undo* the latch": when the query says it
    /// takes a thing off or undoes it and the one skill chosen makes a state of the object true
    /// that another skill of the object makes false, that other skill. Embedded matcher only.
    fn undoing_skill(&self, candidates: &[Candidate], objects: &[Object], chosen: usize) -> Option<usize> {
        if !self.oracle.reads_word_by_word() {
            return None;
        }
        let lexicon = crate::lexical::Lexicon::embedded();
        let undoing = self.query_words.iter().any(|w| {
            w == "off"
                || w == "remove"
                || (w.starts_with("un") && w.len() > 4 && lexicon.is_any_verb(&lexicon.lemma(w)) && {
                    let rest = &w[2..];
                    lexicon.is_any_verb(rest) || lexicon.is_any_verb(&lexicon.lemma(rest))
                })
        });
        if !undoing {
            return None;
        }
        let Some(Object { class: Class::Known(class), .. }) = objects.first() else { return None };
        let primary = self.instances(class);
        let actions = &self.scene.domain.actions;
        let schema_of = |i: usize| actions.iter().find(|a| a.name == candidates[i].symbol);
        let takes = |i: usize| self.takes_any(&candidates[i].symbol, &primary);
        // The one-argument states a skill makes true (`true`) or false of its objects.
        let states = |a: &crate::pddl::ActionSchema| -> Vec<(String, bool)> {
            a.effects
                .iter()
                .filter_map(|e| match e {
                    EffectItem::Add(t) if t.args.len() == 1 => Some((t.predicate.clone(), true)),
                    EffectItem::Del(t) if t.args.len() == 1 => Some((t.predicate.clone(), false)),
                    _ => None,
                })
                .collect()
        };
        let this = schema_of(chosen)?;
        // A name that says undoing: `remove_padlock`, `uncap`, `unlatch_store`.
        let undoing_name = |name: &str| {
            crate::lexical::tokens(name).iter().any(|w| {
                w == "remove"
                    || w == "off"
                    || (w.starts_with("un") && w.len() > 4 && {
                        let rest = &w[2..];
                        lexicon.is_any_verb(rest) || lexicon.is_any_noun(rest)
                    })
            })
        };
        if undoing_name(&this.name) {
            return None;
        }
        let made: Vec<(String, bool)> = states(this);
        let inverses: Vec<usize> = (0..candidates.len())
            .filter(|&i| i != chosen && takes(i))
            .filter(|&i| {
                schema_of(i).is_some_and(|a| {
                    undoing_name(&a.name) && states(a).iter().any(|(p, m)| made.iter().any(|(q, n)| p == q && m != n))
                })
            })
            .collect();
        match inverses.as_slice() {
            [one] => Some(*one),
            _ => None,
        }
    }

    /// "Switch the kiln off" for `kiln_down`, "lift the lid off the crate" for
    /// `lift_crate_lid`: when no skill is named that takes the object, the one skill of the
    /// object's own that the query's other words name (a word of its name or of what it makes
    /// true or false), or whose effect leaves a state of the object as the phrase's particle on
    /// or off says (made true, made false). Embedded matcher only.
    fn own_skill(
        &self,
        candidates: &[Candidate],
        objects: &[Object],
        action_phrase: &str,
        chosen: &[usize],
    ) -> Option<usize> {
        if !self.oracle.reads_word_by_word() {
            return None;
        }
        let first = objects.first()?;
        let Class::Known(class) = &first.class else { return None };
        let primary = self.instances(class);
        let takes = |i: usize| self.takes_any(&candidates[i].symbol, &primary);
        if primary.is_empty() || chosen.iter().any(|&i| takes(i)) {
            return None;
        }
        let lexicon = crate::lexical::Lexicon::embedded();
        let lemma = |w: &str| {
            lexicon
                .base_form(w, crate::lexical::Pos::Verb)
                .or_else(|| lexicon.base_form(w, crate::lexical::Pos::Noun))
                .unwrap_or_else(|| w.to_owned())
        };
        // The words that say the thing itself name no skill of it apart.
        let mut object_words: Vec<String> =
            first.phrase.text.split_whitespace().map(|w| lemma(&w.to_lowercase())).collect();
        object_words.extend(crate::lexical::tokens(class).iter().map(|w| lemma(w)));
        let said: Vec<String> = self
            .query_words
            .iter()
            .map(|w| lemma(w))
            .filter(|w| w.len() > 2 && lexicon.is_content_word(w) && !object_words.contains(w))
            .collect();
        let verb = action_phrase.split_whitespace().next().map(&lemma).unwrap_or_default();
        // "Give the comb a wash": a light verb whose object named the action says no skill
        // (`give_to_client`).
        let said: Vec<String> = said
            .into_iter()
            .filter(|w| *w == verb || !lexicon.has_class(w, crate::lexical::WordClass::Light))
            .collect();
        // The particles of the phrasal verb said ("pop it *up*"), which name a skill whose own
        // verb, if any, is near the verb said.
        let particles: Vec<&str> = action_phrase.split_whitespace().skip(1).collect();
        let particle = particles.iter().copied().find(|w| matches!(*w, "on" | "off"));
        let var_of = |t: &Term| matches!(t, Term::Var(_));
        let directions: Vec<&str> = self
            .query_words
            .iter()
            .map(String::as_str)
            .filter(|w| matches!(*w, "on" | "off" | "up" | "down" | "in" | "out"))
            .collect();
        let mut scored: Vec<(usize, usize)> = Vec::new();
        for i in (0..candidates.len()).filter(|&i| takes(i)) {
            let Some(schema) = self.scene.domain.actions.iter().find(|a| a.name == candidates[i].symbol) else {
                continue;
            };
            let name = crate::lexical::tokens(&schema.name);
            let mut words: Vec<String> = name.iter().map(|w| lemma(w)).collect();
            // The verbs of its name beside the object's words (`charge` of `charge_radio`).
            let verbs: Vec<String> = name
                .iter()
                .filter(|w| !object_words.contains(&lemma(w)) && lexicon.is_content_word(w) && lexicon.is_verb(w))
                .map(|w| lemma(w))
                .collect();
            let (mut makes, mut ends) = (false, false);
            // A switch: its one effect is a state of its object, and its name no verb of its own
            // (`kiln_up`, not `charge_radio`).
            let switch = verbs.is_empty()
                && matches!(schema.effects.as_slice(), [EffectItem::Add(a) | EffectItem::Del(a)]
                if a.args.len() == 1 && a.args.iter().all(var_of));
            for e in &schema.effects {
                let (atom, add) = match e {
                    EffectItem::Add(a) => (a, true),
                    EffectItem::Del(a) => (a, false),
                    _ => continue,
                };
                // What it makes true or false of one of its objects, not the arm's own state.
                if atom.args.len() == 1 && atom.args.iter().all(var_of) {
                    words.extend(crate::lexical::tokens(&atom.predicate).iter().map(|w| lemma(w)));
                    if add {
                        makes = true;
                    } else {
                        ends = true;
                    }
                }
            }
            let mut score = said.iter().filter(|w| words.contains(w)).collect::<std::collections::HashSet<_>>().len();
            // "Pop the lid up": a particle that the skill's effects contradict (it makes "lid
            // up" false) does not name it.
            // "Put the blind down" for `lower_blind`, which makes `(blind_up ?b)` false: the
            // particle's agreement counts whether or not the skill's verb is near the one said.
            let agrees = particle_agrees(schema, &particles);
            let near_verb = verbs.iter().all(|v| *v == verb || lexicon.verb_similarity(&verb, v) >= 0.5);
            let in_name = if agrees != Some(false) && near_verb {
                particles.iter().filter(|p| words.iter().any(|w| w == *p)).count()
            } else {
                0
            };
            // Not when its name says a part the query does not ("put the chair down" is not
            // `lower_footrest`).
            let part_unsaid = name.iter().skip(1).any(|w| {
                let w = lemma(w);
                !object_words.contains(&w)
                    && !said.contains(&w)
                    && lexicon.is_content_word(&w)
                    && lexicon.is_any_noun(&w)
            });
            let agreeing = agrees == Some(true) && !part_unsaid;
            score += in_name.max(usize::from(agreeing));
            // "Get the lid *off* the crate", read as opening the crate: with no particle in the
            // action, a direction word of the query tells apart two skills its other words name
            // alike (`remove_lid` makes `(lid_off ?c)` true, `replace_lid` false).
            if score > 0 && particles.is_empty() && particle_agrees(schema, &directions) == Some(true) {
                score += 1;
            }
            score += if !switch {
                0
            } else {
                match particle {
                    Some("on") => usize::from(makes && !ends),
                    Some("off") => usize::from(ends && !makes),
                    _ => 0,
                }
            };
            scored.push((i, score));
        }
        let best = scored.iter().map(|&(_, s)| s).max().filter(|&s| s > 0)?;
        let top: Vec<usize> = scored.iter().filter(|&&(_, s)| s == best).map(|&(i, _)| i).collect();
        let [only] = top.as_slice() else { return None };
        Some(*only)
    }

    /// The skills among those that name the part or content said, narrowed by the direction
    /// the query says (out or in): the one the action phrase's verb names among them, else all;
    /// those that leave the state as a particle says, if any.
    fn part_skill(
        &mut self,
        candidates: &[Candidate],
        phrase: &str,
        chosen: Vec<usize>,
    ) -> Result<Vec<usize>, OracleError> {
        let mut naming: Vec<usize> =
            (0..candidates.len()).filter(|&i| self.part_skills.contains(&candidates[i].symbol)).collect();
        // "Take the pins *out of* the cotton", "pop batteries *in*": taking the part out is a
        // skill that makes a state of it false (`unpin` deletes `(pinned ?f)`), putting it in one
        // that makes one true.
        if let Some(removed) = self.part_removed {
            let part = self.part_word.clone();
            let directed: Vec<usize> = naming
                .iter()
                .copied()
                .filter(|&i| {
                    self.scene.domain.actions.iter().find(|a| a.name == candidates[i].symbol).is_some_and(|a| {
                        let (adds, dels) = part_effects(a, &part);
                        if removed { dels && !adds } else { adds && !dels }
                    })
                })
                .collect();
            if !directed.is_empty() {
                naming = directed;
            }
        }
        // The verb among those skills alone: the part's own word would name the skill that makes
        // its state true ("undo the laces" is not `lace_up`).
        let offered: Vec<Candidate> = naming.iter().map(|&i| candidates[i].clone()).collect();
        let mut picked: Vec<usize> =
            self.choose(MatchKind::Action, phrase, &offered)?.into_iter().map(|i| naming[i]).collect();
        // A verb that names none of them ("slide the bolt back"): any of them, as the world
        // model allows.
        if picked.is_empty() {
            picked.clone_from(&naming);
        }
        // "Put the cot side back *up*": the particle says the state the skill leaves.
        let particles: Vec<&str> = phrase.split_whitespace().skip(1).collect();
        if picked.len() > 1 {
            let agreeing: Vec<usize> = picked
                .iter()
                .copied()
                .filter(|&i| {
                    self.scene
                        .domain
                        .actions
                        .iter()
                        .find(|a| a.name == candidates[i].symbol)
                        .is_some_and(|a| particle_agrees(a, &particles) == Some(true))
                })
                .collect();
            if !agreeing.is_empty() {
                picked = agreeing;
            }
        }
        Ok(if picked.is_empty() { chosen } else { picked })
    }

    /// Whether the action phrase is a lone verb of putting that needs a place (`placing` in the
    /// lexicon), with one object and no other phrase: "set the alarm clock". Embedded matcher
    /// only.
    fn place_unsaid(&self, action_phrase: &str, objects: &[Object]) -> bool {
        let lexicon = crate::lexical::Lexicon::embedded();
        let [verb] = action_phrase.split_whitespace().collect::<Vec<_>>()[..] else { return false };
        let verb = lexicon.base_form(verb, crate::lexical::Pos::Verb).unwrap_or_else(|| verb.to_owned());
        self.oracle.reads_word_by_word()
            && lexicon.needs_place(&verb)
            && self.left_out.is_empty()
            && matches!(objects, [only] if only.phrase.role.is_none())
    }

    /// "Put the heater on", "set the fan off": a verb of putting with a particle of on or off and
    /// no place to put the thing (no object introduced by the particle) switches the thing, as
    /// "turn ... on" does; so does a verb that is a way of switching on or off ("kill the
    /// light"); the phrase offered to the skills says so. Embedded matcher only.
    fn switching(&self, action_phrase: &str, objects: &[Object]) -> Option<String> {
        if !self.oracle.reads_word_by_word() {
            return None;
        }
        let lexicon = crate::lexical::Lexicon::embedded();
        let words: Vec<&str> = action_phrase.split_whitespace().collect();
        let (verb, rest) = words.split_first()?;
        let verb = lexicon.base_form(verb, crate::lexical::Pos::Verb).unwrap_or_else(|| (*verb).to_owned());
        // "Kill the light": a verb with no particle, one of whose senses is a way of switching
        // off (or on) and of no other.
        // Not a verb that is a word of a skill's own name ("cut the tape" for `cut_tape`).
        let names_skill = || self.scene.domain.actions.iter().any(|a| crate::lexical::tokens(&a.name).contains(&verb));
        if !rest.iter().any(|w| matches!(*w, "on" | "off")) {
            if names_skill() {
                return None;
            }
            let below = |p: &str| lexicon.is_troponym_of(&verb, &format!("switch_{p}"));
            return match (below("on"), below("off")) {
                (true, false) => Some("turn on"),
                (false, true) => Some("turn off"),
                _ => None,
            }
            .map(|turn| std::iter::once(turn).chain(rest.iter().copied()).collect::<Vec<_>>().join(" "));
        }
        let putting = lexicon.concepts(&verb).iter().any(|(c, w)| *c == "place" && *w >= 1.0);
        let particle = rest.iter().copied().find(|w| matches!(*w, "on" | "off"))?;
        let placed =
            objects.iter().any(|o| o.phrase.role.as_deref().is_some_and(|r| matches!(r, "on" | "off" | "onto")));
        if !putting || placed || !lexicon.is_verb(&format!("turn_{particle}")) {
            return None;
        }
        let others: Vec<&str> = rest.iter().copied().filter(|w| *w != particle).collect();
        Some(std::iter::once("turn").chain(std::iter::once(particle)).chain(others).collect::<Vec<_>>().join(" "))
    }

    /// The one skill that takes the object and every other named object, when the person puts
    /// one into, onto or out of the other with a verb of putting, taking or moving (an action
    /// concept's member or a manner of one: "pop", "take"); embedded matcher only.
    fn transfer_skill(
        &self,
        candidates: &[Candidate],
        tiers: &[Vec<usize>],
        objects: &[Object],
        action_phrase: &str,
    ) -> Option<usize> {
        if !self.oracle.reads_word_by_word() || objects.len() < 2 {
            return None;
        }
        let instances = |o: &Object| match &o.class {
            Class::Known(c) => self.instances(c),
            _ => Vec::new(),
        };
        let primary = instances(&objects[0]);
        let roles: Vec<&str> = objects.iter().skip(1).filter_map(|o| o.phrase.role.as_deref()).collect();
        if roles.len() + 1 != objects.len() || !roles.iter().all(|r| TRANSFER_ROLES.contains(r)) {
            return None;
        }
        // Taking out of or off a thing ends a relation between the two; putting into or onto
        // one ends none.
        let source = roles.iter().any(|r| SOURCE_ROLES.contains(r));
        let fitting: Vec<(usize, usize)> = tiers
            .first()?
            .iter()
            .filter_map(|&i| Some((i, self.scene.grounder.schema(&candidates[i].symbol)?)))
            .filter(|&(i, schema)| {
                let ends_relation =
                    self.scene.domain.actions.iter().find(|a| a.name == candidates[i].symbol).is_some_and(|a| {
                        a.effects.iter().any(|e| {
                            matches!(e, EffectItem::Del(atom)
                            if atom.args.iter().filter(|t| matches!(t, Term::Var(_))).count() >= 2)
                        })
                    });
                ends_relation == source
                    && objects
                        .iter()
                        .skip(1)
                        .all(|o| instances(o).iter().any(|&x| primary.iter().any(|&p| self.fits_beside(schema, p, x))))
            })
            .collect();
        let [(only, _)] = fitting.as_slice() else { return None };
        let only = *only;
        let lexicon = crate::lexical::Lexicon::embedded();
        let verb = action_phrase.split_whitespace().next()?;
        let verb = lexicon.base_form(verb, crate::lexical::Pos::Verb).unwrap_or_else(|| verb.to_owned());
        // A verb of taking with where from; a verb of putting (or a manner of an action no
        // concept lists, "pop") with where to. "Hand me the can *in the crate*" says
        // where the can is.
        let concepts: &[&str] = if source { &["grasp", "move"] } else { &["place", "insert", "move"] };
        let named = lexicon.concepts(&verb);
        let listed: Vec<&str> = named.iter().filter(|(_, w)| *w >= 1.0).map(|(c, _)| *c).collect();
        let moving = if listed.is_empty() {
            !source && (named.iter().any(|(c, _)| concepts.contains(c)) || lexicon.is_manner_of_action(&verb))
        } else {
            listed.iter().any(|c| concepts.contains(c))
        };
        moving.then_some(only)
    }

    /// The skills offered to the embedded matcher, narrowest first: those that take the primary
    /// object and every other named object beside it, those that take the primary object, then
    /// all. A room's own skill for the object ("switch on" the strip light is `illuminate`, not
    /// the heater's `start_up`) is then found before a better-named skill that cannot take it.
    /// A language model reads the whole query and weighs the types itself: it is offered all.
    fn skill_tiers(&self, candidates: &[Candidate], objects: &[Object]) -> Vec<Vec<usize>> {
        let all: Vec<usize> = (0..candidates.len()).collect();
        if !self.oracle.reads_word_by_word() {
            return vec![all];
        }
        let grounder = &self.scene.grounder;
        let instances = |o: &Object| match &o.class {
            Class::Known(c) => self.instances(c),
            Class::Ambiguous { classes, observed: true } => classes.iter().flat_map(|c| self.instances(c)).collect(),
            _ => Vec::new(),
        };
        let primary = objects.first().map(instances).unwrap_or_default();
        let others: Vec<Vec<ObjectId>> = objects.iter().skip(1).map(instances).filter(|i| !i.is_empty()).collect();
        let schema_of = |i: usize| grounder.schema(&candidates[i].symbol);
        let takes_primary = |s: usize| primary.iter().any(|&p| !grounder.parameters_accepting(s, p).is_empty());
        let takes_all = |s: usize| {
            primary.iter().any(|&p| {
                !grounder.parameters_accepting(s, p).is_empty()
                    && others.iter().all(|set| set.iter().any(|&x| self.fits_beside(s, p, x)))
            })
        };
        let mut tiers: Vec<Vec<usize>> = Vec::new();
        // A device the domain knows only as a state of the room: its own skills first.
        if objects.is_empty() && !self.device_skills.is_empty() {
            tiers.push(all.iter().copied().filter(|&i| self.device_skills.contains(&candidates[i].symbol)).collect());
        }
        if !primary.is_empty() {
            if !others.is_empty() {
                tiers.push(all.iter().copied().filter(|&i| schema_of(i).is_some_and(takes_all)).collect());
            }
            tiers.push(all.iter().copied().filter(|&i| schema_of(i).is_some_and(takes_primary)).collect());
        }
        tiers.push(all);
        tiers.retain(|t| !t.is_empty());
        tiers.dedup();
        tiers
    }

    /// The instances the query is about: those of the primary phrase's class, narrowed to the
    /// ones in the place the person named ("the book on the armchair", "the glass by the
    /// kettle"), and the instances of the other phrases.
    fn target(&mut self, out: &mut Explanation, objects: &[Object], schemas: &[usize]) -> Result<Target, OracleError> {
        let primary = objects.first();
        let class = primary.and_then(|o| match &o.class {
            Class::Known(c) => Some(c.clone()),
            _ => None,
        });
        out.object_class = class.clone();
        let mut instances: Option<Vec<ObjectId>> = class.as_ref().map(|c| self.instances(c));
        let mut secondary: Vec<Vec<ObjectId>> = Vec::new();
        // Places: the primary phrase's own ("the glass by the kettle"), and another phrase that
        // no parameter of the skills takes beside the object ("bring me the book *from the
        // shelf*").
        let mut places: Vec<(String, Vec<ObjectId>, bool)> = Vec::new();
        let mut sources: Vec<(String, Vec<ObjectId>)> = Vec::new();
        if let (Some(o), Some(_)) = (primary, &instances)
            && let Some(place) = place_of(&o.phrase.text)
        {
            let landmarks = self.landmarks(&place.landmark)?;
            if !landmarks.is_empty() {
                places.push((o.phrase.text.clone(), landmarks, place.nearby));
            }
        }
        for o in objects.iter().skip(1) {
            let others: Vec<ObjectId> = match &o.class {
                Class::Known(c) => self.instances(c),
                Class::Ambiguous { classes, observed: true } => {
                    classes.iter().flat_map(|c| self.instances(c)).collect()
                }
                _ => continue,
            };
            if others.is_empty() {
                continue;
            }
            let fits = instances.as_deref().is_none_or(|primary| {
                schemas.iter().any(|&s| primary.iter().any(|&p| others.iter().any(|&x| self.fits_beside(s, p, x))))
            });
            if fits || o.phrase.role.is_none() {
                // "take the trowel out of the crate": where it is taken from also says which
                // trowel, when the world model relates only some of them to the crate.
                if fits && o.phrase.role.as_deref().is_some_and(|r| SOURCE_ROLES.contains(&r)) {
                    sources.push((o.phrase.text.clone(), others.clone()));
                }
                secondary.push(others);
            } else {
                places.push((o.phrase.text.clone(), others, false));
            }
        }
        if let Some(all) = instances.as_mut() {
            for (phrase, sources) in sources {
                let (placed, how) = self.placed(all, &sources, false);
                if how == RELATIONS && placed.len() < all.len() && !placed.is_empty() {
                    let names: Vec<&str> = placed.iter().map(|&i| self.scene.grounder.object_name(i)).collect();
                    self.note(3, "world_model", format!("\"{phrase}\" holds {} by {how}", names.join(", ")));
                    *all = placed;
                }
            }
            if let Some(o) = primary {
                self.stated(&o.phrase.text, all);
            }
            for (phrase, landmarks, nearby) in places {
                let (placed, how) = self.placed(all, &landmarks, nearby);
                if placed.len() < all.len() && !placed.is_empty() {
                    let names: Vec<&str> = placed.iter().map(|&i| self.scene.grounder.object_name(i)).collect();
                    self.note(3, "world_model", format!("\"{phrase}\" is {} by {how}", names.join(", ")));
                    *all = placed;
                }
            }
        }
        Ok(Target { class, instances, secondary, has_object: primary.is_some() })
    }

    /// "The full cruet", "the empty tray", "the open drawer": a state word of the phrase keeps
    /// the instances the world model has in that state. A one-parameter predicate whose name has a
    /// word of the same dimension says it (`cruet_full`, `tray_filled` for "full"); an instance of
    /// which the domain's predicate of the other value holds is not in it, and one of which only
    /// the predicate of the other value is declared and false is (closed world). Only when the
    /// state tells some instances from the others.
    fn stated(&mut self, phrase: &str, all: &mut Vec<ObjectId>) {
        use crate::lexical::Lexicon;
        if all.len() < 2 {
            return;
        }
        let lexicon = Lexicon::embedded();
        let words_of = |predicate: &str| -> Vec<crate::lexical::Modifier> {
            predicate.split(['_', '-']).filter_map(|w| lexicon.modifier(w)).collect()
        };
        // Only the words before the head ("the *full* cruet"): the head and a place after it
        // ("the light by the bed") name things, not states.
        let mut before: Vec<String> =
            phrase.split_whitespace().map(str::to_lowercase).take_while(|w| !lexicon.is_preposition(w)).collect();
        before.pop();
        for word in before {
            let Some(m) = lexicon.modifier(&word) else { continue };
            if lexicon.is_colour_dimension(m.dimension) {
                continue;
            }
            let declared = |same: bool| {
                self.scene.domain.predicates.iter().any(|p| {
                    p.parameters.len() == 1
                        && words_of(&p.name).iter().any(|w| w.dimension == m.dimension && (w.value == m.value) == same)
                })
            };
            let (said_declared, other_declared) = (declared(true), declared(false));
            if !said_declared && !other_declared {
                continue;
            }
            let grounder = &self.scene.grounder;
            // One pass over the world's one-argument atoms: which of the instances hold the said
            // value, and which another value of its dimension.
            let names: std::collections::HashSet<&str> = all.iter().map(|&i| grounder.object_name(i)).collect();
            let (mut said, mut other) = (std::collections::HashSet::new(), std::collections::HashSet::new());
            for a in self.scene.atoms.iter().filter(|a| a.args.len() == 1 && names.contains(a.args[0].as_str())) {
                for w in words_of(&a.predicate).iter().filter(|w| w.dimension == m.dimension) {
                    if w.value == m.value { &mut said } else { &mut other }.insert(a.args[0].as_str());
                }
            }
            let verdict = |i: ObjectId| -> bool {
                let name = grounder.object_name(i);
                said.contains(name) || (!other.contains(name) && !said_declared && other_declared)
            };
            let kept: Vec<ObjectId> = all.iter().copied().filter(|&i| verdict(i)).collect();
            if !kept.is_empty() && kept.len() < all.len() {
                let names: Vec<&str> = kept.iter().map(|&i| self.scene.grounder.object_name(i)).collect();
                let finding = format!("\"{word}\" is {} by its state", names.join(", "));
                self.note(3, "world_model", finding);
                *all = kept;
            }
        }
    }

    /// The instances of the classes a landmark phrase names.
    fn landmarks(&mut self, phrase: &str) -> Result<Vec<ObjectId>, OracleError> {
        let candidates = self.class_candidates();
        let chosen = self.choose(MatchKind::ObjectClass, phrase, &candidates)?;
        Ok(chosen.iter().flat_map(|&i| self.instances(&candidates[i].symbol)).collect())
    }

    /// Whether `schema` takes `other` in a parameter beside one that takes `primary`.
    fn fits_beside(&self, schema: usize, primary: ObjectId, other: ObjectId) -> bool {
        let grounder = &self.scene.grounder;
        let mine = grounder.parameters_accepting(schema, primary);
        grounder.parameters_accepting(schema, other).iter().any(|p| mine.iter().any(|m| m != p))
    }

    /// The instances in a place: those the world model relates to a landmark (`(on book$1
    /// armchair$7)`), else the one the twin has clearly nearest to it, else those the world
    /// model puts on or in the same thing as the landmark; all of them when none of these
    /// tells. The second value says how.
    fn placed(&self, instances: &[ObjectId], landmarks: &[ObjectId], nearby: bool) -> (Vec<ObjectId>, &'static str) {
        let grounder = &self.scene.grounder;
        let name = |i: ObjectId| grounder.object_name(i);
        let landmark_names: Vec<&str> = landmarks.iter().map(|&l| name(l)).collect();
        let related: Vec<ObjectId> = instances
            .iter()
            .copied()
            .filter(|&i| {
                self.scene.atoms.iter().any(|a| {
                    a.args.iter().any(|x| x == name(i)) && a.args.iter().any(|x| landmark_names.contains(&x.as_str()))
                })
            })
            .collect();
        if !related.is_empty() {
            return (related, RELATIONS);
        }
        if let Some(nearest) = self.nearest(instances, &landmark_names) {
            return (vec![nearest], "the twin's positions");
        }
        if nearby {
            // Two things on the same worktop are by each other.
            let supports = |n: &str| -> Vec<(String, String)> {
                self.scene
                    .atoms
                    .iter()
                    .filter(|a| a.args.len() == 2 && a.args[0] == n)
                    .map(|a| (a.predicate.clone(), a.args[1].clone()))
                    .collect()
            };
            let theirs: Vec<(String, String)> = landmark_names.iter().flat_map(|l| supports(l)).collect();
            let shared: Vec<ObjectId> =
                instances.iter().copied().filter(|&i| supports(name(i)).iter().any(|s| theirs.contains(s))).collect();
            if !shared.is_empty() {
                return (shared, RELATIONS);
            }
        }
        (instances.to_vec(), "")
    }

    /// The instance the twin has nearest to any landmark, when it is clearly the nearest.
    fn nearest(&self, instances: &[ObjectId], landmarks: &[&str]) -> Option<ObjectId> {
        let twin = self.scene.twin.as_ref()?;
        let position = |id: &str| twin.truth.instances.iter().find(|t| t.id == id).map(|t| t.position);
        let marks: Vec<[f64; 3]> = landmarks.iter().filter_map(|l| position(l)).collect();
        if marks.is_empty() {
            return None;
        }
        let mut distances: Vec<(f64, ObjectId)> = Vec::new();
        for &i in instances {
            let p = position(self.scene.grounder.object_name(i))?;
            let d = marks
                .iter()
                .map(|m| ((p[0] - m[0]).powi(2) + (p[1] - m[1]).powi(2) + (p[2] - m[2]).powi(2)).sqrt())
                .fold(f64::INFINITY, f64::min);
            distances.push((d, i));
        }
        distances.sort_by(|a, b| a.0.total_cmp(&b.0));
        match distances.as_slice() {
            [(d, best), (second, _), ..] if *second >= d * CLEARLY_NEARER + NEARER_BY_M => Some(*best),
            _ => None,
        }
    }

    /// The parameter bindings to search: the skills with the target's instances bound. Only
    /// the groundings that involve as many of the named objects as any does: "put the mug in the
    /// microwave" is about the microwave, not about putting the mug on a table.
    fn searches(&self, schemas: &[usize], target: &Target) -> Vec<(usize, Vec<Option<ObjectId>>)> {
        let primary = target.instances.as_deref().unwrap_or(&[]);
        let mut searches: Vec<(usize, Vec<Option<ObjectId>>)> = schemas
            .iter()
            .flat_map(|&schema| {
                self.fixings(schema, target.has_object, primary, &target.secondary)
                    .into_iter()
                    .map(move |fixed| (schema, fixed))
            })
            .collect();
        let coverage = |fixed: &[Option<ObjectId>]| fixed.iter().filter(|f| f.is_some()).count();
        let most = searches.iter().map(|(_, f)| coverage(f)).max().unwrap_or(0);
        searches.retain(|(_, f)| coverage(f) == most);
        searches
    }

    /// Step 2: `FD` when a matching action is available after all.
    fn available(
        &mut self,
        out: &Explanation,
        searches: &[(usize, Vec<Option<ObjectId>>)],
        target: &Target,
    ) -> Option<Explanation> {
        let grounder = &self.scene.grounder;
        let state = &self.scene.state;
        for (schema, fixed) in searches {
            if let Some(found) = grounder.best(state, *schema, fixed, 0) {
                let rendered = grounder.render_action(&found.action);
                self.note(2, "action_graph.available", format!("{rendered} is available"));
                let mut answer = out.clone();
                answer.divergence = Some(Divergence::False);
                answer.action = Some(grounder.schema_name(*schema).to_owned());
                answer.object_instance = self.primary_instance(&found.action, target.instances.as_deref());
                answer.available_action = Some(rendered);
                answer.explanation = format!(
                    "Actually, I can {} right now: it is among the actions I can offer you.",
                    self.say_action(&found.action)
                );
                return Some(self.finish(answer));
            }
        }
        self.note(2, "action_graph.available", "no matching action is available".into());
        None
    }

    /// Step 4: `D_SA` with the unmet preconditions of the blocked action closest to possible
    /// and what would enable it; a question back when several instances are blocked and
    /// the person has not said which; `D_GA` when nothing is blocked either.
    fn blocked(
        &mut self,
        mut out: Explanation,
        searches: &[(usize, Vec<Option<ObjectId>>)],
        schemas: &[usize],
        action_phrase: &str,
        target: &Target,
    ) -> Explanation {
        let grounder = &self.scene.grounder;
        let state = &self.scene.state;
        let mut blocked: Vec<Assessment> =
            searches.iter().filter_map(|(schema, fixed)| grounder.best(state, *schema, fixed, usize::MAX)).collect();
        if blocked.is_empty() {
            return self.not_trained(out, schemas, action_phrase, target.instances.as_deref());
        }
        if let Some(question) = self.which_instance(&mut out, &mut blocked, target) {
            return question;
        }
        let Some(best) = blocked.iter().min_by_key(|a| a.unmet.len()).cloned() else {
            return self.not_trained(out, schemas, action_phrase, target.instances.as_deref());
        };
        let rendered = grounder.render_action(&best.action);
        let unmet = grounder.unmet_conditions(&best);
        self.note(
            4,
            "action_graph.blocked",
            format!("{rendered} is blocked by {}", unmet.iter().map(|u| u.text.as_str()).collect::<Vec<_>>().join(" ")),
        );
        out.divergence = Some(Divergence::SpecificAction);
        out.action = Some(grounder.schema_name(best.action.schema).to_owned());
        out.object_instance = self.primary_instance(&best.action, target.instances.as_deref());
        out.blocked_action = Some(rendered);
        out.unmet_preconditions = unmet.iter().map(|u| u.text.clone()).collect();
        let reasons: Vec<String> = unmet
            .iter()
            .map(|u| match &u.literal {
                // The robot believes the opposite of what the action needs.
                Some((atom, needed)) => self.namer.literal(atom, !needed),
                // A disjunction: every alternative is the other way round.
                None if !u.alternatives.is_empty() => join_and(
                    &u.alternatives.iter().map(|(atom, needed)| self.namer.literal(atom, !needed)).collect::<Vec<_>>(),
                ),
                None => "a condition of it does not hold".to_owned(),
            })
            .collect();
        let mut explanation =
            format!("I can't {} because I believe {}.", self.say_action(&best.action), join_and(&reasons));
        if already_done(grounder, state, &best.action) {
            let names: Vec<&str> = best.action.args.iter().map(|&a| grounder.object_name(a)).collect();
            let (adds, _) = grounder.effects(state, &best.action);
            let done: Vec<String> = adds
                .iter()
                .filter(|a| a.args.iter().any(|x| names.contains(&x.as_str())))
                .map(|a| self.namer.literal(a, true))
                .collect();
            explanation.push_str(&format!(" As far as I know it is already done: {}.", join_and(&done)));
            self.note(4, "action_graph.blocked", "its effects already hold: nothing to do".into());
        } else if let Some(plan) = enabling_actions(grounder, state, &best.action, self.options.max_enabling_steps)
            && !plan.is_empty()
        {
            let steps: Vec<String> = plan.iter().map(|a| self.say_action(a)).collect();
            explanation.push_str(&match steps.as_slice() {
                [one] => format!(" I could {one} first."),
                _ => format!(" I could first {}, and then do it.", steps.join(", then ")),
            });
            out.enabling_actions = plan.iter().map(|a| grounder.render_action(a)).collect();
            self.note(4, "action_graph.blocked", format!("enabled by {}", out.enabling_actions.join(" ")));
        } else {
            let steps = self.options.max_enabling_steps;
            let noun = if steps == 1 { "step" } else { "steps" };
            self.note(4, "action_graph.blocked", format!("no enabling plan within {steps} {noun}"));
        }
        out.explanation = explanation;
        self.finish(out)
    }

    /// Several instances of the class are blocked: the person's answer picks one (`blocked`
    /// keeps only its actions), or they are asked which one they mean. An instance is asked
    /// about when what blocks it is about the instance itself: "the glass" with two glasses
    /// neither of which the robot holds is either of them, but a full hand blocks both alike
    /// and the answer says so without asking.
    fn which_instance(
        &mut self,
        out: &mut Explanation,
        blocked: &mut Vec<Assessment>,
        target: &Target,
    ) -> Option<Explanation> {
        let instances = target.instances.as_deref().filter(|i| i.len() > 1)?;
        let grounder = &self.scene.grounder;
        let mut reasons: Vec<(ObjectId, Vec<String>, bool)> = Vec::new();
        for &instance in instances {
            let mine = blocked.iter().filter(|a| a.action.args.contains(&instance)).min_by_key(|a| a.unmet.len());
            if let Some(a) = mine {
                let name = grounder.object_name(instance);
                let unmet = grounder.unmet_conditions(a);
                let about_it = unmet.iter().any(|u| {
                    u.literal.as_ref().is_some_and(|(atom, _)| atom.args.iter().any(|x| x == name))
                        || u.alternatives.iter().any(|(atom, _)| atom.args.iter().any(|x| x == name))
                });
                let predicates = unmet
                    .into_iter()
                    .map(|u| {
                        u.literal.map_or(u.text, |(atom, positive)| {
                            format!("{}{}", if positive { "" } else { "not " }, atom.predicate)
                        })
                    })
                    .collect();
                reasons.push((instance, predicates, about_it));
            }
        }
        if reasons.len() < 2 {
            return None;
        }
        let differ = reasons.iter().any(|(_, r, _)| *r != reasons[0].1);
        if !differ && !reasons.iter().all(|(_, _, about_it)| *about_it) {
            return None;
        }
        let names: Vec<String> = reasons.iter().map(|(o, _, _)| grounder.object_name(*o).to_owned()).collect();
        if let Some(answer) = self.answer_among(&names)
            && let Some(chosen) = self.scene.grounder.object(&answer)
        {
            self.note(4, "action_graph.blocked", format!("the person chose {answer}"));
            blocked.retain(|a| a.action.args.contains(&chosen));
            return None;
        }
        let class = target.class.clone().unwrap_or_default();
        let mut question = out.clone();
        question.candidates = names;
        let things = plural(&self.namer.class(&class));
        question.explanation = if differ {
            format!(
                "I see {} {things}, and they are blocked for different reasons: which one do you mean?",
                reasons.len()
            )
        } else {
            format!(
                "I see {} {things}, and I can't {} {} of them yet, each for the same reason: which one do you mean?",
                reasons.len(),
                out.query_action.as_deref().unwrap_or("use"),
                if reasons.len() == 2 { "either" } else { "any" }
            )
        };
        self.note(
            4,
            "action_graph.blocked",
            if differ {
                "several instances are blocked differently: asking".into()
            } else {
                "several instances are blocked alike, each by its own state: asking".into()
            },
        );
        Some(self.finish(question))
    }

    /// Step 3: `D_SO` when a named object's class has no instance in the world model.
    fn not_observed(&mut self, out: &mut Explanation, objects: &[Object]) -> Option<Explanation> {
        let object = objects.iter().find(|o| match &o.class {
            Class::Known(c) => !self.has_instances(c),
            Class::Ambiguous { observed: false, .. } => true,
            _ => false,
        })?;
        let mut out = out.clone();
        out.divergence = Some(Divergence::SpecificObject);
        match &object.class {
            Class::Known(c) => {
                out.object_class = Some(c.clone());
                let name = self.namer.class(c);
                self.note(3, "world_model", format!("no instance of {c}"));
                out.explanation = format!(
                    "I know what {} is, but I don't see one: there is no {name} in my world model. If there is one, tell me and I will look again.",
                    with_indefinite_article(&name)
                );
            }
            Class::Ambiguous { classes, .. } => {
                out.object_class = None;
                let names: Vec<String> =
                    classes.iter().map(|c| with_indefinite_article(&self.namer.class(c))).collect();
                self.note(3, "world_model", format!("no instance of {}", classes.join(" or ")));
                out.explanation =
                    format!("I know {}, but I don't see any of them: none is in my world model.", join_and(&names));
            }
            Class::Unknown => {}
        }
        Some(self.finish(out))
    }

    /// Parameter bindings to search for one schema: each primary instance in each position it
    /// fits, with the other phrases' instances in other positions where they fit.
    fn fixings(
        &self,
        schema: usize,
        has_object: bool,
        primary: &[ObjectId],
        secondary: &[Vec<ObjectId>],
    ) -> Vec<Vec<Option<ObjectId>>> {
        let grounder = &self.scene.grounder;
        let arity = self.scene.domain.action(grounder.schema_name(schema)).map_or(0, |a| a.parameters.len());
        if !has_object {
            return vec![vec![None; arity]];
        }
        let mut out = Vec::new();
        for &instance in primary {
            for position in grounder.parameters_accepting(schema, instance) {
                let mut base = vec![None; arity];
                base[position] = Some(instance);
                let mut partial = vec![base];
                for others in secondary {
                    let mut extended = Vec::new();
                    for fixed in &partial {
                        for &other in others {
                            for p in grounder.parameters_accepting(schema, other) {
                                if fixed[p].is_none() {
                                    let mut f = fixed.clone();
                                    f[p] = Some(other);
                                    extended.push(f);
                                }
                            }
                        }
                    }
                    // A phrase that fits no free parameter does not constrain the action.
                    if !extended.is_empty() {
                        partial = extended;
                    }
                }
                out.extend(partial);
            }
        }
        out
    }

    fn primary_instance(&self, action: &GroundAction, primary: Option<&[ObjectId]>) -> Option<String> {
        let primary = primary?;
        action.args.iter().find(|a| primary.contains(a)).map(|&a| self.scene.grounder.object_name(a).to_owned())
    }

    fn say_action(&self, action: &GroundAction) -> String {
        let grounder = &self.scene.grounder;
        let args: Vec<&str> = action.args.iter().map(|&a| grounder.object_name(a)).collect();
        self.namer.action(grounder.schema_name(action.schema), &args)
    }

    /// `D_GA`: neither available nor blocked.
    fn not_trained(
        &mut self,
        mut out: Explanation,
        schemas: &[usize],
        phrase: &str,
        primary: Option<&[ObjectId]>,
    ) -> Explanation {
        out.divergence = Some(Divergence::GeneralAction);
        let object = primary.and_then(|p| p.first()).map(|&o| self.scene.grounder.object_name(o).to_owned());
        out.object_instance = object.clone();
        let named = object.as_deref().map(|o| self.namer.object(o));
        out.explanation = match (schemas.is_empty(), named) {
            (true, Some(thing)) => format!("I can see {thing}, but I have not been trained to {phrase} it."),
            (true, None) => format!("I have not been trained to {phrase}."),
            (false, Some(thing)) => format!(
                "I can {} some things, but I have not been trained to do it with {thing}.",
                self.namer.verb(self.scene.grounder.schema_name(schemas[0]))
            ),
            (false, None) => format!("I know how to {phrase}, but there is nothing here I could do it with."),
        };
        self.note(4, "action_graph.blocked", "no matching action is blocked either: not trained".into());
        self.finish(out)
    }

    /// A query without an action: ask what the person wants done.
    fn ask_for_action(&mut self, mut out: Explanation, objects: &[Object]) -> Explanation {
        let grounder = &self.scene.grounder;
        let class = objects.first().and_then(|o| match &o.class {
            Class::Known(c) => Some(c.clone()),
            _ => None,
        });
        out.object_class = class.clone();
        let instances = class.as_deref().map(|c| self.instances(c)).unwrap_or_default();
        let mut offers = Vec::new();
        for schema in 0..grounder.schema_count() {
            for &instance in &instances {
                for position in grounder.parameters_accepting(schema, instance) {
                    let mut fixed = vec![None; self.scene.domain.actions[schema].parameters.len()];
                    fixed[position] = Some(instance);
                    if let Some(found) = grounder.best(&self.scene.state, schema, &fixed, 0) {
                        let rendered = grounder.render_action(&found.action);
                        if !offers.contains(&rendered) {
                            offers.push(rendered);
                        }
                    }
                }
            }
        }
        if let Some(answer) = self.answer_among(&offers)
            && let Some(action) = self.ground(&answer)
        {
            self.note(0, "query", format!("the person chose {answer}"));
            self.note(2, "action_graph.available", format!("{answer} is available"));
            out.divergence = Some(Divergence::False);
            out.action = Some(grounder.schema_name(action.schema).to_owned());
            out.object_instance = self.primary_instance(&action, Some(&instances));
            out.explanation = format!(
                "Actually, I can {} right now: it is among the actions I can offer you.",
                self.say_action(&action)
            );
            out.available_action = Some(answer);
            return self.finish(out);
        }
        out.explanation = match (&class, offers.is_empty()) {
            (Some(c), false) => format!(
                "What would you like me to do with the {}? Right now I could {}.",
                self.namer.class(c),
                join_or(&offers.iter().filter_map(|o| self.say_rendered(o)).collect::<Vec<_>>())
            ),
            (Some(c), true) => format!("What would you like me to do with the {}?", self.namer.class(c)),
            (None, _) => {
                "What would you like me to do? Please name the action, for example \"grasp the apple\".".to_owned()
            }
        };
        out.candidates = offers;
        self.note(0, "query", "the query names no action: asking".into());
        self.finish(out)
    }

    fn say_rendered(&self, rendered: &str) -> Option<String> {
        let inner = rendered.trim_start_matches('(').trim_end_matches(')');
        let mut words = inner.split_whitespace();
        let schema = words.next()?;
        let args: Vec<&str> = words.collect();
        Some(self.namer.action(schema, &args))
    }

    /// A rendered ground action, `(grasp red_apple$1)`, back as the grounder's action.
    fn ground(&self, rendered: &str) -> Option<GroundAction> {
        let grounder = &self.scene.grounder;
        let inner = rendered.trim().strip_prefix('(')?.strip_suffix(')')?;
        let mut words = inner.split_whitespace();
        let schema = grounder.schema(words.next()?)?;
        let args = words.map(|w| grounder.object(w)).collect::<Option<Vec<_>>>()?;
        Some(GroundAction { schema, args })
    }

    fn finish(&mut self, mut out: Explanation) -> Explanation {
        for (answer, taken) in self.answers.iter().zip(&self.taken) {
            if !taken {
                self.trace.push(TraceStep {
                    step: 0,
                    model: "query".into(),
                    finding: format!("the answer {answer:?} fits no question asked: ignored"),
                });
            }
        }
        out.explanation = capitalise(&out.explanation);
        out.trace = std::mem::take(&mut self.trace);
        out
    }
}

/// How [`Pipeline::placed`] tells instances by what the world model relates them to.
const RELATIONS: &str = "the world model's relations";

/// Prepositions by which one thing is put into, onto or taken out of another.
const TRANSFER_ROLES: &[&str] = &["in", "into", "inside", "on", "onto", "out of", "from", "off", "off of", "out"];

/// Prepositions that name where a thing is taken from ("out of the crate", "off the shelf").
const SOURCE_ROLES: &[&str] = &["from", "out of", "out", "off", "off of"];

/// The action concept of cleaning (`wipe` in the lexicon): its verbs act on the thing what they
/// remove is taken from.
const CLEANING: &str = "wipe";

/// Prepositions that attach a part or a content to its thing ("the pins *out of* the cotton", "the
/// drawer *on* the chest", "the side *of* the cot").
const ATTACHED_ROLES: &[&str] = &["of", "on", "in", "into", "inside", "out of", "off", "off of", "from"];

/// Particles of direction that deny each other, as a state's last word (`lid_up`, `blind_down`).
const PARTICLE_OPPOSITES: &[(&str, &str)] = &[("up", "down"), ("in", "out")];

/// A skill's word names a part with a prefix of this many letters before it (`unpin`, `relace`;
/// not the one letter that makes "clamp" of "lamp").
const PREFIX: usize = 2;

/// Whether a word of a symbol is `word` or `word` after a prefix of [`PREFIX`] letters, as it
/// is or by its noun or verb base form (`unpin`, `pinned` for "pin").
/// The predicates an action schema's precondition and effects name.
fn predicates_of(schema: &crate::pddl::ActionSchema) -> Vec<&str> {
    use crate::pddl::{Condition, EffectItem};
    fn condition<'c>(c: &'c Condition, out: &mut Vec<&'c str>) {
        match c {
            Condition::Atom { predicate, .. } => out.push(predicate),
            Condition::Not(inner) => condition(inner, out),
            Condition::And(parts) | Condition::Or(parts) => parts.iter().for_each(|p| condition(p, out)),
            Condition::Imply(a, b) => {
                condition(a, out);
                condition(b, out);
            }
            Condition::Exists { body, .. } | Condition::Forall { body, .. } => condition(body, out),
            Condition::True | Condition::Equal(..) => {}
        }
    }
    fn effects<'e>(items: &'e [EffectItem], out: &mut Vec<&'e str>) {
        for item in items {
            match item {
                EffectItem::Add(a) | EffectItem::Del(a) => out.push(&a.predicate),
                EffectItem::When { condition: c, effects: e } => {
                    condition(c, out);
                    effects(e, out);
                }
                EffectItem::Forall { effects: e, .. } => effects(e, out),
            }
        }
    }
    let mut out = Vec::new();
    condition(&schema.precondition, &mut out);
    effects(&schema.effects, &mut out);
    out
}

fn names_word(symbol_word: &str, word: &str) -> bool {
    let lexicon = crate::lexical::Lexicon::embedded();
    let verb = lexicon.base_form(symbol_word, crate::lexical::Pos::Verb);
    [Some(symbol_word.to_owned()), Some(lexicon.lemma(symbol_word)), verb]
        .into_iter()
        .flatten()
        .any(|t| t.ends_with(word) && (t.len() == word.len() || t.len() == word.len() + PREFIX))
}

/// The kinds of a part's word, for a symbol that names the part by a narrower word: "the catch"
/// is the `latch` of `unlatch_frame` (a latch is a catch in WordNet). Only the word's own
/// synsets and one step below them.
struct KindsOf {
    above: std::collections::HashMap<u32, u8>,
}

impl KindsOf {
    fn new(word: &str) -> Self {
        let lexicon = crate::lexical::Lexicon::embedded();
        KindsOf { above: lexicon.ancestor_map(word, crate::lexical::Pos::Noun) }
    }

    /// Whether a word of a symbol (as it is, or after a prefix of [`PREFIX`] letters: `unlatch`)
    /// is a noun of the same synset as the part's word or one step below it.
    fn names(&self, symbol_word: &str) -> bool {
        if self.above.is_empty() || symbol_word.len() < 3 {
            return false;
        }
        let lexicon = crate::lexical::Lexicon::embedded();
        let bare = symbol_word.get(PREFIX..).filter(|b| b.len() >= 3 && symbol_word.starts_with("un"));
        [Some(symbol_word), bare].into_iter().flatten().any(|w| {
            let lemma = lexicon.lemma(w);
            lexicon.is_any_noun(&lemma) && lexicon.noun_relation(&self.above, &lemma) >= 0.9
        })
    }
}

/// Whether a skill leaves its object as a particle says ("up": it makes a state of "up" true or
/// one of "down" false: `Some(true)`), the other way (`Some(false)`), or neither.
fn particle_agrees(schema: &crate::pddl::ActionSchema, particles: &[&str]) -> Option<bool> {
    let lexicon = crate::lexical::Lexicon::embedded();
    let mut verdict = None;
    for p in particles {
        let opposite = lexicon.modifier(p).and_then(|m| lexicon.opposite_value(m)).map(str::to_owned).or_else(|| {
            PARTICLE_OPPOSITES
                .iter()
                .find_map(|&(a, b)| if a == *p { Some(b.to_owned()) } else { (b == *p).then(|| a.to_owned()) })
        });
        for e in &schema.effects {
            let (atom, add) = match e {
                EffectItem::Add(a) => (a, true),
                EffectItem::Del(a) => (a, false),
                _ => continue,
            };
            // A state of one thing (`(lid_up ?f)`), not a relation (`(sits_on ?p ?s)`).
            if !matches!(atom.args.as_slice(), [Term::Var(_)]) {
                continue;
            }
            // The state's value is its last word (`lid_up`, `side_down`; not the `on` of
            // `on_charge`).
            let words = crate::lexical::tokens(&atom.predicate);
            let Some(value) = words.last().filter(|_| words.len() > 1) else { continue };
            if value == p {
                verdict = Some(add);
            } else if opposite.as_deref() == Some(value.as_str()) {
                verdict = Some(!add);
            }
        }
    }
    verdict
}

/// Whether a skill's effects add, and whether they delete, a state of one of its objects whose
/// name says `word`.
fn part_effects(schema: &crate::pddl::ActionSchema, word: &str) -> (bool, bool) {
    let (mut adds, mut dels) = (false, false);
    let kinds = KindsOf::new(word);
    for e in &schema.effects {
        let (atom, add) = match e {
            EffectItem::Add(a) => (a, true),
            EffectItem::Del(a) => (a, false),
            _ => continue,
        };
        if atom.args.iter().any(|t| matches!(t, Term::Var(_)))
            && crate::lexical::tokens(&atom.predicate).iter().any(|t| names_word(t, word) || kinds.names(t))
        {
            if add {
                adds = true;
            } else {
                dels = true;
            }
        }
    }
    (adds, dels)
}

/// The action schemas as candidates for an oracle, each with its dictionary entry (unless left
/// out).
pub fn action_candidates(scene: &Scene, use_dictionary: bool) -> Vec<Candidate> {
    scene
        .domain
        .actions
        .iter()
        .map(|a| {
            let mut candidate = Candidate::new(&a.name);
            if use_dictionary && let Some(plain) = scene.dictionary.get(&a.name) {
                candidate = candidate.described(plain);
            }
            candidate
        })
        .collect()
}

/// The object database as candidates for an oracle: each class with its dictionary entry (unless
/// left out), its description and its PDDL type.
pub fn class_candidates(scene: &Scene, use_dictionary: bool) -> Vec<Candidate> {
    scene
        .classes
        .iter()
        .map(|c| {
            let mut candidate = Candidate::new(&c.class);
            if use_dictionary && let Some(plain) = scene.dictionary.get(&c.class) {
                candidate = candidate.described(plain);
            }
            if let Some(d) = &c.description {
                candidate = candidate.described(d);
            }
            if c.ty != c.class {
                candidate = candidate.described(c.ty.replace(['_', '-'], " "));
            }
            candidate
        })
        .collect()
}

/// "a mug", "an apple".
/// The words that the robot knows no such thing, in the person's words and in grammar: "I don't
/// know what a rug is: ..., so I cannot hoover it", "what boarding passes are: they ..., so I
/// cannot send them" (a plural agrees; a verb the person inflected is in its base form), "so I
/// cannot empty it out" (a particle after the pronoun, as one says it).
fn unknown_object_words(phrase: &str, action: Option<&str>) -> String {
    use crate::lexical::{Lexicon, Pos};
    let lexicon = Lexicon::embedded();
    let phrase = phrase.trim();
    let head = phrase.split_whitespace().next_back().unwrap_or("").to_lowercase();
    let known = lexicon.base_form(&head, Pos::Noun);
    let plural = head.len() > 3
        && head.ends_with('s')
        && match known.as_deref() {
            // "trainers", "passes", "glasses": a known noun's plural (also one that is a lemma of
            // its own); a word the lexicon does not know, by its ending.
            Some(base) if base != head => true,
            Some(_) => {
                lexicon.regular_singulars(&head).iter().any(|s| lexicon.base_form(s, Pos::Noun).as_deref() == Some(s))
            }
            None => !["ss", "us", "is"].iter().any(|e| head.ends_with(e)),
        };
    let (what, it, they_are) = if plural {
        (format!("{phrase} are"), "them", "they are")
    } else {
        (format!("{} is", with_indefinite_article(phrase)), "it", "it is")
    };
    let doing = action.map(|a| {
        const PARTICLES: &[&str] =
            &["out", "up", "down", "off", "on", "away", "back", "over", "in", "round", "around", "apart", "together"];
        let mut words = a.split_whitespace();
        let verb = words.next().unwrap_or("").to_lowercase();
        let verb = lexicon.base_form(&verb, Pos::Verb).unwrap_or(verb);
        let rest: Vec<&str> = words.collect();
        if !rest.is_empty() && rest.iter().all(|w| PARTICLES.contains(&w.to_lowercase().as_str())) {
            format!(", so I cannot {verb} {it} {}", rest.join(" "))
        } else if rest.is_empty() {
            format!(", so I cannot {verb} {it}")
        } else {
            format!(", so I cannot {verb} {} {it}", rest.join(" "))
        }
    });
    format!("I don't know what {what}: {they_are} not among the objects I have learned{}.", doing.unwrap_or_default())
}

pub fn with_indefinite_article(noun_phrase: &str) -> String {
    let first = noun_phrase.trim().chars().next().map(|c| c.to_ascii_lowercase());
    let article = if matches!(first, Some('a' | 'e' | 'i' | 'o' | 'u')) { "an" } else { "a" };
    format!("{article} {}", noun_phrase.trim())
}

fn join_or(parts: &[String]) -> String {
    match parts {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

fn plural(noun_phrase: &str) -> String {
    if noun_phrase.ends_with('s')
        || noun_phrase.ends_with('x')
        || noun_phrase.ends_with("sh")
        || noun_phrase.ends_with("ch")
    {
        format!("{noun_phrase}es")
    } else {
        format!("{noun_phrase}s")
    }
}
