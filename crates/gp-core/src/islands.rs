//! The island model: the population split into sub-populations that breed apart and trade a
//! few groups now and then.
//!
//! Why: a single population of walkers converges on one way of moving; when that way cannot
//! last (a gait that falls at 6 s), every lineage is stuck with it. Islands keep several
//! lineages apart, so one converging on a dead end does not take the others with it, and
//! migration lets a good one spread (Whitley, Rana and Heckendorn, "The island model genetic
//! algorithm", J. Comput. Inf. Technol. 7(1), 1999; Cantu-Paz, "Efficient and accurate
//! parallel genetic algorithms", Kluwer 2000).
//!
//! The rules ([`crate::engine::breed`] applies them):
//! - island `i` of `count` holds population slots `n*i/count .. n*(i+1)/count` (contiguous,
//!   sizes differing by at most one); generation 0 is drawn as without islands;
//! - each island keeps its own `elitism` best groups and selects parents only among its own
//!   members, with the configured selection method;
//! - in every generation that is a multiple of `every`, island `i` also receives copies of the
//!   `migrants` best groups of island `i - 1` (a ring), placed after its elites, in place of
//!   as many bred offspring.
//!
//! Everything else (evaluation, memetic tuning, adaptive terminal weights, the horizon, the
//! statistics and the run's best) is the whole population's, as without islands.

use serde::{Deserialize, Serialize};
use std::ops::Range;

/// Island model settings (`gp.islands`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Islands {
    /// Number of islands (at least 2).
    pub count: usize,
    /// Migration interval in generations (at least 1).
    pub every: u64,
    /// Groups each island sends to the next at a migration (at least 1).
    pub migrants: usize,
}

impl Islands {
    /// The population slots of each island for a population of `n`.
    pub fn ranges(&self, n: usize) -> Vec<Range<usize>> {
        (0..self.count)
            .map(|i| n * i / self.count..n * (i + 1) / self.count)
            .collect()
    }

    /// Whether generation `generation` (the one being bred, at least 1) receives migrants.
    pub fn migrates_at(&self, generation: u64) -> bool {
        generation % self.every == 0
    }

    /// Check the settings for a population of `n` with `elitism` elites per island: the
    /// offending field and the problem.
    pub(crate) fn validate(&self, n: usize, elitism: usize) -> Result<(), (&'static str, String)> {
        if self.count < 2 {
            return Err(("islands.count", format!("must be >= 2, got {}", self.count)));
        }
        if self.every < 1 {
            return Err(("islands.every", "must be >= 1".into()));
        }
        if self.migrants < 1 {
            return Err(("islands.migrants", "must be >= 1".into()));
        }
        let smallest = n / self.count;
        if elitism + self.migrants >= smallest {
            return Err((
                "islands.migrants",
                format!(
                    "({}) + elitism ({elitism}) must be smaller than the smallest island \
                     (population_size {n} / count {} = {smallest} groups)",
                    self.migrants, self.count
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_cover_the_population_in_order_and_differ_by_at_most_one() {
        for (n, count) in [(300, 4), (301, 4), (10, 3), (7, 7)] {
            let is = Islands {
                count,
                every: 5,
                migrants: 1,
            };
            let r = is.ranges(n);
            assert_eq!(r.len(), count);
            assert_eq!(r[0].start, 0);
            assert_eq!(r[count - 1].end, n);
            for w in r.windows(2) {
                assert_eq!(w[0].end, w[1].start);
            }
            let sizes: Vec<usize> = r.iter().map(|x| x.len()).collect();
            let (lo, hi) = (sizes.iter().min().unwrap(), sizes.iter().max().unwrap());
            assert!(hi - lo <= 1, "{sizes:?}");
        }
    }

    #[test]
    fn bad_settings_name_their_field() {
        let ok = Islands {
            count: 4,
            every: 10,
            migrants: 2,
        };
        assert!(ok.validate(300, 2).is_ok());
        let f = |is: Islands, n, e| is.validate(n, e).unwrap_err().0;
        assert_eq!(
            f(
                Islands {
                    count: 1,
                    ..ok.clone()
                },
                300,
                2
            ),
            "islands.count"
        );
        assert_eq!(
            f(
                Islands {
                    every: 0,
                    ..ok.clone()
                },
                300,
                2
            ),
            "islands.every"
        );
        assert_eq!(
            f(
                Islands {
                    migrants: 0,
                    ..ok.clone()
                },
                300,
                2
            ),
            "islands.migrants"
        );
        // 4 islands of 5: 2 elites + 3 migrants leave no bred offspring.
        assert_eq!(
            f(
                Islands {
                    migrants: 3,
                    ..ok.clone()
                },
                20,
                2
            ),
            "islands.migrants"
        );
        assert!(Islands { migrants: 2, ..ok }.validate(20, 2).is_ok());
    }
}
