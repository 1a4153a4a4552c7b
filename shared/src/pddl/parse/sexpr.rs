//! A small, non-recursive s-expression reader that keeps source positions, and the renderer that
//! turns its trees into the normalised text the `pddl` crate reads reliably.
//!
//! The reader does not understand PDDL; it only splits the text into atoms and lists, skips `;`
//! comments, checks that parentheses balance and bounds the nesting depth (so that the recursive
//! descent of the `pddl` crate can neither overflow the stack nor backtrack for long).

use super::PddlError;

/// Deepest nesting accepted. Real domains stay below 15; the bound keeps the recursive parsers
/// that run afterwards far from any stack limit (wasm32 included).
pub(crate) const MAX_DEPTH: usize = 32;

/// A 1-based place in the original text (column counted in characters).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Pos {
    pub line: usize,
    pub column: usize,
}

impl Pos {
    pub(crate) fn error(self, message: impl Into<String>) -> PddlError {
        PddlError { line: self.line, column: self.column, message: message.into() }
    }
}

/// An atom (any run of characters other than white space, parentheses and `;`) or a list.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Sexpr {
    /// The atom lower-cased, and where it starts.
    Atom(String, Pos),
    /// The items, where the `(` is, and where the `)` is.
    List(Vec<Sexpr>, Pos, Pos),
}

impl Sexpr {
    pub(crate) fn pos(&self) -> Pos {
        match self {
            Sexpr::Atom(_, pos) | Sexpr::List(_, pos, _) => *pos,
        }
    }

    pub(crate) fn atom(&self) -> Option<&str> {
        match self {
            Sexpr::Atom(text, _) => Some(text),
            Sexpr::List(..) => None,
        }
    }

    pub(crate) fn items(&self) -> Option<&[Sexpr]> {
        match self {
            Sexpr::List(items, _, _) => Some(items),
            Sexpr::Atom(..) => None,
        }
    }

    /// The lower-cased head atom of a list, such as `:action` in `(:action ...)`.
    pub(crate) fn head(&self) -> Option<&str> {
        self.items().and_then(|items| items.first()).and_then(Sexpr::atom)
    }

    /// How deeply lists nest in this tree (an atom is 0, `()` and `(a)` are 1).
    pub(crate) fn depth(&self) -> usize {
        let mut deepest = 0;
        let mut stack = vec![(self, 0usize)];
        while let Some((node, d)) = stack.pop() {
            if let Sexpr::List(items, _, _) = node {
                deepest = deepest.max(d + 1);
                stack.extend(items.iter().map(|i| (i, d + 1)));
            }
        }
        deepest
    }

    /// The first list (pre-order) in this tree whose head is `head` and that satisfies `also`.
    pub(crate) fn find_list(&self, head: &str, also: &dyn Fn(&[Sexpr]) -> bool) -> Option<&Sexpr> {
        let mut stack = vec![self];
        while let Some(node) = stack.pop() {
            if let Sexpr::List(items, _, _) = node {
                if node.head() == Some(head) && also(items) {
                    return Some(node);
                }
                stack.extend(items.iter().rev());
            }
        }
        None
    }

    /// The first atom (pre-order) in this tree equal to `text` that is not the head of a list.
    pub(crate) fn find_arg(&self, text: &str) -> Option<Pos> {
        let mut stack = vec![(self, false)];
        while let Some((node, is_head)) = stack.pop() {
            match node {
                Sexpr::Atom(t, pos) if !is_head && t == text => return Some(*pos),
                Sexpr::Atom(..) => {}
                Sexpr::List(items, _, _) => {
                    stack.extend(items.iter().enumerate().rev().map(|(i, item)| (item, i == 0)));
                }
            }
        }
        None
    }
}

