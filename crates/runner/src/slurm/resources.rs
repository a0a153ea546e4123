//! What a Slurm job asks for: partition, time limit, CPUs and memory per task,
//! each checked against the formats `sbatch` accepts so that a typo is an error
//! here (exit 2, nothing written) rather than a rejected submission later.

/// The most array tasks (shards): Slurm's default `MaxArraySize` is 1001, so
/// indices 0..=1000 are always accepted; 1000 shards already give every core of a
/// large cluster more tasks than any job here holds.
pub const MAX_SHARDS: u16 = 1000;

/// The most CPUs one array task may ask for (threads of one shard).
pub const MAX_CPUS_PER_TASK: u16 = 1024;

/// The resources of each array task and of the merge job.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Resources {
    /// `--partition`; `None` for the cluster's default partition.
    pub partition: Option<Partition>,
    /// `--time`; `None` for the partition's default limit.
    pub time: Option<TimeLimit>,
    /// `--cpus-per-task` of each shard: its worker threads.
    pub cpus_per_task: u16,
    /// `--mem` per array task; `None` for the partition's default.
    pub mem: Option<Memory>,
}

/// A partition name, or a comma-separated list of them (`sbatch --partition`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Partition(String);

/// A time limit in one of Slurm's formats: `M`, `M:S`, `H:M:S`, `D-H`, `D-H:M`,
/// `D-H:M:S`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TimeLimit(String);

/// Memory per node in Slurm's format: a whole number with an optional unit
/// `K`, `M` (the default), `G` or `T`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Memory(String);

impl Partition {
    /// Checks a `--partition` value: letters, digits, `_`, `.`, `-`, and commas
    /// between names.
    pub fn parse(text: &str) -> Result<Self, String> {
        let ok = |name: &str| {
            !name.is_empty()
                && name
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '-'))
        };
        if text.split(',').all(ok) {
            Ok(Self(text.to_string()))
        } else {
            Err(format!(
                "'{text}' is not a partition name (letters, digits, '_', '.', '-'; \
                 several separated by commas)"
            ))
        }
    }
}

impl TimeLimit {
    /// Checks a `--time` value: minutes `M`, `M:S`, `H:M:S`, `D-H`, `D-H:M` or
    /// `D-H:M:S`, every field a whole number, seconds and minutes below 60 after
    /// a larger unit, hours below 24 after days, and not zero in all.
    pub fn parse(text: &str) -> Result<Self, String> {
        let bad = |why: &str| {
            Err(format!(
                "'{text}' is not a Slurm time limit ({why}; formats: M, M:S, H:M:S, D-H, \
                 D-H:M, D-H:M:S, e.g. 30, 2:00:00, 1-12)"
            ))
        };
        let (days, clock) = match text.split_once('-') {
            Some((d, rest)) => (Some(d), rest),
            None => (None, text),
        };
        let number = |field: &str| -> Option<u64> {
            if field.is_empty() || field.len() > 9 || !field.bytes().all(|b| b.is_ascii_digit()) {
                None
            } else {
                field.parse().ok()
            }
        };
        let Some(fields) = clock.split(':').map(number).collect::<Option<Vec<u64>>>() else {
            return bad("every field is a whole number");
        };
        let days = match days.map(number) {
            None => None,
            Some(Some(d)) => Some(d),
            Some(None) => return bad("the days are a whole number"),
        };
        // (hours, minutes, seconds) as written, and whether minutes and seconds
        // follow a larger unit (and so must stay below 60).
        let (h, m, s, minutes_bounded, seconds_bounded) = match (days.is_some(), &fields[..]) {
            (false, &[m]) => (0, m, 0, false, false),
            (false, &[m, s]) => (0, m, s, false, true),
            (false, &[h, m, s]) | (true, &[h, m, s]) => (h, m, s, true, true),
            (true, &[h]) => (h, 0, 0, false, false),
            (true, &[h, m]) => (h, m, 0, true, false),
            _ => return bad("too many fields"),
        };
        if seconds_bounded && s >= 60 {
            return bad("seconds below 60");
        }
        if minutes_bounded && m >= 60 {
            return bad("minutes below 60");
        }
        if days.is_some() && h >= 24 {
            return bad("hours below 24 after days");
        }
        if days.unwrap_or(0) + h + m + s == 0 {
            return bad("zero; leave --time out for the partition's default");
        }
        Ok(Self(text.to_string()))
    }
}

impl Memory {
    /// Checks a `--mem` value: a positive whole number, optionally followed by
    /// `K`, `M`, `G` or `T`.
    pub fn parse(text: &str) -> Result<Self, String> {
        let digits = text.strip_suffix(['K', 'M', 'G', 'T']).unwrap_or(text);
        let positive = !digits.is_empty()
            && digits.len() <= 12
            && digits.bytes().all(|b| b.is_ascii_digit())
            && digits.bytes().any(|b| b != b'0');
        if positive {
            Ok(Self(text.to_string()))
        } else {
            Err(format!(
                "'{text}' is not a Slurm memory size (a positive whole number of MB, or \
                 with a unit K, M, G or T, e.g. 4000 or 4G)"
            ))
        }
    }
}

macro_rules! as_str {
    ($($t:ty),*) => {$(
        impl $t {
            /// The value as `sbatch` takes it.
            pub fn as_str(&self) -> &str {
                &self.0
            }
        }
    )*};
}
as_str!(Partition, TimeLimit, Memory);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_limits_in_every_slurm_format_are_accepted() {
        for t in ["30", "5:30", "2:00:00", "1-12", "1-12:30", "1-0:0:1", "0:1"] {
            assert_eq!(TimeLimit::parse(t).map(|t| t.0), Ok(t.to_string()), "{t}");
        }
    }

    #[test]
    fn malformed_time_limits_are_refused_with_the_reason() {
        for (t, why) in [
            ("", "whole number"),
            ("1h", "whole number"),
            ("1:2:3:4", "too many"),
            ("1:60", "seconds below 60"),
            ("1:60:00", "minutes below 60"),
            ("1-24", "hours below 24"),
            ("1-2:60", "minutes below 60"),
            ("x-2", "days"),
            ("0", "zero"),
            ("0-0:0:0", "zero"),
            ("-5", "days"),
        ] {
            let e = TimeLimit::parse(t).expect_err(t);
            assert!(e.contains(why), "{t}: {e}");
        }
    }

    #[test]
    fn memory_takes_a_positive_size_with_an_optional_unit() {
        for m in ["4000", "4G", "512M", "1T", "100K"] {
            assert!(Memory::parse(m).is_ok(), "{m}");
        }
        for m in ["", "0", "0G", "4GB", "G", "-1", "1.5G", "4g"] {
            assert!(Memory::parse(m).is_err(), "{m}");
        }
    }

    #[test]
    fn partitions_are_names_or_lists_of_names() {
        for p in ["debug", "long,short", "gpu-a100", "p_1.x"] {
            assert!(Partition::parse(p).is_ok(), "{p}");
        }
        for p in ["", "a b", "a,", "a;rm", "$(x)"] {
            assert!(Partition::parse(p).is_err(), "{p}");
        }
    }
}
