"""Whether a model's mesh files are where engines will look for them.

FK does not read meshes, but an engine that loads geometry refuses a model whose mesh
does not resolve, or leaves the geometry out without a word. Rules followed (ROS's
resource_retriever, as urdfdom's users resolve them):
- ``package://pkg/rest``: ``rest`` in package ``pkg``, found as ``$(find pkg)`` is
  (`fkref.readers.xacro.expand.find_package`: the model's own repository first, then
  ``ROS_PACKAGE_PATH``), else in a folder above the model named ``pkg``: an installed
  package's ``share/pkg`` (example-robot-data installs as ``share/example-robot-data``,
  whose package.xml says ``example_robot_descriptions``);
- ``file:///abs`` and an absolute path: that file; a relative path: relative to the
  model's directory;
- any other scheme (``http://``, ``model://``): not checked, as fkref fetches nothing.
"""

from __future__ import annotations

import os
from collections.abc import Callable

from fkref.readers.xacro.expand import UnknownPackage, find_package

__all__ = ["MeshResolver", "mesh_resolver"]

# filename -> None when the file is there, else why not (a phrase).
MeshResolver = Callable[[str], "str | None"]


def _ancestors(directory: str) -> list[str]:
    found = [directory]
    while os.path.dirname(found[-1]) != found[-1]:
        found.append(os.path.dirname(found[-1]))
    return found


def mesh_resolver(model_path: str) -> MeshResolver:
    """The resolver for the meshes of the model file ``model_path`` (packages looked up once each)."""
    directory = os.path.dirname(os.path.abspath(model_path))
    packages: dict[str, str | UnknownPackage] = {}

    def package(name: str) -> str | UnknownPackage:
        if name not in packages:
            try:
                packages[name] = find_package(name, near=model_path)
            except UnknownPackage as exc:
                packages[name] = next((d for d in _ancestors(directory) if os.path.basename(d) == name), exc)
        return packages[name]

    def resolve(filename: str) -> str | None:
        scheme, sep, rest = filename.partition("://")
        if not sep:
            path = filename if os.path.isabs(filename) else os.path.join(directory, filename)
        elif scheme == "file":
            path = rest
        elif scheme == "package":
            name, _, inside = rest.partition("/")
            if not name:
                return f"the package name is empty ({filename[:13]!r}: three slashes)"
            found = package(name)
            if isinstance(found, UnknownPackage):
                return f"no package {name!r} near the model nor on ROS_PACKAGE_PATH"
            path = os.path.join(found, inside)
            if not os.path.isfile(path):
                return f"package {name!r} ({found}) has no {inside!r}"
            return None
        else:
            return None
        return None if os.path.isfile(path) else f"no file {path!r}"

    return resolve
