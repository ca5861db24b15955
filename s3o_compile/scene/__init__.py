"""The `s3o-scene/1` scene: model (`model`), validation rules (`rules`), generator (`generator`), JSON Schema."""

from s3o_compile.scene.model import (  # re-exported: the package is the obvious place to import from
    FORMAT,
    ID_PATTERN,
    NAME_PATTERN,
    Box,
    Obstacle,
    Params,
    Robot,
    Scene,
    SceneObject,
    Table,
    Workspace,
    dump_json,
    load_scene,
    loads_scene,
    schema_path,
)

__all__ = [
    "FORMAT",
    "NAME_PATTERN",
    "ID_PATTERN",
    "Box",
    "Table",
    "Obstacle",
    "SceneObject",
    "Robot",
    "Workspace",
    "Params",
    "Scene",
    "dump_json",
    "load_scene",
    "loads_scene",
    "schema_path",
]
