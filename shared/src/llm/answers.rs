//! What the model answers: the structs its JSON is parsed into, their JSON schemas (generated
//! with `schemars`, with the live candidate symbols as `enum`s), and the validation that turns an
//! answer into the oracle's values or a short reason why it does not count.
//!
//! Every answer starts with `reasoning` (the paper's chain of thought): the schemas keep the
//! fields in declaration order, so a constrained model writes its reasoning before its choice.
//!
//! Every schema is bounded: each list has a `maxItems` (symbol lists at most the symbols offered,
//! with `uniqueItems`), each string a `maxLength` or an `enum`, so the longest valid answer has a
//! known length ([`max_answer_chars`]) and the request's `max_tokens` is derived from it. A model
//! that loops on one symbol is stopped by the grammar of a constrained server, and an answer that
//! breaks a bound anyway is rejected by [`conforms`] before it is read.

use schemars::generate::SchemaSettings;
use schemars::{JsonSchema, Schema};
use serde::Deserialize;
use serde_json::Value;

use super::grounding::PersonText;
use crate::oracle::{Candidate, Choice, Claim, ObjectPhrase, QueryParts, RebuttalParts};

/// Phrases longer than this are cut (the pipeline cuts at the same length).
pub const MAX_PHRASE_CHARS: usize = 120;
/// At most this many object phrases or claims are read from one text (the schemas' `maxItems`).
pub const MAX_PHRASES: usize = 6;
/// The longest reasoning the schema allows, in characters: a model that rambles is cut off by a
/// constrained server rather than waited for.
pub const MAX_REASONING_CHARS: usize = 400;
/// The longest phrase (object, action, subject, state) the schema allows, in characters.
pub const MAX_TEXT_CHARS: usize = 60;
/// The longest preposition (`role`) the schema allows.
pub const MAX_ROLE_CHARS: usize = 12;
/// At most this many symbols in one list of an answer (fewer when fewer are offered).
pub const MAX_CHOICES: usize = 4;
/// Characters per token assumed when the answer's length bound becomes `max_tokens`: JSON
/// punctuation, symbols and short words are denser than prose (about four characters a token).
const CHARS_PER_TOKEN: usize = 2;
/// Tokens added to the bound for the whitespace a server may put between JSON tokens.
const TOKEN_SLACK: u32 = 32;

/// An object phrase as the model writes it.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PhraseAnswer {
    pub text: String,
    pub role: Option<String>,
}

/// The answer to the query-reading question (`query_reading`).
#[derive(Debug, Clone, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct QueryAnswer {
    pub reasoning: String,
    pub action: Option<String>,
    pub objects: Vec<PhraseAnswer>,
}

/// The answer to a matching question (`object_class_match`, `action_match`, `instance_match`,
/// `state_match`): the candidate symbols the phrase means, none, one or several.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MatchAnswer {
    pub reasoning: String,
    pub matches: Vec<String>,
}

/// One claim of a rebuttal as the model writes it.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ClaimAnswer {
    pub subject: Option<String>,
    pub state: String,
    pub negated: bool,
    pub other: Option<PhraseAnswer>,
    /// The claim is about the robot itself ("your hand is empty").
    pub robot: bool,
}

/// The answer to the rebuttal-reading question (`rebuttal_reading`).
#[derive(Debug, Clone, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RebuttalAnswer {
    pub reasoning: String,
    pub claims: Vec<ClaimAnswer>,
    pub objects: Vec<PhraseAnswer>,
}

/// An object phrase of the fused answer with the classes it means.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FusedObject {
    pub text: String,
    pub role: Option<String>,
    pub classes: Vec<String>,
}

/// The answer to the fused question (`explanation_reading`): the query reading, the skills the
/// action phrase means and the classes each object phrase means.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FusedAnswer {
    pub reasoning: String,
    pub action: Option<String>,
    pub skills: Vec<String>,
    pub objects: Vec<FusedObject>,
}

