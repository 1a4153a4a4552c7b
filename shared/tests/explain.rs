//! The explanation pipeline end to end with the embedded lexical oracle: each divergence from
//! several phrasings (the paper's example queries, paraphrases, typos, synonyms, a query naming
//! no object, one naming no known action), on two scenes.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

mod common;

use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::scene::Scene;
use reconcile_core::wire::{Divergence, Explanation};

fn ask(scene: &Scene, query: &str, options: ExplainOptions) -> Explanation {
    explain(scene, query, &mut LexicalOracle::new(), options).unwrap()
}

/// One row: the query, the divergence code (`?` for a question back), and the symbols expected
/// (`-` for null). `blocked` and `unmet` are checked only for D_SA rows.
fn check(scene: &Scene, rows: &[(&str, &str, &str, &str)]) {
    let mut failures = Vec::new();
    for (query, divergence, class, instance) in rows {
        let e = ask(scene, query, ExplainOptions::default());
        let got_divergence = e.divergence.map_or("?".to_owned(), |d| d.code().to_owned());
        let got_class = e.object_class.clone().unwrap_or("-".into());
        let got_instance = e.object_instance.clone().unwrap_or("-".into());
        if (got_divergence.as_str(), got_class.as_str(), got_instance.as_str()) != (*divergence, *class, *instance) {
            failures.push(format!(
                "{query:?}: got {got_divergence} {got_class} {got_instance}, want {divergence} {class} {instance} ({})",
                e.explanation
            ));
        }
        assert!(!e.explanation.contains('$'), "{query}: raw id in {:?}", e.explanation);
        assert!(!e.explanation.is_empty());
        assert_eq!(e.oracle, "lexical");
    }
    assert!(failures.is_empty(), "{} of {} rows failed:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn kitchen_false_divergence() {
    check(
        &common::scene("kitchen"),
        &[
            ("Why can you not grasp the apple?", "FD", "red_apple", "red_apple$1"),
            ("why can't you pick up the red apple", "FD", "red_apple", "red_apple$1"),
            ("Robot, why won't you grab the apple?", "FD", "red_apple", "red_apple$1"),
            ("why cant u take the aple", "FD", "red_apple", "red_apple$1"),
            ("Why can't you lift the thermos bottle?", "FD", "thermos", "thermos$3"),
            ("why can't you fetch the vacuum flask", "FD", "thermos", "thermos$3"),
            ("why can't you grasp the greenish cup?", "FD", "mug_green", "mug_green$2"),
            ("Why can't you open the kitchen cabinet?", "FD", "ikea_bagganas", "ikea_bagganas$6"),
            ("why is the microwave not opening for me", "FD", "microwave", "microwave$5"),
            ("Why won't you close the drawer?", "FD", "drawer", "drawer$4"),
            ("why can't you turn on the microwave", "FD", "microwave", "microwave$5"),
            ("why can't you grasp", "FD", "-", "-"),
        ],
    );
}

#[test]
fn kitchen_unmet_preconditions() {
    let scene = common::scene("kitchen");
    check(
        &scene,
        &[
            ("Why can't you pour into the green mug?", "D_SA", "mug_green", "mug_green$2"),
            ("why won't you pour from the thermos into the green mug", "D_SA", "mug_green", "mug_green$2"),
            ("why cannot you pour some coffee into my greenish cup?", "D_SA", "mug_green", "mug_green$2"),
            ("Hey robot, I cannot open the drawer, what is the issue?", "D_SA", "drawer", "drawer$4"),
            ("Why won't you put the greenish cup in the microwave?", "D_SA", "mug_green", "mug_green$2"),
            ("why can't you put the mug into the kitchen cabinet", "D_SA", "mug_green", "mug_green$2"),
            ("why can't you hand me the thermos", "D_SA", "thermos", "thermos$3"),
            ("why can you not close the microwave?", "D_SA", "microwave", "microwave$5"),
            ("why can't you pour?", "D_SA", "-", "-"),
        ],
    );
    let e = ask(&scene, "Why can't you pour into the green mug?", ExplainOptions::default());
    assert_eq!(e.blocked_action.as_deref(), Some("(pour_from thermos$3 mug_green$2)"));
    assert_eq!(e.unmet_preconditions, ["(grasped thermos$3)"]);
    assert_eq!(e.enabling_actions, ["(grasp thermos$3)"]);
    assert!(e.explanation.contains("the thermos is not grasped"), "{}", e.explanation);
    assert!(e.explanation.contains("I could grasp the thermos first"), "{}", e.explanation);
    let e = ask(&scene, "Why won't you put the greenish cup in the microwave?", ExplainOptions::default());
    assert_eq!(e.blocked_action.as_deref(), Some("(place_in mug_green$2 microwave$5)"));
    assert_eq!(e.unmet_preconditions, ["(open microwave$5)"]);
    assert_eq!(e.enabling_actions, ["(open microwave$5)"]);
}

#[test]
fn kitchen_object_not_seen() {
    check(
        &common::scene("kitchen"),
        &[
            ("Why can you not grasp the purple mug?", "D_SO", "mug_lilac", "-"),
            ("why can't you pick up the violet cup", "D_SO", "mug_lilac", "-"),
            ("why can't you grab the red mug", "D_SO", "mug_red", "-"),
            ("why can't you take the banana", "D_SO", "banana", "-"),
            ("Why can't you slice the bread?", "D_SO", "bread_loaf", "-"),
            ("why can't you pour from the water bottle into the green mug", "D_SO", "water_bottle", "-"),
            ("what about the banana?", "D_SO", "banana", "-"),
            ("why can't you grasp the green apple?", "D_SO", "apple_green", "-"),
        ],
    );
}

#[test]
fn kitchen_unknown_objects() {
    check(
        &common::scene("kitchen"),
        &[
            ("Why can't you grasp the pineapple?", "D_GO", "-", "-"),
            ("why won't you pick up my toy octopus", "D_GO", "-", "-"),
            ("why can't you grab the laptop", "D_GO", "-", "-"),
            ("why can't you open the fridge", "D_GO", "-", "-"),
            ("why can't you hand me the scissors", "D_GO", "-", "-"),
        ],
    );
}

#[test]
fn kitchen_not_trained() {
    check(
        &common::scene("kitchen"),
        &[
            ("Why can't you cut the apple?", "D_GA", "red_apple", "red_apple$1"),
            ("why can you not peel the apple", "D_GA", "red_apple", "red_apple$1"),
            ("why can't you throw the thermos", "D_GA", "thermos", "thermos$3"),
            ("Why can't you wash the green mug?", "D_GA", "mug_green", "mug_green$2"),
            ("why can't you fly", "D_GA", "-", "-"),
        ],
    );
}

#[test]
fn living_room() {
    let scene = common::scene("living_room");
    check(
        &scene,
        &[
            ("why can't you pass me the remote", "D_SA", "tv_remote", "tv_remote$1"),
            ("why can't you grab my glasses", "FD", "reading_glasses", "reading_glasses$2"),
            ("why won't you switch on the lamp", "D_SA", "floor_lamp", "floor_lamp$5"),
            ("why can't you turn off the tv", "D_SA", "television", "television$6"),
            ("why can't you water the big house plant", "D_SA", "monstera", "monstera$11"),
            ("why can't you get me the blue book", "D_SO", "book_blue", "-"),
            ("why can't you put the remote on the coffee table", "D_SA", "tv_remote", "tv_remote$1"),
            ("why can't you open the curtain", "D_SA", "curtain", "curtain$7"),
            ("why can't you grasp the piano", "D_GO", "-", "-"),
            ("why can't you dance with the sofa", "D_GA", "sofa", "sofa$8"),
        ],
    );
    let e = ask(&scene, "why won't you switch on the lamp", ExplainOptions::default());
    assert_eq!(e.unmet_preconditions, ["(plugged_in floor_lamp$5)"]);
    assert!(e.enabling_actions.is_empty(), "nothing the robot can do plugs the lamp in");
}

#[test]
fn the_dictionary_translates_uncommon_symbols() {
    // The robot's PDDL type for the cabinet says only that it opens, as in the paper's robot,
    // where nothing but the dictionary tells that `ikea_bagganas` is a cabinet.
    let mut file = common::scene("kitchen").file;
    let cabinet = file.object_database.iter_mut().find(|c| c.class == "ikea_bagganas").unwrap();
    cabinet.ty = Some("openable".into());
    let folder = common::assets().join("scenes");
    let mut read = |f: &str| std::fs::read_to_string(folder.join(f)).map_err(|e| e.to_string());
    let scene = reconcile_core::scene::build_scene("kitchen.json", file, &mut read).unwrap();
    let query = "why can't you put the mug into the kitchen cabinet";
    let with = ask(&scene, query, ExplainOptions::default());
    assert_eq!(with.object_instance.as_deref(), Some("mug_green$2"));
    assert_eq!(with.blocked_action.as_deref(), Some("(place_in mug_green$2 ikea_bagganas$6)"));
    assert!(with.explanation.contains("the kitchen cabinet is closed"), "{}", with.explanation);
    // Experiment B2's ablation: without the dictionary, "kitchen cabinet" is no known object.
    let without = ask(&scene, query, ExplainOptions { use_dictionary: false, ..ExplainOptions::default() });
    assert_eq!(without.divergence.map(|d| d.code()), Some("D_GO"), "{}", without.explanation);
    // And the names it uses are the raw symbol's words.
    let without = ask(
        &scene,
        "why can't you open the ikea bagganas",
        ExplainOptions { use_dictionary: false, ..ExplainOptions::default() },
    );
    assert!(without.explanation.contains("ikea bagganas"), "{}", without.explanation);
}

#[test]
fn explanations_read_as_english() {
    let scene = common::scene("kitchen");
    let says = |q: &str| ask(&scene, q, ExplainOptions::default()).explanation;
    assert_eq!(
        says("Why can't you pour into the green mug?"),
        "I can't pour from the thermos into the green mug because I believe the thermos is not grasped yet. I could grasp the thermos first."
    );
    assert_eq!(
        says("Why can you not grasp the apple?"),
        "Actually, I can grasp the red apple right now: it is among the actions I can offer you."
    );
    assert_eq!(
        says("Why can't you grasp the pineapple?"),
        "I don't know what a pineapple is: it is not among the objects I have learned, so I cannot grasp it."
    );
    // A thing the robot does not know, in grammar: plurals agree, the verb is in its base form,
    // a particle comes after the pronoun.
    let unknown = [
        ("Why can't you shred the boarding passes?", "what boarding passes are: they are", "shred them."),
        ("why won't you polish my trainers", "what trainers are: they are", "polish them."),
        ("Why didn't you bring the umbrella?", "what an umbrella is: it is", "bring it."),
        ("Why can't you grasp the atlas?", "what an atlas is: it is", "grasp it."),
        ("Why haven't you tidied the jigsaws?", "what jigsaws are", "tidy them."),
        ("Why can't you turn the gramophone down?", "what a gramophone is", "turn it down."),
        ("pick up the pineapples", "what pineapples are", "pick them up."),
    ];
    for (query, what, doing) in unknown {
        let e = ask(&scene, query, ExplainOptions::default());
        assert_eq!(e.divergence, Some(Divergence::GeneralObject), "{query}");
        assert!(e.explanation.contains(what) && e.explanation.ends_with(doing), "{query}: {}", e.explanation);
    }
    assert_eq!(
        says("Hey robot, I cannot open the drawer, what is the issue?"),
        "I can't open the drawer because I believe the drawer is open. As far as I know it is already done: the drawer is open."
    );
}

#[test]
fn huge_and_junk_queries_get_an_answer_or_a_clear_refusal() {
    let scene = common::scene("kitchen");
    for query in ["?!?!", "🤖🤖🤖 ☕", "(((((", "grasp grasp grasp grasp grasp", &"mug ".repeat(400)] {
        let e = explain(&scene, query, &mut LexicalOracle::new(), ExplainOptions::default()).unwrap();
        assert!(!e.explanation.is_empty(), "{query}");
    }
    assert!(explain(&scene, &"x".repeat(200_000), &mut LexicalOracle::new(), ExplainOptions::default()).is_err());
}

/// Queries made of random everyday words never break the pipeline, and every answer is
/// consistent with its divergence.
#[test]
fn random_queries_give_consistent_answers() {
    use reconcile_core::wire::Divergence;
    let words = [
        "why",
        "can't",
        "you",
        "grasp",
        "pick",
        "up",
        "the",
        "a",
        "green",
        "greenish",
        "red",
        "purple",
        "mug",
        "cup",
        "apple",
        "thermos",
        "pour",
        "into",
        "from",
        "open",
        "drawer",
        "microwave",
        "kitchen",
        "cabinet",
        "cut",
        "fly",
        "pineapple",
        "banana",
        "put",
        "in",
        "on",
        "table",
        "hand",
        "me",
        "?",
        "!",
        ",",
        "please",
        "robot",
        "not",
        "thremos",
        "bottle",
        "water",
        "switch",
        "close",
        "wipe",
        "sponge",
        "bread",
        "slice",
        "ikea",
        "bagganas",
    ];
    let scene = common::scene("kitchen");
    let mut seed: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let mut oracle = LexicalOracle::new();
    for _ in 0..400 {
        let length = 1 + (next() % 9) as usize;
        let query: Vec<&str> = (0..length).map(|_| words[(next() % words.len() as u64) as usize]).collect();
        let query = query.join(" ");
        let e = explain(&scene, &query, &mut oracle, ExplainOptions::default()).unwrap();
        assert!(!e.explanation.is_empty() && !e.explanation.contains('$'), "{query}: {}", e.explanation);
        match e.divergence {
            Some(Divergence::SpecificAction) => {
                assert!(e.blocked_action.is_some() && !e.unmet_preconditions.is_empty(), "{query}: {e:?}");
                assert!(e.available_action.is_none());
            }
            Some(Divergence::False) => assert!(e.available_action.is_some() && e.blocked_action.is_none(), "{query}"),
            Some(Divergence::SpecificObject) => {
                assert!(e.object_instance.is_none() && e.blocked_action.is_none(), "{query}: {e:?}")
            }
            Some(Divergence::GeneralObject) => {
                assert!(e.object_class.is_none() && e.object_instance.is_none(), "{query}: {e:?}")
            }
            Some(Divergence::GeneralAction) => assert!(e.blocked_action.is_none() && e.available_action.is_none()),
            None => assert!(
                !e.candidates.is_empty() || e.explanation.ends_with('?') || e.explanation.contains('?'),
                "{query}: {e:?}"
            ),
        }
        if let Some(instance) = &e.object_instance {
            assert!(scene.instance(instance).is_some(), "{query}: {instance}");
        }
    }
}
