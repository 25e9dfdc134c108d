"""Issue 16's planar target as the experiment scripts read it from a generation's best walk
(`best_scores` in stats.jsonl): 20 s walked without falling at 0.8-1.4 m/s. A walker that
stands for 20 s does not count. Shared by scratch_table.py and horizons.py."""

SPEED_BAND = (0.8, 1.4)


def is_target_walk(scores):
    """True for a best walk that meets the target."""
    return (scores.get("time", 0.0) >= 20.0 - 1e-9 and scores.get("fell") == 0.0
            and SPEED_BAND[0] <= scores.get("speed", 0.0) <= SPEED_BAND[1])
