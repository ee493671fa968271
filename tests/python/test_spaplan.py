# The Python module (python/, docs/api.md, "Python") as a user's script uses it:
# load, solve, verify, the CLI's plan JSON, orders made in Python, planners
# written in Python, gaps. ctest runs it with PYTHONPATH at the built module
# (tests/python/CMakeLists.txt).
import json
import math
import os
import pathlib
import signal
import subprocess
import threading
import time
import warnings

import pytest

import spaplan

SOURCE = os.environ.get("SPAPLAN_SOURCE_DIR",
                        os.path.join(os.path.dirname(__file__), "..", ".."))
AVALANCHE = os.path.join(SOURCE, "scenarios", "tutorial", "avalanche.json")
CLI = os.environ.get("SPAPLAN_EXE")

TWO_BY_TWO = {
    "name": "py-2x2",
    "vehicles": [{"id": "v1", "position": [0, 0], "speed": 10},
                 {"id": "v2", "position": [100, 0], "speed": 10}],
    "tasks": [{"id": "A", "position": [0, 50]}, {"id": "B", "position": [100, 50]},
              {"id": "C", "position": [50, 100]}],
    "spec": "(A || B) S C",
    "objective": "minmax",
}


def nearest(scenario, context=None):
    """Each objective of the first choices, in written order, to the vehicle
    allowed to fly it that ends nearest to it."""
    at = {v.id: v.position for v in scenario.vehicles}
    where = {t.id: t.position for t in scenario.tasks}
    orders = {v: [] for v in at}
    for o in spaplan.objectives(scenario):
        if o.first_choice:
            v = min(o.vehicles, key=lambda v: math.dist(at[v], where[o.task]))
            orders[v].append((o.task, 0, o.atom))
            at[v] = where[o.task]
    return orders


def without_wall_clock(plan_text, deterministic_text):
    """The plan minus the stats a deterministic run leaves out (its wall-clock figures)."""
    d = json.loads(plan_text)
    keep = json.loads(deterministic_text)["stats"].keys()
    d["stats"] = {k: v for k, v in d["stats"].items() if k in keep}
    return d


def test_load_a_shipped_scenario():
    s = spaplan.load_scenario(AVALANCHE)
    assert s.name == "avalanche"
    assert [v.id for v in s.vehicles] == ["u1", "u2", "f1"]
    assert s.vehicles[0].position == (0.0, 0.0) and s.vehicles[0].speed == 12
    kinds = {t.id: t.kind for t in s.tasks}
    assert kinds["Debris"] == "area" and kinds["Ridge"] == "line" and kinds["B1"] == "point"
    assert "Debris@u1" in s.spec
    assert s.objective == "minmax"
    assert spaplan.load_scenario(pathlib.Path(AVALANCHE)).name == "avalanche"


def test_load_a_uxas_folder():
    folder = os.path.join(SOURCE, "scenarios", "uxas", "05_AssignTasks")
    with warnings.catch_warnings(record=True):
        warnings.simplefilter("always")
        s = spaplan.load_scenario(folder)
    assert len(s.vehicles) > 0 and len(s.tasks) > 0


def test_a_missing_file_is_an_input_error():
    with pytest.raises(spaplan.InputError) as e:
        spaplan.load_scenario(os.path.join(SOURCE, "scenarios", "no-such-file.json"))
    assert isinstance(e.value, ValueError)
    assert "no-such-file.json" in str(e.value)


def test_solve_exact_is_optimal_and_verified():
    s = spaplan.load_scenario(AVALANCHE)
    r = spaplan.solve(s, "exact")
    assert r.ok and r.status == "optimal"
    assert r.plan is not None and r.plan.status == "optimal" and r.plan.optimal
    assert r.plan.method == "exact"
    assert spaplan.verify(s, r.plan) == []
    assert r.lower_bound == pytest.approx(r.plan.cost)
    assert spaplan.gap(r.plan.cost, r.lower_bound) == pytest.approx(0, abs=1e-9)
    assert "seconds" in r.stats and r.seconds >= 0
    entries = [e for v in r.plan.vehicles for e in v.schedule]
    assert {e.task for e in entries} == {"Debris", "Ridge", "B1", "B2"}  # the spec's tasks
    for e in entries:
        assert e.start >= e.arrive and e.end >= e.start
        assert e.loiter == pytest.approx(e.start - e.arrive)
    assert max(v.completion for v in r.plan.vehicles) == pytest.approx(r.plan.cost)


