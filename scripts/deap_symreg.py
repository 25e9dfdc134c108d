#!/usr/bin/env python3
"""DEAP's standard symbolic-regression example (deap/examples/gp/symbreg.py) with issue 18's
settings, as the reference that gp-core's `symreg` example is compared with.

Kept from the example: primitives add, sub, mul, protectedDiv, neg, cos, sin and the ephemeral
constant randint(-1, 1); ramped half-and-half init with depths 1..2; one-point crossover
(probability 0.5) and uniform mutation by a full tree of depth 0..2 (probability 0.1), both
under a static height limit of 17; mean squared error as the fitness; eaSimple's loop
(varAnd, evaluate the changed individuals, select).

Changed, as issue 18 measures: population 500 x 50 generations, tournament size 7 (or
`--tournament N`), the 20 fitness cases np.linspace(-1, 1, 20) (as Python floats: numpy scalars
would turn protectedDiv's ZeroDivisionError into a warning and slow every operation down), a hit
= |error| < 0.01, and the run stops once an individual hits all 20 cases. An evaluation that
overflows or meets a math domain error (e.g. sin(inf)) gets an infinite fitness instead of
crashing the run.

Usage: deap_symreg.py --target quintic|sextic --seeds 1-30 [--tournament 7] [--no-early-stop]
Prints one JSON line per run (seed, solved, generations, seconds), then a summary line.
"""

import argparse
import json
import math
import operator
import random
import time
from functools import partial

import numpy as np
from deap import base, creator, gp, tools
from deap.algorithms import varAnd

TARGETS = {
    "quintic": lambda x: x**5 - 2 * x**3 + x,
    "sextic": lambda x: x**6 - 2 * x**4 + x**2,
}
HIT = 0.01


def protectedDiv(left, right):
    try:
        return left / right
    except ZeroDivisionError:
        return 1


pset = gp.PrimitiveSet("MAIN", 1)
pset.addPrimitive(operator.add, 2)
pset.addPrimitive(operator.sub, 2)
pset.addPrimitive(operator.mul, 2)
pset.addPrimitive(protectedDiv, 2)
pset.addPrimitive(operator.neg, 1)
pset.addPrimitive(math.cos, 1)
pset.addPrimitive(math.sin, 1)
pset.addEphemeralConstant("rand101", partial(random.randint, -1, 1))
pset.renameArguments(ARG0="x")

creator.create("FitnessMin", base.Fitness, weights=(-1.0,))
creator.create("Individual", gp.PrimitiveTree, fitness=creator.FitnessMin)

toolbox = base.Toolbox()
toolbox.register("expr", gp.genHalfAndHalf, pset=pset, min_=1, max_=2)
toolbox.register("individual", tools.initIterate, creator.Individual, toolbox.expr)
toolbox.register("population", tools.initRepeat, list, toolbox.individual)
toolbox.register("compile", gp.compile, pset=pset)


def evalSymbReg(individual, points, targets):
    """Mean squared error (the example's fitness); also records the hits."""
    func = toolbox.compile(expr=individual)
    try:
        errors = [abs(func(x) - y) for x, y in zip(points, targets)]
    except (OverflowError, ValueError):
        individual.hits = 0
        return (math.inf,)
    individual.hits = sum(e < HIT for e in errors)
    mse = math.fsum(e * e for e in errors) / len(points)
    return (mse if math.isfinite(mse) else math.inf,)


toolbox.register("mate", gp.cxOnePoint)
toolbox.register("expr_mut", gp.genFull, min_=0, max_=2)
toolbox.register("mutate", gp.mutUniform, expr=toolbox.expr_mut, pset=pset)
toolbox.decorate("mate", gp.staticLimit(key=operator.attrgetter("height"), max_value=17))
toolbox.decorate("mutate", gp.staticLimit(key=operator.attrgetter("height"), max_value=17))


def run(seed, target, population, generations, early_stop=True, cxpb=0.5, mutpb=0.1):
    """eaSimple, stopping once an individual hits every case (unless not `early_stop`).
    Returns (solved, generation solved or the last)."""
    random.seed(seed)
    points = np.linspace(-1, 1, 20).tolist()
    targets = [TARGETS[target](x) for x in points]
    toolbox.register("evaluate", evalSymbReg, points=points, targets=targets)
    n = len(points)
    pop = toolbox.population(n=population)
    for ind in pop:
        ind.fitness.values = toolbox.evaluate(ind)
    solved = None
    if any(ind.hits == n for ind in pop):
        solved = 0
        if early_stop:
            return True, 0
    for gen in range(1, generations + 1):
        offspring = toolbox.select(pop, len(pop))
        offspring = varAnd(offspring, toolbox, cxpb, mutpb)
        for ind in offspring:
            if not ind.fitness.valid:
                ind.fitness.values = toolbox.evaluate(ind)
        pop[:] = offspring
        if solved is None and any(ind.hits == n for ind in pop):
            solved = gen
            if early_stop:
                break
    return solved is not None, generations if solved is None else solved


def seed_range(text):
    lo, _, hi = text.partition("-")
    return range(int(lo), int(hi or lo) + 1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--target", choices=sorted(TARGETS), default="quintic")
    ap.add_argument("--seeds", type=seed_range, default=seed_range("1-30"))
    ap.add_argument("--tournament", type=int, default=7)
    ap.add_argument("--population", type=int, default=500)
    ap.add_argument("--generations", type=int, default=50)
    ap.add_argument("--no-early-stop", action="store_true", help="run every generation")
    args = ap.parse_args()
    toolbox.register("select", tools.selTournament, tournsize=args.tournament)
    solved = 0
    start = time.perf_counter()
    for seed in args.seeds:
        t0 = time.perf_counter()
        ok, gen = run(
            seed, args.target, args.population, args.generations, not args.no_early_stop
        )
        solved += ok
        line = {"seed": seed, "solved": ok, "generations": gen}
        line["seconds"] = round(time.perf_counter() - t0, 4)
        print(json.dumps(line), flush=True)
    total = time.perf_counter() - start
    print(f"deap {args.target}: solved {solved}/{len(args.seeds)}, {total:.2f} s in all")


if __name__ == "__main__":
    main()
