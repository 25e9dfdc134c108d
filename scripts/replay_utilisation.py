#!/usr/bin/env python3
"""Replay a run's measured walk durations through the MPI master/worker schedule (issue 19).

    scripts/replay_utilisation.py RUN_DIR [--workers 63] [--depth N] [--latency-us 50]
                                  [--master-us-per-job 10] [--encode-us-per-job 5]
                                  [--generations A:B] [--oracle | --by-size] [--no-master]
                                  [--unmeasured-gap-ms MS] [--synchronous-save] [--long-only MS] [--quiet]

Input: RUN_DIR/walks.jsonl (one line per evaluated batch: each job's total node count, its
walk's wall duration in us and who ran it; written by `evobiped evolve` and `evobiped-master`)
and RUN_DIR/timings.jsonl (the run's mode). The schedule is evobiped-master's
(crates/evobiped/src/dist/master.rs):

- Jobs of a batch go out in the order the record names (`order`: evobiped's DispatchOrder,
  longest-expected first by the parent's walk time, then by total node count; a local run
  records the order the master would have used); `--by-size` sorts by node count only, and
  `--oracle` by the measured durations (a bound no master can reach).
- `depth` (`run.jobs_per_worker`, read from RUN_DIR/config.toml unless given) jobs are sent to
  every worker at the batch's start, worker by worker; then each result that comes back is
  answered with the next job, to the worker that sent it (any_process order).
- A worker runs its queued jobs one after another with no gap (its main thread receives while
  its evaluation thread walks). A message takes `latency` one way. Once fewer jobs are left
  than there are workers, a job goes only to a worker with none queued (`--tail 1`, the
  master's rule since issue 19; `--tail 0`: always to the worker that answered).
- The master is one thread: handling a result and posting the next send costs
  `master-us-per-job` (measured under MPI: `master_us_per_eval` in timings.jsonl, 5-11 us here).
- Between two batches the master works alone, on the critical path: the measured gap between
  the end of one batch (last result in) and the first dispatch of the next (statistics, the
  checkpoint snapshot handed to the writer thread, breeding, encoding the first wave of jobs).
  A run recorded in local mode has no encoding in its gaps, so `encode-us-per-job` times the
  first wave (depth x W jobs) is added to each of its gaps. `--synchronous-save` replays the
  master before issue 19, which wrote the checkpoint, stats.jsonl and best.ctl between
  generations (the writer thread's measured `save_seconds`) and encoded every job of a batch
  before the first send.

Utilisation of a generation = total walk time / (W x the generation's wall time), where the wall
time runs from the end of the previous generation's last batch to the end of its own last batch
(so the master's gap before the generation counts against it). Printed per generation and
overall. Only durations are replayed; no result depends on them.
"""

import argparse
import heapq
import json
import os
import sys


def load_batches(run):
    """The batches of walks.jsonl, the last record of each (generation, batch) kept (a resumed
    run repeats the generations a kill interrupted), in run order."""
    path = os.path.join(run, "walks.jsonl")
    seen = {}
    with open(path) as f:
        for line in f:
            try:
                b = json.loads(line)
            except json.JSONDecodeError:
                continue  # a line cut by a kill
            seen[(b["generation"], b["batch"])] = b
    return [seen[k] for k in sorted(seen)]


def save_seconds(run):
    """The writer thread's save time of each generation (timings.jsonl), by generation."""
    out = {}
    try:
        with open(os.path.join(run, "timings.jsonl")) as f:
            for line in f:
                try:
                    t = json.loads(line)
                except json.JSONDecodeError:
                    continue
                out[t["generation"]] = t.get("save_seconds", 0.0)
    except OSError:
        pass
    return out


def run_mode(run):
    try:
        with open(os.path.join(run, "timings.jsonl")) as f:
            return json.loads(f.readline()).get("mode", "local")
    except (OSError, ValueError):
        return "local"


