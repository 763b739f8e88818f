//! Movies opened once per process: every world of an evaluation (every seed, navigator and
//! thread) reads the same opened movie and its one bounded cache. A movie is known by its
//! canonical path, size and modification time, so a file rewritten since is opened anew.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::SystemTime;

use super::error::MovieError;
use super::opened::Movie;
use crate::base::Allow;

type Key = (PathBuf, u64, Option<SystemTime>);

static OPENED: Mutex<Option<HashMap<Key, Arc<Movie>>>> = Mutex::new(None);

fn key(path: &Path) -> Result<Key, MovieError> {
    let canon = path
        .canonicalize()
        .map_err(|e| MovieError::io(path, "the movie", e))?;
    let meta = std::fs::metadata(&canon).map_err(|e| MovieError::io(path, "the movie", e))?;
    // A Zarr folder's own time changes when its entries do; its arrays' files are checked
    // by the scan when it is opened.
    Ok((canon, meta.len(), meta.modified().ok()))
}

/// The movie at `path`, opened and scanned the first time it is asked for (see
/// [`Movie::open`]), the same `Arc` after that.
pub fn open_shared(path: &Path, allow: Allow) -> Result<Arc<Movie>, MovieError> {
    let k = key(path)?;
    {
        let map = OPENED.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(m) = map.as_ref().and_then(|m| m.get(&k)) {
            return Ok(m.clone());
        }
    }
    // Opened outside the lock: a long scan does not hold up readers of other movies.
    let movie = Movie::open(path, allow)?;
    let mut map = OPENED.lock().unwrap_or_else(|p| p.into_inner());
    let map = map.get_or_insert_with(HashMap::new);
    // Movies of an older version of the same file are dropped with their caches.
    map.retain(|old, _| old.0 != k.0);
    Ok(map.entry(k).or_insert(movie).clone())
}
