"""Which self-collision pairs of a URDF robot are worth checking (no dartpy here: `dart_world`
samples, this module keys, stores and finds the result).

MoveIt's setup assistant does the same: sample many random configurations of the joints that
move, count per link pair how often it touches, and never check the pairs that touched in no
sample ("never in collision"). Here only the planned joints move (every other joint stays at
its travel value, as in every query the executor makes), so the samples cover exactly the
configurations the checker is asked about. Pairs that collided in every sample ("always") are
reported but kept: the candidate pairs already exclude those touching in travel, and disabling
them would change verdicts.

The result is bound to a content key (the prepared URDF text, the SRDF, the planned joints
with their limits, the travel configuration, the candidate pairs, the sampling parameters and
the procedure's version): the shipped entries (`self_collision.json` next to this module) are
used when the key matches, else `$S3O_CACHE/self-collision/`, else the pairs are sampled
(a few seconds) and stored there atomically. Editing a robot file's free text changes nothing;
editing its arm or travel configuration computes new pairs.
"""

from __future__ import annotations

import functools
import hashlib
import json
import logging
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from s3o_compile.io.output import write_text_atomic
from s3o_compile.robot.reachability import cache_dir

logger = logging.getLogger(__name__)

FORMAT = "s3o-self-collision/1"
VERSION = 1  # of the sampling procedure: bump when it changes
SAMPLES = 10_000  # MoveIt's default sampling density
SEED = 0
SHIPPED = Path(__file__).with_name("self_collision.json")

Pair = tuple[str, str]


@dataclass(frozen=True)
class PairList:
    """The sampled verdict per candidate pair: `kept` pairs (touched in some sample, with
    their counts), the rest never touched and are not checked."""

    key: str
    robot: str
    samples: int
    candidates: int
    kept: dict[Pair, int]

    @property
    def always(self) -> list[Pair]:
        return sorted(p for p, n in self.kept.items() if n == self.samples)

    def to_json(self) -> dict:
        return {
            "format": FORMAT,
            "robot": self.robot,
            "key": self.key,
            "samples": self.samples,
            "seed": SEED,
            "candidates": self.candidates,
            "never": self.candidates - len(self.kept),
            "always": len(self.always),
            "kept": [[a, b, n] for (a, b), n in sorted(self.kept.items())],
        }

    @classmethod
    def from_json(cls, data: dict) -> PairList:
        if data.get("format") != FORMAT:
            raise ValueError(f"format: expected {FORMAT}")
        kept = {(str(a), str(b)): int(n) for a, b, n in data["kept"]}
        return cls(str(data["key"]), str(data["robot"]), int(data["samples"]), int(data["candidates"]), kept)


def pair_key(
    urdf_text: str,
    srdf_text: str,
    joints: Sequence[str],
    limits: Iterable[tuple[float, float]],
    travel: Iterable[float],
    candidates: Iterable[Pair],
    samples: int = SAMPLES,
) -> str:
    """sha256 of everything the sampled verdicts depend on."""
    h = hashlib.sha256()
    payload = {
        "version": VERSION,
        "samples": samples,
        "seed": SEED,
        "joints": list(joints),
        "limits": [[round(lo, 9), round(hi, 9)] for lo, hi in limits],
        "travel": [round(v, 9) for v in travel],
        "candidates": sorted(sorted(p) for p in candidates),
    }
    h.update(json.dumps(payload, sort_keys=True).encode())
    h.update(hashlib.sha256(urdf_text.encode()).digest())
    h.update(hashlib.sha256(srdf_text.encode()).digest())
    return h.hexdigest()


def cache_path(robot: str, key: str) -> Path:
    return cache_dir() / "self-collision" / f"{robot}-{key[:16]}.json"


@functools.cache
def _shipped_entries() -> dict[str, dict]:
    if not SHIPPED.is_file():
        return {}
    return {data["key"]: data for data in json.loads(SHIPPED.read_text()).get("robots", {}).values()}


def _shipped(key: str) -> PairList | None:
    data = _shipped_entries().get(key)
    return None if data is None else PairList.from_json(data)


def stored(robot: str, key: str) -> PairList | None:
    """The pair list of exactly this key: shipped first, then the cache (a damaged file is a miss)."""
    found = _shipped(key)
    if found is not None:
        return found
    path = cache_path(robot, key)
    if path.is_file():
        try:
            found = PairList.from_json(json.loads(path.read_text()))
        except (ValueError, KeyError, TypeError):
            return None
        if found.key == key:
            return found
    return None


def pair_list(
    robot: str,
    key: str,
    candidates: Sequence[Pair],
    count: Callable[[int], dict[Pair, int]],
    samples: int = SAMPLES,
) -> PairList:
    """The stored pair list for `key`, else `count(samples)` (contact counts per candidate
    pair over seeded random configurations), stored in the cache atomically."""
    found = stored(robot, key)
    if found is not None:
        return found
    logger.info("%s: sampling %d configurations for its self-collision pairs (cached)", robot, samples)
    counts = count(samples)
    kept = {tuple(sorted(p)): counts[p] for p in candidates if counts.get(p, 0) > 0}
    result = PairList(key, robot, samples, len(candidates), kept)  # type: ignore[arg-type]
    try:
        write_text_atomic(cache_path(robot, key), json.dumps(result.to_json(), sort_keys=True, indent=1) + "\n")
    except OSError as exc:  # a read-only cache costs the sampling next time, nothing else
        logger.warning("self-collision pairs not cached: %s", exc)
    return result