def config_depth(run):
    try:
        with open(os.path.join(run, "config.toml")) as f:
            for line in f:
                k, _, v = line.partition("=")
                if k.strip() == "jobs_per_worker":
                    return int(v.strip())
    except OSError:
        pass
    return 2


def replay_batch(durations, order, workers, depth, latency, master_cost, tail=0):
    """Seconds from the first dispatch to the master's handling of the last result. With
    `tail` > 0, once fewer than `tail` jobs are left to send, a worker gets a job only when it
    has none queued (depth 1 for the tail)."""
    n = len(order)
    free_at = [0.0] * workers  # when each worker's evaluation thread becomes free
    outstanding = [0] * workers
    events = []  # (time a result reaches the master, worker)
    master = 0.0  # when the master is next free
    nxt = 0

    def send(w, t):
        nonlocal nxt
        arrive = t + latency
        start = max(arrive, free_at[w])
        free_at[w] = start + durations[order[nxt]]
        heapq.heappush(events, (free_at[w] + latency, w))
        outstanding[w] += 1
        nxt += 1

    for _ in range(depth):
        for w in range(workers):
            if nxt < n:
                master += master_cost
                send(w, master)
    end = master
    while events:
        t, w = heapq.heappop(events)
        master = max(master, t) + master_cost
        end = master
        outstanding[w] -= 1
        if nxt < n and (n - nxt >= tail or outstanding[w] == 0):
            send(w, master)
    return end


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", help="run folder with walks.jsonl")
    ap.add_argument("--workers", type=int, nargs="+", default=[63])
    ap.add_argument("--depth", type=int, help="jobs in flight per worker (default: the run's)")
    ap.add_argument("--latency-us", type=float, default=50.0)
    ap.add_argument("--master-us-per-job", type=float, default=10.0)
    ap.add_argument("--encode-us-per-job", type=float, default=5.0)
    ap.add_argument("--generations", help="A:B, the generations to replay (inclusive)")
    ap.add_argument(
        "--oracle",
        action="store_true",
        help="dispatch by the measured duration, longest first (a bound: the master cannot know it)",
    )
    ap.add_argument(
        "--by-size",
        action="store_true",
        help="dispatch by node count only (the master before issue 19), not the recorded order",
    )
    ap.add_argument(
        "--unmeasured-gap-ms",
        type=float,
        help="the master's gap where a resume restarted the clock (default: the median measured gap)",
    )
    ap.add_argument(
        "--synchronous-save",
        action="store_true",
        help="the master before issue 19: each generation's save (save_seconds) and the encoding "
        "of all its jobs on the critical path",
    )
    ap.add_argument(
        "--long-only",
        type=float,
        metavar="MS",
        help="a generation of long walks only: each batch's walks longer than MS, repeated in "
        "turn until the batch has its original number of jobs (a late generation where every "
        "walk lasts the full time, built from measured long walks)",
    )
    ap.add_argument(
        "--tail",
        type=float,
        default=1.0,
        help="once fewer than TAIL x W jobs are left, send only to workers with none queued "
        "(the master's rule: 1; 0 = the master before issue 19)",
    )
    ap.add_argument("--no-master", action="store_true", help="leave out the master's gaps (a bound)")
    ap.add_argument("--quiet", action="store_true", help="only the overall line per W")
    a = ap.parse_args()

    batches = load_batches(a.run)
    if not batches:
        sys.exit(f"{a.run}/walks.jsonl: no batches")
    mode = run_mode(a.run)
    depth = a.depth or config_depth(a.run)
    lo, hi = 0, float("inf")
    if a.generations:
        l, _, h = a.generations.partition(":")
        lo, hi = int(l or 0), float(h) if h else float("inf")

    # The master's measured gap before each batch: from the previous batch's end to this
    # batch's dispatch (the first batch of the run: from evaluate's start to its dispatch).
    # After a resume the clock starts again (another pid): such a gap was not measured, and the
    # median of the measured ones stands in for it.
    gaps = []
    for i, b in enumerate(batches):
        prev = batches[i - 1] if i > 0 else None
        if prev is None:
            gaps.append(max(0.0, b["dispatch"] - b["start"]))
        elif prev.get("pid") == b.get("pid") and b["dispatch"] >= prev["end"]:
            gaps.append(b["dispatch"] - prev["end"])
        else:
            gaps.append(None)
    measured = sorted(g for g in gaps[1:] if g is not None) or [0.0]
    median_gap = measured[len(measured) // 2]
    if a.unmeasured_gap_ms is not None:
        median_gap = a.unmeasured_gap_ms * 1e-3
    if any(g is None for g in gaps):
        print(f"(a resume restarted the clock: that gap is taken as {1e3 * median_gap:.2f} ms)")
    gaps = [median_gap if g is None else g for g in gaps]

    print(
        f"{a.run}: {mode} run, {len(batches)} batches, depth {depth}, latency {a.latency_us} us, "
        f"master {a.master_us_per_job} us/job"
        + (f", + {a.encode_us_per_job} us/job encoding of the first wave" if mode == "local" else "")
    )
    saves = save_seconds(a.run)
    for w in a.workers:
        per_gen = {}
        for b, gap in zip(batches, gaps):  # noqa: B007 (gap is reset by --no-master)
            g = b["generation"]
            if not (lo <= g <= hi):
                continue
            if a.long_only is not None:
                keep = [i for i, u in enumerate(b["us"]) if u > a.long_only * 1e3]
                if not keep:
                    continue
                n = len(b["us"])
                pick = [keep[j % len(keep)] for j in range(n)]
                b = dict(b, us=[b["us"][i] for i in pick], nodes=[b["nodes"][i] for i in pick], order=None)
            d = [u * 1e-6 for u in b["us"]]
            encoded = len(d) if a.synchronous_save else min(len(d), depth * w)
            extra = a.encode_us_per_job * 1e-6 * encoded if mode == "local" else 0.0
            if a.synchronous_save and b["batch"] == 0 and g - 1 in saves:
                extra += saves[g - 1]
            if a.oracle:
                order = sorted(range(len(d)), key=lambda i: -d[i])
            elif b.get("order") and not a.by_size:
                order = b["order"]  # the master's (evobiped's DispatchOrder)
            else:
                order = sorted(range(len(d)), key=lambda i: -b["nodes"][i])  # stable
            span = replay_batch(
                d, order, w, depth, a.latency_us * 1e-6, a.master_us_per_job * 1e-6, a.tail * w
            )
            if a.no_master:
                gap, extra = 0.0, 0.0
            r = per_gen.setdefault(g, {"walks": 0, "walk": 0.0, "gap": 0.0, "wall": 0.0, "max": 0.0})
            r["walks"] += len(d)
            r["walk"] += sum(d)
            r["gap"] += gap + extra
            r["wall"] += gap + extra + span
            r["max"] = max(r["max"], max(d))
        if not per_gen:
            sys.exit("no generation in the range")
        print(f"\nW = {w} workers")
        if not a.quiet:
            print(" gen  walks  walk_s  mean_ms  max_ms  master_ms  wall_ms  util%")
            for g, r in sorted(per_gen.items()):
                print(
                    f"{g:4d} {r['walks']:6d} {r['walk']:7.2f} {1e3 * r['walk'] / r['walks']:8.2f} "
                    f"{1e3 * r['max']:7.1f} {1e3 * r['gap']:10.2f} {1e3 * r['wall']:8.1f} "
                    f"{100 * r['walk'] / (w * r['wall']):6.1f}"
                )
        walk = sum(r["walk"] for r in per_gen.values())
        wall = sum(r["wall"] for r in per_gen.values())
        gap = sum(r["gap"] for r in per_gen.values())
        print(
            f"overall W={w}: generations {min(per_gen)}-{max(per_gen)}, "
            f"{sum(r['walks'] for r in per_gen.values())} walks, {walk:.2f} s of walks, "
            f"wall {wall:.3f} s (master alone {gap:.3f} s), utilisation {100 * walk / (w * wall):.1f} %"
        )


if __name__ == "__main__":
    main()
