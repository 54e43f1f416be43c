"""The layout planner's fallback shares on the canned-answer run: the tests' OpenAI-compatible
server (tests/support/planner_server.py: good, malformed, partial, absurd, unknown-rooms and timeout
answers, one scenario per house by the description's hash) plans the houses of the tiny params
(tests/support/tiny.py TINY) with `n` descriptions; prints layout's `planner` metrics and the
rejected answer items by reason.

    .venv/bin/python -m bench.layout_llm_shares [n_houses]
"""

from __future__ import annotations

import json
import sys
import tempfile
from collections import Counter
from pathlib import Path

from pipeline.parquet import iter_records
from pipeline.paths import Artifacts
from schemas.rejection import Rejection
from stages import describe, layout
from tests.support.fake_openai_server import running_server
from tests.support.planner_server import make_responder
from tests.support.tiny import TINY, make_params


def main(n_houses: int = 12) -> dict:
    with tempfile.TemporaryDirectory() as tmp, running_server(make_responder()) as server:
        params = make_params({**TINY, "describe": {**TINY["describe"], "n_houses": n_houses},
                              "layout": {**TINY["layout"], "n_pictures": 0, "planner": "llm",
                                         "llm": {"base_url": server.base_url, "timeout_s": 0.5,
                                                 "max_retries": 0,
                                                 "cache_dir": f"{tmp}/cache"}}})
        artifacts = Artifacts(Path(tmp) / "artifacts")
        describe.run(params, artifacts)
        metrics = layout.run(params, artifacts)
        rejected = iter_records(artifacts.root / "houses" / "rejected.parquet", Rejection)
        reasons = Counter(r.reason for r in rejected if r.reason.startswith("planner_"))
    out = {"planner": metrics["planner"], "rejected_by_reason": dict(sorted(reasons.items()))}
    print(json.dumps(out, indent=2))
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 12)
