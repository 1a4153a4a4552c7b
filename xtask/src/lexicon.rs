//! `cargo xtask lexicon`: generates the embedded household lexicon in `assets/lexicon/` from
//! WordNet 3.0 (Debian's `wordnet-base`, files under `/usr/share/wordnet`).
//!
//! The seed vocabulary and the hyponym roots are data, in `assets/lexicon/seeds.txt`. The output
//! is line-oriented text that `reconcile-core` embeds with `include_str!`:
//!
//! - `wordnet.tsv`: the selected synsets (`n`/`v`/`a` lines: id, lexicographer file, lemmas with
//!   their sense rank, hypernyms, and for verbs the verb group, for adjectives similar-to) and the
//!   morphological exceptions (`x` lines: inflected form, base form);
//! - `words.txt`: single-word lemmas that count as known English words.
//!
//! Usage: `cargo xtask lexicon [--wordnet DIR] [--out DIR]`.

use anyhow::{Context, Result, bail};
use std::collections::{BTreeMap, BTreeSet, HashMap, VecDeque};
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

/// Noun lexicographer files kept for seed words: artifact, food, substance (object and plant only
/// when a word has none of those).
const NOUN_FILES: &[u8] = &[6, 13, 27];
const NOUN_FALLBACK_FILES: &[u8] = &[17, 20];
/// Verb lexicographer files of physical manipulation: change, consumption, contact, creation,
/// motion, possession.
const VERB_FILES: &[u8] = &[30, 34, 35, 36, 38, 40];

/// WordNet's lexicographer files by number (lexnames(5)).
const LEXFILES: &[&str] = &[
    "adj.all",
    "adj.pert",
    "adv.all",
    "noun.Tops",
    "noun.act",
    "noun.animal",
    "noun.artifact",
    "noun.attribute",
    "noun.body",
    "noun.cognition",
    "noun.communication",
    "noun.event",
    "noun.feeling",
    "noun.food",
    "noun.group",
    "noun.location",
    "noun.motive",
    "noun.object",
    "noun.person",
    "noun.phenomenon",
    "noun.plant",
    "noun.possession",
    "noun.process",
    "noun.quantity",
    "noun.relation",
    "noun.shape",
    "noun.state",
    "noun.substance",
    "noun.time",
    "verb.body",
    "verb.change",
    "verb.cognition",
    "verb.communication",
    "verb.competition",
    "verb.consumption",
    "verb.contact",
    "verb.creation",
    "verb.emotion",
    "verb.motion",
    "verb.perception",
    "verb.possession",
    "verb.social",
    "verb.stative",
    "verb.weather",
    "adj.ppl",
];

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
struct Key {
    pos: char,
    offset: u32,
}

#[derive(Debug)]
struct Synset {
    lexfile: u8,
    words: Vec<String>,
    /// (pointer symbol, target)
    ptrs: Vec<(String, Key)>,
}

#[derive(Debug, Default)]
struct WordNet {
    synsets: HashMap<Key, Synset>,
    /// (pos, lemma) -> synsets in sense order
    index: HashMap<(char, String), Vec<Key>>,
    tagged: BTreeSet<String>,
    all_verbs: BTreeSet<String>,
    exceptions: Vec<(char, String, String)>,
}

fn norm_pos(c: char) -> char {
    if c == 's' { 'a' } else { c }
}

fn clean_word(w: &str) -> String {
    // Adjective markers: "(a)", "(p)", "(ip)".
    let w = w.split('(').next().unwrap_or(w);
    w.to_lowercase()
}

fn parse_data(wn: &mut WordNet, path: &Path) -> Result<()> {
    let text = fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    for line in text.lines() {
        if line.starts_with(' ') || line.is_empty() {
            continue;
        }
        let body = line.split(" | ").next().unwrap_or(line);
        let f: Vec<&str> = body.split_whitespace().collect();
        if f.len() < 4 {
            continue;
        }
        let offset: u32 = f[0].parse()?;
        let lexfile: u8 = f[1].parse()?;
        let pos = norm_pos(f[2].chars().next().unwrap_or('n'));
        let w_cnt = usize::from_str_radix(f[3], 16)?;
        let mut i = 4;
        let mut words = Vec::new();
        for _ in 0..w_cnt {
            words.push(clean_word(f[i]));
            i += 2;
        }
        let p_cnt: usize = f[i].parse()?;
        i += 1;
        let mut ptrs = Vec::new();
        for _ in 0..p_cnt {
            let sym = f[i].to_string();
            let target: u32 = f[i + 1].parse()?;
            let tpos = norm_pos(f[i + 2].chars().next().unwrap_or('n'));
            ptrs.push((sym, Key { pos: tpos, offset: target }));
            i += 4;
        }
        wn.synsets.insert(Key { pos, offset }, Synset { lexfile, words, ptrs });
    }
    Ok(())
}

