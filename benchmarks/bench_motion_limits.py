"""Speeds and manners, measured: what "slowly", "quickly" and the fragile rule do to the robot.

Each row runs its commands on the home scene and reports the simulator's peak speeds (deterministic:
the same on a loaded machine) and, for a place, the height the object was let go from. Prints JSON.
"""

from __future__ import annotations

import json
import os

from executive.language import CommandParser
from executive.testing import measure_motion
from primitives.world import Scene

ROWS = [
    ["go to the kitchen"],
    ["go to the kitchen slowly"],
    ["go to the kitchen quickly"],
    ["pick up the red cup"],
    ["pick up the red cup slowly"],
    ["pick up the red cup quickly"],
    ["pick up the vase"],
    ["pick up the red cup", "put it on the kitchen table"],
    ["pick up the red cup", "put it on the kitchen table carefully"],
]


def main() -> None:
    scene = Scene.builtin("home")
    rows = []
    for commands in ROWS:
        parser = CommandParser(scene.copy())
        steps = [step.describe() for command in commands for step in parser.parse(command).steps]
        run = measure_motion(*commands, scene=scene)
        rows.append(
            {
                "commands": commands,
                "steps": steps,
                "statuses": list(run.statuses),
                "sim_time_s": round(run.duration, 2),
                "peak_base_speed_m_s": round(run.base_speed, 3),
                "peak_joint_speed_rad_s": round(run.joint_speed, 3),
                "peak_joint_fraction_of_limit": round(run.joint_fraction, 3),
                "release_height_m": None if run.release_height is None else round(run.release_height, 4),
            }
        )
    by = {" / ".join(r["commands"]): r for r in rows}
    normal, slow = by["pick up the red cup"], by["pick up the red cup slowly"]
    ratios = {
        "slow_over_normal_drive_base": round(
            by["go to the kitchen slowly"]["peak_base_speed_m_s"]
            / by["go to the kitchen"]["peak_base_speed_m_s"],
            3,
        ),
        "slow_over_normal_grasp_joint": round(
            slow["peak_joint_speed_rad_s"] / normal["peak_joint_speed_rad_s"], 3
        ),
        "vase_over_normal_grasp_joint": round(
            by["pick up the vase"]["peak_joint_speed_rad_s"] / normal["peak_joint_speed_rad_s"], 3
        ),
        "fast_over_normal_drive_base": round(
            by["go to the kitchen quickly"]["peak_base_speed_m_s"]
            / by["go to the kitchen"]["peak_base_speed_m_s"],
            3,
        ),
    }
    print(
        json.dumps(
            {"benchmark": "motion_limits", "load": os.getloadavg()[0], "rows": rows, "ratios": ratios},
            indent=1,
        )
    )


if __name__ == "__main__":
    main()
