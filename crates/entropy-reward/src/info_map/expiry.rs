//! Which cells saturate when: the free cells last seen at each of the last
//! ⌈λ_max·T⌉ steps, as doubly linked lists threaded through per-cell links,
//! so that at the end of step t the cells last seen at t − ⌈λ_max·T⌉ are
//! found without scanning the map or asking the caller what it saw then.

const NONE: u32 = u32::MAX;

#[derive(Debug, Clone)]
pub(crate) struct SeenLists {
    /// One list head per step, a ring of saturation_age + 1 entries.
    heads: Vec<u32>,
    next: Vec<u32>,
    prev: Vec<u32>,
}

impl SeenLists {
    pub(crate) fn new(n_cells: usize, saturation_age: u32) -> Self {
        SeenLists {
            heads: vec![NONE; saturation_age as usize + 1],
            next: vec![NONE; n_cells],
            prev: vec![NONE; n_cells],
        }
    }

    pub(crate) fn clear(&mut self) {
        self.heads.fill(NONE);
        self.next.fill(NONE);
        self.prev.fill(NONE);
    }

    #[inline]
    fn slot(&self, step: i32) -> usize {
        step.rem_euclid(self.heads.len() as i32) as usize
    }

    /// Takes `cell`, last seen at `seen_at`, out of that step's list.
    #[inline]
    pub(crate) fn unlink(&mut self, cell: u32, seen_at: i32) {
        let c = cell as usize;
        let (before, after) = (self.prev[c], self.next[c]);
        if before == NONE {
            let slot = self.slot(seen_at);
            self.heads[slot] = after;
        } else {
            self.next[before as usize] = after;
        }
        if after != NONE {
            self.prev[after as usize] = before;
        }
        self.prev[c] = NONE;
        self.next[c] = NONE;
    }

    /// Puts `cell` into the list of `step`.
    #[inline]
    pub(crate) fn link(&mut self, cell: u32, step: i32) {
        let slot = self.slot(step);
        let head = self.heads[slot];
        self.next[cell as usize] = head;
        self.prev[cell as usize] = NONE;
        if head != NONE {
            self.prev[head as usize] = cell;
        }
        self.heads[slot] = cell;
    }

    /// Empties the list of `step`, calling `each` on its cells.
    pub(crate) fn drain(&mut self, step: i32, mut each: impl FnMut(usize)) {
        let slot = self.slot(step);
        let mut cell = self.heads[slot];
        self.heads[slot] = NONE;
        while cell != NONE {
            let c = cell as usize;
            cell = self.next[c];
            self.next[c] = NONE;
            self.prev[c] = NONE;
            each(c);
        }
    }

    pub(crate) fn heap_bytes(&self) -> usize {
        (self.heads.capacity() + self.next.capacity() + self.prev.capacity()) * size_of::<u32>()
    }
}