/// Where across the image an object is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Horizontal {
    Left,
    Centre,
    Right,
}

/// How far from the camera an object is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Distance {
    Near,
    Middle,
    Far,
}

/// The answer to the localisation question (`image_location`).
#[derive(Debug, Clone, PartialEq, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LocateAnswer {
    pub reasoning: String,
    pub visible: bool,
    pub horizontal: Option<Horizontal>,
    pub distance: Option<Distance>,
    pub bbox: Option<[f64; 4]>,
}

/// Where the camera image shows the object: the VLM's validated answer.
#[derive(Debug, Clone, PartialEq)]
pub struct ImageLocation {
    pub horizontal: Horizontal,
    pub distance: Distance,
    /// `[x_min, y_min, x_max, y_max]` as fractions of the image, 0 at the left and top.
    pub bbox: Option<[f64; 4]>,
}

/// The JSON schema of an answer type, in the form strict servers accept: subschemas inline, every
/// property required (optional ones may be `null`), no additional properties, no `format`s or
/// descriptions.
pub fn schema_for<T: JsonSchema>() -> Value {
    let generator = SchemaSettings::draft2020_12().with(|s| s.inline_subschemas = true).into_generator();
    let schema: Schema = generator.into_root_schema_for::<T>();
    let mut value = schema.to_value();
    if let Some(root) = value.as_object_mut() {
        root.remove("$schema");
        root.remove("title");
    }
    make_strict(&mut value);
    bound(&mut value);
    value
}

/// The bound of a property by its name: `maxLength` for a string, `maxItems` for a list of
/// phrases or claims. Symbol lists are bounded where their `enum` is set ([`restrict`]).
fn bound_of(name: &str) -> Option<(&'static str, usize)> {
    match name {
        "reasoning" => Some(("maxLength", MAX_REASONING_CHARS)),
        "text" | "action" | "subject" | "state" => Some(("maxLength", MAX_TEXT_CHARS)),
        "role" => Some(("maxLength", MAX_ROLE_CHARS)),
        "objects" | "claims" => Some(("maxItems", MAX_PHRASES)),
        _ => None,
    }
}

/// Bounds every named string and list of a schema (and its subschemas).
fn bound(schema: &mut Value) {
    let Some(map) = schema.as_object_mut() else {
        return;
    };
    if let Some(Value::Object(properties)) = map.get_mut("properties") {
        for (name, property) in properties.iter_mut() {
            if let (Some((key, limit)), Some(place)) = (bound_of(name), property.as_object_mut()) {
                place.insert(key.into(), limit.into());
            }
            bound(property);
        }
    }
    if let Some(items) = map.get_mut("items") {
        bound(items);
    }
    for key in ["anyOf", "oneOf", "allOf", "prefixItems"] {
        if let Some(Value::Array(list)) = map.get_mut(key) {
            list.iter_mut().for_each(bound);
        }
    }
}

/// The longest answer a schema admits, in characters of compact JSON; `None` when some string or
/// list of it is unbounded. Strings count twice their `maxLength` plus the quotes, for escapes.
pub fn max_answer_chars(schema: &Value) -> Option<usize> {
    let map = schema.as_object()?;
    // A phrase's enum is a guide ([`offer_phrases`]); a server that ignores it may write up to
    // the phrase's `maxLength`.
    if let Some(Value::Array(symbols)) = map.get("enum").filter(|_| !map.contains_key("maxLength")) {
        return symbols.iter().map(|s| Some(serde_json::to_string(s).ok()?.len())).max()?;
    }
    for key in ["anyOf", "oneOf"] {
        if let Some(Value::Array(list)) = map.get(key) {
            return list.iter().map(max_answer_chars).collect::<Option<Vec<_>>>()?.into_iter().max();
        }
    }
    let types: Vec<&str> = match map.get("type") {
        Some(Value::String(t)) => vec![t.as_str()],
        Some(Value::Array(ts)) => ts.iter().filter_map(Value::as_str).collect(),
        _ => return None,
    };
    let mut longest = 0;
    for ty in types {
        let chars = match ty {
            "null" => 4,
            "boolean" => 5,
            "number" | "integer" => 24,
            "string" => 2 * map.get("maxLength")?.as_u64()? as usize + 2,
            "array" => {
                let items = map.get("maxItems")?.as_u64()? as usize;
                let item = if items == 0 { 0 } else { max_answer_chars(map.get("items")?)? };
                2 + items * (item + 1)
            }
            "object" => {
                let properties = map.get("properties")?.as_object()?;
                let mut total = 2;
                for (name, property) in properties {
                    total += name.len() + 4 + max_answer_chars(property)?;
                }
                total
            }
            _ => return None,
        };
        longest = longest.max(chars);
    }
    Some(longest)
}

