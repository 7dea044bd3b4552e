//! Which cells saturate when: the free cells last seen at each of the last
//! ⌈λ_max·T⌉ steps, as doubly linked lists threaded through per-cell links,
//! so that at the end of step t the cells last seen at t − ⌈λ_max·T⌉ are
//! found without scanning the map or asking the caller what it saw then.

const NONE: u32 = u32::MAX;

#[derive(Debug, Clone)]
pub(crate) struct SeenLists {
    /// One list head per step, a ring of at least saturation_age + 1 entries
    /// (a power of two, so a step's slot is a mask, not a division).
    heads: Vec<u32>,
    mask: usize,
    /// Per cell: [previous, next] in its step's list.
    links: Vec<[u32; 2]>,
}

impl SeenLists {
    pub(crate) fn new(n_cells: usize, saturation_age: u32) -> Self {
        let ring = (saturation_age as usize + 1).next_power_of_two();
        SeenLists { heads: vec![NONE; ring], mask: ring - 1, links: vec![[NONE; 2]; n_cells] }
    }

    pub(crate) fn clear(&mut self) {
        self.heads.fill(NONE);
        self.links.fill([NONE; 2]);
    }

    /// Steps of growing cells are never negative.
    #[inline]
    fn slot(&self, step: i32) -> usize {
        step as usize & self.mask
    }

    /// Takes `cell`, last seen at `seen_at`, out of that step's list.
    #[inline]
    pub(crate) fn unlink(&mut self, cell: u32, seen_at: i32) {
        let [before, after] = std::mem::replace(&mut self.links[cell as usize], [NONE; 2]);
        if before == NONE {
            let slot = self.slot(seen_at);
            self.heads[slot] = after;
        } else {
            self.links[before as usize][1] = after;
        }
        if after != NONE {
            self.links[after as usize][0] = before;
        }
    }

    /// Puts `cell` into the list of `step`.
    #[inline]
    pub(crate) fn link(&mut self, cell: u32, step: i32) {
        let slot = self.slot(step);
        let head = std::mem::replace(&mut self.heads[slot], cell);
        self.links[cell as usize] = [NONE, head];
        if head != NONE {
            self.links[head as usize][0] = cell;
        }
    }

    /// Empties the list of `step`, calling `each` on its cells.
    pub(crate) fn drain(&mut self, step: i32, mut each: impl FnMut(usize)) {
        let slot = self.slot(step);
        let mut cell = std::mem::replace(&mut self.heads[slot], NONE);
        while cell != NONE {
            let c = cell as usize;
            cell = std::mem::replace(&mut self.links[c], [NONE; 2])[1];
            each(c);
        }
    }

    pub(crate) fn heap_bytes(&self) -> usize {
        self.heads.capacity() * size_of::<u32>() + self.links.capacity() * size_of::<[u32; 2]>()
    }
}
