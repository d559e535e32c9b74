"""The warning codes of `workbench check`, each with what `--explain CODE` prints."""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import WorkbenchError


@dataclass(frozen=True)
class Code:
    code: str
    title: str
    means: str
    why: str
    fix: str

    def text(self) -> str:
        return (f"{self.code}: {self.title}\n\nWhat it means: {self.means}\n\n"
                f"Why it matters: {self.why}\n\nHow to fix it: {self.fix}\n")


CODES: dict[str, Code] = {c.code: c for c in (
    Code("W001", "a required parameter is undefined",
         "A skill in the files checked leaves a parameter whose meta says it is required "
         "(visibility 'required' or restrictions.required) without a value. The library's "
         "own templates (skills/core, skills/library) are not warned about: they declare "
         "required parameters for their clones to set.",
         "The skill cannot run as it is: the run is refused when it starts.",
         "Give the parameter a value in the clone (<member id=\"target\">component_1"
         "</member>), or leave the skill as a template that other skills clone."),
    Code("W002", "a skill that can never end",
         "A top-level skill that could run as it is (no required value undefined) and is no "
         "template (no definition uses it as its prototype, and it is not one of "
         "skills/core and skills/library) has no way to end: no monitor it reaches raises "
         "an event. A plain skill ends by its monitors; a sequence reaches a sub-skill only "
         "when the ones before it can succeed, and ends with the last one's succeeded (or "
         "any other event of a sub-skill it reaches); a concurrency ends with any event of "
         "any sub-skill; a statechart when a state it reaches ends with an event that has "
         "no transition or a transition to an outcome. The warning stands at what stops it "
         "(the sub-skill a sequence waits for, or the concurrency or statechart).",
         "A run of it goes on until its timeout (or until someone stops it), holding the "
         "robot: nothing in the skill says it is done.",
         "Add a monitor (a control_error_monitor, a duration_monitor, ...) to the skill "
         "named, give a concurrency a sub-skill that ends, or a statechart a transition to "
         "an outcome. A skill meant to run only beside others (like hold_pose) is fine as a "
         "prototype: clone it inside the concurrency that ends it."),
    Code("W003", "an event no transition handles where the statechart expects an outcome",
         "In a statechart that writes its ends as outcomes (some transition has an "
         "'outcome'), a state it reaches ends with an event no transition handles: "
         "'succeeded', or an event a transition handles for another state. The statechart "
         "then ends with that event at that state. A failure event nothing in the "
         "statechart names (grasp_failed, say) passes on as the statechart's event by "
         "design (DESIGN section 7) and is not warned about.",
         "The states after it are skipped and the statechart's parent sees an event that "
         "is not one of the outcomes written for it: usually a transition was forgotten.",
         "Add a transition for the event to the state (<clone prototype=\"transition\">"
         "<member id=\"event\">succeeded</member><member id=\"target\">next</member>"
         "</clone>), or one to an outcome."),
    Code("W004", "a transition that can never fire",
         "A statechart's transition whose source state never ends with its event (no "
         "monitor of the state raises it), whose source state is never reached from the "
         "initial state, or that an earlier transition of the same state and event hides "
         "(the state's own transitions come first, then the statechart's).",
         "The step it describes never happens; often the event's name is misspelt, or the "
         "transition names the wrong state.",
         "Spell the event as the state's monitor raises it (workbench show lists the "
         "monitors' events), give the state a monitor raising it, or remove the "
         "transition."),
    Code("W005", "two tasks at the same priority constrain the same coordinate",
         "Two tasks of one skill constrain the same coordinate. A skill is one priority "
         "level (a concurrency orders its sub-skills by priority: the paper, section IV); "
         "the workbench solves a skill's tasks one below the other, and the skill's errors "
         "of a coordinate (what its monitors read) are those of its last task on it (a bound's "
         "only where no other task constrains it). So a "
         "later task never acts on the shared coordinates, and a bound_task after a task is "
         "sacrificed to it whenever they disagree. A bound before a task (the task moving "
         "within it) is the bounded motion and is not warned about.",
         "The monitors read the later task's error: a motion that arrives where the first "
         "task takes it never ends (it times out); a bound after a task never holds it "
         "back, so the motion may leave the interval the bound was written to keep.",
         "Constrain each coordinate in one task (select them with 'coordinates'), put a "
         "bound first, or put the tasks into sub-skills of a concurrency_skill, whose "
         "order is their priority."),
    Code("W006", "a frame the scene does not have",
         "With --scene NAME: a frame parameter (tool, target, a chain's base or tip, a "
         "script's or monitor's frame) names a frame that is neither in the scene's frame "
         "tree (the robot's links and frames, the scene's taught frames) nor made by a "
         "script of the same skill (temp_frame_script, frame_list_script).",
         "The run in that scene is refused when the skill starts: the frame cannot be "
         "found.",
         "Use one of the frames listed in the warning (workbench run --scene NAME runs "
         "where it exists), or make the frame with a temp_frame_script."),
    Code("W007", "a controller without gains",
         "A controller that has gains (gain, or *_gain: the position and force "
         "controllers) with every gain undefined or zero.",
         "It commands zero velocity whatever the error: its coordinates stand still and a "
         "monitor waiting for them to arrive never fires.",
         "Give the controller a positive gain (<member id=\"gain\">5.0</member>), or use a "
         "velocity_feedforward_controller if the coordinates are to move at a set "
         "velocity."),
    Code("W008", "a parameter defined and never referenced",
         "A basic parameter a top-level skill declares (a clone or type its prototype does "
         "not have) that no reference reads, neither in the skill nor in a skill derived "
         "from it; or a basic top-level parameter (not a skill) that no reference names and "
         "no definition uses as its prototype. Members of monitors, scripts, controllers "
         "and sub-skills are read by their classes and not checked; nor are the members of "
         "a skill that names its own implementation.",
         "Setting it changes nothing: someone tuning it is misled, and often a reference "
         "was meant to read it (a misspelt reference_id reads another parameter).",
         "Reference it where it is meant to act (<member id=\"offsets\" "
         "reference_id=\"above\"/>), or remove it."),
    Code("W009", "a csv whose length does not match its coordinates",
         "A list of values per coordinate with the wrong length: a "
         "velocity_feedforward_controller's velocity (one value, or one per coordinate "
         "assigned to it), a bound_task's lower or upper (one value, one per coordinate "
         "of the task, or one per feature coordinate), a trajectory_script's max_velocity, "
         "max_acceleration or max_jerk "
         "(one value, one per coordinate of the task it moves, or one per feature "
         "coordinate). A task's desired (offsets) and a control-error monitor's errors of "
         "the wrong length are errors of the strict check, not warnings.",
         "The run is refused when the skill starts, at this line.",
         "Give one value for all the coordinates, or one per coordinate, in the order of "
         "the task's coordinates (its axes)."),
    Code("W010", "a task coordinate that no controller covers",
         "A task of a skill that is no template selects coordinates (its coordinates, or "
         "all the feature coordinates of its skill) that none of its "
         "controller_assignments lists. The paper's Listing 6, as printed, is one: its "
         "orientation controller is elided. Bound tasks have no controllers and are not "
         "concerned.",
         "The run is refused when the skill starts: nothing would drive those coordinates.",
         "Add a controller_assignment listing them (<member id=\"coordinates\">roll, "
         "pitch, yaw</member> with a position_controller), or narrow the task's "
         "coordinates (its axes) to those that have one."),
)}


def explain(code: str) -> str:
    """What `workbench check --explain CODE` prints."""
    found = CODES.get(code.strip().upper())
    if found is None:
        raise WorkbenchError(f"--explain: unknown warning code '{code}' (known: "
                             f"{', '.join(CODES)})")
    return found.text()
