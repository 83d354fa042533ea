//! A few latest items, the oldest replaced first: the rings of the
//! oracle's per-thread caches.

/// At most `N` items; once full, a new one replaces the oldest.
pub(super) struct Latest<T, const N: usize> {
    items: Vec<T>,
    /// The oldest item's index once full.
    next: usize,
}

impl<T, const N: usize> Default for Latest<T, N> {
    fn default() -> Self {
        Self {
            items: Vec::new(),
            next: 0,
        }
    }
}

impl<T, const N: usize> Latest<T, N> {
    /// Keeps `item` (in place of the oldest once full) and returns its
    /// index.
    pub(super) fn keep(&mut self, item: T) -> usize {
        if self.items.len() < N {
            self.items.push(item);
            self.items.len() - 1
        } else {
            let i = self.next;
            self.next = (i + 1) % N;
            self.items[i] = item;
            i
        }
    }
}

impl<T, const N: usize> std::ops::Deref for Latest<T, N> {
    type Target = [T];

    fn deref(&self) -> &[T] {
        &self.items
    }
}

impl<T, const N: usize> std::ops::DerefMut for Latest<T, N> {
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.items
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_latest_keep_the_newest_and_replace_the_oldest() {
        let mut l = Latest::<u32, 3>::default();
        assert_eq!([l.keep(10), l.keep(11), l.keep(12)], [0, 1, 2]);
        assert_eq!(l.keep(13), 0, "the oldest goes first");
        assert_eq!(l.keep(14), 1);
        assert_eq!(&*l, &[13, 14, 12]);
        // Once full, the next item takes the oldest's place.
        assert_eq!(l[2], 12);
        assert_eq!(l.keep(15), 2);
        assert_eq!(l.keep(16), 0);
    }
}