fn parse_index(wn: &mut WordNet, path: &Path) -> Result<()> {
    let text = fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    for line in text.lines() {
        if line.starts_with(' ') || line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 6 {
            continue;
        }
        let lemma = f[0].to_string();
        let pos = norm_pos(f[1].chars().next().unwrap_or('n'));
        let synset_cnt: usize = f[2].parse()?;
        let p_cnt: usize = f[3].parse()?;
        let tagged: usize = f[5 + p_cnt].parse()?;
        let offsets = &f[6 + p_cnt..];
        let keys: Vec<Key> =
            offsets.iter().take(synset_cnt).filter_map(|o| o.parse().ok()).map(|offset| Key { pos, offset }).collect();
        let single = lemma.chars().all(|c| c.is_ascii_lowercase());
        if single && tagged > 0 {
            wn.tagged.insert(lemma.clone());
        }
        if single && pos == 'v' {
            wn.all_verbs.insert(lemma.clone());
        }
        wn.index.insert((pos, lemma), keys);
    }
    Ok(())
}

fn parse_exc(wn: &mut WordNet, path: &Path, pos: char) -> Result<()> {
    let text = fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    for line in text.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() >= 2 {
            wn.exceptions.push((pos, f[0].to_string(), f[1].to_string()));
        }
    }
    Ok(())
}

#[derive(Debug, Default)]
struct Seeds {
    /// Lexicographer files included whole: `noun.artifact`, `verb.contact`.
    files: Vec<String>,
    roots: Vec<String>,
    nouns: Vec<String>,
    verbs: Vec<String>,
    adjectives: Vec<String>,
}

fn parse_seeds(text: &str) -> Result<Seeds> {
    let mut seeds = Seeds::default();
    let mut section = String::new();
    for line in text.lines() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        if line.starts_with('[') && line.ends_with(']') {
            section = line.trim_matches(|c| c == '[' || c == ']').to_string();
            continue;
        }
        let list = match section.as_str() {
            "files" => &mut seeds.files,
            "roots" => &mut seeds.roots,
            "nouns" => &mut seeds.nouns,
            "verbs" => &mut seeds.verbs,
            "adjectives" => &mut seeds.adjectives,
            other => bail!("seeds: unknown section [{other}]"),
        };
        list.extend(line.split_whitespace().map(str::to_string));
    }
    Ok(seeds)
}

/// `container.n.01` -> the synset.
fn root_key(wn: &WordNet, spec: &str) -> Result<Key> {
    let parts: Vec<&str> = spec.rsplitn(3, '.').collect();
    if parts.len() != 3 {
        bail!("root {spec}: expected lemma.pos.NN");
    }
    let (sense, pos, lemma) = (parts[0], parts[1], parts[2]);
    let sense: usize = sense.parse()?;
    let pos = pos.chars().next().unwrap_or('n');
    let keys = wn.index.get(&(pos, lemma.to_string())).with_context(|| format!("root {spec}: no such lemma"))?;
    keys.get(sense.wrapping_sub(1)).copied().with_context(|| format!("root {spec}: no such sense"))
}

fn senses_in(wn: &WordNet, pos: char, lemma: &str, files: &[u8]) -> Vec<Key> {
    wn.index
        .get(&(pos, lemma.to_string()))
        .map(|keys| {
            keys.iter().copied().filter(|k| wn.synsets.get(k).is_some_and(|s| files.contains(&s.lexfile))).collect()
        })
        .unwrap_or_default()
}

fn targets<'a>(s: &'a Synset, sym: &'a str) -> impl Iterator<Item = Key> + 'a {
    s.ptrs.iter().filter(move |(p, _)| p == sym).map(|(_, k)| *k)
}

