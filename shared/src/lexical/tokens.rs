//! Splitting robot symbols and English text into words, and the typo distance between words.

/// The most words of a text that are read; the rest is ignored.
pub(crate) const MAX_WORDS: usize = 64;
/// Longer "words" are junk and skipped.
const MAX_WORD_LEN: usize = 40;

/// Splits a robot symbol into lower-case words: on `_ - $ .`, spaces and digits, and at camelCase
/// boundaries; an instance suffix `$n` is dropped. `mug_green$2` -> `["mug", "green"]`,
/// `pickUpObject` -> `["pick", "up", "object"]`.
pub fn tokens(symbol: &str) -> Vec<String> {
    let base = match symbol.rsplit_once('$') {
        Some((b, n)) if n.chars().all(|c| c.is_ascii_digit()) => b,
        _ => symbol,
    };
    let chars: Vec<char> = base.chars().take(256).collect();
    let mut out = Vec::new();
    let mut cur = String::new();
    for (i, &c) in chars.iter().enumerate() {
        if !c.is_alphabetic() {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            continue;
        }
        if c.is_uppercase() && !cur.is_empty() {
            let prev_lower = chars.get(i.wrapping_sub(1)).is_some_and(|p| p.is_lowercase());
            let next_lower = chars.get(i + 1).is_some_and(|n| n.is_lowercase());
            let prev_upper = chars.get(i.wrapping_sub(1)).is_some_and(|p| p.is_uppercase());
            if prev_lower || (prev_upper && next_lower) {
                out.push(std::mem::take(&mut cur));
            }
        }
        cur.extend(c.to_lowercase());
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Optimal-string-alignment distance (insertions, deletions, substitutions, adjacent
/// transpositions) between `a` and `b`, or `max + 1` as soon as it is known to exceed `max`.
pub(crate) fn edit_distance(a: &str, b: &str, max: usize) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    if a.len().abs_diff(b.len()) > max {
        return max + 1;
    }
    let w = b.len() + 1;
    let mut prev2 = vec![0usize; w];
    let mut prev: Vec<usize> = (0..w).collect();
    let mut cur = vec![0usize; w];
    for i in 1..=a.len() {
        cur[0] = i;
        let mut row_min = cur[0];
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut d = (prev[j] + 1).min(cur[j - 1] + 1).min(prev[j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d = d.min(prev2[j - 2] + 1);
            }
            cur[j] = d;
            row_min = row_min.min(d);
        }
        if row_min > max {
            return max + 1;
        }
        std::mem::swap(&mut prev2, &mut prev);
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()].min(max + 1)
}

/// A word or a punctuation mark of English text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Piece {
    Word(String),
    /// `, ; :` and the like: ends a phrase.
    Break,
    /// `. ? !`: ends a sentence (and a phrase).
    End,
}

impl Piece {
    /// Whether the piece ends a phrase (a break or the end of a sentence).
    pub(crate) fn is_break(&self) -> bool {
        !matches!(self, Piece::Word(_))
    }
}

/// Splits text into lower-case words and breaks, expanding contractions (`can't` -> `can not`,
/// `what's` -> `what is`, possessive `'s` dropped). Reads at most [`MAX_WORDS`] words.
pub(crate) fn words(text: &str) -> Vec<Piece> {
    words_joining(text, &|_| None)
}

/// [`words`], reading a hyphenated word ("clip-on", "blow-up") as the one word `compound` gives
/// for it (the lexicon's compound), and as its parts when it gives none.
pub(crate) fn words_joining(text: &str, compound: &dyn Fn(&str) -> Option<String>) -> Vec<Piece> {
    words_with(text, compound, false)
}

/// The clitic `'s` of a noun, kept as a word of its own by [`words_keeping_clitic`]: it is a
/// possessive ("the dehumidifier's bucket") or "is"/"has" ("the shredder's jammed"), which only the
/// words after it tell.
pub(crate) const CLITIC_S: &str = "'s";

/// [`words_joining`], keeping a noun's `'s` as the word [`CLITIC_S`] instead of dropping it.
pub(crate) fn words_keeping_clitic(text: &str, compound: &dyn Fn(&str) -> Option<String>) -> Vec<Piece> {
    words_with(text, compound, true)
}

fn words_with(text: &str, compound: &dyn Fn(&str) -> Option<String>, keep_clitic: bool) -> Vec<Piece> {
    let mut out: Vec<Piece> = Vec::new();
    let mut count = 0usize;
    let mut cur = String::new();
    let mut cur_len = 0usize;
    let flush = |cur: &mut String, cur_len: &mut usize, out: &mut Vec<Piece>, count: &mut usize| {
        // A dash standing alone ("far too bright - switch it off") parts two clauses, like a comma.
        if !cur.is_empty() && cur.chars().all(|c| c == '-') {
            if out.last().is_some_and(|p| !p.is_break()) {
                out.push(Piece::Break);
            }
        } else if !cur.is_empty() && *cur_len <= MAX_WORD_LEN {
            let w = cur.trim_matches(|c| c == '\'' || c == '-' || c == '_');
            let joined = w.contains('-').then(|| compound(w)).flatten();
            for part in joined.map_or_else(|| expand(w, keep_clitic), |j| vec![j]) {
                out.push(Piece::Word(part));
                *count += 1;
            }
        }
        cur.clear();
        *cur_len = 0;
    };
    for c in text.chars() {
        if count >= MAX_WORDS {
            break;
        }
        let c = if c == '\u{2019}' || c == '\u{2018}' || c == '`' { '\'' } else { c };
        if c.is_alphanumeric() || c == '\'' || c == '-' || c == '_' || c == '$' {
            if cur_len <= MAX_WORD_LEN {
                cur.extend(c.to_lowercase());
            }
            cur_len += 1;
        } else {
            flush(&mut cur, &mut cur_len, &mut out, &mut count);
            if matches!(c, '.' | '?' | '!') {
                // A sentence end replaces a break just before it ("the mug, ?").
                if out.last() == Some(&Piece::Break) {
                    out.pop();
                }
                if out.last().is_some_and(|p| !p.is_break()) {
                    out.push(Piece::End);
                }
            } else if matches!(c, ',' | ';' | ':' | '(' | ')' | '"' | '\u{2013}' | '\u{2014}')
                && out.last().is_some_and(|p| !p.is_break())
            {
                out.push(Piece::Break);
            }
        }
    }
    if count < MAX_WORDS {
        flush(&mut cur, &mut cur_len, &mut out, &mut count);
    }
    out
}

/// Contractions and hyphens: `can't` -> `can not`, `light-green` -> `light green`.
fn expand(w: &str, keep_clitic: bool) -> Vec<String> {
    let fixed: &[(&str, &[&str])] = &[
        ("can't", &["can", "not"]),
        ("cant", &["can", "not"]),
        ("cannot", &["can", "not"]),
        ("won't", &["will", "not"]),
        ("wont", &["will", "not"]),
        ("dont", &["do", "not"]),
        ("doesnt", &["does", "not"]),
        ("didnt", &["did", "not"]),
        ("isnt", &["is", "not"]),
        ("couldnt", &["could", "not"]),
        ("wouldnt", &["would", "not"]),
        ("shouldnt", &["should", "not"]),
        ("arent", &["are", "not"]),
        ("wasnt", &["was", "not"]),
        ("havent", &["have", "not"]),
        ("hasnt", &["has", "not"]),
        // "the candle thats lit", "whats wrong": `'s` of a pronoun written without its
        // apostrophe.
        ("thats", &["that", "is"]),
        ("whats", &["what", "is"]),
        ("theres", &["there", "is"]),
        ("wheres", &["where", "is"]),
        ("i'm", &["i", "am"]),
        ("let's", &["let", "us"]),
    ];
    if let Some((_, parts)) = fixed.iter().find(|(k, _)| *k == w) {
        return parts.iter().map(|s| (*s).to_string()).collect();
    }
    let mut out: Vec<String> = Vec::new();
    let mut w = w.to_string();
    if let Some(stem) = w.strip_suffix("n't") {
        out.extend(expand_hyphens(stem));
        out.push("not".to_string());
        return out;
    }
    for suffix in ["'s", "'re", "'ll", "'ve", "'m", "'d", "'"] {
        if let Some(stem) = w.strip_suffix(suffix) {
            let keep_is = suffix == "'s" && matches!(stem, "what" | "it" | "that" | "there" | "where" | "who" | "how");
            w = stem.to_string();
            if keep_is {
                out.extend(expand_hyphens(&w));
                out.push("is".to_string());
                return out;
            }
            // "you're holding it", "we've got it": the verb is what a rebuttal turns on.
            let verb = match suffix {
                "'re" => Some("are"),
                "'ve" => Some("have"),
                "'m" => Some("am"),
                _ => None,
            };
            if let Some(verb) = verb {
                out.extend(expand_hyphens(&w));
                out.push(verb.to_string());
                return out;
            }
            if keep_clitic && suffix == "'s" && !w.is_empty() {
                out.extend(expand_hyphens(&w));
                out.push(CLITIC_S.to_string());
                return out;
            }
            break;
        }
    }
    out.extend(expand_hyphens(&w));
    out
}

fn expand_hyphens(w: &str) -> Vec<String> {
    w.split(['-', '\'', '_']).filter(|s| !s.is_empty()).flat_map(split_digits).collect()
}

/// Letters and digits run together are separate words, as in a symbol (`wd40` -> `wd 40`,
/// `3m` -> `3 m`); an instance id (`mug$2`) stays whole.
fn split_digits(w: &str) -> Vec<String> {
    if w.contains('$') {
        return vec![w.to_string()];
    }
    let mut out: Vec<String> = Vec::new();
    let mut prev_digit = None;
    for c in w.chars() {
        let digit = c.is_ascii_digit();
        if prev_digit != Some(digit) {
            out.push(String::new());
        }
        if let Some(last) = out.last_mut() {
            last.push(c);
        }
        prev_digit = Some(digit);
    }
    out
}
