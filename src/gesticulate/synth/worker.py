"""`python -m gesticulate.synth.worker SPEC_JSON OUT_DIR`: make one scene in this fresh process.

A scene gets a process of its own so that nothing an engine remembers (espeak-ng's running voice
state, onnxruntime's generator) leaks from one scene into the next; see corpus.py.
"""

from __future__ import annotations

import json
import sys

from gesticulate.synth.scene import SceneSpec, make_scene


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print("usage: python -m gesticulate.synth.worker SPEC_JSON OUT_DIR", file=sys.stderr)
        return 2
    info = make_scene(SceneSpec(**json.loads(argv[0])), argv[1])
    print(json.dumps(info))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
