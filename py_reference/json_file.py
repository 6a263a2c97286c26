"""A JSON file read with one message for what can go wrong: not there, not readable, not
JSON (with the line), each naming what the file was for."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from .errors import HarnessError


def read_json(path: Path | str, what: str) -> Any:
    """The file's JSON; a HarnessError "cannot read {what} {path}: ..." or "{what} {path}
    is not valid JSON: ..." otherwise."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as error:
        raise HarnessError(f"cannot read {what} {path}: {error.strerror}") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        raise HarnessError(f"{what} {path} is not valid JSON: {error.msg} (line {error.lineno})") from None