/// The `max_tokens` of a request whose answer has `schema`: enough for its longest valid answer.
pub fn max_tokens_for(schema: &Value) -> u32 {
    let chars = max_answer_chars(schema).unwrap_or(4 * MAX_REASONING_CHARS);
    u32::try_from(chars.div_ceil(CHARS_PER_TOKEN)).unwrap_or(u32::MAX).saturating_add(TOKEN_SLACK)
}

/// Makes one schema (and its subschemas) strict. Only schema objects are edited, never the map of
/// property names, so a field called `format` or `description` would survive.
fn make_strict(schema: &mut Value) {
    let Some(map) = schema.as_object_mut() else {
        return;
    };
    // Doc comments become descriptions: prompt tokens that tell the model nothing.
    map.remove("format");
    map.remove("description");
    if let Some(Value::Object(properties)) = map.get_mut("properties") {
        properties.values_mut().for_each(make_strict);
        let names: Vec<Value> = properties.keys().cloned().map(Value::String).collect();
        map.insert("required".into(), Value::Array(names));
        map.insert("additionalProperties".into(), Value::Bool(false));
    }
    if let Some(items) = map.get_mut("items") {
        make_strict(items);
    }
    for key in ["anyOf", "oneOf", "allOf", "prefixItems"] {
        if let Some(Value::Array(list)) = map.get_mut(key) {
            list.iter_mut().for_each(make_strict);
        }
    }
}

/// Constrains the list at `pointer` (e.g. `/properties/matches`) to distinct `symbols`: its
/// items an `enum` of them, at most as many items as symbols (and at most [`MAX_CHOICES`]). With
/// no symbols the list must be empty (an empty `enum` is a schema some servers reject). Returns
/// whether the place exists; the tests check every question's places.
pub fn restrict(schema: &mut Value, pointer: &str, symbols: &[&str]) -> bool {
    let Some(list) = schema.pointer_mut(pointer).and_then(Value::as_object_mut) else {
        return false;
    };
    list.insert("maxItems".into(), symbols.len().min(MAX_CHOICES).into());
    if symbols.is_empty() {
        return true;
    }
    list.insert("uniqueItems".into(), true.into());
    match list.get_mut("items").and_then(Value::as_object_mut) {
        Some(items) => {
            items.insert("enum".into(), symbols.iter().map(|s| Value::String((*s).to_owned())).collect());
            true
        }
        None => false,
    }
}

