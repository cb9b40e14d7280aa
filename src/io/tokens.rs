//! A whitespace token scanner over text that knows line numbers, shared by the
//! plain-text readers (`.rsd`, ASCII VTK). `#` starts a comment to the end of the
//! line when `comments` is on.

use crate::error::{Error, Result};

/// Yields whitespace-separated tokens with their 1-based line numbers.
pub(crate) struct Tokens<'a> {
    text: &'a str,
    pos: usize,
    line: usize,
    comments: bool,
    file: &'a str,
    /// Line of the last token returned (for errors after the end of input).
    last_line: usize,
}

impl<'a> Tokens<'a> {
    pub(crate) fn new(text: &'a str, file: &'a str, comments: bool) -> Tokens<'a> {
        Tokens {
            text,
            pos: 0,
            line: 1,
            comments,
            file,
            last_line: 1,
        }
    }

    /// The next token and its line, or `None` at the end.
    pub(crate) fn next_token(&mut self) -> Option<(&'a str, usize)> {
        let b = self.text.as_bytes();
        loop {
            while self.pos < b.len() && b[self.pos].is_ascii_whitespace() {
                if b[self.pos] == b'\n' {
                    self.line += 1;
                }
                self.pos += 1;
            }
            if self.pos >= b.len() {
                return None;
            }
            if self.comments && b[self.pos] == b'#' {
                while self.pos < b.len() && b[self.pos] != b'\n' {
                    self.pos += 1;
                }
                continue;
            }
            let start = self.pos;
            while self.pos < b.len()
                && !b[self.pos].is_ascii_whitespace()
                && !(self.comments && b[self.pos] == b'#')
            {
                self.pos += 1;
            }
            self.last_line = self.line;
            return Some((&self.text[start..self.pos], self.line));
        }
    }

    /// The next token, or an error saying `what` was expected.
    pub(crate) fn require(&mut self, what: &str) -> Result<(&'a str, usize)> {
        let last = self.last_line;
        self.next_token().ok_or_else(|| {
            Error::parse(
                self.file,
                last,
                format!("unexpected end of file: expected {what}"),
            )
        })
    }

    /// The next token as a non-negative integer.
    pub(crate) fn usize(&mut self, what: &str) -> Result<usize> {
        let (t, line) = self.require(what)?;
        t.parse::<usize>().map_err(|_| {
            Error::parse(
                self.file,
                line,
                format!("expected {what} (a non-negative integer), found '{t}'"),
            )
        })
    }

    /// The next token as a vertex id below `n`, with its line.
    pub(crate) fn vertex_id(&mut self, n: usize, what: &str) -> Result<(u32, usize)> {
        let (t, line) = self.require(what)?;
        let v: u64 = t.parse().map_err(|_| {
            Error::parse(
                self.file,
                line,
                format!("expected {what} (a vertex id), found '{t}'"),
            )
        })?;
        if v >= n as u64 {
            return Err(Error::parse(
                self.file,
                line,
                format!("{what}: vertex id {v} out of range 0..{n}"),
            ));
        }
        Ok((v as u32, line))
    }

    /// The next token as a finite number (NaN and infinities are errors).
    pub(crate) fn finite(&mut self, what: &str) -> Result<f64> {
        let (t, line) = self.require(what)?;
        parse_finite(t).map_err(|m| Error::parse(self.file, line, format!("{what}: {m}")))
    }
}

/// Parses a finite `f64`; the message says why not.
pub(crate) fn parse_finite(t: &str) -> std::result::Result<f64, String> {
    match t.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        Ok(x) => Err(format!(
            "value '{t}' is {}, only finite numbers are allowed",
            if x.is_nan() { "NaN" } else { "infinite" }
        )),
        Err(_) => Err(format!("expected a number, found '{t}'")),
    }
}
