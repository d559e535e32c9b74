"""W006: a frame name the chosen scene (``--scene``) does not have.

The frames a skill may name: the scene's frame tree as a session builds it
(the robot's links and frames, the scene's taught frames), plus every
temporary frame a script anywhere in the same top-level skill makes
(``temp_frame_script``, ``frame_list_script``: `frames_made`). Checked: every
defined value of a ``frame`` parameter, and the ``frames`` list of a script
that makes frames, at the file:line where the value was set.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..errors import WorkbenchError
from ..instantiate import implementation, natives
from ..model import Parameter, walk
from ..spec.loops import value_where
from .context import Context, Warning_


def scene_frames(robot: Parameter, scene: str) -> list[str]:
    """The frame names of a session's frame tree for `robot` (its parameter) in `scene`."""
    from ..kinematics.frames import FrameTree
    from ..robot.description import RobotDescription
    from ..sim.scene import build_kinematic_model

    description = RobotDescription.from_parameter(robot)
    return FrameTree(build_kinematic_model(description, scene), description.joints).names()


def check(ctx: Context) -> Iterator[Warning_]:
    if ctx.scene is None:
        return
    known = set(scene_frames(ctx.lib["robot"], ctx.scene))
    for top in ctx.skills():
        views = list(walk(top))
        made = set(known)
        lists: list[Parameter] = []
        for view in views:
            if view.is_reference or not view.is_a("script"):
                continue
            try:
                found = implementation(view)
                maker = getattr(found.load(), "frames_made", None) if found else None
                if maker is not None:
                    made.update(maker(natives(view)))
                    if "frames" in view:
                        lists.append(view["frames"])
            except (WorkbenchError, TypeError, ValueError):
                continue  # a script that cannot be read is an error of its own
        for view in views:
            if not view.is_reference and view.is_a("frame"):
                yield from _unknown(ctx, view, [view.value], made)
        for frames in lists:
            yield from _unknown(ctx, frames, frames.value or [], made)


def _unknown(ctx: Context, view: Parameter, names: list[object],
             known: set[str]) -> Iterator[Warning_]:
    missing = [n for n in names if isinstance(n, str) and n and n not in known]
    if not missing:
        return
    where = value_where(view) or view.where
    said = ", ".join(f"'{n}'" for n in missing)
    yield Warning_("W006", f"{view.path}: scene '{ctx.scene}' has no frame {said} (its "
                   f"frames: {', '.join(sorted(known))})", where)
