"""The reach envelope: where, relative to the base centre, the gripper can take an object
from a table of a given height with the robot file's grasp approach.

Random joint configurations within limits (a seeded Generator: the same robot file gives the
same envelope) are projected onto the grasp constraints by damped least squares (gripper
frame at the grasp height, approach axis down for `top-down`, horizontal along the bearing
from the base centre for `side`, as DART's grasp poses are), then
pushed outwards and inwards along the constraint manifold (the null-space gradient of the
horizontal distance), so the extremes of the reach are sampled, not just its bulk. Every
pose met on the way that satisfies the constraints within the tolerances is kept if its arm
skeleton (the joint origins after the first planned joint) stays out of the base (inside
the footprint and below the base top) and above the table top outside the footprint.
Rejection sampling alone keeps about 1 in 2000 configurations of a 7-DoF arm for a
10 degree top-down cone and a 1 cm band: too few for the rim of the envelope.

The summary is base-relative: `r_min`/`r_max` of the horizontal distance (mm), and a polar
map (`fraction`: per 5 cm ring, the share of 10 degree bearings where a pose was kept).
The geometric feasibility model uses `r_min <= d <= r_max` at each table's height; the base
can turn on the spot, so the bearing is free.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely

RING_M = 0.05
BEARINGS = 36
PROJECT_STEPS = 40
PUSH_STEPS = 30
PUSH_M = 0.02  # metres of horizontal distance per push step
DAMPING = 0.05
MAX_STEP = 0.3  # rad (or m) per joint per step
_UNLIMITED = math.pi  # sampling range of joints without limits
# The arm's links have thickness: outside the base, the skeleton (joint origins and the
# midpoints between them, the gripper frame excepted) stays this far above the table top.
LINK_CLEARANCE = 0.05


@dataclass(frozen=True)
class ReachEnvelope:
    """Base-relative reachability of the gripper at one table height."""

    table_height: float
    grasp_height: float
    r_min: float  # m, horizontal distance base centre -> gripper frame (0 when empty)
    r_max: float
    bearing_min: float  # rad, in the base frame (x forward)
    bearing_max: float
    radii: tuple[float, ...]  # ring edges (m)
    fraction: tuple[float, ...]  # per ring: share of bearings with a kept pose
    samples: int  # kept poses
    sectors: tuple[int, ...] = ()  # per ring: bit k set = a pose kept in bearing sector k

    def bearing_for(self, d: float) -> float | None:
        """The base-frame bearing (rad, sector centre) at which the gripper reaches an object
        `d` m from the base centre, nearest to straight ahead; None outside the ring. Prefers
        sectors also reached in the neighbouring rings (the map is sampled): a heading of
        `atan2(object - base) - bearing_for(d)` puts the object where this arm reaches it
        (the PR2's right arm, for one, reaches farthest to its right)."""
        if self.empty or not self.r_min <= d <= self.r_max:
            return None
        i = min(int(d / RING_M), len(self.sectors) - 1)
        here = self.sectors[i]
        around = here
        for j in (i - 1, i + 1):
            if 0 <= j < len(self.sectors) and self.sectors[j]:
                around &= self.sectors[j]
        pool = around or here
        if not pool:  # a sampled hole in the ring: the nearest ring that has a hit
            rings = [j for j, m in enumerate(self.sectors) if m]
            pool = self.sectors[min(rings, key=lambda j: abs(j - i))]
        centres = [(k + 0.5) * 2 * math.pi / BEARINGS - math.pi for k in range(BEARINGS) if pool >> k & 1]
        return min(centres, key=abs)

    @property
    def empty(self) -> bool:
        return self.samples == 0

    def reachable_radius(self, d: np.ndarray | float) -> np.ndarray:
        """Whether a base centre at horizontal distance `d` from the object can serve it."""
        d = np.asarray(d)
        if self.empty:
            return np.zeros(d.shape, dtype=bool)
        return (d >= self.r_min) & (d <= self.r_max)

    def to_json(self) -> dict[str, object]:
        return {
            "table_height": self.table_height,
            "grasp_height": self.grasp_height,
            "r_min": self.r_min,
            "r_max": self.r_max,
            "bearing_min_deg": round(math.degrees(self.bearing_min), 1),
            "bearing_max_deg": round(math.degrees(self.bearing_max), 1),
            "ring_m": RING_M,
            "fraction": list(self.fraction),
            "samples": self.samples,
        }


class _Problem:
    """The chain in the base frame and the grasp constraints at one grasp height."""

    def __init__(self, robot: Any, table_height: float) -> None:
        self.robot = robot
        model, arm = robot.model, robot.arm
        config = robot.configuration()
        self.chain = model.chain(arm.root_link, arm.tip_link, arm.joints, config)
        self.to_base = (
            model.link_pose(robot.base.frame, arm.root_link, config) if arm.root_link != robot.base.frame else np.eye(4)
        )
        self.gripper = arm.gripper_transform
        self.axis = np.asarray(arm.approach_axis)
        limits = self.chain.limits
        self.low = np.where(np.isfinite(limits[:, 0]), limits[:, 0], -_UNLIMITED)
        self.high = np.where(np.isfinite(limits[:, 1]), limits[:, 1], _UNLIMITED)
        self.bounded = np.isfinite(limits).all(axis=1)
        self.prismatic = np.array([model.joints[j].kind == "prismatic" for j in arm.joints])
        self.height = table_height + robot.grasp.height_above_table
        self.table_height = table_height
        self.top_down = robot.grasp.approach == "top-down"
        self.footprint = shapely.Polygon(robot.base.footprint)
        # Products with an identity are skipped: they return their operand up to the sign of a
        # zero entry, and a signed zero changes no sum with a non-zero term (only an exactly
        # zero coordinate's sign could differ), so the numbers stay those of the full products.
        self.moved_root = not np.array_equal(self.to_base, np.eye(4))
        self.offset = not np.array_equal(self.gripper, np.eye(4))
        self.any_prismatic = bool(self.prismatic.any())

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, ...]:
        """Gripper position (N, 3), approach vector (N, 3), residual (N, m), its Jacobian
        (N, m, n), the gripper's horizontal Jacobian d(x, y)/dq (N, n, 2) and the origins of
        the planned joints' child links (N, n, 3), all in the base frame."""
        p, a, residual, jac, jp, w, o = self._constraints(q)
        moved = o + np.where(self.prismatic[None, :, None], w * q[..., None], 0.0)  # link origins after the motion
        return p, a, residual, jac, jp[..., :2], moved

    def project(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The residual and its Jacobian alone (`evaluate`'s numbers, without the rest)."""
        _, _, residual, jac, _, _, _ = self._constraints(q)
        return residual, jac

    def _constraints(
        self, q: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """p, a, residual, jac (as `evaluate`), the position Jacobian (N, n, 3), the joint
        axes and origins (N, n, 3) in the base frame."""
        pose, axes, points = self.chain.frames(q)
        if self.moved_root:
            rot = self.to_base[:3, :3]
            pose = self.to_base @ pose
            w = axes @ rot.T
            o = points @ rot.T + self.to_base[:3, 3]  # joint origins
        else:
            w, o = axes, points
        if self.offset:
            pose = pose @ self.gripper
        p = pose[:, :3, 3]
        a = pose[:, :3, :3] @ self.axis
        jp = _cross(w, p[:, None, :] - o)  # (N, n, 3)
        ja = _cross(w, a[:, None, :])
        if self.any_prismatic:
            jp = np.where(self.prismatic[None, :, None], w, jp)
            ja = np.where(self.prismatic[None, :, None], 0.0, ja)
        if self.top_down:
            residual = np.stack([p[:, 2] - self.height, a[:, 0], a[:, 1], a[:, 2] + 1.0], axis=1)
            jac = np.stack([jp[..., 2], ja[..., 0], ja[..., 1], ja[..., 2]], axis=1)
        else:  # horizontal, along the bearing from the base centre (no tangential component)
            r = np.maximum(np.hypot(p[:, 0], p[:, 1]), 1e-9)[:, None]
            tangential = (p[:, 0] * a[:, 1] - p[:, 1] * a[:, 0])[:, None] / r
            d_r = (p[:, 0, None] * jp[..., 0] + p[:, 1, None] * jp[..., 1]) / r
            d_t = (
                jp[..., 0] * a[:, 1, None]
                + p[:, 0, None] * ja[..., 1]
                - jp[..., 1] * a[:, 0, None]
                - p[:, 1, None] * ja[..., 0]
            ) / r - tangential * d_r / r
            residual = np.stack([p[:, 2] - self.height, a[:, 2], tangential[:, 0]], axis=1)
            jac = np.stack([jp[..., 2], ja[..., 2], d_t], axis=1)
        return p, a, residual, jac, jp, w, o

    def step(self, q: np.ndarray, dq: np.ndarray) -> np.ndarray:
        q = q + np.clip(dq, -MAX_STEP, MAX_STEP)
        wrapped = np.where(self.bounded, q, np.mod(q + math.pi, 2 * math.pi) - math.pi)
        return np.clip(wrapped, self.low, self.high)

    def satisfied(self, p: np.ndarray, a: np.ndarray, joints: np.ndarray) -> np.ndarray:
        """Constraints within the tolerances, the gripper off the base, and a plausible arm
        skeleton: the origins of the planned joints after the first (N, n, 3) and the gripper."""
        grasp = self.robot.grasp
        ok = np.abs(p[:, 2] - self.height) <= grasp.height_tolerance
        if self.top_down:
            ok &= a[:, 2] <= -math.cos(grasp.angle_tolerance)
        else:  # the approach within the tolerance of the horizontal bearing outwards
            r = np.maximum(np.hypot(p[:, 0], p[:, 1]), 1e-9)
            ok &= (p[:, 0] * a[:, 0] + p[:, 1] * a[:, 1]) / r >= math.cos(grasp.angle_tolerance)
        ok &= ~shapely.contains_xy(self.footprint, p[:, 0], p[:, 1])  # no object stands on the base
        idx = np.flatnonzero(ok)
        if idx.size:
            chain = np.concatenate([joints[idx, 1:], p[idx, None, :]], axis=1)
            skel = np.concatenate([chain[:, :-1], (chain[:, 1:] + chain[:, :-1]) / 2.0], axis=1)  # + midpoints
            inside = shapely.contains_xy(self.footprint, skel[..., 0], skel[..., 1])
            low = skel[..., 2] < self.table_height + LINK_CLEARANCE
            bad = (inside & (skel[..., 2] < self.robot.base.height)) | (~inside & low)
            ok[idx[bad.any(axis=1)]] = False
        return ok


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """`np.cross` over the last axis of (..., 3) arrays: the same products and differences in
    the same order (so the same numbers), without its axis bookkeeping."""
    u0, u1, u2 = u[..., 0], u[..., 1], u[..., 2]
    v0, v1, v2 = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([u1 * v2 - u2 * v1, u2 * v0 - u0 * v2, u0 * v1 - u1 * v0], axis=-1)


def _dls(jac: np.ndarray, residual: np.ndarray, null: bool = True) -> tuple[np.ndarray, np.ndarray | None]:
    """The damped least-squares correction (N, n) and the null-space projector (N, n, n;
    None unless `null`)."""
    jt = np.swapaxes(jac, 1, 2)
    m = jac.shape[1]
    inv = np.linalg.inv(jac @ jt + DAMPING**2 * np.eye(m))
    pinv = jt @ inv
    correction = -(pinv @ residual[..., None])[..., 0]
    return correction, (np.eye(jac.shape[2]) - pinv @ jac) if null else None


def reach_envelope(robot: Any, table_height: float) -> ReachEnvelope:
    """Sample, project and push (module docstring); deterministic for a robot file. `robot`
    is a `RobotDescription` (not imported here: its `envelope` method calls this)."""
    problem = _Problem(robot, table_height)
    rng = np.random.default_rng(robot.envelope_spec.seed)
    n = robot.envelope_spec.samples
    q = rng.uniform(problem.low, problem.high, size=(n, len(problem.low)))
    for _ in range(PROJECT_STEPS):
        residual, jac = problem.project(q)
        correction, _ = _dls(jac, residual, null=False)
        q = problem.step(q, correction)
    p, a, residual, jac, jxy, origins = problem.evaluate(q)
    kept = [p[problem.satisfied(p, a, origins)]]
    direction = np.where(np.arange(n) % 2 == 0, 1.0, -1.0)  # half outwards, half inwards
    for _ in range(PUSH_STEPS):
        correction, null = _dls(jac, residual)
        assert null is not None
        r = np.maximum(np.hypot(p[:, 0], p[:, 1]), 1e-9)[:, None]
        grad = (p[:, 0, None] * jxy[..., 0] + p[:, 1, None] * jxy[..., 1]) / r  # d r / d q
        move = (null @ grad[..., None])[..., 0]
        gain = np.einsum("ij,ij->i", grad, move)  # d r per unit of `move`
        push = direction[:, None] * PUSH_M * move / np.maximum(gain, 1e-6)[:, None]
        q = problem.step(q, correction + push)
        p, a, residual, jac, jxy, origins = problem.evaluate(q)
        kept.append(p[problem.satisfied(p, a, origins)])
    return summarise(np.concatenate(kept), table_height, problem.height)


def summarise(points: np.ndarray, table_height: float, grasp_height: float) -> ReachEnvelope:
    """The base-relative summary of kept gripper positions (N, 3)."""
    if not len(points):
        return ReachEnvelope(table_height, round(grasp_height, 3), 0.0, 0.0, 0.0, 0.0, (), (), 0)
    r = np.hypot(points[:, 0], points[:, 1])
    bearing = np.arctan2(points[:, 1], points[:, 0])
    r_min = math.ceil(float(r.min()) * 1000.0) / 1000.0
    r_max = math.floor(float(r.max()) * 1000.0) / 1000.0
    rings = max(1, math.ceil(r_max / RING_M))
    ring = np.minimum((r / RING_M).astype(int), rings - 1)
    sector = np.minimum(((bearing + math.pi) / (2 * math.pi) * BEARINGS).astype(int), BEARINGS - 1)
    hits = np.zeros((rings, BEARINGS), dtype=bool)
    hits[ring, sector] = True
    return ReachEnvelope(
        table_height=table_height,
        grasp_height=round(grasp_height, 3),
        r_min=min(r_min, r_max),
        r_max=r_max,
        bearing_min=float(bearing.min()),
        bearing_max=float(bearing.max()),
        radii=tuple(round(RING_M * i, 3) for i in range(rings + 1)),
        fraction=tuple(round(float(f), 3) for f in hits.mean(axis=1)),
        samples=int(len(points)),
        sectors=tuple(int(sum(1 << k for k in np.flatnonzero(row))) for row in hits),
    )


def grasp_configurations(
    robot: Any, table_height: float, target: tuple[float, float], count: int = 8, seed: int = 0, samples: int = 400
) -> np.ndarray:
    """Up to `count` configurations of `arm.joints` (rows, closest to the travel configuration
    first) that put the gripper over `target` (x, y in the base frame) at this table's grasp
    height with the grasp approach, passing the envelope's checks: IK seeds for an executor
    whose own restarts miss the poses the envelope found. Empty when none converged."""
    problem = _Problem(robot, table_height)
    rng = np.random.default_rng(seed)
    q = rng.uniform(problem.low, problem.high, size=(samples, len(problem.low)))
    tx, ty = target
    for _ in range(2 * PROJECT_STEPS):
        p, _, residual, jac, jxy, _ = problem.evaluate(q)
        residual = np.concatenate([residual, np.stack([p[:, 0] - tx, p[:, 1] - ty], axis=1)], axis=1)
        jac = np.concatenate([jac, np.swapaxes(jxy, 1, 2)], axis=1)
        correction, _ = _dls(jac, residual, null=False)
        q = problem.step(q, correction)
    p, a, _, _, _, origins = problem.evaluate(q)
    ok = problem.satisfied(p, a, origins) & (np.hypot(p[:, 0] - tx, p[:, 1] - ty) <= robot.grasp.height_tolerance)
    travel = np.array([robot.configuration()[j] for j in robot.arm.joints])
    found = q[ok]
    order = np.argsort(np.linalg.norm(found - travel, axis=1), kind="stable")
    return found[order][:count]