/// The household selection, and the synsets of the whole lexicographer files of `[files]`
/// outside it (with their hypernyms): the wide vocabulary, which names and relates words but
/// does not make them household words.
fn select_all(wn: &WordNet, seeds: &Seeds) -> Result<(BTreeSet<Key>, BTreeSet<Key>)> {
    let core = select(wn, seeds)?;
    let mut wide: BTreeSet<Key> = BTreeSet::new();
    for name in &seeds.files {
        let number =
            LEXFILES.iter().position(|f| f == name).with_context(|| format!("no lexicographer file {name}"))?;
        wide.extend(
            wn.synsets.iter().filter(|(k, s)| usize::from(s.lexfile) == number && !core.contains(k)).map(|(k, _)| *k),
        );
    }
    let mut queue: VecDeque<Key> = wide.iter().copied().collect();
    while let Some(k) = queue.pop_front() {
        if let Some(s) = wn.synsets.get(&k) {
            for h in targets(s, "@") {
                if !core.contains(&h) && wide.insert(h) {
                    queue.push_back(h);
                }
            }
        }
    }
    Ok((core, wide))
}

fn select(wn: &WordNet, seeds: &Seeds) -> Result<BTreeSet<Key>> {
    let mut chosen: BTreeSet<Key> = BTreeSet::new();
    // Noun roots: hyponym closure.
    for spec in &seeds.roots {
        let root = root_key(wn, spec)?;
        let mut queue = VecDeque::from([root]);
        while let Some(k) = queue.pop_front() {
            if !chosen.insert(k) {
                continue;
            }
            if let Some(s) = wn.synsets.get(&k) {
                queue.extend(targets(s, "~"));
            }
        }
    }
    // Seed nouns.
    for w in &seeds.nouns {
        let mut keys = senses_in(wn, 'n', w, NOUN_FILES);
        if keys.is_empty() {
            keys = senses_in(wn, 'n', w, NOUN_FALLBACK_FILES);
        }
        if keys.is_empty() {
            eprintln!("lexicon: seed noun {w} not found in WordNet");
        }
        chosen.extend(keys);
    }
    // Seed verbs, their verb groups and two levels of troponyms.
    for w in &seeds.verbs {
        let keys = senses_in(wn, 'v', w, VERB_FILES);
        if keys.is_empty() {
            eprintln!("lexicon: seed verb {w} not found in WordNet");
        }
        for k in keys {
            chosen.insert(k);
            let Some(s) = wn.synsets.get(&k) else {
                continue;
            };
            chosen.extend(targets(s, "$"));
            for t in targets(s, "~") {
                chosen.insert(t);
                if let Some(ts) = wn.synsets.get(&t) {
                    chosen.extend(targets(ts, "~"));
                }
            }
        }
    }
    // Seed adjectives and their satellites.
    for w in &seeds.adjectives {
        let keys = wn.index.get(&('a', w.clone())).cloned().unwrap_or_default();
        if keys.is_empty() {
            eprintln!("lexicon: seed adjective {w} not found in WordNet");
        }
        for k in keys {
            chosen.insert(k);
            if let Some(s) = wn.synsets.get(&k) {
                chosen.extend(targets(s, "&").filter(|t| t.pos == 'a'));
            }
        }
    }
    // Hypernym closure of every chosen noun and verb.
    let mut queue: VecDeque<Key> = chosen.iter().copied().filter(|k| k.pos != 'a').collect();
    while let Some(k) = queue.pop_front() {
        if let Some(s) = wn.synsets.get(&k) {
            for h in targets(s, "@") {
                if chosen.insert(h) {
                    queue.push_back(h);
                }
            }
        }
    }
    Ok(chosen)
}

