//! A bounded cache of decoded frames, least recently used out first: a movie is read a slab
//! of frames at a time and never held whole.

use std::collections::HashMap;
use std::sync::Arc;

use super::source::Var;

type Key = (Var, usize);

/// Decoded frames, at most `cap_bytes` of them.
#[derive(Debug)]
pub struct FrameCache {
    cap_bytes: usize,
    used_bytes: usize,
    clock: u64,
    /// (variable, frame) -> (last use, values).
    frames: HashMap<Key, (u64, Arc<[f32]>)>,
}

impl FrameCache {
    /// An empty cache holding at most `cap_bytes` (bytes) of frames.
    pub fn new(cap_bytes: usize) -> Self {
        Self {
            cap_bytes,
            used_bytes: 0,
            clock: 0,
            frames: HashMap::new(),
        }
    }

    /// Frame `k` of `var`, if cached (it becomes the most recently used).
    pub fn get(&mut self, var: Var, k: usize) -> Option<Arc<[f32]>> {
        self.clock += 1;
        let now = self.clock;
        self.frames.get_mut(&(var, k)).map(|(used, f)| {
            *used = now;
            f.clone()
        })
    }

    /// Keeps frame `k` of `var`, dropping the least recently used frames to make room.
    pub fn put(&mut self, var: Var, k: usize, frame: Arc<[f32]>) {
        let size = frame.len() * size_of::<f32>();
        while self.used_bytes + size > self.cap_bytes && !self.frames.is_empty() {
            let oldest = self
                .frames
                .iter()
                .min_by_key(|(key, (used, _))| (*used, key.1))
                .map(|(key, _)| *key);
            if let Some(key) = oldest
                && let Some((_, f)) = self.frames.remove(&key)
            {
                self.used_bytes -= f.len() * size_of::<f32>();
            }
        }
        self.clock += 1;
        if let Some((_, old)) = self.frames.insert((var, k), (self.clock, frame)) {
            self.used_bytes -= old.len() * size_of::<f32>();
        }
        self.used_bytes += size;
    }

    /// Bytes of frames held.
    pub fn used_bytes(&self) -> usize {
        self.used_bytes
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn it_stays_within_its_bound_dropping_the_least_recently_used() {
        let frame = |v: f32| -> Arc<[f32]> { vec![v; 4].into() };
        let mut c = FrameCache::new(3 * 16);
        for k in 0..3 {
            c.put(Var::Concentration, k, frame(k as f32));
        }
        assert!(c.get(Var::Concentration, 0).is_some());
        c.put(Var::Concentration, 3, frame(3.0));
        assert_eq!(c.used_bytes(), 48);
        assert!(
            c.get(Var::Concentration, 1).is_none(),
            "1 was the least recently used"
        );
        assert!(c.get(Var::Concentration, 0).is_some());
        assert_eq!(c.get(Var::Concentration, 3).map(|f| f[0]), Some(3.0));
    }
}
