"""Canned answers for the layout planner's prompts (prompts/layout/planner/), served by the
fake OpenAI-compatible server of tests/support/fake_openai_server.py over real HTTP.

Each house gets one scenario: chosen by `scenario_of(description)` (a fixed one in unit tests,
by the description's hash in the end-to-end run). The answers are built from the prompt itself
(its room ids and sizes), as a model that read it would.
"""

from __future__ import annotations

import hashlib
import json
import re

from tests.support.fake_openai_server import Behaviour, last_user_text, sleep

SCENARIOS = ("good", "malformed", "partial", "absurd", "unknown_rooms", "timeout")
TIMEOUT_SLEEP_S = 3.0  # longer than the tests' layout.llm.timeout_s

GOOD_OBJECTS = [
    {"name": "oak reading table", "size_cm": [120, 75, 70], "count": 1, "on": "floor"},
    {"name": "upholstered armchair", "size_cm": [75, 90, 80], "count": 2, "on": "floor"},
    {"name": "brass floor lamp", "size_cm": [40, 160, 40], "count": 1, "on": "floor"},
    {"name": "framed botanical print", "size_cm": [60, 80, 3], "count": 1, "on": "wall"},
    {"name": "ceramic teapot", "size_cm": [22, 18, 15], "count": 1,
     "on": "on top of oak reading table"},
]
GOOD_CONSTRAINTS = [
    ("oak reading table", "middle", None, None),
    ("upholstered armchair", "middle", "around", "oak reading table"),
    ("brass floor lamp", "corner", "near", "upholstered armchair"),
]


def by_hash(description: str) -> str:
    digest = hashlib.sha256(description.encode()).digest()
    return SCENARIOS[digest[0] % len(SCENARIOS)]


def description_of(prompt: str) -> str:
    m = re.search(r'described as: "(.*)"\.', prompt)
    return m.group(1) if m else ""


def rooms_of(prompt: str) -> list[str]:
    return re.findall(r"^- (room-\d+):? ", prompt, flags=re.M)


def types_of(prompt: str) -> list[str]:
    m = re.search(r"comes from this list: (.*) \(the first", prompt)
    return m.group(1).split(", ") if m else []


def make_responder(scenario_of=by_hash):
    def respond(body: dict) -> str | Behaviour:
        prompt = last_user_text(body)
        scenario = scenario_of(description_of(prompt))
        rooms = rooms_of(prompt)
        if scenario == "timeout":
            return sleep(TIMEOUT_SLEEP_S)
        if scenario == "malformed":
            return '{"rooms": [{"room": "room-0", "floor": oak'  # cut off, not JSON
        if "plan, windows" in prompt:
            return json.dumps(_windows(scenario, rooms))
        if "plan, doors" in prompt:
            return json.dumps(_doors(scenario, prompt))
        if "plan, floor plan" in prompt:
            return json.dumps(_floor_plan(scenario, types_of(prompt)))
        step = next(s for s in ("materials", "object selection", "placement constraints")
                    if f"plan, {s}" in prompt)
        answer = {"materials": _materials, "object selection": _objects,
                  "placement constraints": _constraints}[step](scenario, rooms)
        return "```json\n" + json.dumps(answer) + "\n```"
    return respond


def _floor_plan(scenario: str, types: list[str]) -> dict:
    main, other = types[0], types[-1]
    rooms = [{"type": main, "rect": [0, 0, 5, 4]}, {"type": other, "rect": [5, 0, 8.5, 3.5]}]
    if scenario == "partial":
        rooms = [*rooms, {"type": other}]  # the third has no rectangle
    if scenario == "absurd":
        rooms += [{"type": main, "rect": [0, 4, 40, 8]}, {"type": other, "rect": [0, 4, 3.1, 7]}]
    if scenario == "unknown_rooms":
        rooms += [{"type": "ballroom", "rect": [0, 4, 5, 8]},
                  {"type": other, "rect": [20, 20, 24, 24]}, {"type": other, "rect": [1, 1, 4, 4]}]
    return {"rooms": rooms}


def _doors(scenario: str, prompt: str) -> dict:
    pairs = re.findall(r"^- (room-\d+) and (room-\d+)$", prompt, flags=re.M)
    doors = [{"between": list(p)} for p in pairs]
    if scenario == "unknown_rooms":
        doors += [{"between": ["room-0", "room-ballroom"]}, {"between": ["room-0", "room-9"]}]
    if scenario == "partial":
        doors = doors[:1] + [{"between": ["room-0"]}]
    return {"doors": doors}


def _windows(scenario: str, rooms: list[str]) -> dict:
    out = [{"room": r, "count": 1} for r in rooms]
    if scenario == "absurd":
        out[0]["count"] = 50
    if scenario == "partial":
        out = out[:1]
    if scenario == "unknown_rooms":
        out.append({"room": "room-ballroom", "count": 3})
    return {"windows": out}


def _materials(scenario: str, rooms: list[str]) -> dict:
    out = [{"room": r, "floor": "walnut", "wall": "wood panelling"} for r in rooms]
    if scenario == "partial":
        out = out[:1]
        out[0]["wall"] = "chocolate"  # not an allowed wall material
    if scenario == "unknown_rooms":
        out.append({"room": "room-ballroom", "floor": "marble", "wall": "stone"})
    return {"rooms": out}


def _objects(scenario: str, rooms: list[str]) -> dict:
    objs = [dict(o) for o in GOOD_OBJECTS]
    if scenario == "absurd":
        objs += [{"name": "velvet sofa", "size_cm": [4000, 80, 90], "count": 1, "on": "floor"},
                 {"name": "bed", "size_cm": [200, 1, 160], "count": 1, "on": "floor"},
                 {"name": "tiny rug", "size_cm": [0.5, 1, 0.5], "count": 50, "on": "floor"}]
        objs[0]["count"] = 99  # repaired to the bound
    if scenario == "unknown_rooms":
        objs.append({"name": "chess set", "size_cm": [40, 8, 40], "count": 1,
                     "on": "on top of grand piano"})
        return {"rooms": [{"room": "room-ballroom", "objects": objs}]
                + [{"room": r, "objects": objs} for r in rooms]}
    if scenario == "partial":
        return {"rooms": [{"room": rooms[0], "objects": objs[:3] + [{"name": "rug"}]}]}
    return {"rooms": [{"room": r, "objects": objs} for r in rooms]}


def _constraints(scenario: str, rooms: list[str]) -> dict:
    out = []
    for r in rooms:
        for name, where, rel, of in GOOD_CONSTRAINTS:
            c = {"room": r, "object": name, "where": where}
            if rel:
                c.update(relation=rel, of=of)
            out.append(c)
    if scenario == "partial":
        out = out[:1]
    if scenario in ("absurd", "unknown_rooms") and out:
        out[1] = dict(out[1], relation="levitating above")
        out.append({"room": rooms[0], "object": "grand piano", "where": "edge"})
    return {"constraints": out}
