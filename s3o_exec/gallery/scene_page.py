"""One compiled scene folder as the parts of its gallery page: images as PNG data URIs, the
map's SVG layers (one `<g>` per kept partition) and the page's JSON data.

SVG coordinates are centimetres with y downwards: X = 100 (x - x_min), Y = 100 (y_max - y)
over the scene's workspace, so the overhead image and every layer share one viewBox. Cells
come from each partition's `partition.geojson` (collinear grid vertices dropped with shapely),
heatmaps from `rasters.npz`, the overhead image from the scene (`render_overhead`).
"""

from __future__ import annotations

import base64
import html
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from shapely.geometry import shape

from s3o_compile.emit.rasters import read_rasters
from s3o_compile.io.jsonread import read_json_file
from s3o_compile.scene import Scene, load_scene
from s3o_compile.statespace.sites import catalogue
from s3o_compile.world.maps import GridFrame
from s3o_compile.world.overhead import render_overhead

IMAGE_RESOLUTION = 0.025  # m per pixel of the overhead image
PLANNER_FILES = ("domain.pddl", "problem.pddl", "domain.lp", "problem.lp")
PALETTE = ("#e69f00", "#56b4e9", "#009e73", "#f0e442", "#0072b2", "#d55e00", "#cc79a7", "#9467bd", "#8c564b")


class Map:
    """World metres -> SVG centimetres of one scene."""

    def __init__(self, scene: Scene) -> None:
        self.x0 = scene.workspace.min[0]
        self.y1 = scene.workspace.max[1]
        self.width = round(100 * scene.workspace.width, 1)
        self.height = round(100 * scene.workspace.depth, 1)

    def xy(self, x: float, y: float) -> tuple[float, float]:
        return round(100 * (x - self.x0), 1), round(100 * (self.y1 - y), 1)

    def pt(self, x: float, y: float) -> str:
        u, v = self.xy(x, y)
        return f"{u:g},{v:g}"

    def path(self, geometry: Any) -> str:
        """SVG path data of a shapely polygon or multipolygon (every ring closed)."""
        polys = getattr(geometry, "geoms", [geometry])
        out = []
        for poly in polys:
            for ring in [poly.exterior, *poly.interiors]:
                coords = list(ring.coords)[:-1]
                out.append("M" + " L".join(self.pt(x, y) for x, y in coords) + "Z")
        return "".join(out)


