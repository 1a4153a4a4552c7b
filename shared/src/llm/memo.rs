//! The model's valid answers, by question: the same request (the same prompt, candidates, schema
//! and seed) is not sent twice while its answer is remembered.
//!
//! A recovery explains its query again before it reads the rebuttal, and the person saw that
//! explanation one turn before: with the memo, the model's reading of the query is the one the
//! person saw (a sampling model could read it otherwise the second time), and the recovery's one
//! deadline is left whole for the rebuttal. Only answers that passed every check are kept
//! (failures, cut-off or invalid answers are asked again, and a retry's seed differs anyway), and
//! questions with an image are never kept (a camera frame is asked about once). The memo is
//! bounded: past [`AnswerMemo::capacity`] entries the oldest is forgotten.

use std::collections::{HashMap, VecDeque};
use std::sync::{Arc, Mutex};

use super::protocol::{ChatRequest, Content};

/// How many answers a memo keeps unless told otherwise: a fused question is about 6 kB, so a
/// full memo is under 2 MB.
pub const DEFAULT_CAPACITY: usize = 256;

/// A memo shared by the oracles of one server, or of one evaluation run.
pub type SharedMemo = Arc<Mutex<AnswerMemo>>;

/// The answers, by the request's JSON text.
#[derive(Debug)]
pub struct AnswerMemo {
    capacity: usize,
    answers: HashMap<String, String>,
    order: VecDeque<String>,
    hits: u64,
}

impl Default for AnswerMemo {
    fn default() -> Self {
        AnswerMemo::new(DEFAULT_CAPACITY)
    }
}

impl AnswerMemo {
    pub fn new(capacity: usize) -> Self {
        AnswerMemo { capacity: capacity.max(1), answers: HashMap::new(), order: VecDeque::new(), hits: 0 }
    }

    /// A new, empty memo to share.
    pub fn shared() -> SharedMemo {
        Arc::new(Mutex::new(AnswerMemo::default()))
    }

    pub fn capacity(&self) -> usize {
        self.capacity
    }

    pub fn len(&self) -> usize {
        self.answers.len()
    }

    pub fn is_empty(&self) -> bool {
        self.answers.is_empty()
    }

    /// How many questions were answered from the memo.
    pub fn hits(&self) -> u64 {
        self.hits
    }

    /// The memo's key for a request; `None` for a question the memo does not keep (one with an
    /// image).
    pub fn key(request: &ChatRequest) -> Option<String> {
        if request.messages.iter().any(|m| matches!(m.content, Content::Parts(_))) {
            return None;
        }
        serde_json::to_string(request).ok()
    }

    /// The answer (the model's message content) given to this request before.
    pub fn recall(&mut self, key: &str) -> Option<String> {
        let answer = self.answers.get(key).cloned();
        if answer.is_some() {
            self.hits += 1;
        }
        answer
    }

    /// Keeps a valid answer; the oldest one goes when the memo is full.
    pub fn keep(&mut self, key: String, answer: String) {
        if self.answers.contains_key(&key) {
            return;
        }
        while self.order.len() >= self.capacity {
            if let Some(oldest) = self.order.pop_front() {
                self.answers.remove(&oldest);
            }
        }
        self.order.push_back(key.clone());
        self.answers.insert(key, answer);
    }
}