/// Offers `spans` (the person's words, [`super::grounding::phrase_spans`]) as the `enum` of every
/// phrase the model reads in a schema (`action`, `text`, `subject`, `state`), with `null` where the
/// phrase may be missing, so a constraining server can write only the person's words. The phrase
/// keeps its `maxLength`, which marks its `enum` as a guide: [`conforms`] does not hold an answer
/// to it, since the grounding check ([`PersonText::contains`]) accepts what the enum cannot list
/// (case, inflection, typos) when a server does not constrain.
pub fn offer_phrases(schema: &mut Value, spans: &[String]) {
    let Some(map) = schema.as_object_mut() else {
        return;
    };
    if let Some(Value::Object(properties)) = map.get_mut("properties") {
        for (name, property) in properties.iter_mut() {
            if matches!(name.as_str(), "action" | "text" | "subject" | "state")
                && let Some(place) = property.as_object_mut()
                && place.contains_key("maxLength")
            {
                let nullable = match place.get("type") {
                    Some(Value::Array(types)) => types.iter().any(|t| t == "null"),
                    _ => false,
                };
                let mut values: Vec<Value> = spans.iter().cloned().map(Value::String).collect();
                if nullable {
                    values.push(Value::Null);
                }
                place.insert("enum".into(), Value::Array(values));
            }
            offer_phrases(property, spans);
        }
    }
    if let Some(items) = map.get_mut("items") {
        offer_phrases(items, spans);
    }
    for key in ["anyOf", "oneOf", "allOf", "prefixItems"] {
        if let Some(Value::Array(list)) = map.get_mut(key) {
            list.iter_mut().for_each(|s| offer_phrases(s, spans));
        }
    }
}

/// Checks an answer against the schema that was sent, whatever the server enforced: every string
/// within its `maxLength` or one of its `enum`, every list within its `maxItems`, every property
/// of the schema and no other. A repeated symbol is allowed here (servers that ignore
/// `uniqueItems` repeat) and folded when the answer is read.
pub fn conforms(value: &Value, schema: &Value) -> Result<(), Rejection> {
    let Some(map) = schema.as_object() else {
        return Ok(());
    };
    // A phrase's enum (it has a `maxLength` too) guides the server; the grounding check judges it.
    if let Some(Value::Array(symbols)) = map.get("enum").filter(|_| !map.contains_key("maxLength")) {
        return if symbols.contains(value) {
            Ok(())
        } else {
            Err(Rejection::retry(format!(
                "the answer named a symbol that is {} {} offered",
                super::NOT_OFFERED,
                symbols.len()
            )))
        };
    }
    for key in ["anyOf", "oneOf"] {
        if let Some(Value::Array(list)) = map.get(key) {
            let mut first_error = None;
            for option in list {
                match conforms(value, option) {
                    Ok(()) => return Ok(()),
                    Err(e) => {
                        first_error.get_or_insert(e);
                    }
                }
            }
            return Err(first_error.unwrap_or_else(|| Rejection::retry("the answer's JSON did not fit the schema")));
        }
    }
    let unfit = || Rejection::retry("the answer's JSON did not fit the schema");
    let fits_type = |ty: &str| match (ty, value) {
        ("null", Value::Null) | ("boolean", Value::Bool(_)) | ("string", Value::String(_)) => true,
        ("number", Value::Number(_)) | ("array", Value::Array(_)) | ("object", Value::Object(_)) => true,
        ("integer", Value::Number(n)) => n.is_i64() || n.is_u64(),
        _ => false,
    };
    let typed = match map.get("type") {
        Some(Value::String(t)) => fits_type(t),
        Some(Value::Array(ts)) => ts.iter().filter_map(Value::as_str).any(fits_type),
        _ => true,
    };
    if !typed {
        return Err(unfit());
    }
    match value {
        Value::String(text) => {
            if let Some(limit) = map.get("maxLength").and_then(Value::as_u64)
                && text.chars().count() as u64 > limit
            {
                return Err(Rejection::retry(format!("the answer had a text longer than its {limit} characters")));
            }
        }
        Value::Array(items) => {
            if let Some(limit) = map.get("maxItems").and_then(Value::as_u64)
                && items.len() as u64 > limit
            {
                return Err(Rejection::retry(format!("the answer listed more than the {limit} items allowed")));
            }
            if let Some(item_schema) = map.get("items") {
                items.iter().try_for_each(|item| conforms(item, item_schema))?;
            }
        }
        Value::Object(fields) => {
            if let Some(Value::Object(properties)) = map.get("properties") {
                if fields.keys().any(|k| !properties.contains_key(k))
                    || properties.keys().any(|k| !fields.contains_key(k))
                {
                    return Err(unfit());
                }
                for (name, property) in properties {
                    conforms(&fields[name], property)?;
                }
            }
        }
        _ => {}
    }
    Ok(())
}

