//! A bounded cache of decoded tiles (a tile is a whole frame where the container is not
//! chunked in y and x), least recently used out first: a movie is read a slab of frames at
//! a time and never held whole.

use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

use super::source::Var;

/// (variable, frame, tile).
type Key = (Var, usize, usize);

/// Decoded tiles, at most `cap_bytes` of them.
#[derive(Debug)]
pub struct FrameCache {
    cap_bytes: usize,
    used_bytes: usize,
    clock: u64,
    /// key -> (last use, values).
    tiles: HashMap<Key, (u64, Arc<[f32]>)>,
    /// last use -> key, oldest first: evicting is O(log n) with thousands of small tiles.
    by_use: BTreeMap<u64, Key>,
}

impl FrameCache {
    /// An empty cache holding at most `cap_bytes` (bytes) of tiles.
    pub fn new(cap_bytes: usize) -> Self {
        Self {
            cap_bytes,
            used_bytes: 0,
            clock: 0,
            tiles: HashMap::new(),
            by_use: BTreeMap::new(),
        }
    }

    /// Tile `n` of frame `k` of `var`, if cached (it becomes the most recently used).
    pub fn get(&mut self, var: Var, k: usize, n: usize) -> Option<Arc<[f32]>> {
        self.clock += 1;
        let now = self.clock;
        let (used, f) = self.tiles.get_mut(&(var, k, n))?;
        self.by_use.remove(used);
        self.by_use.insert(now, (var, k, n));
        *used = now;
        Some(f.clone())
    }

    /// Keeps tile `n` of frame `k` of `var`, dropping the least recently used to make room.
    pub fn put(&mut self, var: Var, k: usize, n: usize, tile: Arc<[f32]>) {
        let key = (var, k, n);
        if let Some((used, old)) = self.tiles.remove(&key) {
            self.by_use.remove(&used);
            self.used_bytes -= old.len() * size_of::<f32>();
        }
        let size = tile.len() * size_of::<f32>();
        while self.used_bytes + size > self.cap_bytes {
            let Some((_, oldest)) = self.by_use.pop_first() else {
                break;
            };
            if let Some((_, f)) = self.tiles.remove(&oldest) {
                self.used_bytes -= f.len() * size_of::<f32>();
            }
        }
        self.clock += 1;
        self.by_use.insert(self.clock, key);
        self.tiles.insert(key, (self.clock, tile));
        self.used_bytes += size;
    }

    /// Bytes of tiles held.
    pub fn used_bytes(&self) -> usize {
        self.used_bytes
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn it_stays_within_its_bound_dropping_the_least_recently_used() {
        let tile = |v: f32| -> Arc<[f32]> { vec![v; 4].into() };
        let c = Var::Concentration;
        let mut m = FrameCache::new(3 * 16);
        for k in 0..3 {
            m.put(c, k, 0, tile(k as f32));
        }
        assert!(m.get(c, 0, 0).is_some());
        m.put(c, 3, 0, tile(3.0));
        assert_eq!(m.used_bytes(), 48);
        assert!(m.get(c, 1, 0).is_none(), "1 was the least recently used");
        assert!(m.get(c, 0, 0).is_some());
        assert_eq!(m.get(c, 3, 0).map(|f| f[0]), Some(3.0));
        m.put(c, 3, 0, tile(4.0));
        assert_eq!(m.used_bytes(), 48, "a tile put again replaces itself");
        assert_eq!(m.get(c, 3, 0).map(|f| f[0]), Some(4.0));
        m.put(c, 9, 1, vec![0.0; 12].into());
        assert_eq!(m.used_bytes(), 48, "room made for a larger tile");
        assert!(m.get(c, 0, 0).is_none() && m.get(c, 3, 0).is_none());
    }
}
