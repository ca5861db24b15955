"""The numbers a home (`home`) is drawn from: counts, room, wall and door sizes, the furniture
kinds, spacings, clutter and the pickability thresholds, in one table so the generator's
modules (`home_layout`, `home_furniture`, `home_items`, `home_pickable`) share one source.
"""

from __future__ import annotations

from dataclasses import dataclass

ROBOT_RADIUS = 0.3
REACH = 1.0
ROOMS = (2, 6)  # default range of the room count
OBJECTS = (10, 60)  # default range of the object count
MAX_ROOMS = 6
MAX_OBJECTS = 120
ROOM_WIDTH = (3.8, 5.0)  # m, per room of the fullest row
ROOM_DEPTH = (3.6, 4.8)  # m, per row
MIN_ROOM_WIDTH = 3.2
WALL_THICKNESS = 0.1
WALL_HEIGHT = 2.0
DOOR_WIDTH = (0.8, 1.0)
DOOR_END_CLEARANCE = 0.35  # m, door edge to the end of its wall
DOOR_ZONE_DEPTH = 1.0  # m, keep-out zone in front of a door (each side)
DOOR_ZONE_MARGIN = 0.2  # m, of the zone beyond each door edge
EXTRA_DOOR = 0.4  # probability of a second door in the wall between the rows
AISLE = 2 * ROBOT_RADIUS + 0.3  # m, least clearance between pieces, and free pieces to walls
WALL_GAP = 0.02  # m, between a wall-standing piece and its wall
OBJECT_INSET = 0.1
OBJECT_SPACING = 0.15
PAIR_DISTANCE = (0.2, 0.45)
CLUTTER_P = 0.4
CLUTTER_OFFSET = (0.3, 0.7)  # m, clutter centre from the surface edge
CLUTTER_ALONG = 0.4
CLUTTER_GAP = 0.02
CHAIR = ((0.45, 0.45), 0.9)  # size, height
BOX_SIZE = (0.3, 0.5)
BOX_HEIGHT = (0.3, 0.6)
START_CLEARANCE = 0.1
REACH_MARGIN = 0.05  # m: an object counts as reachable from a pose this much inside the reach
MIN_POSES = 40  # free base-pose pixels (0.1 m^2) an object needs: fewer blur below Fea^m's 2 % cut
CLUTTER_RADIUS = 1.5  # m: clutter this near an unpickable object may be taken away
MAX_ATTEMPTS = 100
TRIES = 200


@dataclass(frozen=True)
class Kind:
    """A kind of furniture: size ranges (w along the wall or long side, d), height range, placement."""

    width: tuple[float, float]
    depth: tuple[float, float]
    height: tuple[float, float]
    against_wall: bool
    weight: float  # chance of an extra piece being this kind


KINDS: dict[str, Kind] = {
    "table": Kind((1.0, 1.6), (0.7, 0.9), (0.75, 0.75), False, 0.3),
    "counter": Kind((1.4, 2.4), (0.6, 0.6), (0.9, 0.9), True, 0.25),
    "shelf": Kind((0.8, 1.4), (0.4, 0.4), (1.0, 1.4), True, 0.25),
    "coffee": Kind((0.8, 1.2), (0.5, 0.6), (0.45, 0.45), False, 0.2),
}


def round_cm(value: float) -> float:
    """Wall lines and doors on a centimetre grid, so that wall boxes end exactly on them."""
    return round(float(value), 2) + 0.0
