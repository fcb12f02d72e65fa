"""The spec's test of every claim (C01-C87), carried in the package so that the report and
``docs/claims.md`` do not send a reader to a file outside the repository.

:data:`TESTS` maps a claim id to the bullets that follow its statement in our reading of the paper
(``paper-spec.md`` section 2: the test, what it needs, notes). It is extracted, not retyped:
``python -m woundheal.claims.spec_tests PATH/TO/paper-spec.md`` rewrites ``spec_tests_data.json``
beside this module, and ``tests/claims/test_report_scale.py`` checks that every claim of the catalogue
has its text. The statements themselves are in :mod:`woundheal.claims.catalogue`.
"""
from __future__ import annotations

import json
import re
import sys
from functools import lru_cache
from pathlib import Path

DATA = Path(__file__).with_name("spec_tests_data.json")
_HEAD = re.compile(r"^\*\*(C\d\d) — .*?\*\*")


def extract(spec_text: str) -> dict[str, str]:
    """``{claim id: markdown bullets}`` of section 2 of ``paper-spec.md`` (the lines after each
    claim's bold heading line, up to the next claim or heading; blank lines dropped)."""
    section = spec_text.split("\n## 2. Claims", 1)[1].split("\n## 3.", 1)[0]
    out: dict[str, list[str]] = {}
    cur = None
    for line in section.splitlines():
        m = _HEAD.match(line)
        if m:
            cur = m.group(1)
            out[cur] = []
        elif line.startswith("#"):
            cur = None
        elif cur is not None and line.strip() and not re.fullmatch(r"-{3,}", line.strip()):
            out[cur].append(line.rstrip())
    return {k: "\n".join(v) for k, v in out.items()}


@lru_cache(maxsize=1)
def _tests() -> dict[str, str]:
    return json.loads(DATA.read_text(encoding="utf-8"))


def test_text(cid: str) -> str:
    """The spec's test of claim ``cid`` (markdown bullets; "" if the spec gives none)."""
    return _tests().get(cid, "")


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python -m woundheal.claims.spec_tests PATH/TO/paper-spec.md", file=sys.stderr)
        return 2
    tests = extract(Path(argv[0]).read_text(encoding="utf-8"))
    tmp = DATA.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(tests, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    tmp.replace(DATA)
    print(f"{len(tests)} claims written to {DATA}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
