"""How a report states the settings its numbers were made under: the GA and the biped's physics."""

from __future__ import annotations

import json
from typing import Any

from evolve.config import GAConfig
from landscape.biped.config import LEGACY_VALUES, SimConfig


def physics_json(physics: dict[str, Any] | None) -> str | None:
    """A biped run's full physics settings as sorted JSON (older stores' missing keys filled in)."""
    if physics is None:
        return None
    return json.dumps(SimConfig.from_dict(physics).to_dict(), sort_keys=True)


def solver_text(config: dict[str, Any]) -> str:
    """The constraint solver of a stored config, in words (a config without the newer keys reads as before)."""
    c = {**LEGACY_VALUES, **config}
    text = f"{c['solver_iterations']} solver iterations"
    if c["solver_inner_iterations"] != 1:
        text += f" of {c['solver_inner_iterations']} sweeps over the servos and joint limits"
    if c["solver_residual_threshold"] is not None:
        text += f" (residual threshold {c['solver_residual_threshold']:g})"
    if c["solver"] == "dantzig":
        text = "the Dantzig MLCP solver with " + text  # the iteration settings move its results too
    if c["global_cfm"] is not None:
        text += f", global CFM {c['global_cfm']:g}"
    if c["servo_mode"] == "torque":
        text += f", servos as explicit torques ({c['servo_damping']:g} N m s/rad)"
    return text


def physics_text(config: dict[str, Any]) -> str:
    """The settings a reader compares between studies, in words."""
    return (f"servos {config['servo_force']:g} N m with time constant {config['servo_time_constant']:g} s, "
            f"spinning friction {config['spinning_friction']:g} ul, friction {config['friction']:g}, "
            f"time step 1/{1 / config['time_step']:.0f} s, {solver_text(config)}, "
            f"weight scale {config['weight_scale']:g}, {config['max_steps']} steps, fall rule "
            f"{config['fall_rule']!r}"
            + (", fitness from one start (standing still)" if config["starts"] == 1 else
               f", fitness the lower median of {config['starts']} starts (standing, then leaning "
               f"+-{config['start_lean']:g} rad)"))


def ga_text(ga: dict[str, Any]) -> str:
    """A run's GA settings, in words."""
    g = GAConfig.from_dict(ga)
    return (f"population {g.population}, {g.generations} generations, {g.elites} elites, "
            f"{g.crossover_pairs} crossings, {g.mutants} mutants, tournaments of {g.tournament}, "
            f"{g.mutations_mean:g} mutations per mutant")