/// Why an answer does not count, and whether asking again may help.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rejection {
    /// A short reason for a person, without the answer's text.
    pub reason: String,
    pub worth_retrying: bool,
}

impl Rejection {
    pub fn retry(reason: impl Into<String>) -> Self {
        Rejection { reason: reason.into(), worth_retrying: true }
    }

    pub fn fatal(reason: impl Into<String>) -> Self {
        Rejection { reason: reason.into(), worth_retrying: false }
    }
}

/// Parses an answer's content: exactly one JSON object of the expected shape, nothing around it.
pub fn parse_content<T: for<'de> Deserialize<'de>>(content: &str) -> Result<T, Rejection> {
    read_value(parse_json(content)?)
}

/// An answer's JSON as the answer type.
pub fn read_value<T: for<'de> Deserialize<'de>>(value: Value) -> Result<T, Rejection> {
    serde_json::from_value(value).map_err(|_| Rejection::retry("the answer's JSON did not fit the schema"))
}

/// An answer's content as one bare JSON object, nothing around it.
pub fn parse_json(content: &str) -> Result<Value, Rejection> {
    let trimmed = content.trim();
    if trimmed.is_empty() {
        return Err(Rejection::retry("the answer was empty"));
    }
    if trimmed.starts_with("```") {
        return Err(Rejection::retry("the answer was wrapped in a code fence, not bare JSON"));
    }
    if !trimmed.starts_with('{') {
        return Err(Rejection::retry("the answer was prose, not JSON"));
    }
    let value: Value = serde_json::from_str(trimmed).map_err(|e| {
        if e.is_eof() {
            Rejection::retry("the answer was cut off before its JSON ended")
        } else if e.to_string().starts_with("trailing characters") {
            Rejection::retry("the answer had text after its JSON")
        } else {
            Rejection::retry("the answer was not valid JSON")
        }
    })?;
    Ok(value)
}

fn clean_phrase(text: &str) -> Option<String> {
    let text: String = text.trim().chars().take(MAX_PHRASE_CHARS).collect();
    let text = text.trim().to_owned();
    if text.is_empty() { None } else { Some(text) }
}

/// A preposition as a role: one lower-case word, or nothing.
fn clean_role(role: Option<&str>) -> Option<String> {
    let role = role?.trim().to_lowercase();
    let plausible = !role.is_empty() && role.len() <= 16 && role.chars().all(|c| c.is_alphabetic());
    plausible.then_some(role)
}

fn phrase(answer: &PhraseAnswer) -> Option<ObjectPhrase> {
    Some(ObjectPhrase { text: clean_phrase(&answer.text)?, role: clean_role(answer.role.as_deref()) })
}

/// The rejection of an answer that read words the person did not write. The phrase is not
/// repeated: it may be anything the model made up.
fn not_in_text() -> Rejection {
    Rejection::retry(format!("the answer read a phrase that is {}", super::NOT_IN_TEXT))
}

/// `raw` cleaned ([`clean_phrase`]), when the person's text has it (as written, before the cut).
fn grounded(raw: Option<&str>, text: &PersonText) -> Result<Option<String>, Rejection> {
    match raw.and_then(clean_phrase) {
        Some(_) if raw.is_some_and(|r| !text.contains(r)) => Err(not_in_text()),
        other => Ok(other),
    }
}

fn grounded_phrase(answer: &PhraseAnswer, text: &PersonText) -> Result<Option<ObjectPhrase>, Rejection> {
    match phrase(answer) {
        Some(_) if !text.contains(&answer.text) => Err(not_in_text()),
        other => Ok(other),
    }
}