/// Reads every top-level expression of `text`.
pub(crate) fn read(text: &str) -> Result<Vec<Sexpr>, PddlError> {
    // Each open list: its items so far and where its `(` is.
    let mut open: Vec<(Vec<Sexpr>, Pos)> = Vec::new();
    let mut top: Vec<Sexpr> = Vec::new();
    let mut chars = text.char_indices().peekable();
    let (mut line, mut column) = (1usize, 1usize);
    while let Some(&(start, c)) = chars.peek() {
        let pos = Pos { line, column };
        match c {
            '\n' => {
                chars.next();
                line += 1;
                column = 1;
            }
            c if c.is_whitespace() => {
                chars.next();
                column += 1;
            }
            ';' => {
                while let Some(&(_, c)) = chars.peek() {
                    if c == '\n' {
                        break;
                    }
                    chars.next();
                }
            }
            '(' => {
                chars.next();
                column += 1;
                if open.len() >= MAX_DEPTH {
                    return Err(pos.error(format!(
                        "expressions are nested more than {MAX_DEPTH} deep here; no PDDL domain needs that"
                    )));
                }
                open.push((Vec::new(), pos));
            }
            ')' => {
                chars.next();
                column += 1;
                let Some((items, open_pos)) = open.pop() else {
                    return Err(pos.error("this `)` closes nothing: there is no `(` left open before it"));
                };
                let list = Sexpr::List(items, open_pos, pos);
                match open.last_mut() {
                    Some((parent, _)) => parent.push(list),
                    None => top.push(list),
                }
            }
            _ => {
                let mut end = start;
                while let Some(&(i, c)) = chars.peek() {
                    if c.is_whitespace() || c == '(' || c == ')' || c == ';' {
                        break;
                    }
                    end = i + c.len_utf8();
                    column += 1;
                    chars.next();
                }
                let word = text.get(start..end).unwrap_or_default().to_lowercase();
                let atom = Sexpr::Atom(word, pos);
                match open.last_mut() {
                    Some((parent, _)) => parent.push(atom),
                    None => top.push(atom),
                }
            }
        }
    }
    if let Some((_, pos)) = open.last() {
        return Err(pos.error("this `(` is never closed: the text ends first"));
    }
    Ok(top)
}

/// Normalised text for one expression, plus where each atom and list of it came from.
#[derive(Debug, Default)]
pub(crate) struct Rendered {
    pub text: String,
    /// (byte offset in `text`, position in the original), in increasing offset order.
    marks: Vec<(usize, Pos)>,
}

impl Rendered {
    pub(crate) fn new() -> Self {
        Rendered::default()
    }

    /// Appends `node`: lower-cased atoms separated by one space, `()` for an empty list.
    pub(crate) fn push(&mut self, node: &Sexpr) {
        self.marks.push((self.text.len(), node.pos()));
        match node {
            Sexpr::Atom(text, _) => self.text.push_str(text),
            Sexpr::List(items, _, close) => {
                self.text.push('(');
                for (i, item) in items.iter().enumerate() {
                    if i > 0 {
                        self.text.push(' ');
                    }
                    self.push(item);
                }
                self.marks.push((self.text.len(), *close));
                self.text.push(')');
            }
        }
    }

    /// Appends `items` separated by one space, without parentheses around them.
    pub(crate) fn push_items(&mut self, items: &[Sexpr]) {
        for (i, item) in items.iter().enumerate() {
            if i > 0 {
                self.text.push(' ');
            }
            self.push(item);
        }
    }

    /// The original position of the rendered byte `offset`.
    pub(crate) fn origin(&self, offset: usize) -> Option<Pos> {
        let i = self.marks.partition_point(|(o, _)| *o <= offset);
        i.checked_sub(1).and_then(|i| self.marks.get(i)).map(|(_, pos)| *pos)
    }

    /// The rendered word at `offset`, for messages.
    pub(crate) fn word_at(&self, offset: usize) -> &str {
        let rest = self.text.get(offset..).unwrap_or_default();
        let rest = rest.trim_start();
        let end = rest
            .char_indices()
            .skip(1)
            .find(|(_, c)| c.is_whitespace() || *c == '(' || *c == ')')
            .map_or(rest.len(), |(i, _)| i);
        rest.get(..end).unwrap_or_default()
    }
}
