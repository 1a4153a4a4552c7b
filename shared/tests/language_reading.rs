//! The embedded matcher's reading of everyday sentences, phenomenon by phenomenon, with
//! sentences written for these tests: question frames and statements, particles split from their
//! verb, verbs with their result, light verbs, amounts and times, partitives, trailing sentences,
//! typos of frame words; the choice of skills by phrasal verbs and results, and of classes by
//! part names, compounds and contents; rebuttals with pronouns, parts, evidence clauses and
//! negated states.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

use reconcile_core::lexical::LexicalOracle;
use reconcile_core::oracle::{Candidate, Choice, MatchKind, Oracle};

/// Each query reads as the action and the object phrases (`text` or `text@role`).
fn check_reading(rows: &[(&str, Option<&str>, &[&str])]) {
    let mut failures = Vec::new();
    for (query, action, objects) in rows {
        let got = LexicalOracle::new().read_query(query).unwrap();
        let got_objects: Vec<String> = got
            .objects
            .iter()
            .map(|o| match &o.role {
                Some(r) => format!("{}@{r}", o.text),
                None => o.text.clone(),
            })
            .collect();
        if got.action.as_deref() != *action || got_objects != *objects {
            failures.push(format!("{query:?}: got {:?} {got_objects:?}, want {action:?} {objects:?}", got.action));
        }
    }
    assert!(failures.is_empty(), "{} of {} rows failed:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn question_frames_give_the_verb_and_the_object() {
    check_reading(&[
        ("What's stopping you from lifting the kettle?", Some("lifting"), &["kettle"]),
        ("what keeps you from emptying the bin", Some("emptying"), &["bin"]),
        ("What is preventing you from opening the oven?", Some("opening"), &["oven"]),
        ("any chance you could bring me the remote", Some("bring"), &["remote"]),
        ("Is there any reason you won't wash the pan?", Some("wash"), &["pan"]),
        ("you never fetch my slippers", Some("fetch"), &["slippers"]),
        ("You didn't put the butter in the fridge.", Some("put"), &["butter", "fridge@in"]),
        ("Why haven't you closed the window?", Some("closed"), &["window"]),
        ("Would you mind passing the salt?", Some("passing"), &["salt"]),
        ("I need the scissors, why won't you give them to me?", Some("give"), &["scissors"]),
        ("wy cant yuo grab the cup", Some("grab"), &["cup"]),
    ]);
}

#[test]
fn particles_results_and_light_verbs() {
    check_reading(&[
        // A particle split from its verb, and several of them.
        ("why won't you switch the kettle on", Some("switch on"), &["kettle"]),
        ("can you turn the music down a little?", Some("turn down"), &["music"]),
        ("why can't you put the book back up on the shelf", Some("put back up"), &["book", "shelf@on"]),
        ("why won't you take the coat down off the hook", Some("take down"), &["coat", "hook@off"]),
        // A particle before its object stays a particle; "off the hook" is a place.
        ("why can't you pick up the keys off the floor", Some("pick up"), &["keys", "floor@off"]),
        // A verb with its result.
        ("why can't you wedge the gate open", Some("wedge open"), &["gate"]),
        ("why won't you wipe the table dry", Some("wipe dry"), &["table"]),
        // Light verbs: the deverbal noun is the action.
        ("why can't you give the floor a sweep", Some("sweep"), &["floor"]),
        ("why won't you give the window a clean", Some("clean"), &["window"]),
        ("Why won't you take a look at the plant?", Some("look"), &["plant@at"]),
        // A bare verb after a preposition goes with the action.
        ("why won't you put the phone on charge", Some("put charge"), &["phone"]),
    ]);
}

#[test]
fn amounts_times_partitives_places_and_other_sentences() {
    check_reading(&[
        ("why won't you open the blinds a touch", Some("open"), &["blinds"]),
        ("why can't you set the oven for eight", Some("set"), &["oven"]),
        ("why won't you bring me a couple of plates", Some("bring"), &["plates"]),
        ("why can't you hand me a pair of socks", Some("hand"), &["socks"]),
        ("why can't you grab the mug behind the kettle", Some("grab"), &["mug behind the kettle"]),
        ("Why won't you open the door? It's hot in here.", Some("open"), &["door"]),
        ("Where's my wallet? Can you fetch it?", Some("fetch"), &["wallet"]),
        ("Where has my cup got to?", None, &["cup"]),
        // A verb form that may be a noun's second half stays in the phrase.
        ("why can't you fetch the dog leads", Some("fetch"), &["dog leads"]),
        // A clause of circumstances says nothing about the action's objects.
        ("you never bring me the paper when I ask", Some("bring"), &["paper"]),
        ("Could you lift the lid? Or can't you?", Some("lift"), &["lid"]),
    ]);
}

fn candidates(symbols: &[&str]) -> Vec<Candidate> {
    symbols
        .iter()
        .map(|s| {
            let mut parts = s.split('|');
            let mut c = Candidate::new(parts.next().unwrap_or(""));
            for d in parts {
                c = c.described(d);
            }
            c
        })
        .collect()
}

/// Each phrase chooses these symbols (empty: none) among `symbols` (`symbol|description|...`).
fn check_choice(kind: MatchKind, symbols: &[&str], rows: &[(&str, &[&str])]) {
    let cands = candidates(symbols);
    let mut failures = Vec::new();
    for (phrase, want) in rows {
        let got: Vec<&str> = match LexicalOracle::new().choose(kind, phrase, &cands).unwrap() {
            Choice::One { index, .. } => vec![cands[index].symbol.as_str()],
            Choice::Several(ix) => ix.iter().map(|&i| cands[i].symbol.as_str()).collect(),
            Choice::NoMatch => Vec::new(),
        };
        let mut sorted = got.clone();
        sorted.sort_unstable();
        let mut want_sorted = want.to_vec();
        want_sorted.sort_unstable();
        if sorted != want_sorted {
            failures.push(format!("{phrase:?}: got {got:?}, want {want:?}"));
        }
    }
    assert!(failures.is_empty(), "{} of {} rows failed:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn phrasal_skills_and_results() {
    let skills = &["pick_up", "take_out", "hang_up", "put_back", "switch_on", "switch_off", "push_shut", "pull_open"];
    check_choice(
        MatchKind::Action,
        skills,
        &[
            ("turn on", &["switch_on"]),
            ("turn off", &["switch_off"]),
            ("hang back up", &["hang_up"]),
            ("hang on", &["hang_up"]),
            ("get out of", &["take_out"]),
            ("lift up", &["pick_up"]),
            ("put back", &["put_back"]),
            // By the result in the skill's name, or in the phrase.
            ("shut", &["push_shut"]),
            ("close", &["push_shut"]),
            ("open", &["pull_open"]),
            ("jam open", &["pull_open"]),
            // A verb of putting with exactly the skill's particle.
            ("pop on", &["switch_on"]),
            // A verb of its own is not a skill.
            ("paint", &[]),
            ("type on", &[]),
        ],
    );
}

#[test]
fn names_compounds_and_contents() {
    let classes = &[
        "cellphone|mobile phone|phone",
        "hairbrush|hair brush|brush",
        "sink_plug|plug of the wash basin|plug",
        "ikea_kallax|shelf unit with storage boxes|shelving",
        "spray_can|can of WD-40|supply",
        "coat_hook|hook on the wall|hook",
        "glasses|pair of reading glasses|eyewear",
    ];
    check_choice(
        MatchKind::ObjectClass,
        classes,
        &[
            // One part of a compound name that is no household noun of its own.
            ("mobile", &["cellphone"]),
            // The head of a compound name, and a compound written apart.
            ("hook", &["coat_hook"]),
            ("hair brush", &["hairbrush"]),
            // Another kind of the same head is not this one.
            ("clothes brush", &[]),
            ("toilet brush", &[]),
            // What a description says a thing holds or has, and a name with a number.
            ("storage boxes", &["ikea_kallax"]),
            ("WD40", &["spray_can"]),
            ("reading glasses", &["glasses"]),
            // An unknown word beside a head that matches does not make the thing unknown.
            ("zorbly hairbrush", &["hairbrush"]),
        ],
    );
}

/// Each rebuttal reads as these claims: `subject|state|negated` (`-` for no subject).
fn check_rebuttal(rows: &[(&str, &[&str])]) {
    let mut failures = Vec::new();
    for (rebuttal, want) in rows {
        let got: Vec<String> = LexicalOracle::new()
            .read_rebuttal(rebuttal)
            .unwrap()
            .claims
            .iter()
            .map(|c| {
                let subject = c.subject.as_ref().map_or("-".to_owned(), |s| s.text.clone());
                format!("{subject}|{}|{}", c.state, c.negated)
            })
            .collect();
        if got != *want {
            failures.push(format!("{rebuttal:?}: got {got:?}, want {want:?}"));
        }
    }
    assert!(failures.is_empty(), "{} of {} rows failed:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn rebuttals_pronouns_parts_evidence_and_polarity() {
    check_rebuttal(&[
        // A state of a dimension whose values deny each other is said by its positive value.
        ("the kettle is not switched off", &["kettle|on|false"]),
        ("The oven is off.", &["oven|on|true"]),
        ("the window isn't closed", &["window|open|false"]),
        // Locking is its own dimension: "not locked" is not "open".
        ("the gate isn't locked", &["gate|locked|true"]),
        ("I unlocked it this morning", &["-|locked|true"]),
        // Pronouns and "that one" are the thing the explanation was about.
        ("you're holding that one already", &["-|holding|false"]),
        ("I've switched it back on", &["-|on|false"]),
        ("but you've already got the towel in your hand", &["towel|got|false"]),
        // A part for the whole.
        ("the lid is open", &["-|open|false"]),
        // Evidence is not a claim of its own.
        ("It's on, I can hear it humming.", &["-|on|false"]),
        ("I can see it is open", &["-|open|false"]),
    ]);
}
