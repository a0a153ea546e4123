//! Shards: `--shard K/N` splits a job's tasks into N disjoint sets so that N
//! processes (a Slurm job array `--array=0-(N-1)`) can run them, and `runner
//! merge` joins their parts. Task `i` belongs to shard `i mod N` (round-robin):
//! deterministic, and balanced when cost varies smoothly along a sweep, since
//! neighbouring tasks (similar cost) land in different shards.

use std::fmt;
use std::str::FromStr;

/// Shard `index` of `count` (0-based: `0 <= index < count`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// Whether task `id` belongs to this shard.
    pub fn holds(self, id: usize) -> bool {
        id % self.count == self.index
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = String;

    /// `K/N` with integers `0 <= K < N`.
    fn from_str(s: &str) -> Result<Self, String> {
        let usage = || format!("`{s}` is not K/N with integers 0 <= K < N (e.g. 0/4)");
        let (k, n) = s.split_once('/').ok_or_else(usage)?;
        let index: usize = k.trim().parse().map_err(|_| usage())?;
        let count: usize = n.trim().parse().map_err(|_| usage())?;
        if index >= count {
            return Err(usage());
        }
        Ok(Self { index, count })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_zero_based_and_partition_the_tasks() {
        let s: Shard = "1/3".parse().unwrap();
        assert_eq!(s, Shard { index: 1, count: 3 });
        for bad in ["3/3", "-1/3", "1", "a/b", "0/0", "1/3/4"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
        let shards: Vec<Shard> = (0..3).map(|index| Shard { index, count: 3 }).collect();
        for id in 0..10 {
            assert_eq!(shards.iter().filter(|s| s.holds(id)).count(), 1);
        }
        assert!(shards[1].holds(4) && shards[2].holds(5) && shards[0].holds(6));
    }
}