fn render(wn: &WordNet, chosen: &BTreeSet<Key>, wide: &BTreeSet<Key>) -> (String, String) {
    let ids: HashMap<Key, usize> = chosen.iter().enumerate().map(|(i, k)| (*k, i)).collect();
    let mut out = String::new();
    out.push_str(
        "# reconcile household lexicon, generated by `cargo xtask lexicon` from WordNet 3.0 \
         (see WORDNET_LICENSE).\n# n|v|a <TAB> id <TAB> lexfile <TAB> lemma/sense-rank ... \
         <TAB> hypernym ids <TAB> verb-group (v) or similar-to (a) ids\n# N|V: the same for the \
         wide vocabulary (whole lexicographer files, not household words)\n# x <TAB> pos <TAB> \
         inflected <TAB> base\n",
    );
    let mut vocab: BTreeSet<String> = BTreeSet::new();
    for k in chosen {
        let Some(s) = wn.synsets.get(k) else { continue };
        let id = ids[k];
        let words: Vec<String> = s
            .words
            .iter()
            .map(|w| {
                vocab.insert(w.clone());
                let rank = wn
                    .index
                    .get(&(k.pos, w.clone()))
                    .and_then(|keys| keys.iter().position(|x| x == k))
                    .map_or(99, |p| p + 1);
                format!("{w}/{rank}")
            })
            .collect();
        let list = |sym: &str| -> String {
            let mut v: Vec<usize> = targets(s, sym).filter_map(|t| ids.get(&t).copied()).collect();
            v.sort_unstable();
            v.dedup();
            v.iter().map(usize::to_string).collect::<Vec<_>>().join(" ")
        };
        let extra = match k.pos {
            'v' => list("$"),
            'a' => list("&"),
            _ => String::new(),
        };
        let pos = if wide.contains(k) { k.pos.to_ascii_uppercase() } else { k.pos };
        let _ = writeln!(out, "{pos}\t{id}\t{}\t{}\t{}\t{extra}", s.lexfile, words.join(" "), list("@"));
    }
    let mut seen = BTreeSet::new();
    for (pos, infl, base) in &wn.exceptions {
        if vocab.contains(base) && infl != base && seen.insert((*pos, infl.clone(), base.clone())) {
            let _ = writeln!(out, "x\t{pos}\t{infl}\t{base}");
        }
    }
    let mut words: BTreeSet<String> = wn.tagged.clone();
    words.extend(wn.all_verbs.iter().cloned());
    words.extend(vocab.into_iter().filter(|w| w.chars().all(|c| c.is_ascii_lowercase())));
    let mut list =
        String::from("# Known English words (WordNet 3.0 lemmas: sense-tagged, verbs, household vocabulary).\n");
    for w in words {
        list.push_str(&w);
        list.push('\n');
    }
    (out, list)
}

fn workspace_root() -> PathBuf {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().map_or(manifest.clone(), Path::to_path_buf)
}

/// Entry point of `cargo xtask lexicon [--wordnet DIR] [--out DIR]`.
pub fn run(args: &[String]) -> Result<()> {
    let mut wordnet = PathBuf::from("/usr/share/wordnet");
    let mut out_dir = workspace_root().join("assets/lexicon");
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--wordnet" => wordnet = it.next().context("--wordnet needs a directory")?.into(),
            "--out" => out_dir = it.next().context("--out needs a directory")?.into(),
            other => bail!("lexicon: unknown argument {other}"),
        }
    }
    if !wordnet.join("data.noun").exists() {
        bail!(
            "WordNet not found in {} (install Debian's wordnet-base: apt-get install wordnet-base)",
            wordnet.display()
        );
    }
    let mut wn = WordNet::default();
    for (pos, name) in [('n', "noun"), ('v', "verb"), ('a', "adj")] {
        parse_data(&mut wn, &wordnet.join(format!("data.{name}")))?;
        parse_index(&mut wn, &wordnet.join(format!("index.{name}")))?;
        parse_exc(&mut wn, &wordnet.join(format!("{name}.exc")), pos)?;
    }
    parse_index(&mut wn, &wordnet.join("index.adv"))?;
    let seeds_path = out_dir.join("seeds.txt");
    let seeds =
        parse_seeds(&fs::read_to_string(&seeds_path).with_context(|| format!("reading {}", seeds_path.display()))?)?;
    let (core, wide) = select_all(&wn, &seeds)?;
    let chosen: BTreeSet<Key> = core.union(&wide).copied().collect();
    let (data, words) = render(&wn, &chosen, &wide);
    let mut counts: BTreeMap<char, usize> = BTreeMap::new();
    for k in &chosen {
        *counts.entry(k.pos).or_default() += 1;
    }
    fs::write(out_dir.join("wordnet.tsv"), &data)?;
    fs::write(out_dir.join("words.txt"), &words)?;
    eprintln!(
        "lexicon: {} synsets ({:?}), wordnet.tsv {} bytes, words.txt {} bytes",
        chosen.len(),
        counts,
        data.len(),
        words.len()
    );
    Ok(())
}