/// The query reading, cleaned: phrases trimmed and cut, empty ones dropped, at most
/// [`MAX_PHRASES`]; roles that are not one word dropped. Every phrase must be in `query`.
pub fn query_parts(answer: &QueryAnswer, query: &PersonText) -> Result<QueryParts, Rejection> {
    let mut objects = Vec::new();
    for object in answer.objects.iter().take(MAX_PHRASES) {
        if let Some(p) = grounded_phrase(object, query)? {
            objects.push(p);
        }
    }
    Ok(QueryParts { action: grounded(answer.action.as_deref(), query)?, objects })
}

/// The candidate that `symbol` names: the exact symbol, else the only one equal ignoring case.
fn candidate_index(symbol: &str, candidates: &[&str]) -> Option<usize> {
    let symbol = symbol.trim();
    candidates.iter().position(|c| *c == symbol).or_else(|| {
        let mut folded = candidates.iter().enumerate().filter(|(_, c)| c.eq_ignore_ascii_case(symbol));
        match (folded.next(), folded.next()) {
            (Some((i, _)), None) => Some(i),
            _ => None,
        }
    })
}

/// The indices of `symbols` among `candidates`, deduplicated in order; an unknown symbol rejects
/// the whole answer (its name is not repeated: it may be anything the model made up).
pub fn symbol_indices(symbols: &[String], candidates: &[&str]) -> Result<Vec<usize>, Rejection> {
    let mut out = Vec::new();
    for symbol in symbols {
        let index = candidate_index(symbol, candidates).ok_or_else(|| {
            Rejection::retry(format!(
                "the answer named a symbol that is {} {} offered",
                super::NOT_OFFERED,
                candidates.len()
            ))
        })?;
        if !out.contains(&index) {
            out.push(index);
        }
    }
    Ok(out)
}

/// Indices as the pipeline's [`Choice`].
pub fn choice(indices: Vec<usize>) -> Choice {
    match indices.as_slice() {
        [] => Choice::NoMatch,
        [index] => Choice::One { index: *index, confidence: 0.9 },
        _ => Choice::Several(indices),
    }
}

/// A matching answer against the candidates offered.
pub fn match_choice(answer: &MatchAnswer, candidates: &[Candidate]) -> Result<Choice, Rejection> {
    let symbols: Vec<&str> = candidates.iter().map(|c| c.symbol.as_str()).collect();
    Ok(choice(symbol_indices(&answer.matches, &symbols)?))
}

/// The rebuttal reading, cleaned like a query reading; claims without a state are dropped. Every
/// phrase (subjects, states, other objects, objects) must be in `rebuttal`.
pub fn rebuttal_parts(answer: &RebuttalAnswer, rebuttal: &PersonText) -> Result<RebuttalParts, Rejection> {
    let mut claims = Vec::new();
    for c in answer.claims.iter().take(MAX_PHRASES) {
        let subject = grounded(c.subject.as_deref(), rebuttal)?;
        let other = match &c.other {
            Some(other) => grounded_phrase(other, rebuttal)?,
            None => None,
        };
        let Some(state) = grounded(Some(&c.state), rebuttal)? else {
            continue;
        };
        claims.push(Claim {
            subject: subject.map(|text| ObjectPhrase { text, role: None }),
            state,
            negated: c.negated,
            other,
            robot: c.robot,
        });
    }
    let mut objects = Vec::new();
    for object in answer.objects.iter().take(MAX_PHRASES) {
        if let Some(p) = grounded_phrase(object, rebuttal)? {
            objects.push(p);
        }
    }
    Ok(RebuttalParts { claims, objects })
}

/// The fused answer, validated against the classes and skills its schema offered.
#[derive(Debug, Clone, PartialEq)]
pub struct FusedReading {
    pub parts: QueryParts,
    /// The skills the action phrase means (symbols), when there is an action phrase.
    pub skills: Vec<String>,
    /// Each object phrase (as in `parts`) with the classes it means (symbols).
    pub classes: Vec<(String, Vec<String>)>,
}