@pytest.mark.skipif(not CLI, reason="SPAPLAN_EXE (the spaplan command) not set")
def test_plan_json_is_the_clis():
    s = spaplan.load_scenario(AVALANCHE)
    for method in ("exact", "greedy"):
        cli = subprocess.run([CLI, "solve", AVALANCHE, "--method", method, "--json", "--deterministic"],
                             check=True, capture_output=True, text=True).stdout
        mine = spaplan.solve(s, method, deterministic=True).plan.to_json()
        assert mine == cli  # byte for byte
        cli_timed = subprocess.run([CLI, "solve", AVALANCHE, "--method", method, "--json"],
                                   check=True, capture_output=True, text=True).stdout
        timed = spaplan.solve(s, method).plan.to_json()
        assert set(json.loads(timed)["stats"]) == set(json.loads(cli_timed)["stats"])
        assert without_wall_clock(timed, cli) == without_wall_clock(cli_timed, cli)


def test_plan_json_round_trip():
    s = spaplan.load_scenario(AVALANCHE)
    p = spaplan.solve(s, "greedy").plan
    back = spaplan.Plan.from_json(p.to_json())
    assert back.to_json() == p.to_json()
    assert spaplan.verify(s, back) == []
    assert back.to_dict() == json.loads(p.to_json())
    with pytest.raises(spaplan.InputError):
        spaplan.Plan.from_json("{not json")


def test_dict_scenario():
    s = spaplan.scenario_from_dict(TWO_BY_TWO)
    assert s.name == "py-2x2" and s.spec == "(A || B) S C"
    again = spaplan.scenario_from_dict(s.to_dict())
    assert again.to_dict() == s.to_dict()
    assert json.loads(s.to_json()) == s.to_dict()
    r = spaplan.solve(s)
    assert r.ok and r.status == "optimal" and spaplan.verify(s, r.plan) == []
    bad = dict(TWO_BY_TWO, vehicles=[{"id": "v1", "position": [0, 0], "speed": -1}])
    with pytest.raises(spaplan.InputError) as e:
        spaplan.scenario_from_dict(bad)
    assert "vehicles[0]" in str(e.value) and "vehicles[0]" in e.value.where


def test_plan_from_orders_and_verify():
    s = spaplan.scenario_from_dict(TWO_BY_TWO)
    p = spaplan.plan_from_orders(s, {"v1": ["A", "C"], "v2": [("B", 0)]})
    assert p.method == "python" and p.status == "feasible" and p.lower_bound is None
    assert spaplan.verify(s, p) == []
    best = spaplan.solve(s).plan
    assert p.cost >= best.cost - 1e-9
    assert spaplan.gap(p.cost, best.lower_bound) >= 0
    # The sync: C starts when A and B are both done.
    entries = {e.task: e for v in p.vehicles for e in v.schedule}
    assert entries["C"].start >= max(entries["A"].end, entries["B"].end) - 1e-9


def test_objectives():
    s = spaplan.scenario_from_dict(dict(TWO_BY_TWO, spec="(A@v1 + A@v2) || (B + C)"))
    obj = spaplan.objectives(s)
    assert [o.text for o in obj] == ["A@v1", "A@v2", "B", "C"]
    assert [o.atom for o in obj] == [0, 1, 2, 3]
    assert [o.first_choice for o in obj] == [True, False, True, False]
    assert obj[2].vehicles == ["v1", "v2"]
    p = spaplan.plan_from_orders(s, {"v1": [("A", 0, 0)], "v2": ["B"]})
    assert spaplan.verify(s, p) == []


