"""The physical scale of the biped: one place that turns the paper's units into SI.

The paper gives every length in ``ul`` (the radius of a knee or hip sphere) and every mass in
``um`` (the mass of a knee or hip sphere). The simulator needs metres and kilograms, so the
project fixes one scale here and nowhere else. Fitness is reported back in ``ul``, as the paper
does (its walkers reach 15 to 23 ul).

With 1 ul = 0.05 m the standing biped is 0.95 m tall; with 1 um = 1 kg it weighs 7.25 kg. That is
a child-sized walker, whose 60 N m hip and knee servos can brake a leg within a step but cannot
hold the body against a fall, as its rocker feet pass no torque to the ground (see
``landscape.biped.config``).
"""

from __future__ import annotations

UL_IN_M: float = 0.05
"""Metres in one ``ul``."""

UM_IN_KG: float = 1.0
"""Kilograms in one ``um``."""
