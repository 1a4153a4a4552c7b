//! Aggregation of judged runs into the answer of `reconcile eval` (docs/CONTRACT.md section 3): accuracy
//! per unit over every run, the failures with what differed, and the agreement between the
//! structured judge and a model as judge (Cohen's kappa).

pub use crate::wire::{EvalReport, Failure, JudgeAgreement, RunRecord, UnitScore};
use std::collections::BTreeMap;

/// How a run of the harness was set up, for the report.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunSetup {
    pub system: String,
    pub dictionary: bool,
    pub deterministic: bool,
}

/// Aggregates judged runs. `episodes` is the number of episodes, `runs` how often each ran.
pub fn aggregate(episodes: usize, runs: usize, records: &[RunRecord], setup: &RunSetup) -> EvalReport {
    let mut units: BTreeMap<String, Vec<&RunRecord>> = BTreeMap::new();
    for r in records {
        units.entry(r.unit.clone()).or_default().push(r);
    }
    let score = |records: &[&RunRecord]| {
        let n = records.len();
        let correct = records.iter().filter(|r| r.correct).count();
        let labels: Vec<bool> = records.iter().filter_map(|r| r.judge_label).collect();
        UnitScore {
            n,
            correct,
            accuracy: ratio(correct, n),
            episodes: n.checked_div(runs).unwrap_or(0),
            judge_accuracy: (!labels.is_empty()).then(|| ratio(labels.iter().filter(|l| **l).count(), labels.len())),
            degraded: records.iter().filter(|r| r.degraded).count(),
            fallbacks: records.iter().filter(|r| r.degraded).fold(BTreeMap::new(), |mut by, r| {
                *by.entry(r.fallback.clone().unwrap_or_else(|| "unknown".to_owned())).or_default() += 1;
                by
            }),
        }
    };
    let failures = records
        .iter()
        .filter(|r| !r.correct)
        .map(|r| Failure {
            episode: r.episode.clone(),
            unit: r.unit.clone(),
            run: r.run,
            differences: r.differences.clone(),
            reply: r.reply.clone(),
        })
        .collect();
    let all: Vec<&RunRecord> = records.iter().collect();
    let asked = records.iter().any(|r| r.judge_label.is_some());
    let judge = asked.then(|| {
        let (structured, model): (Vec<bool>, Vec<bool>) =
            records.iter().filter_map(|r| r.judge_label.map(|l| (r.correct, l))).unzip();
        let agree = structured.iter().zip(&model).filter(|(a, b)| a == b).count();
        JudgeAgreement {
            labelled: model.len(),
            unparsed: records.len() - model.len(),
            agreement: ratio(agree, model.len()),
            kappa: cohen_kappa(&structured, &model),
        }
    });
    let overall = score(&all);
    // Named by who really answered: a language model that fell back is said to have.
    let system = match overall.degraded {
        0 => setup.system.clone(),
        d if d == overall.n => format!("{} (every answer fell back to the embedded matcher)", setup.system),
        d => format!("{} ({d} of {} answers fell back to the embedded matcher)", setup.system, overall.n),
    };
    EvalReport {
        episodes,
        runs,
        units: units.iter().map(|(unit, records)| (unit.clone(), score(records))).collect(),
        failures,
        system,
        dictionary: setup.dictionary,
        deterministic: setup.deterministic,
        overall,
        judge,
    }
}

fn ratio(part: usize, whole: usize) -> f64 {
    if whole == 0 { 0.0 } else { part as f64 / whole as f64 }
}

/// Cohen's kappa between two raters' binary labels of the same items: `(p_o - p_e) / (1 - p_e)`.
/// `None` when the lists differ in length or are empty. When both raters give one and the same
/// label to everything, chance agreement is 1 and so is agreement: kappa is taken as 1.
pub fn cohen_kappa(a: &[bool], b: &[bool]) -> Option<f64> {
    if a.len() != b.len() || a.is_empty() {
        return None;
    }
    let n = a.len() as f64;
    let observed = a.iter().zip(b).filter(|(x, y)| x == y).count() as f64 / n;
    let a_true = a.iter().filter(|x| **x).count() as f64 / n;
    let b_true = b.iter().filter(|x| **x).count() as f64 / n;
    let chance = a_true * b_true + (1.0 - a_true) * (1.0 - b_true);
    if (1.0 - chance).abs() < 1e-12 {
        return Some(1.0);
    }
    Some((observed - chance) / (1.0 - chance))
}

/// The CSV of the per-unit table: `unit,episodes,n,correct,accuracy`, then `overall`.
pub fn units_csv(report: &EvalReport) -> String {
    let mut out = String::from("unit,episodes,n,correct,accuracy\n");
    for (unit, s) in report.units.iter().chain(std::iter::once((&"overall".to_owned(), &report.overall))) {
        out.push_str(&format!("{},{},{},{},{:.4}\n", csv_field(unit), s.episodes, s.n, s.correct, s.accuracy));
    }
    out
}

fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) { format!("\"{}\"", text.replace('"', "\"\"")) } else { text.to_owned() }
}
