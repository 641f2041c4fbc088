"""What a subtree factory gets: the runtime handles plus what earlier steps will have done."""

from __future__ import annotations

from dataclasses import dataclass, field

from primitives.actions import SIDES, Side
from primitives.context import TaskContext
from primitives.world import Scene


@dataclass
class BuildContext:
    """Compile-time state of one command, threaded through its steps in order.

    Attributes:
        task: The runtime handles every leaf keeps.
        holding: Side -> object id, as the hands will be when the next step starts (starts from
            the live world; a grasp step adds, a place step removes).
        names: Node names used so far (py_trees' XML parser needs unique names).
        exempt: The person the command works with (followed, escorted, handed to).
        last_object: The object the previous step handled.
    """

    task: TaskContext
    holding: dict[str, str] = field(default_factory=dict)
    names: set[str] = field(default_factory=set)
    exempt: str = ""
    last_object: str = ""

    @classmethod
    def for_scene(cls, task: TaskContext, used_names: set[str] | None = None) -> BuildContext:
        """Start a command's build from the live world (what the hands hold now)."""
        holding = {o.held_by: o.id for o in task.scene.objects.values() if o.held_by in ("left", "right")}
        return cls(task=task, holding=dict(holding), names=set(used_names or ()))

    @property
    def scene(self) -> Scene:
        """The live world."""
        return self.task.scene

    def unique(self, name: str) -> str:
        """Return ``name``, suffixed with a number if a node of this command already has it."""
        candidate, n = name, 2
        while candidate in self.names:
            candidate = f"{name} ({n})"
            n += 1
        self.names.add(candidate)
        return candidate

    def side_holding(self, item: str) -> Side | None:
        """Which hand will hold ``item`` when this step starts, if any."""
        for side in SIDES:
            if self.holding.get(side) == item:
                return side
        return None
