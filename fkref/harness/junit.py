"""JUnit XML: one test case per robot x engine, for CI systems."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from typing import Any

from .markdown import cell


def is_failure(r: dict[str, Any], strict: bool = False) -> bool:
    """Whether a result fails the run: a disagreement or crash that is not a known finding."""
    if r["status"] in ("disagree", "crashed", "load_failed"):
        return strict or not r.get("known_finding")
    return False


def render(report: dict[str, Any], strict: bool = False) -> str:
    results = report["results"]
    suite = ET.Element("testsuite", name="fkref-conformance", tests=str(len(results)))
    failures = skipped = 0
    for r in results:
        case = ET.SubElement(
            suite, "testcase", classname=f"fkref.{r['engine']}", name=r["robot"], time=f"{r.get('total_time_s', 0):.3f}"
        )
        if is_failure(r, strict):
            failures += 1
            ET.SubElement(case, "failure", message=f"{r['status']}: {r['reason']}", type=r["status"]).text = cell(r)
        elif r["status"] != "agree":
            skipped += 1
            ET.SubElement(case, "skipped", message=f"{r['status']} ({r.get('known_finding') or r['reason']})")
    suite.set("failures", str(failures))
    suite.set("skipped", str(skipped))
    return ET.tostring(suite, encoding="unicode", xml_declaration=True) + "\n"
