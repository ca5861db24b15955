"""ROS 2 Humble message definitions of the recorder's topics, as `ros2msg` schema texts.

A schema is the type's own fields followed by every type it uses (depth first, in field
order, each once), separated by a line of 80 `=` and `MSG: <type>`: exactly what the `rosbags`
Humble typestore generates (`get_typestore(Stores.ROS2_HUMBLE).generate_msgdef(t, ros_version=2)`,
the definitions rosbags itself writes into bags: fields only, no comments or constants).
tests/test_recording.py checks `MSGDEFS` against that store, so they cannot drift. They are
kept here because building the store costs more than the whole recording (issue 25's 10 %
budget for `--record`).
"""

from __future__ import annotations

import re

SEPARATOR = "=" * 80 + "\n"
# Each type's own fields, by its short name (`pkg/Type`, as the schema texts name them).
FIELDS = {
    "builtin_interfaces/Duration": ("int32 sec\nuint32 nanosec\n"),
    "builtin_interfaces/Time": ("int32 sec\nuint32 nanosec\n"),
    "geometry_msgs/Point": ("float64 x\nfloat64 y\nfloat64 z\n"),
    "geometry_msgs/Pose": ("geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n"),
    "geometry_msgs/PoseStamped": ("std_msgs/Header header\ngeometry_msgs/Pose pose\n"),
    "geometry_msgs/Quaternion": ("float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n"),
    "geometry_msgs/Transform": ("geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n"),
    "geometry_msgs/TransformStamped": (
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n"
    ),
    "geometry_msgs/Vector3": ("float64 x\nfloat64 y\nfloat64 z\n"),
    "nav_msgs/MapMetaData": (
        "builtin_interfaces/Time map_load_time\n"
        "float32 resolution\n"
        "uint32 width\n"
        "uint32 height\n"
        "geometry_msgs/Pose origin\n"
    ),
    "nav_msgs/OccupancyGrid": ("std_msgs/Header header\nnav_msgs/MapMetaData info\nint8[] data\n"),
    "nav_msgs/Path": ("std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n"),
    "sensor_msgs/CompressedImage": ("std_msgs/Header header\nstring format\nuint8[] data\n"),
    "std_msgs/ColorRGBA": ("float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n"),
    "std_msgs/Header": ("builtin_interfaces/Time stamp\nstring frame_id\n"),
    "std_msgs/String": "string data\n",
    "tf2_msgs/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
    "visualization_msgs/Marker": (
        "int32 ARROW=0\n"
        "int32 CUBE=1\n"
        "int32 SPHERE=2\n"
        "int32 CYLINDER=3\n"
        "int32 LINE_STRIP=4\n"
        "int32 LINE_LIST=5\n"
        "int32 CUBE_LIST=6\n"
        "int32 SPHERE_LIST=7\n"
        "int32 POINTS=8\n"
        "int32 TEXT_VIEW_FACING=9\n"
        "int32 MESH_RESOURCE=10\n"
        "int32 TRIANGLE_LIST=11\n"
        "int32 ADD=0\n"
        "int32 MODIFY=0\n"
        "int32 DELETE=2\n"
        "int32 DELETEALL=3\n"
        "std_msgs/Header header\n"
        "string ns\n"
        "int32 id\n"
        "int32 type\n"
        "int32 action\n"
        "geometry_msgs/Pose pose\n"
        "geometry_msgs/Vector3 scale\n"
        "std_msgs/ColorRGBA color\n"
        "builtin_interfaces/Duration lifetime\n"
        "bool frame_locked\n"
        "geometry_msgs/Point[] points\n"
        "std_msgs/ColorRGBA[] colors\n"
        "string texture_resource\n"
        "sensor_msgs/CompressedImage texture\n"
        "visualization_msgs/UVCoordinate[] uv_coordinates\n"
        "string text\n"
        "string mesh_resource\n"
        "visualization_msgs/MeshFile mesh_file\n"
        "bool mesh_use_embedded_materials\n"
    ),
    "visualization_msgs/MarkerArray": "visualization_msgs/Marker[] markers\n",
    "visualization_msgs/MeshFile": ("string filename\nuint8[] data\n"),
    "visualization_msgs/UVCoordinate": ("float32 u\nfloat32 v\n"),
}
TYPES = (
    "geometry_msgs/msg/PoseStamped",
    "nav_msgs/msg/OccupancyGrid",
    "nav_msgs/msg/Path",
    "std_msgs/msg/String",
    "tf2_msgs/msg/TFMessage",
    "visualization_msgs/msg/MarkerArray",
)


def _uses(name: str, seen: list[str]) -> list[str]:
    for line in FIELDS[name].splitlines():
        used = re.sub(r"\[.*\]$", "", line.split()[0])
        if "/" in used and used not in seen:
            seen.append(used)
            _uses(used, seen)
    return seen


def msgdef(msgtype: str) -> str:
    """The `ros2msg` schema text of `msgtype` (`pkg/msg/Type`)."""
    short = msgtype.replace("/msg/", "/")
    return FIELDS[short] + "".join(f"{SEPARATOR}MSG: {used}\n{FIELDS[used]}" for used in _uses(short, []))


MSGDEFS = {msgtype: msgdef(msgtype) for msgtype in TYPES}
