//! The nine moves (SPEC §2) and [`ActionMask`], the set of those available.

use std::fmt;

/// The nine moves, in the fixed encoding of SPEC §2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum Action {
    /// Stay in place.
    Stay = 0,
    /// One row up.
    Up = 1,
    /// Up and right (diagonal).
    UpRight = 2,
    /// One column right.
    Right = 3,
    /// Down and right (diagonal).
    DownRight = 4,
    /// One row down.
    Down = 5,
    /// Down and left (diagonal).
    DownLeft = 6,
    /// One column left.
    Left = 7,
    /// Up and left (diagonal).
    UpLeft = 8,
}

/// How many actions there are.
pub const N_ACTIONS: usize = 9;

impl Action {
    /// Every action, in index order.
    pub const ALL: [Action; N_ACTIONS] = [
        Action::Stay,
        Action::Up,
        Action::UpRight,
        Action::Right,
        Action::DownRight,
        Action::Down,
        Action::DownLeft,
        Action::Left,
        Action::UpLeft,
    ];

    /// The action with encoding `index`, if there is one.
    pub fn from_index(index: u8) -> Option<Action> {
        Action::ALL.get(usize::from(index)).copied()
    }

    /// The action's index (0–8), as observations and networks number it.
    pub fn index(self) -> u8 {
        self as u8
    }

    /// (row, column) change; rows grow downwards.
    pub fn delta(self) -> (i32, i32) {
        match self {
            Action::Stay => (0, 0),
            Action::Up => (-1, 0),
            Action::UpRight => (-1, 1),
            Action::Right => (0, 1),
            Action::DownRight => (1, 1),
            Action::Down => (1, 0),
            Action::DownLeft => (1, -1),
            Action::Left => (0, -1),
            Action::UpLeft => (-1, -1),
        }
    }

    /// Whether it moves diagonally.
    pub fn is_diagonal(self) -> bool {
        let (dr, dc) = self.delta();
        dr != 0 && dc != 0
    }
}

/// A set of actions, one bit per action index.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct ActionMask(u16);

impl ActionMask {
    /// Only `Stay`, which is always available.
    pub const STAY_ONLY: ActionMask = ActionMask(1);

    /// The mask with bit i set for each available action of index i.
    pub fn from_bits(bits: u16) -> ActionMask {
        ActionMask(bits & ((1 << N_ACTIONS) - 1))
    }

    /// Bit i set for each available action of index i.
    pub fn bits(self) -> u16 {
        self.0
    }

    /// Marks `action` available.
    pub fn insert(&mut self, action: Action) {
        self.0 |= 1 << action.index();
    }

    /// Whether `action` is available.
    pub fn contains(self, action: Action) -> bool {
        self.0 & (1 << action.index()) != 0
    }

    /// How many actions are available.
    pub fn count(self) -> u32 {
        self.0.count_ones()
    }

    /// The `k`-th available action in encoding order, if `k < count()`.
    pub fn nth(self, k: u32) -> Option<Action> {
        let mut bits = self.0;
        for _ in 0..k {
            bits &= bits.wrapping_sub(1);
        }
        (bits != 0).then(|| Action::ALL[bits.trailing_zeros() as usize])
    }

    /// An action drawn uniformly from the set (`Stay` from an empty set).
    pub fn sample(self, rng: &mut impl rand::Rng) -> Action {
        match self.count() {
            0 => Action::Stay,
            n => self.nth(rng.random_range(0..n)).unwrap_or(Action::Stay),
        }
    }

    /// The available actions, in index order.
    pub fn iter(self) -> impl Iterator<Item = Action> {
        Action::ALL.into_iter().filter(move |a| self.contains(*a))
    }

    /// Writes 1 for available and 0 for unavailable actions into `out[..9]`.
    pub fn write_u8(self, out: &mut [u8]) {
        for (k, slot) in out.iter_mut().take(N_ACTIONS).enumerate() {
            *slot = ((self.0 >> k) & 1) as u8;
        }
    }
}

impl fmt::Debug for ActionMask {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_set().entries(self.iter()).finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nth_walks_set_bits_in_order() {
        let mask = ActionMask::from_bits(0b1_0010_1001);
        let all: Vec<_> = (0..mask.count()).map(|k| mask.nth(k).unwrap()).collect();
        assert_eq!(all, vec![Action::Stay, Action::Right, Action::Down, Action::UpLeft]);
        assert_eq!(mask.nth(4), None);
        assert_eq!(mask.iter().collect::<Vec<_>>(), all);
    }

    #[test]
    fn encoding_round_trips() {
        for a in Action::ALL {
            assert_eq!(Action::from_index(a.index()), Some(a));
        }
        assert!(Action::try_from(9).is_err());
    }
}