def test_invalid_orders_are_located_input_errors():
    s = spaplan.scenario_from_dict(TWO_BY_TWO)
    with pytest.raises(spaplan.InputError) as e:
        spaplan.plan_from_orders(s, {"v1": ["A", "A"], "v2": ["B", "C"]})
    assert "orders.v1[1]" in str(e.value) and "twice" in str(e.value)
    with pytest.raises(spaplan.InputError, match="unknown task"):
        spaplan.plan_from_orders(s, {"v1": ["Z"]})
    with pytest.raises(spaplan.InputError, match="unknown vehicle"):
        spaplan.plan_from_orders(s, {"v9": ["A"]})
    with pytest.raises(spaplan.InputError) as e:
        spaplan.plan_from_orders(s, {"v1": ["A", 3]})
    assert e.value.where == "orders.v1[1]"
    with pytest.raises(spaplan.InputError):
        spaplan.plan_from_orders(s, {"v1": ["A"], "v2": ["B"]})  # C is missing


def test_a_python_planner_is_a_method():
    spaplan.register_planner("py-nearest", nearest, "each task to the nearest vehicle")
    assert "py-nearest" in spaplan.methods() and "exact" in spaplan.methods()
    with pytest.raises(ValueError):
        spaplan.register_planner("py-nearest", nearest)  # taken
    for path in (AVALANCHE,):
        s = spaplan.load_scenario(path)
        r = spaplan.solve(s, "py-nearest")
        assert r.ok and r.status == "feasible", r.message
        assert r.plan.method == "py-nearest" and r.lower_bound is None
        assert spaplan.verify(s, r.plan) == []
        exact = spaplan.solve(s, "exact")
        assert spaplan.gap(r.plan.cost, exact.lower_bound) >= -1e-12


def test_a_python_planner_sees_the_context():
    seen = {}

    def planner(scenario, context):
        seen["objective"], seen["dot"] = context.objective, context.dot
        seen["stop"] = context.should_stop()
        seen["context"] = context
        return nearest(scenario)

    spaplan.register_planner("py-context", planner)
    s = spaplan.scenario_from_dict(TWO_BY_TWO)
    r = spaplan.solve(s, "py-context", objective="cumulative", dot="assignment")
    assert r.ok
    assert seen["objective"] == "cumulative" and seen["dot"] == "assignment" and seen["stop"] is False
    assert r.plan.objective == "cumulative"
    # Kept past its call, a context says stop.
    assert seen["context"].should_stop() is True


def test_a_python_planner_that_raises_fails_the_call():
    def broken(scenario, context):
        raise RuntimeError("no idea where to fly")

    spaplan.register_planner("py-broken", broken)
    r = spaplan.solve(spaplan.scenario_from_dict(TWO_BY_TWO), "py-broken")
    assert not r.ok and r.status == "error" and r.plan is None and r.lower_bound is None
    assert "RuntimeError: no idea where to fly" in r.message and "py-broken" in r.message


def test_a_python_planner_returning_no_plan_fails_the_call():
    spaplan.register_planner("py-half", lambda s, c: {"v1": ["A"]})
    spaplan.register_planner("py-junk", lambda s, c: 42)
    s = spaplan.scenario_from_dict(TWO_BY_TWO)
    half = spaplan.solve(s, "py-half")
    assert not half.ok and "no plan" in half.message
    junk = spaplan.solve(s, "py-junk")
    assert not junk.ok and "expected a dict" in junk.message


def test_a_python_planner_is_told_to_stop():
    def patient(scenario, context):
        while not context.should_stop():
            time.sleep(0.005)
        return nearest(scenario)

    spaplan.register_planner("py-patient", patient)
    r = spaplan.solve(spaplan.scenario_from_dict(TWO_BY_TWO), "py-patient", time_limit=0.2)
    assert r.ok and r.status == "time_limit" and r.plan is not None


def test_ctrl_c_stops_a_solve():
    def until_stopped(scenario, context):
        while not context.should_stop():
            time.sleep(0.005)
        return nearest(scenario)

    spaplan.register_planner("py-until-stopped", until_stopped)
    timer = threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            spaplan.solve(spaplan.scenario_from_dict(TWO_BY_TWO), "py-until-stopped", time_limit=60)
    finally:
        timer.cancel()


