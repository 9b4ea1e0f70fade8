//! A list of at most `N` items stored inline: the per-wheel and per-joint arrays of the state and the
//! snapshot, sized by the model when a run starts but never allocated during it. It reads as a slice of
//! its valid items (`len()`, indexing, iteration), so a loop over it covers this rover's wheels or
//! joints, however many the description gave.

use std::ops::{Deref, DerefMut};

/// Up to `N` items of `T`, the first `len` valid; the rest hold the filler they were made with.
#[derive(Clone, Copy)]
pub struct Bounded<T: Copy, const N: usize> {
    items: [T; N],
    len: usize,
}

impl<T: Copy, const N: usize> Bounded<T, N> {
    /// `len` copies of `value`. Panics if `len > N` (a model's sizes are checked against the
    /// capacities when it is compiled, so a compiled model never asks for more).
    pub const fn filled(value: T, len: usize) -> Self {
        assert!(len <= N, "more items than the capacity");
        Self {
            items: [value; N],
            len,
        }
    }
}

impl<T: Copy, const N: usize> Deref for Bounded<T, N> {
    type Target = [T];
    #[inline]
    fn deref(&self) -> &[T] {
        &self.items[..self.len]
    }
}

impl<T: Copy, const N: usize> DerefMut for Bounded<T, N> {
    #[inline]
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.items[..self.len]
    }
}

impl<'a, T: Copy, const N: usize> IntoIterator for &'a Bounded<T, N> {
    type Item = &'a T;
    type IntoIter = std::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl<'a, T: Copy, const N: usize> IntoIterator for &'a mut Bounded<T, N> {
    type Item = &'a mut T;
    type IntoIter = std::slice::IterMut<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter_mut()
    }
}

impl<T: Copy + PartialEq, const N: usize> PartialEq for Bounded<T, N> {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl<T: Copy + std::fmt::Debug, const N: usize> std::fmt::Debug for Bounded<T, N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_as_its_valid_items_only() {
        let mut b = Bounded::<f64, 8>::filled(0.0, 3);
        b[2] = 5.0;
        assert_eq!(b.len(), 3);
        assert_eq!(b.iter().sum::<f64>(), 5.0);
        assert_eq!(&*b, &[0.0, 0.0, 5.0]);
    }

    #[test]
    #[should_panic(expected = "capacity")]
    fn refuses_more_than_its_capacity() {
        let _ = Bounded::<u8, 2>::filled(0, 3);
    }
}
