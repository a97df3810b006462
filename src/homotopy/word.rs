//! [`Word`]: a freely reduced word in a free group, the form every surface label takes.

/// A word in the free group on generators `0, 1, 2, ...`, kept freely reduced as letters
/// are appended: a letter is `+(g + 1)` for generator `g` and `-(g + 1)` for its inverse.
///
/// Free reduction is exact: two words in a free group are the same element if and only
/// if their reduced forms are equal.
///
/// ```
/// use pathmodes::homotopy::Word;
/// let mut w = Word::default();
/// w.push(0, 1);
/// w.push(1, 1);
/// w.push(1, -1); // cancels the b just pushed
/// w.push(0, 1);
/// assert_eq!(w.format(&["a", "b"]), "a^2");
/// assert_eq!(Word::default().format(&["a"]), "1");
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct Word {
    letters: Vec<i32>,
}

impl Word {
    /// Append generator `generator` with exponent sign `sign` (±1), cancelling it against
    /// the last letter when that is its inverse.
    pub fn push(&mut self, generator: usize, sign: i32) {
        let letter = (generator as i32 + 1) * sign.signum();
        if letter == 0 {
            return;
        }
        if self.letters.last() == Some(&-letter) {
            self.letters.pop();
        } else {
            self.letters.push(letter);
        }
    }

    /// Append a whole word.
    pub fn extend(&mut self, other: &Word) {
        for &l in &other.letters {
            self.push(l.unsigned_abs() as usize - 1, l.signum());
        }
    }

    /// The inverse word.
    pub fn inverse(&self) -> Word {
        Word {
            letters: self.letters.iter().rev().map(|l| -l).collect(),
        }
    }

    /// The letters (`±(generator + 1)`), reduced.
    pub fn letters(&self) -> &[i32] {
        &self.letters
    }

    /// Whether this is the identity.
    pub fn is_empty(&self) -> bool {
        self.letters.is_empty()
    }

    /// The sum of the exponents of each of `generators` generators (the word's image in
    /// the abelianization: winding numbers when each generator is a cut from a hole).
    pub fn exponent_sums(&self, generators: usize) -> Vec<i64> {
        let mut sums = vec![0; generators];
        for &l in &self.letters {
            if let Some(s) = sums.get_mut(l.unsigned_abs() as usize - 1) {
                *s += i64::from(l.signum());
            }
        }
        sums
    }

    /// The word as text: generators by `names`, runs as powers (`a^2 b^-1`); `1` for the
    /// identity.
    pub fn format(&self, names: &[&str]) -> String {
        if self.letters.is_empty() {
            return "1".into();
        }
        let mut parts = Vec::new();
        let mut i = 0;
        while i < self.letters.len() {
            let l = self.letters[i];
            let mut run = 1;
            while i + run < self.letters.len() && self.letters[i + run] == l {
                run += 1;
            }
            let g = l.unsigned_abs() as usize - 1;
            let name = names.get(g).copied().unwrap_or("?");
            let power = run as i64 * i64::from(l.signum());
            parts.push(if power == 1 {
                name.to_string()
            } else {
                format!("{name}^{power}")
            });
            i += run;
        }
        parts.join(" ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reduces_and_inverts() {
        let mut w = Word::default();
        for (g, s) in [(0, 1), (1, -1), (1, -1), (2, 1), (2, -1), (1, 1)] {
            w.push(g, s);
        }
        assert_eq!(w.format(&["a", "b", "c"]), "a b^-1");
        let mut both = w.clone();
        both.extend(&w.inverse());
        assert!(both.is_empty());
        assert_eq!(w.exponent_sums(3), vec![1, -1, 0]);
    }
}
