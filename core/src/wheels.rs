//! One value per drive wheel, in one order everywhere: right, then left (the order of eq. 4 and 11-12).

use serde::{Deserialize, Serialize};
use std::ops::{Index, IndexMut};

/// A value for each drive wheel: speeds (rad/s), angles or increments (rad), counts, forces. Indexed, 0 is
/// the right wheel and 1 the left, the order of [`Wheels::iter`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Wheels<T> {
    /// Right wheel.
    pub right: T,
    /// Left wheel.
    pub left: T,
}

impl<T> Wheels<T> {
    /// The pair (right, left).
    pub const fn new(right: T, left: T) -> Self {
        Wheels { right, left }
    }

    /// Both values through `f`.
    pub fn map<U>(self, mut f: impl FnMut(T) -> U) -> Wheels<U> {
        Wheels { right: f(self.right), left: f(self.left) }
    }

    /// The values of both pairs, wheel by wheel.
    pub fn zip<U>(self, other: Wheels<U>) -> Wheels<(T, U)> {
        Wheels { right: (self.right, other.right), left: (self.left, other.left) }
    }

    /// Right, then left.
    pub fn iter(&self) -> impl Iterator<Item = &T> {
        [&self.right, &self.left].into_iter()
    }

    /// Right, then left, to change.
    pub fn iter_mut(&mut self) -> impl Iterator<Item = &mut T> {
        [&mut self.right, &mut self.left].into_iter()
    }

    /// The pair as `[right, left]`.
    pub fn into_array(self) -> [T; 2] {
        [self.right, self.left]
    }
}

impl<T> From<[T; 2]> for Wheels<T> {
    fn from([right, left]: [T; 2]) -> Self {
        Wheels { right, left }
    }
}

impl<T> Index<usize> for Wheels<T> {
    type Output = T;
    fn index(&self, wheel: usize) -> &T {
        match wheel {
            0 => &self.right,
            1 => &self.left,
            _ => panic!("wheel index {wheel}: 0 is right, 1 is left"),
        }
    }
}

impl<T> IndexMut<usize> for Wheels<T> {
    fn index_mut(&mut self, wheel: usize) -> &mut T {
        match wheel {
            0 => &mut self.right,
            1 => &mut self.left,
            _ => panic!("wheel index {wheel}: 0 is right, 1 is left"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn right_comes_first_everywhere() {
        let w = Wheels::new(1, 2);
        assert_eq!((w[0], w[1]), (1, 2));
        assert_eq!(w.iter().copied().collect::<Vec<_>>(), [1, 2]);
        assert_eq!(w.into_array(), [1, 2]);
        assert_eq!(Wheels::from([1, 2]), w);
        assert_eq!(w.map(|v| v * 10).zip(w), Wheels::new((10, 1), (20, 2)));
    }
}
