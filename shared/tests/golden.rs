//! The golden answers the web app's copy of the core must reproduce in the browser
//! (`frontend/tests/core_parity.rs`): computed natively here and compared with
//! `golden/browser_parity.json` (`UPDATE_EXPECT=1` rewrites it).

#[path = "golden/parity.rs"]
mod parity;

#[test]
fn browser_parity_answers() {
    let answers = parity::answers().unwrap();
    expect_test::expect_file!["golden/browser_parity.json"].assert_eq(&answers);
}

/// The golden file holds what the README promises for the five examples, so rewriting it with
/// `UPDATE_EXPECT=1` cannot quietly bless a wrong answer.
#[test]
fn golden_answers_are_the_papers() {
    let answers: serde_json::Value = serde_json::from_str(&parity::answers().unwrap()).unwrap();
    let divergences: Vec<&str> = answers["explain"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["answer"]["divergence"].as_str().unwrap_or("-"))
        .collect();
    assert_eq!(divergences, ["D_GO", "D_SO", "D_GA", "D_SA", "FD", "-"]);
    let asks_back = &answers["explain"][5]["answer"];
    assert!(!asks_back["candidates"].as_array().unwrap().is_empty(), "{asks_back}");
    let overwrite = &answers["recover"][0]["report"]["recovery"];
    assert_eq!(overwrite["accepted"], true, "{overwrite}");
    assert!(answers["perception"]["seen"].as_array().unwrap().iter().any(|id| id == "mug_green$2"));
}
