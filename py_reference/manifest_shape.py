"""The manifest's shape against its JSON Schema (manifest.schema.json), the twin of
site/src/core/manifest_shape.js: kept apart there so that no page ships a schema
compiler, and here so that the twins match."""

from __future__ import annotations

from typing import Any

import jsonschema


def shape_problem(raw: Any, schema: dict) -> str | None:
    """The manifest's first shape problem against its JSON Schema (by place in the file),
    as one message, e.g. "manifest: passes/scene/params/x: 'unit' is a required property";
    None when it has the schema's shape (shapeProblem in site/src/core/manifest_shape.js)."""
    errors = sorted(jsonschema.Draft202012Validator(schema).iter_errors(raw), key=lambda e: [str(p) for p in e.path])
    if not errors:
        return None
    where = "/".join(str(part) for part in errors[0].path) or "(top)"
    return f"manifest: {where}: {errors[0].message}"
