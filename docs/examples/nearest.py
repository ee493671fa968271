# docs/api.md, "Python": a nearest-neighbour heuristic written in Python, registered
# as a spaplan method, and its verified gap to exact's proven bound on the
# generated families.    PYTHONPATH=build/python python3 docs/examples/nearest.py
import math
import spaplan


def nearest(scenario, context):
    """Each objective (every `+` on its first choice), in written order, to
    the allowed vehicle that ends nearest to it."""
    at = {v.id: v.position for v in scenario.vehicles}
    where = {t.id: t.position for t in scenario.tasks}
    orders = {v: [] for v in at}
    for o in (o for o in spaplan.objectives(scenario) if o.first_choice):
        v = min(o.vehicles, key=lambda v: math.dist(at[v], where[o.task]))
        orders[v].append((o.task, 0, o.atom))
        at[v] = where[o.task]
    return orders


spaplan.register_planner("nearest", nearest, "each objective to the nearest allowed vehicle")
cost = lambda r: f"{r.plan.cost:.1f} ({r.status})" if r.plan else r.status
print("| instance | nearest | exact | gap |\n|---|---:|---:|---:|")
notes = []
for s in (spaplan.generate(f, 3, 7, seed) for f in spaplan.families() for seed in (1, 2, 3)):
    mine, best = spaplan.solve(s, "nearest"), spaplan.solve(s, "exact", time_limit=10)
    if mine.ok and spaplan.verify(s, mine.plan) == []:  # solve verified it; so can you
        gap = spaplan.gap(mine.plan.cost, best.lower_bound)
        print(f"| {s.name} | {mine.plan.cost:.1f} | {cost(best)} | " + ("-" if gap is None else f"{100 * gap:.1f} %") + " |")
    else:  # orders that are no plan: the reason, never a cost
        notes.append(f"[{len(notes) + 1}] {s.name}: {mine.message}")
        print(f"| {s.name} | no plan [{len(notes)}] | {cost(best)} | |")
print("\n" + "\n".join(notes))
