//! A whitespace tokenizer that remembers line numbers.

use super::FormatError;

pub(crate) struct Tokens<'a> {
    iter: std::iter::Peekable<Box<dyn Iterator<Item = (usize, &'a str)> + 'a>>,
    last_line: usize,
}

impl<'a> Tokens<'a> {
    pub fn new(text: &'a str) -> Self {
        let it: Box<dyn Iterator<Item = (usize, &'a str)> + 'a> = Box::new(
            text.lines()
                .enumerate()
                .flat_map(|(i, l)| l.split_whitespace().map(move |t| (i + 1, t))),
        );
        Self {
            iter: it.peekable(),
            last_line: 1,
        }
    }

    /// The next token, or an error naming what was expected. `what` is
    /// formatted only for an error (callers pass `format_args!`: reading
    /// a number allocates nothing).
    pub fn next(&mut self, what: impl std::fmt::Display) -> Result<(usize, &'a str), FormatError> {
        match self.iter.next() {
            Some((line, t)) => {
                self.last_line = line;
                Ok((line, t))
            }
            None => Err(FormatError::Syntax {
                line: self.last_line,
                message: format!("unexpected end of file: expected {what}"),
            }),
        }
    }

    pub fn is_empty(&mut self) -> bool {
        self.iter.peek().is_none()
    }

    pub fn number(&mut self, what: impl std::fmt::Display) -> Result<f64, FormatError> {
        let (line, t) = self.next(&what)?;
        let v: f64 = t.parse().map_err(|_| FormatError::Syntax {
            line,
            message: format!("expected {what}, found {:?}", super::cut(t)),
        })?;
        if !v.is_finite() {
            return Err(FormatError::Syntax {
                line,
                message: format!("{what} is not finite: {:?}", super::cut(t)),
            });
        }
        Ok(v)
    }

    pub fn integer(&mut self, what: impl std::fmt::Display) -> Result<i64, FormatError> {
        let (line, t) = self.next(&what)?;
        t.parse().map_err(|_| FormatError::Syntax {
            line,
            message: format!("expected {what} (an integer), found {:?}", super::cut(t)),
        })
    }

    pub fn count(
        &mut self,
        what: impl std::fmt::Display,
        max: usize,
    ) -> Result<usize, FormatError> {
        let line = self.peek_line();
        let v = self.integer(&what)?;
        if v < 0 || v as u64 > max as u64 {
            return Err(FormatError::Syntax {
                line,
                message: format!("{what} {v} is out of range (0..={max})"),
            });
        }
        Ok(v as usize)
    }

    pub fn expect(&mut self, word: &str) -> Result<(), FormatError> {
        let (line, t) = self.next(format_args!("{word:?}"))?;
        if t != word {
            return Err(FormatError::Syntax {
                line,
                message: format!("expected {word:?}, found {:?}", super::cut(t)),
            });
        }
        Ok(())
    }

    pub fn peek_line(&mut self) -> usize {
        self.iter.peek().map_or(self.last_line, |(l, _)| *l)
    }
}