def png_uri(rgb_or_rgba: np.ndarray) -> str:
    a = rgb_or_rgba
    code = cv2.COLOR_RGBA2BGRA if a.shape[2] == 4 else cv2.COLOR_RGB2BGR
    ok, buf = cv2.imencode(".png", cv2.cvtColor(a, code), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    assert ok
    return "data:image/png;base64," + base64.b64encode(buf.tobytes()).decode("ascii")


def heat_uri(heat: np.ndarray) -> str:
    """A heatmap as a transparent inferno overlay (alpha grows with Fea^m)."""
    h = np.clip(heat, 0.0, 1.0)
    rgb = cv2.cvtColor(cv2.applyColorMap(np.round(h * 255).astype(np.uint8), cv2.COLORMAP_INFERNO), cv2.COLOR_BGR2RGB)
    alpha = np.round(np.sqrt(h) * 230).astype(np.uint8)
    return png_uri(np.dstack([rgb, alpha]))


def _e(text: object) -> str:
    return html.escape(str(text), quote=True)


def static_svg(scene: Scene, m: Map) -> str:
    """Tables, every obstacle (unmapped chairs dashed: the robot does not know them) and the start."""
    parts = []
    for t in scene.tables:
        parts.append(f'<path class="table" data-id="{_e(t.id)}" d="{m.path(t.footprint())}"/>')
    for o in scene.obstacles:
        cls = "obstacle" if o.mapped else "obstacle unmapped"
        parts.append(f'<path class="{cls}" id="obs-{_e(o.id)}" data-id="{_e(o.id)}" d="{m.path(o.footprint())}"/>')
    x, y, _ = scene.robot.start
    u, v = m.xy(x, y)
    parts.append(f'<circle class="start" cx="{u:g}" cy="{v:g}" r="{100 * scene.robot.radius:g}"/>')
    return "".join(parts)


def partition_svg(folder: Path, part: dict[str, Any], m: Map, shown: bool) -> str:
    """The `<g>` of one kept partition: cells, representatives, objects, targets, drop-off."""
    g = read_json_file(folder / part["dir"] / "partition.geojson")
    colour = {loc["id"]: PALETTE[i % len(PALETTE)] for i, loc in enumerate(part["locations"])}
    cells, marks, objects = [], [], []
    for f in g["features"]:
        p, geom = f["properties"], f["geometry"]
        kind = p["kind"]
        if kind == "location":
            d = m.path(shape(geom).simplify(0))
            cells.append(
                f'<path class="cell" data-loc="{_e(p["id"])}" fill="{colour[p["id"]]}" d="{d}">'
                f"<title>{_e(p['id'])}: {_e(', '.join(p['objects']))}</title></path>"
            )
            u, v = m.xy(*p["representative"])
            marks.append(
                f'<g class="loc" data-loc="{_e(p["id"])}"><path class="rep" d="M{u - 8:g},{v - 8:g}L{u + 8:g},{v + 8:g}'
                f'M{u - 8:g},{v + 8:g}L{u + 8:g},{v - 8:g}"/><text x="{u + 10:g}" y="{v - 6:g}">{_e(p["id"])}</text></g>'
            )
        elif kind == "object":
            u, v = m.xy(*geom["coordinates"])
            cls = "object" + (" goal" if p.get("goal") else "") + (" infeasible" if p.get("infeasible") else "")
            objects.append(
                f'<circle class="{cls}" data-id="{_e(p["id"])}" cx="{u:g}" cy="{v:g}" r="6">'
                f"<title>{_e(p['id'])} ({_e(p.get('location') or 'no location')})</title></circle>"
            )
        elif kind == "target":
            u, v = m.xy(*geom["coordinates"])
            objects.append(
                f'<circle class="target" data-id="{_e(p["id"])}" cx="{u:g}" cy="{v:g}" r="9">'
                f"<title>{_e(p['id'])} at {_e(p.get('location'))}</title></circle>"
            )
        elif kind == "drop-off":
            objects.append(
                f'<path class="dropoff" data-id="{_e(p["id"])}" d="{m.path(shape(geom))}">'
                f"<title>{_e(p['id'])} at {_e(p.get('location'))}</title></path>"
            )
    hidden = "" if shown else " hidden"
    return (
        f'<g class="layer{hidden}" id="layer-{_e(part["dir"])}" data-rank="{part["rank"]}">'
        + "".join(cells + objects + marks)
        + "</g>"
    )


def heatmaps(folder: Path, scene: Scene, resolution: float, sites: list[str]) -> list[dict[str, Any]]:
    data = np.load(folder / "rasters.npz")
    frame = GridFrame.for_scene(scene, resolution)
    rows, cols = (int(v) for v in data["shape"])
    heat, _ = read_rasters(folder / "rasters.npz", len(sites), (rows, cols))
    return [{"id": site, "uri": heat_uri(heat[i]), "frame": frame} for i, site in enumerate(sites)]


def image_tag(uri: str, frame: GridFrame, m: Map, cls: str, ident: str = "") -> str:
    u, v = m.xy(frame.x_min, frame.y_max)
    w = round(100 * frame.cols * frame.resolution, 1)
    h = round(100 * frame.rows * frame.resolution, 1)
    extra = f' id="{_e(ident)}"' if ident else ""
    return (
        f'<image class="{cls}"{extra} x="{u:g}" y="{v:g}" width="{w:g}" height="{h:g}" '
        f'preserveAspectRatio="none" href="{uri}"/>'
    )


def scene_parts(folder: Path) -> dict[str, Any]:
    """Everything a scene page shows that comes from its compiled folder."""
    manifest = read_json_file(folder / "manifest.json")
    scene = load_scene(folder / "scene.json")
    m = Map(scene)
    overhead = render_overhead(scene, GridFrame.for_scene(scene, IMAGE_RESOLUTION))
    first = manifest["partitions"][0]["dir"] if manifest["partitions"] else None
    heats = heatmaps(folder, scene, manifest["resolution"], [site.id for site in catalogue(scene)])
    layers, files = [], {}
    for part in manifest["partitions"]:
        layers.append(partition_svg(folder, part, m, part["dir"] == first))
        files[part["dir"]] = {name: (folder / part["dir"] / name).read_text(encoding="utf-8") for name in PLANNER_FILES}
    return {
        "manifest": manifest,
        "scene": scene,
        "map": m,
        "overhead": image_tag(png_uri(overhead), GridFrame.for_scene(scene, IMAGE_RESOLUTION), m, "overhead"),
        "heatmaps": [
            (h["id"], image_tag(h["uri"], h["frame"], m, "heat hidden", f"heat-{i}")) for i, h in enumerate(heats)
        ],
        "static": static_svg(scene, m),
        "layers": layers,
        "files": files,
        "thumbnail": png_uri(
            cv2.resize(overhead, (overhead.shape[1] // 2, overhead.shape[0] // 2), interpolation=cv2.INTER_AREA)
        ),
    }
