"""The MJCF MuJoCo writes when it converts each example-robot-data URDF: the same robot
in a second format, for the corpus (``mjcf/<robot>``) and for checking the two against
each other (tests/readers/test_formats.py).

    python -m fkref.corpus.mjcf_conversion        # rewrites fkref/corpus/models/mjcf_from_urdf/

Each URDF goes to MuJoCo as the MuJoCo adapter feeds it (geometry stripped, fixed-joint
children kept as bodies, the inertials MuJoCo rejects repaired: `fkref.engines.mujoco.
prepare_urdf`), then ``mj_saveLastXML`` writes the compiled model. The files are
committed, so that the corpus does not change with the installed MuJoCo, and a new
MuJoCo's conversion shows as a diff when they are rewritten. A URDF MuJoCo cannot load
is left out and named in the output.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

OUT_DIR = Path(__file__).parent / "models" / "mjcf_from_urdf"


def convert(urdf_text: str) -> str:
    """The MJCF MuJoCo saves after compiling ``urdf_text`` (raises what MuJoCo raises)."""
    import mujoco

    from fkref.engines.mujoco.urdf import prepare_urdf

    model = mujoco.MjModel.from_xml_string(prepare_urdf(urdf_text))
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "model.xml"
        mujoco.mj_saveLastXML(str(path), model)
        return path.read_text(encoding="utf-8")


def main() -> int:
    import importlib.metadata

    import mujoco

    from fkref.corpus.registry import registry

    OUT_DIR.mkdir(exist_ok=True)
    for old in OUT_DIR.glob("*.xml"):
        old.unlink()
    erd = importlib.metadata.version("example-robot-data")
    written, skipped = 0, []
    for model in registry():
        if not model.source.startswith("example-robot-data") or model.format != "urdf" or model.invalid:
            continue
        try:
            text = convert(model.urdf)
        except Exception as exc:  # noqa: BLE001 - MuJoCo's compiler errors: the robot is left out
            skipped.append(f"{model.name}: {' '.join(str(exc).split())[:120]}")
            continue
        head = (f"<!-- {model.name}: MuJoCo {mujoco.__version__}'s conversion of example-robot-data {erd} "
                f"{model.description} (python -m fkref.corpus.mjcf_conversion) -->\n")
        (OUT_DIR / f"{model.name}.xml").write_text(head + text, encoding="utf-8")
        written += 1
    print(f"wrote {written} files to {OUT_DIR}")
    for line in skipped:
        print(f"left out {line}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