/// Checks a fused answer: every class and skill must be one offered, every phrase in `query`.
pub fn fused_reading(
    answer: &FusedAnswer,
    classes: &[&str],
    skills: &[&str],
    query: &PersonText,
) -> Result<FusedReading, Rejection> {
    let mut parts = QueryParts { action: grounded(answer.action.as_deref(), query)?, objects: Vec::new() };
    let skill_symbols: Vec<String> =
        symbol_indices(&answer.skills, skills)?.into_iter().map(|i| skills[i].to_owned()).collect();
    let mut matched = Vec::new();
    for object in answer.objects.iter().take(MAX_PHRASES) {
        let Some(p) = grounded_phrase(&PhraseAnswer { text: object.text.clone(), role: object.role.clone() }, query)?
        else {
            continue;
        };
        let symbols = symbol_indices(&object.classes, classes)?.into_iter().map(|i| classes[i].to_owned()).collect();
        matched.push((p.text.clone(), symbols));
        parts.objects.push(p);
    }
    if parts.action.is_none() && !skill_symbols.is_empty() {
        return Err(Rejection::retry(format!("the answer chose {}", super::NO_ACTION_PHRASE)));
    }
    Ok(FusedReading { parts, skills: skill_symbols, classes: matched })
}

impl FusedReading {
    /// The answer to the pipeline's question about `phrase` among `candidates`, when this reading
    /// covers it: the phrase is one it read and every symbol it chose is among those offered.
    pub fn answer(&self, kind: crate::oracle::MatchKind, phrase: &str, candidates: &[Candidate]) -> Option<Choice> {
        use crate::oracle::MatchKind;
        let symbols = match kind {
            // "The microwave" of a rebuttal is the "microwave" the query's reading matched.
            MatchKind::ObjectClass => {
                let said = bare_phrase(phrase);
                &self.classes.iter().find(|(text, _)| bare_phrase(text) == said)?.1
            }
            // The pipeline may add the objects' prepositions ("take" -> "take out of"); the fused
            // answer read the whole query, so it covers them.
            MatchKind::Action
                if self.parts.action.as_deref().is_some_and(|a| {
                    phrase == a || phrase.strip_prefix(a).is_some_and(|rest| rest.starts_with(' '))
                }) =>
            {
                &self.skills
            }
            _ => return None,
        };
        let offered: Vec<&str> = candidates.iter().map(|c| c.symbol.as_str()).collect();
        symbols.iter().map(|s| offered.iter().position(|o| o == s)).collect::<Option<Vec<usize>>>().map(choice)
    }
}

/// A phrase as compared with another: lower case, single spaces, without the determiners and
/// possessives the embedded lexicon lists.
fn bare_phrase(phrase: &str) -> String {
    let lexicon = crate::lexical::Lexicon::embedded();
    let words: Vec<String> = phrase.split_whitespace().map(str::to_lowercase).collect();
    let skip = words.iter().take_while(|w| lexicon.has_class(w, crate::lexical::WordClass::Det)).count();
    words[skip..].join(" ")
}

/// A localisation answer, checked: a visible object needs a place, a box must lie in the image.
pub fn image_location(answer: &LocateAnswer) -> Result<Option<ImageLocation>, Rejection> {
    if !answer.visible {
        return Ok(None);
    }
    let (Some(horizontal), Some(distance)) = (answer.horizontal, answer.distance) else {
        return Err(Rejection::retry("the answer saw the object but did not say where"));
    };
    let bbox = match answer.bbox {
        Some(b) => {
            let inside = b.iter().all(|v| v.is_finite() && (0.0..=1.0).contains(v));
            if !inside || b[0] >= b[2] || b[1] >= b[3] {
                return Err(Rejection::retry("the answer's bounding box is not a box inside the image"));
            }
            Some(b)
        }
        None => None,
    };
    Ok(Some(ImageLocation { horizontal, distance, bbox }))
}
