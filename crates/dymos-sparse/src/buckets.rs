//! Integer-keyed bucket queue with O(1) insert, remove and re-key (doubly linked lists).

const NONE: usize = usize::MAX;

/// Items `0..n` kept in buckets by an integer key `0..=max_key`.
#[derive(Clone, Debug)]
pub(crate) struct Buckets {
    head: Vec<usize>,
    next: Vec<usize>,
    prev: Vec<usize>,
    key: Vec<usize>,
}

impl Buckets {
    /// Empty buckets for items `0..n_items` and keys `0..=max_key`.
    pub(crate) fn new(n_items: usize, max_key: usize) -> Buckets {
        Buckets {
            head: vec![NONE; max_key + 1],
            next: vec![NONE; n_items],
            prev: vec![NONE; n_items],
            key: vec![NONE; n_items],
        }
    }

    /// Inserts `item` (not currently present) at the front of bucket `key`.
    pub(crate) fn insert(&mut self, item: usize, key: usize) {
        let h = self.head[key];
        self.next[item] = h;
        self.prev[item] = NONE;
        if h != NONE {
            self.prev[h] = item;
        }
        self.head[key] = item;
        self.key[item] = key;
    }

    /// Removes `item` (currently present) from its bucket.
    pub(crate) fn remove(&mut self, item: usize) {
        let (p, n) = (self.prev[item], self.next[item]);
        if p == NONE {
            self.head[self.key[item]] = n;
        } else {
            self.next[p] = n;
        }
        if n != NONE {
            self.prev[n] = p;
        }
        self.key[item] = NONE;
    }

    /// Moves `item` (currently present) to the front of bucket `key`.
    pub(crate) fn rekey(&mut self, item: usize, key: usize) {
        self.remove(item);
        self.insert(item, key);
    }

    /// The key of `item` if present.
    pub(crate) fn key(&self, item: usize) -> Option<usize> {
        (self.key[item] != NONE).then_some(self.key[item])
    }

    /// The front item of bucket `key`, if any.
    pub(crate) fn front(&self, key: usize) -> Option<usize> {
        (self.head[key] != NONE).then_some(self.head[key])
    }
}

#[cfg(test)]
mod tests {
    use super::Buckets;

    #[test]
    fn insert_remove_rekey() {
        let mut b = Buckets::new(4, 3);
        b.insert(0, 1);
        b.insert(1, 1);
        b.insert(2, 3);
        assert_eq!(b.front(1), Some(1));
        assert_eq!(b.front(0), None);
        b.rekey(1, 0);
        assert_eq!(b.front(1), Some(0));
        assert_eq!(b.front(0), Some(1));
        b.remove(0);
        assert_eq!(b.front(1), None);
        assert_eq!(b.key(0), None);
        assert_eq!(b.key(2), Some(3));
        assert_eq!(b.key(3), None);
    }
}
