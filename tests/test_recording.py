"""`s3o-exec --record`: a ROS 2 bag in MCAP of the worked example (two-cups), read back with an
independent reader (`rosbags`: its own MCAP reader, CDR decoder and ROS 2 Humble typestore; the
bag is written with `mcap` + `mcap-ros2-support`), checked against result.json; deterministic;
result.json unchanged by recording."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest

from s3o_compile.scene import load_scene
from s3o_compile.world.maps import GridFrame

pytest.importorskip("mcap_ros2.writer")
rosbag2 = pytest.importorskip("rosbags.rosbag2")
typesys = pytest.importorskip("rosbags.typesys")
STORE = typesys.get_typestore(typesys.Stores.ROS2_HUMBLE)

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "examples" / "scenes" / "two-cups.json"
TYPES = {
    "/map": "nav_msgs/msg/OccupancyGrid",
    "/world": "visualization_msgs/msg/MarkerArray",
    "/plan/path": "nav_msgs/msg/Path",
    "/executed_path": "nav_msgs/msg/Path",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/robot/pose": "geometry_msgs/msg/PoseStamped",
    "/plan/events": "std_msgs/msg/String",
}


def _exec(argv: list[str]) -> int:
    from s3o_exec.cli_exec import main

    return main(argv)


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    """The worked example's plan, executed with --record (twice, in two folders) and without."""
    from s3o_ground.cli import main as ground

    work = tmp_path_factory.mktemp("record")
    plan = work / "plan.json"
    assert (
        ground([str(ROOT / "domains" / "two-cups"), "--method", "s3o-grop*", "--iterations", "10", "--out", str(plan)])
        == 0
    )
    base = [str(plan), "--scene", str(SCENE)]
    assert _exec([*base, "--out", str(work / "plain.json")]) == 0
    assert _exec([*base, "--out", str(work / "result.json"), "--record", str(work / "run.mcap")]) == 0
    assert _exec([*base, "--out", str(work / "again.json"), "--record", str(work / "again" / "run.mcap")]) == 0
    return work


def _read(path: Path) -> tuple[dict[str, str], list[tuple[str, str, str, str, int, object]]]:
    """({type: schema text}, [(topic, type, schema format, serialisation, log time, decoded)]),
    in log-time order, decoded with rosbags' own Humble definitions (rosbags refuses a file
    whose MCAP profile is not `ros2`)."""
    with rosbag2.Reader(path) as reader:
        schemas = {c.msgtype: c.msgdef.data for c in reader.connections}
        rows = [
            (
                c.topic,
                c.msgtype,
                c.msgdef.format.name,
                c.ext.serialization_format,
                t,
                STORE.deserialize_cdr(raw, c.msgtype),
            )
            for c, t, raw in reader.messages()
        ]
    return schemas, rows


def _file_order_times(path: Path) -> list[int]:
    from mcap.reader import make_reader

    with path.open("rb") as f:
        return [m.log_time for _, _, m in make_reader(f).iter_messages(log_time_order=False)]


def _ns(stamp) -> int:
    return stamp.sec * 10**9 + stamp.nanosec


