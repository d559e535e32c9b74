"""Cost of one control cycle's kinematics: frame-tree update + Cartesian loop chi + J.

For each robot, 10,000 evaluations of Listing 2's loop (base -> flange -> tool,
base -> target -> tool, Cartesian feature chain) at random joint positions,
timed one by one. Baselines measured in the same run on the same model and
configurations: a bare ``mujoco.mj_kinematics`` call, and the least MuJoCo
work the loop needs (``mj_kinematics`` + ``mj_comPos`` + one ``mj_jacSite``).

Prints human-readable figures, then as its last line one JSON object with
``panda_median_us``, ``panda_p99_us``, ``ur5e_median_us``, ``ur5e_p99_us``.
"""

from __future__ import annotations

import importlib.util
import json
import time
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from workbench.kinematics import CartesianChain, FrameTree, JointChain, KinematicLoop

ROOT = Path(__file__).resolve().parents[1]
EVALUATIONS = 10_000
ROBOTS = {
    "panda": ([f"panda_joint{i}" for i in range(1, 8)], "panda_link0", "panda_flange"),
    "ur5e": ([f"ur5e_joint{i}" for i in range(1, 7)], "ur5e_base", "ur5e_flange"),
}


def kinematic_tree(robot: str) -> FrameTree:
    """The tabletop scene's kinematic model, or the bare robot with stand-in frames."""
    joints, _, _ = ROBOTS[robot]
    if importlib.util.find_spec("workbench.sim.scene") is not None:
        from workbench.sim.scene import build_kinematic_model

        return FrameTree(build_kinematic_model(robot, "tabletop"), joints)
    model = mujoco.MjModel.from_xml_path(str(ROOT / "robots" / robot / f"{robot}.xml"))
    tree = FrameTree(model, joints)
    tree.add_frame("grip_point", f"{robot}_hand", pin.SE3(np.eye(3), np.array([0, 0, 0.1])))
    tree.add_frame("component_1", "world",
                   pin.SE3(pin.rpy.rpyToMatrix(np.pi, 0, 0.3), np.array([0.5, 0.1, 0.02])))
    return tree


def random_configurations(tree: FrameTree, n: int, rng: np.random.Generator) -> np.ndarray:
    m = tree.model
    ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in tree.joints]
    low = np.array([m.jnt_range[j, 0] if m.jnt_limited[j] else -np.pi for j in ids])
    high = np.array([m.jnt_range[j, 1] if m.jnt_limited[j] else np.pi for j in ids])
    return rng.uniform(low, high, size=(n, len(ids)))


def timed(step, configurations: np.ndarray) -> np.ndarray:
    """Microseconds of each ``step(q)`` call."""
    clock = time.perf_counter_ns
    out = np.empty(len(configurations))
    for i, q in enumerate(configurations):
        start = clock()
        step(q)
        out[i] = clock() - start
    return out / 1e3


def bench(robot: str, rng: np.random.Generator) -> dict[str, float]:
    joints, base, ee = ROBOTS[robot]
    tree = kinematic_tree(robot)
    loop = KinematicLoop(
        tree,
        robot_chains=[JointChain(base, ee), CartesianChain(ee, "grip_point")],
        feature_chains=[CartesianChain(base, "component_1"),
                        CartesianChain("component_1", "grip_point", "feature")])
    qs = random_configurations(tree, EVALUATIONS, rng)

    def cycle(q: np.ndarray) -> None:
        tree.update(q)
        loop.evaluate()

    model = tree.model
    data = mujoco.MjData(model)
    adr = np.array([model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j)]
                    for j in joints])
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, ee)
    site = site if site >= 0 else mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "flange")
    jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))

    def bare_kinematics(q: np.ndarray) -> None:
        data.qpos[adr] = q
        mujoco.mj_kinematics(model, data)

    def least_mujoco(q: np.ndarray) -> None:
        data.qpos[adr] = q
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        mujoco.mj_jacSite(model, data, jacp, jacr, site)

    timed(cycle, qs[:500])  # warm up
    loop_us = timed(cycle, qs)
    bare_us = timed(bare_kinematics, qs)
    least_us = timed(least_mujoco, qs)
    median, p99 = float(np.median(loop_us)), float(np.percentile(loop_us, 99))
    print(f"{robot} ({len(joints)} joints, {EVALUATIONS} evaluations): update + cartesian "
          f"loop chi + J  median {median:.1f} us, p99 {p99:.1f} us")
    for label, base_us in (("bare mj_kinematics", bare_us),
                           ("mj_kinematics + mj_comPos + mj_jacSite", least_us)):
        ratio = median / float(np.median(base_us))
        print(f"    baseline {label}: median {np.median(base_us):.1f} us "
              f"(loop = {ratio:.1f} x)")
    return {f"{robot}_median_us": round(median, 2), f"{robot}_p99_us": round(p99, 2)}


def main() -> None:
    rng = np.random.default_rng(0)
    figures: dict[str, float] = {}
    for robot in ROBOTS:
        figures.update(bench(robot, rng))
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