def test_bad_solve_arguments_are_input_errors():
    s = spaplan.scenario_from_dict(TWO_BY_TWO)
    with pytest.raises(spaplan.InputError, match="unknown method"):
        spaplan.solve(s, "nope")
    with pytest.raises(spaplan.InputError) as e:
        spaplan.solve(s, "lns", options={"seed": -3})
    assert e.value.where == "options.seed"
    with pytest.raises(spaplan.InputError):
        spaplan.solve(s, objective="cheapest")
    with pytest.raises(spaplan.InputError):
        spaplan.solve(s, time_limit=-1)
    bad_spec = spaplan.scenario_from_dict(dict(TWO_BY_TWO, spec="A || Q"))
    with pytest.raises(spaplan.InputError) as e:
        spaplan.solve(bad_spec)
    assert e.value.where.startswith("spec:1:")


def test_options_reach_the_method():
    s = spaplan.load_scenario(AVALANCHE)
    a = spaplan.solve(s, "lns", options={"seed": 7}, node_limit=200, deterministic=True)
    b = spaplan.solve(s, "lns", options={"seed": 7}, node_limit=200, deterministic=True)
    assert a.ok and spaplan.verify(s, a.plan) == []
    assert a.plan.to_json() == b.plan.to_json()


def test_gap():
    assert spaplan.gap(10, 8) == pytest.approx(0.2)
    assert spaplan.gap(0, 0) == 0
    assert spaplan.gap(5, None) is None
    assert spaplan.gap(5, float("-inf")) is None


def test_generate_is_the_clis_generator():
    s = spaplan.generate("mixed", 3, 6, 2)
    assert s.name == "mixed-v3-t6-s2" and len(s.vehicles) == 3 and len(s.tasks) == 6
    assert "parallel" in spaplan.families()
    if CLI:
        cli = subprocess.run([CLI, "generate", "--family", "mixed", "--vehicles", "3", "--tasks", "6", "--seed", "2"],
                             check=True, capture_output=True, text=True).stdout
        assert s.to_json() == cli
    with pytest.raises(spaplan.InputError):
        spaplan.generate("nope", 2, 2, 1)


def test_bad_inputs_are_input_errors_never_crashes():
    s = spaplan.scenario_from_dict(TWO_BY_TWO)
    for bad in ([1, 2], {"name": float("nan")}, {"name": "x"}):
        with pytest.raises(spaplan.InputError):
            spaplan.scenario_from_dict(bad)
    for orders in (None, {"v1": "A"}, {1: ["A"]}, {"v1": [("A", "0")]}, {"v1": [("A", 0, 0, 0)]}):
        with pytest.raises(spaplan.InputError):
            spaplan.plan_from_orders(s, orders)
    with pytest.raises(spaplan.InputError):
        spaplan.plan_from_orders(s, {"v1": [("A", 5)], "v2": ["B", "C"]})  # no option 5
    for kwargs in ({"options": {"seed": [1]}}, {"time_limit": float("nan")}, {"node_limit": -1},
                   {"dot": "sometimes"}):
        with pytest.raises(spaplan.InputError):
            spaplan.solve(s, **kwargs)
    # The spec is read when solving (as on the CLI): a located parse error.
    with pytest.raises(spaplan.InputError) as e:
        spaplan.solve(spaplan.scenario_from_dict(dict(TWO_BY_TWO, spec="A ||")))
    assert e.value.where == "spec:1:5" and "expected an objective" in str(e.value)
    with pytest.raises(spaplan.InputError):
        spaplan.generate("mixed", 0, 5, 1)
    # A plan of another scenario: violations, not a crash.
    other = spaplan.solve(spaplan.load_scenario(AVALANCHE), "greedy").plan
    assert spaplan.verify(s, other) != []


def test_a_python_planner_may_call_spaplan():
    def via_greedy(scenario, context):
        plan = spaplan.solve(scenario, "greedy").plan  # a solve inside a solve
        return {v.id: [(e.task, e.option, e.atom) for e in v.schedule] for v in plan.vehicles}

    spaplan.register_planner("py-via-greedy", via_greedy)
    s = spaplan.load_scenario(AVALANCHE)
    r = spaplan.solve(s, "py-via-greedy")
    assert r.ok and r.status == "feasible" and spaplan.verify(s, r.plan) == []