def _yaw(q) -> float:
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def test_recording_reads_back_and_agrees_with_the_result(run: Path) -> None:
    result = json.loads((run / "result.json").read_text())
    plan = json.loads((run / "plan.json").read_text())
    scene = load_scene(SCENE)
    schemas, rows = _read(run / "run.mcap")
    # types, encodings and counts; the schemas are ROS 2 Humble's
    assert {(r[0], r[1]) for r in rows} == set(TYPES.items())
    assert {(r[2], r[3]) for r in rows} == {("MSG", "cdr")}
    assert schemas == {t: STORE.generate_msgdef(t, ros_version=2)[0] for t in TYPES.values()}
    count = Counter(r[0] for r in rows)
    events = result["events"]
    end_ns = round(result["execution_time_s"] * 1e9)
    assert count["/map"] == count["/world"] == count["/plan/path"] == 1
    assert count["/plan/events"] == len(events)
    stops = {
        e["t"]
        for e in events
        if e["event"] in ("arrived", "goal unreachable", "sensed", "blocked", "recovered", "unreachable")
    }
    assert count["/executed_path"] == len(stops | {result["execution_time_s"]}) >= 3
    assert count["/tf"] == count["/robot/pose"] > 10
    # simulated time from 0, in order in the file, every header stamped with its log time
    times = [r[4] for r in rows]
    assert times == sorted(times) and times[0] == 0
    assert _file_order_times(run / "run.mcap") == times  # written in time order, too
    assert times[-1] == end_ns
    for topic, _, _, _, t, msg in rows:
        stamps = [tf.header.stamp for tf in msg.transforms] if topic == "/tf" else []
        if topic in ("/map", "/plan/path", "/executed_path", "/robot/pose"):
            stamps = [msg.header.stamp]
        assert all(_ns(s) == (t if topic != "/plan/path" else 0) for s in stamps), topic
    # the plan's events, one JSON object each, in order
    assert [json.loads(r[5].data) for r in rows if r[0] == "/plan/events"] == events
    assert [r[4] for r in rows if r[0] == "/plan/events"] == [round(e["t"] * 1e9) for e in events]
    # the final pose (pose topic, tf, executed path) is where result.json says the base arrived last
    final = [e["pose"] for e in events if e["event"] == "arrived"][-1]
    pose = [r[5] for r in rows if r[0] == "/robot/pose"][-1].pose
    tf = [r[5] for r in rows if r[0] == "/tf"][-1].transforms[0]
    path = [r[5] for r in rows if r[0] == "/executed_path"][-1]
    assert (tf.header.frame_id, tf.child_frame_id, path.header.frame_id) == ("map", "base_link", "map")
    for x, y, q in (
        (pose.position.x, pose.position.y, pose.orientation),
        (tf.transform.translation.x, tf.transform.translation.y, tf.transform.rotation),
        (path.poses[-1].pose.position.x, path.poses[-1].pose.position.y, path.poses[-1].pose.orientation),
    ):
        assert math.hypot(x - final[0], y - final[1]) <= 1e-4
        assert abs(math.remainder(_yaw(q) - final[2], 2 * math.pi)) <= 1e-6
    first = [r[5] for r in rows if r[0] == "/robot/pose"][0].pose
    assert (first.position.x, first.position.y) == pytest.approx(scene.robot.start[:2], abs=1e-4)
    # the planned path: from the start through every goto of plan.json
    planned = [r[5] for r in rows if r[0] == "/plan/path"][0].poses
    xy = [(p.pose.position.x, p.pose.position.y) for p in planned]
    assert xy[0] == pytest.approx(scene.robot.start[:2])
    gotos = [s["pose"] for s in plan["steps"] if s["action"] == "goto"]
    for g in gotos:
        assert min(math.hypot(x - g[0], y - g[1]) for x, y in xy) <= 1e-9
    assert xy[-1] == pytest.approx(gotos[-1][:2])


def test_the_map_is_row_0_at_the_origin(run: Path) -> None:
    """OccupancyGrid cell (row r, col c) covers origin + (c, r) * resolution: every table
    centre is occupied there, the start is free (table-b's centre is free in the grid read
    upside down, so a grid in the project's raster order fails)."""
    scene = load_scene(SCENE)
    frame = GridFrame.for_scene(scene)
    grid = next(r[5] for r in _read(run / "run.mcap")[1] if r[0] == "/map")
    info = grid.info
    assert (info.width, info.height, info.resolution) == (frame.cols, frame.rows, pytest.approx(frame.resolution))
    assert (info.origin.position.x, info.origin.position.y) == pytest.approx((frame.x_min, frame.y_min))
    assert grid.header.frame_id == "map" and len(grid.data) == info.width * info.height

    def cell(x: float, y: float) -> int:
        c = int((x - info.origin.position.x) / info.resolution)
        r = int((y - info.origin.position.y) / info.resolution)
        return grid.data[r * info.width + c]

    assert all(cell(*t.center) == 100 for t in scene.tables)
    assert cell(*scene.robot.start[:2]) == 0
    assert set(grid.data) == {0, 100}
    # the chairs the robot was not told about are not on its map
    for obs in scene.obstacles:
        if not obs.mapped and all(not t.footprint().intersects(obs.footprint()) for t in scene.tables):
            assert cell(*obs.center) == 0


