"""Load and resolve speed of the DSL and the parameter model.

Prints human-readable figures, ratios against a baseline measured in the same
run (lxml parsing the same bytes: the floor any DSL reader pays), and, last,
one JSON line:

- ``library_ms``: ``skills/`` and the panda descriptor loaded and every
  reference resolved (strict check);
- ``synthetic_1000_ms``: 1,000 synthetic skills (chains 20 deep) loaded and
  resolved on top of an already-loaded ``skills/core`` (the core's own load is
  not counted; the baseline parses the synthetic file alone);
- ``deep_lookup_us``: a value at depth 20 resolved after an edit invalidated
  every cache (the real resolution, the whole prototype chain walked);
- ``deep_lookup_cached_us``: the same lookup again, unchanged library (a cache hit).

Goals on a 2-core machine: 50 ms, 1 s, 20 µs (``deep_lookup_us``).
"""

from __future__ import annotations

import json
import statistics
import tempfile
import time
from pathlib import Path

from lxml import etree

import workbench as wb
from workbench.model.validate import check_references


def best_of(n: int, fn) -> float:  # noqa: ANN001
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def parse_only(files: list[Path]) -> None:
    for f in files:
        etree.fromstring(f.read_bytes())


def load_and_resolve(*paths: Path) -> wb.Library:
    lib = wb.Library().load(*paths)
    problems = lib.check(strict=True)
    assert not problems, problems[:3]
    return lib


def load_on_core(path: Path) -> float:
    """Seconds to load `path` onto a library already holding ``skills/core`` and
    resolve every reference of the parameters it defines."""
    lib = wb.Library().load(wb.CORE)   # not timed
    t0 = time.perf_counter()
    lib.load(path)
    problems = check_references(lib, lib.ids(path))
    elapsed = time.perf_counter() - t0
    assert not problems, problems[:3]
    return elapsed


def synthetic(folder: Path, skills: int = 1000, depth: int = 20) -> Path:
    """`skills` skills in chains `depth` deep, each level editing and adding a member."""
    rows = ["<library>"]
    for c in range(skills // depth):
        rows.append(f'<clone id="c{c}_0" prototype="skill">'
                    '<clone id="p" prototype="float">0</clone>'
                    '<clone id="done" prototype="string">finished</clone>'
                    '<clone id="axes" prototype="string_csv">x, y</clone>'
                    '<member id="monitors"><clone id="m" prototype="monitor">'
                    '<member id="event" reference_id="done"/></clone></member></clone>')
        for level in range(1, depth):
            rows.append(f'<clone id="c{c}_{level}" prototype="c{c}_{level - 1}">'
                        f'<clone id="own{level}" prototype="int">{level}</clone>'
                        f'<member id="axes">x, y, z{level}</member></clone>')
    rows.append("</library>")
    path = folder / "synthetic.xml"
    path.write_text("\n".join(rows))
    return path


def main() -> None:
    skill_files = sorted(wb.SKILLS.rglob("*.xml"))
    robot = wb.robot_descriptor("panda")
    base_lib = best_of(5, lambda: parse_only(skill_files + [robot]))
    lib_s = best_of(5, lambda: load_and_resolve(wb.SKILLS, robot))
    print(f"whole library ({len(skill_files)} files): load + strict resolve "
          f"{lib_s * 1e3:.1f} ms; lxml parse alone {base_lib * 1e3:.2f} ms "
          f"(ratio {lib_s / base_lib:.1f})")

    with tempfile.TemporaryDirectory() as tmp:
        path = synthetic(Path(tmp))
        base_syn = best_of(3, lambda: parse_only([path]))
        syn_s = min(load_on_core(path) for _ in range(3))
        print(f"synthetic 1,000 skills, chains 20 deep, onto a loaded skills/core: load + "
              f"strict resolve {syn_s * 1e3:.0f} ms; lxml parse alone {base_syn * 1e3:.1f} ms "
              f"(ratio {syn_s / base_syn:.1f})")
        lib = wb.Library().load(wb.CORE, path)

    deepest = lib["c0_19"]
    assert deepest["p"].value == 0.0 and deepest["axes"].value == ["x", "y", "z19"]
    n = 20000
    warm = []
    for _ in range(n):
        t0 = time.perf_counter()
        lib["c0_19"]["p"].value  # noqa: B018
        warm.append(time.perf_counter() - t0)
    cold = []
    for i in range(2000):
        lib["c1_0"]["p"] = float(i)  # any edit invalidates every cache
        t0 = time.perf_counter()
        lib["c0_19"]["p"].value  # noqa: B018
        cold.append(time.perf_counter() - t0)
    dict_base = []
    d = {"c0_19": {"p": 0.0}}
    for _ in range(n):
        t0 = time.perf_counter()
        d["c0_19"]["p"]  # noqa: B018
        dict_base.append(time.perf_counter() - t0)
    warm_us = statistics.median(warm) * 1e6
    cold_us = statistics.median(cold) * 1e6
    base_us = statistics.median(dict_base) * 1e6
    print(f"value lookup at depth 20: {cold_us:.1f} µs after an edit invalidated the caches, "
          f"{warm_us:.2f} µs cached; a nested dict lookup {base_us:.3f} µs "
          f"(ratio cached / dict {warm_us / base_us:.0f})")
    print(json.dumps({"library_ms": round(lib_s * 1e3, 2),
                      "synthetic_1000_ms": round(syn_s * 1e3, 1),
                      "deep_lookup_us": round(cold_us, 2),
                      "deep_lookup_cached_us": round(warm_us, 2)}))


if __name__ == "__main__":
    main()
