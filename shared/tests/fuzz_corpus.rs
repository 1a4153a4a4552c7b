//! The fuzzer's kept corpus (`fuzz/corpus.tar.gz`, `cargo xtask fuzz --keep`) replayed on stable:
//! every input that libFuzzer found new coverage with goes through the same entry point as its
//! target (the scene loader, the PDDL parser, the query and rebuttal readers, the request
//! bodies) and is answered or refused, never a panic. Fuzzing needs nightly and hours; this keeps
//! what it found checked by every `cargo test`.
#![expect(clippy::expect_used, reason = "tests")]

use std::collections::BTreeMap;
use std::io::Read;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// The fuzz targets' own entry points.
#[path = "../fuzz/fuzz_targets/common.rs"]
mod targets;

/// The regular files of a gzipped tar archive, as `(path, bytes)`: the archive is written by
/// GNU tar (`cargo xtask fuzz --keep`) with short names, so the ustar header's name and size
/// fields are all this needs.
fn archive_files(gzipped: &[u8]) -> Vec<(String, Vec<u8>)> {
    let mut tar = Vec::new();
    flate2::read::GzDecoder::new(gzipped).read_to_end(&mut tar).expect("the corpus is gzip");
    let mut files = Vec::new();
    let mut at = 0;
    while at + 512 <= tar.len() {
        let header = &tar[at..at + 512];
        if header.iter().all(|&b| b == 0) {
            break;
        }
        let field = |range: std::ops::Range<usize>| {
            let bytes = &header[range];
            let end = bytes.iter().position(|&b| b == 0).unwrap_or(bytes.len());
            String::from_utf8(bytes[..end].to_vec()).expect("a tar header field is text")
        };
        let name = field(0..100);
        let prefix = field(345..500);
        let size = usize::from_str_radix(field(124..136).trim(), 8).expect("a tar size is octal");
        let kind = header[156];
        let body = at + 512;
        if kind == b'0' || kind == 0 {
            let path = if prefix.is_empty() { name } else { format!("{prefix}/{name}") };
            files.push((path, tar[body..body + size].to_vec()));
        }
        at = body + size.div_ceil(512) * 512;
    }
    files
}

#[test]
fn every_input_the_fuzzer_kept_is_answered_without_a_panic() {
    let gzipped = include_bytes!("../fuzz/corpus.tar.gz");
    let files = archive_files(gzipped);
    let mut per_target: BTreeMap<&str, usize> = BTreeMap::new();
    let mut panicked = Vec::new();
    for (path, data) in &files {
        let (target, _) = path.split_once('/').expect("every input is in its target's folder");
        *per_target.entry(target).or_default() += 1;
        if catch_unwind(AssertUnwindSafe(|| targets::run(target, data))).is_err() {
            panicked.push(path.clone());
        }
    }
    assert!(panicked.is_empty(), "inputs that panicked: {panicked:?}");
    // The archive holds every target, each with the inputs a real run kept.
    for target in targets::TARGETS {
        let count = per_target.get(target).copied().unwrap_or(0);
        assert!(count >= 100, "the kept corpus has {count} inputs for `{target}`: {per_target:?}");
    }
}

#[test]
fn the_archive_reader_reads_what_tar_writes() {
    // A panic in a replayed input is caught and reported, not lost: the reader must see the files.
    let files = archive_files(include_bytes!("../fuzz/corpus.tar.gz"));
    assert!(files.iter().all(|(path, _)| path.split('/').count() == 2), "{:?}", &files[..3]);
    assert!(files.iter().any(|(_, data)| !data.is_empty()));
}