def test_the_world_markers_are_the_true_world(run: Path) -> None:
    scene = load_scene(SCENE)
    world = next(r[5] for r in _read(run / "run.mcap")[1] if r[0] == "/world")
    by_ns = Counter(m.ns for m in world.markers)
    assert by_ns["walls"] == 4
    assert by_ns["tables"] == len(scene.tables)
    assert by_ns["objects"] == by_ns["labels"] == len(scene.objects)
    assert by_ns["obstacles/unmapped"] == len([o for o in scene.obstacles if not o.mapped]) > 0
    assert by_ns["obstacles/mapped"] == len(scene.mapped_obstacles)
    assert by_ns["place_targets"] == len(scene.places)
    assert sorted(m.text for m in world.markers if m.ns == "labels") == sorted(o.id for o in scene.objects)
    assert len({(m.ns, m.id) for m in world.markers}) == len(world.markers)
    assert {m.header.frame_id for m in world.markers} == {"map"}
    for table, m in zip(scene.tables, [m for m in world.markers if m.ns == "tables"]):
        assert (m.pose.position.x, m.pose.position.y) == pytest.approx(table.center)
        assert (m.scale.x, m.scale.y, m.scale.z) == pytest.approx((*table.size, table.height))


def test_recording_is_deterministic_and_leaves_the_result_alone(run: Path) -> None:
    assert (run / "run.mcap").read_bytes() == (run / "again" / "run.mcap").read_bytes()
    assert (run / "result.json").read_bytes() == (run / "plain.json").read_bytes() == (run / "again.json").read_bytes()
    assert not [p for p in run.rglob("*") if ".s3o-tmp-" in p.name]


def test_without_record_rosbags_is_not_imported(run: Path) -> None:
    code = (
        "import sys; from s3o_exec.cli_exec import main; "
        f"rc = main([{str(run / 'plan.json')!r}, '--scene', {str(SCENE)!r}, '--out', {str(run / 'x.json')!r}]); "
        "assert rc == 0; assert not [m for m in sys.modules if m.split('.')[0] in ('rosbags', 'mcap', 'mcap_ros2')]"
    )
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT, capture_output=True)


