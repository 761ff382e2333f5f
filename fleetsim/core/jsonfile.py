"""Reading the project's small JSON files (manifests, operating points, calibrations): a file
that is not valid JSON is a usage error that names it, not a traceback."""
from __future__ import annotations

import json
from pathlib import Path

from fleetsim.core.errors import UsageError


def read_json(path: str | Path):
    """The JSON value in ``path``; :class:`~fleetsim.core.errors.UsageError` naming the file
    if it is not valid JSON (a missing file stays ``FileNotFoundError``)."""
    path = Path(path)
    try:
        return json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise UsageError(f"{path}: not valid JSON: {err}") from None
