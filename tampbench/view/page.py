"""One self-contained HTML page per run: the viewer's data, its script and stylesheet, and the
three.js client of the `meshcat` package (read from the installed package when the page is
written; nothing third-party is kept in this repository). The page needs no server and no network."""

from __future__ import annotations

import functools
import html
import json
from importlib import resources
from pathlib import Path
from typing import Any

from tampbench.errors import TampbenchError

MESHCAT_CLIENT = "meshcat/viewer/dist/main.min.js"  # in the `meshcat` wheel


@functools.cache
def meshcat_client() -> str:
    """The text of meshcat's browser bundle (three.js, its orbit controls, a scene tree), read from
    the installed distribution without importing the package (it would start loading its servers)."""
    from importlib import metadata

    try:
        path = Path(str(metadata.distribution("meshcat").locate_file(MESHCAT_CLIENT)))
        return path.read_text(encoding="utf-8")
    except (metadata.PackageNotFoundError, OSError):
        raise TampbenchError(
            "tampbench view needs the `meshcat` package for its three.js client: "
            "pip install 'tampbench[view]'"
        ) from None


def page(data: dict[str, Any]) -> str:
    """The HTML of the viewer of one run (`data` from `view_data`)."""
    own = resources.files("tampbench.view")
    script = own.joinpath("viewer.js").read_text(encoding="utf-8")
    style = own.joinpath("viewer.css").read_text(encoding="utf-8")
    run = data.get("run", {})
    title = f"tampbench: {run.get('run_id', 'run')}"
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    return (
        "<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n"
        f"<title>{html.escape(title)}</title>\n<style>{style}</style>\n</head>\n"
        "<body data-ready='0'>\n"
        "<div id='layout'><div id='scene-box'><div id='scene'></div>"
        "<div id='failure-banner' hidden></div></div>"
        "<aside id='side'></aside></div>\n"
        "<div id='timeline'></div>\n"
        f"<script id='tampbench-data' type='application/json'>{payload}</script>\n"
        f"<script>{_escaped(meshcat_client())}</script>\n"
        f"<script>{_escaped(script)}</script>\n"
        "</body>\n</html>\n"
    )


def write_page(data: dict[str, Any], out: Path) -> Path:
    """`out`, written whole or not at all."""
    from tampbench.results.store import write_atomic

    text = page(data)
    try:
        write_atomic(out, text)
    except OSError as error:
        raise TampbenchError(f"{out}: cannot write the page ({error.strerror or error})") from None
    return out


def _escaped(script: str) -> str:
    """A script's text as it may stand inside <script>...</script>."""
    return script.replace("</script", "<\\/script")