def test_a_missing_package_is_exit_2_naming_the_extra(
    run: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setitem(sys.modules, "mcap_ros2.writer", None)  # import mcap_ros2.writer -> ImportError
    out = tmp_path / "r.json"
    code = _exec(
        [str(run / "plan.json"), "--scene", str(SCENE), "--out", str(out), "--record", str(tmp_path / "r.mcap")]
    )
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "--record" in err and "mcap-ros2-support" in err and "s3o[record]" in err
    assert list(tmp_path.iterdir()) == []  # refused before the run: nothing written


@pytest.mark.parametrize("target", ["folder", "under-a-file", "newline-under-a-file", "stdout"])
def test_bad_record_paths_are_exit_2(
    run: Path, tmp_path: Path, target: str, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "folder").mkdir()
    (tmp_path / "file").write_text("x")
    record = {
        "folder": str(tmp_path / "folder"),
        "under-a-file": str(tmp_path / "file" / "r.mcap"),
        "newline-under-a-file": str(tmp_path / "file") + "/\n",  # the name's newline is shown escaped: still one line
        "stdout": "-",
    }[target]
    before = sorted(p.name for p in tmp_path.rglob("*"))
    code = _exec([str(run / "plan.json"), "--scene", str(SCENE), "--out", str(tmp_path / "r.json"), "--record", record])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "record" in err.lower(), err
    assert sorted(p.name for p in tmp_path.rglob("*")) == before


def test_the_vendored_definitions_are_rosbags_humble_ones() -> None:
    from s3o_exec.recording import TOPICS
    from s3o_exec.recording_msgs import MSGDEFS

    assert set(MSGDEFS) == {t for _, t, _ in TOPICS}
    for msgtype, text in MSGDEFS.items():
        assert text == STORE.generate_msgdef(msgtype, ros_version=2)[0], msgtype


def test_s3o_run_records_the_same_bag(run: Path, tmp_path: Path) -> None:
    """`s3o run --record` on the scene: the same plan as s3o-ground on the committed folder, so
    the same result and a byte-identical bag."""
    from s3o_exec.cli import main

    out = tmp_path / "run"
    argv = [
        str(SCENE),
        "--method",
        "s3o-grop*",
        "--iterations",
        "10",
        "--out",
        str(out),
        "--record",
        str(out / "run.mcap"),
    ]
    assert main(["run", *argv]) == 0
    assert (out / "plan.json").read_bytes() == (run / "plan.json").read_bytes()
    assert (out / "result.json").read_bytes() == (run / "result.json").read_bytes()
    assert (out / "run.mcap").read_bytes() == (run / "run.mcap").read_bytes()


def test_thinned_pose_samples_interpolate_to_every_waypoint() -> None:
    """`thin` keeps the ends of straight stretches, waits and one sample per 0.2 m: linear
    interpolation between the kept samples (what tf2 and Foxglove do) gives back every dropped
    waypoint's position at its time."""
    from s3o_exec.recording import POSE_STEP_M, thin

    samples = [(i * 0.125, i * 0.05, 0.0, 0.0) for i in range(21)]  # 1 m east at 0.4 m/s
    samples.append((5.0, 1.0, 0.0, math.pi / 2))  # turns on the spot, then waits
    samples.append((9.0, 1.0, 0.0, math.pi / 2))
    samples += [(9.0 + i * 0.125, 1.0, i * 0.05, math.pi / 2) for i in range(1, 11)]  # 0.5 m north
    kept = thin(samples)
    assert kept[0] == samples[0] and kept[-1] == samples[-1]
    assert (
        (2.5, 1.0, 0.0, 0.0) in kept and (5.0, 1.0, 0.0, math.pi / 2) in kept and (9.0, 1.0, 0.0, math.pi / 2) in kept
    )
    assert len(kept) < len(samples) / 2
    for a, b in zip(kept, kept[1:]):
        assert math.hypot(b[1] - a[1], b[2] - a[2]) <= POSE_STEP_M + 1e-9
    for t, x, y, _ in samples:
        a = max((k for k in kept if k[0] <= t), key=lambda k: k[0])
        b = min((k for k in kept if k[0] >= t), key=lambda k: k[0])
        f = 0.0 if b[0] == a[0] else (t - a[0]) / (b[0] - a[0])
        assert (a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])) == pytest.approx((x, y), abs=1e-9)


def test_a_failing_recording_writes_nothing(run: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The bag is built in memory and renamed into place: an error half-way leaves no file,
    no temporary and no result."""
    import mcap_ros2.writer

    calls = []
    write = mcap_ros2.writer.Writer.write_message

    def failing(self, *args, **kwargs):
        calls.append(1)
        if len(calls) > 20:
            raise RuntimeError("disk on fire")
        return write(self, *args, **kwargs)

    monkeypatch.setattr(mcap_ros2.writer.Writer, "write_message", failing)
    code = _exec(
        [
            str(run / "plan.json"),
            "--scene",
            str(SCENE),
            "--out",
            str(tmp_path / "r.json"),
            "--record",
            str(tmp_path / "r.mcap"),
        ]
    )
    assert code == 1 and len(calls) == 21
    assert list(tmp_path.iterdir()) == []
